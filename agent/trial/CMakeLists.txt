# agent/trial: the one trial runner (trial_run), its lockstep driver, trial options, records and summaries.
file(GLOB S2D_TRIAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(s2d_trial STATIC ${S2D_TRIAL_SOURCES})
target_include_directories(s2d_trial PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_trial PUBLIC s2d_sim s2d_nav s2d_sim_camera s2d_nav_line s2d_labels
                      PRIVATE opencv_imgcodecs nlohmann_json::nlohmann_json fmt::fmt)
