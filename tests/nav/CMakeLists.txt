s2d_add_test(test_nav SOURCES test_stair.cpp test_corridor.cpp test_coordinator.cpp test_params.cpp LIBS s2d_nav)
