# The operator console: plot engine and actions as pure functions, layouts and scripts, and a real
# headless (EGL) screenshot of a recorded stair trial checked by the plot's own transforms.
add_library(s2d_console_test_support STATIC console_fixture.cpp)
target_link_libraries(s2d_console_test_support PUBLIC s2d_trial s2d_db s2d_labels fmt::fmt)

s2d_add_test(test_console_plot
  SOURCES test_decimate.cpp test_readout.cpp
  LIBS s2d_plot_core
  TIMEOUT 60)

s2d_add_test(test_console_app
  SOURCES test_actions.cpp test_layout.cpp test_script.cpp test_browser.cpp test_export.cpp test_labelling.cpp
          test_live_source.cpp test_overlay_view.cpp
  LIBS s2d_console_app s2d_console_test_support fmt::fmt
  TIMEOUT 120)

s2d_add_test(test_console_headless
  SOURCES test_screenshot.cpp test_video_panel.cpp
  LIBS s2d_console_app s2d_console_test_support opencv_imgcodecs fmt::fmt
  TIMEOUT 240)
target_compile_definitions(test_console_headless PRIVATE S2D_CONSOLE="$<TARGET_FILE:s2d-console>")
add_dependencies(test_console_headless s2d-console)

add_executable(console_record_fixture record_fixture_main.cpp)
target_link_libraries(console_record_fixture PRIVATE s2d_console_test_support)

# Blind coding and video files: real MJPG/AVI files written by OpenCV, a real store, the blind
# session and its headless frame; `s2d db attach-video` run as a user runs it.
add_library(s2d_console_blind_support STATIC blind_fixture.cpp)
target_link_libraries(s2d_console_blind_support PUBLIC s2d_db fmt::fmt opencv_videoio opencv_imgproc opencv_core)
s2d_add_test(test_console_blind
  SOURCES test_blind.cpp test_video.cpp
  LIBS s2d_console_app s2d_console_model s2d_console_blind_support s2d_console_test_support opencv_imgcodecs fmt::fmt
  TIMEOUT 120)
target_compile_definitions(test_console_blind PRIVATE S2D_CLI="$<TARGET_FILE:s2d>")
add_dependencies(test_console_blind s2d)
target_compile_definitions(test_console_blind PRIVATE S2D_CONSOLE="$<TARGET_FILE:s2d-console>")
add_dependencies(test_console_blind s2d-console)
add_executable(blind_store_fixture blind_store_main.cpp)
target_link_libraries(blind_store_fixture PRIVATE s2d_console_blind_support)

# `s2d figures` and the study view against a small real campaign recorded by the built `s2d`.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
s2d_add_test(test_console_figures
  SOURCES test_figures.cpp test_plot_items.cpp
  LIBS s2d_figures_files s2d_console_app s2d_report s2d_feasibility s2d_labels opencv_imgcodecs PkgConfig::IMGUI
       fmt::fmt
  TIMEOUT 300)
target_compile_definitions(test_console_figures PRIVATE S2D_CLI="$<TARGET_FILE:s2d>"
                                                     S2D_CONSOLE="$<TARGET_FILE:s2d-console>")
add_dependencies(test_console_figures s2d s2d-console)

# The simulated trial's rendered side/top video, from a recorded lockstep stair trial's ground truth.
s2d_add_test(test_console_video
  SOURCES test_rendered_video.cpp
  LIBS s2d_console_model s2d_console_test_support opencv_imgcodecs opencv_imgproc fmt::fmt
  TIMEOUT 120)

if(S2D_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_rendered_video bench_rendered_video.cpp)
  target_link_libraries(bench_rendered_video PRIVATE s2d_console_model s2d_console_test_support benchmark::benchmark)
endif()
