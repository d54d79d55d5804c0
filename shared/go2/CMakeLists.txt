# shared/go2: the Go2 protocol (sport api, videohub, Request_/Response_, state conversions) for
# both s2d-sim and the agent's go2 backend.
add_library(s2d_go2 STATIC go2_api.cpp go2_state.cpp)
target_include_directories(s2d_go2 PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_go2 PUBLIC s2d_msgs s2d_shared PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
