s2d_add_test(test_go2 SOURCES test_go2_api.cpp test_go2_state.cpp LIBS s2d_go2 nlohmann_json::nlohmann_json)
