s2d_add_test(test_line SOURCES test_line_detect.cpp test_line_follow.cpp test_line_corner.cpp test_line_closed_loop.cpp
             LIBS s2d_nav_line s2d_sim_camera nlohmann_json::nlohmann_json fmt::fmt)
# The line follower on the simulated Go2 in lockstep (shipped course, robot and parameters).
s2d_add_test(test_line_trial SOURCES test_line_trial.cpp LIBS s2d_trial)

if(S2D_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_line bench_line.cpp)
  target_link_libraries(bench_line PRIVATE s2d_nav_line s2d_sim_camera nlohmann_json::nlohmann_json
                                           benchmark::benchmark_main)
endif()
