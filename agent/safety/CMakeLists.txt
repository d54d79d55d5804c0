# agent/safety: the pure safety supervisor (no threads, sleeps or I/O): command limits, hostile-sample
# checks, the console lease, the e-stop latch and the per-iteration supervisor.
add_library(s2d_safety STATIC command_limits.cpp sample_checks.cpp lease.cpp supervisor.cpp)
target_include_directories(s2d_safety PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_safety PUBLIC s2d_shared PRIVATE fmt::fmt)
