# console/model: a trial as the console holds it (typed column arrays loaded from the store), the
# trial browser's rows, the thresholds a trial ran with. No ImGui, no GL.
add_library(s2d_console_model STATIC stream_columns.cpp recorded_source.cpp live_source.cpp trial_context.cpp trial_index.cpp
            overlay.cpp video_file.cpp trial_video.cpp truth_render.cpp rendered_video.cpp)
target_include_directories(s2d_console_model PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_console_model PUBLIC s2d_db s2d_shared s2d_plot_core
                      PRIVATE s2d_trial s2d_nav_line s2d_labels opencv_imgcodecs opencv_imgproc opencv_videoio nlohmann_json::nlohmann_json fmt::fmt)
