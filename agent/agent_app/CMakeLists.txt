# agent/agent_app: the s2d-agent executable (never links db/ or console/).
add_executable(s2d-agent main.cpp agent_server.cpp dds_sink.cpp bench_loop.cpp)
target_link_libraries(s2d-agent PRIVATE s2d_runtime s2d_robot_sim s2d_dds s2d_msg_convert CLI11::CLI11
                      nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(s2d-agent PRIVATE S2D_VERSION="${PROJECT_VERSION}")
if(TARGET s2d_robot_go2)
  target_link_libraries(s2d-agent PRIVATE s2d_robot_go2)
  target_compile_definitions(s2d-agent PRIVATE S2D_HAVE_GO2=1)
endif()
set_target_properties(s2d-agent PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
