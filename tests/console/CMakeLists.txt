# The operator console: plot engine and actions as pure functions, layouts and scripts, and a real
# headless (EGL) screenshot of a recorded stair trial checked by the plot's own transforms.
add_library(s2d_console_test_support STATIC console_fixture.cpp)
target_link_libraries(s2d_console_test_support PUBLIC s2d_trial s2d_db s2d_labels fmt::fmt)

s2d_add_test(test_console_plot
  SOURCES test_decimate.cpp test_readout.cpp
  LIBS s2d_plot_core
  TIMEOUT 60)

s2d_add_test(test_console_app
  SOURCES test_actions.cpp test_layout.cpp test_script.cpp test_browser.cpp test_export.cpp test_live_source.cpp
          test_overlay_view.cpp
  LIBS s2d_console_app s2d_console_test_support fmt::fmt
  TIMEOUT 120)

s2d_add_test(test_console_headless
  SOURCES test_screenshot.cpp
  LIBS s2d_console_app s2d_console_test_support opencv_imgcodecs fmt::fmt
  TIMEOUT 240)
target_compile_definitions(test_console_headless PRIVATE S2D_CONSOLE="$<TARGET_FILE:s2d-console>")
add_dependencies(test_console_headless s2d-console)

add_executable(console_record_fixture record_fixture_main.cpp)
target_link_libraries(console_record_fixture PRIVATE s2d_console_test_support)
