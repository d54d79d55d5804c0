s2d_add_test(test_camera SOURCES test_camera_model.cpp test_camera_geometry.cpp test_camera_render.cpp
             LIBS s2d_sim_camera nlohmann_json::nlohmann_json opencv_imgcodecs)

if(S2D_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_camera bench_camera.cpp)
  target_link_libraries(bench_camera PRIVATE s2d_sim_camera s2d_nav_line nlohmann_json::nlohmann_json
                                             benchmark::benchmark_main)
endif()
