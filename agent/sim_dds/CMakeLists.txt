# agent/sim_dds: s2d-sim, the simulated Go2 on DDS (Unitree's topics and services, real time, faults).
find_package(Threads REQUIRED)
add_library(s2d_sim_dds STATIC sim_options.cpp faults.cpp camera_service.cpp sim_node.cpp)
target_include_directories(s2d_sim_dds PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_sim_dds PUBLIC s2d_robot s2d_go2 s2d_dds s2d_msg_convert s2d_sim s2d_sim_camera Threads::Threads
                      PRIVATE opencv_imgcodecs CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)

add_executable(s2d-sim main.cpp)
target_link_libraries(s2d-sim PRIVATE s2d_sim_dds)
set_target_properties(s2d-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
