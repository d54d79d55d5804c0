# agent/runtime: the real-time trial (control loop and camera pipeline on their own threads, the
# coordinator and the safety supervisor) and the start command's configuration.
add_library(s2d_runtime STATIC realtime_trial.cpp safety_watch.cpp trial_config.cpp)
target_include_directories(s2d_runtime PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_runtime PUBLIC s2d_robot s2d_safety s2d_nav s2d_nav_line s2d_trial s2d_msg_convert
                      PRIVATE opencv_imgcodecs nlohmann_json::nlohmann_json fmt::fmt)
