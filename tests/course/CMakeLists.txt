s2d_add_test(test_course SOURCES test_course.cpp LIBS s2d_shared)
