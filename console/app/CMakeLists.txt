# console/app: s2d-console's shell (window, headless EGL, benchmark), application state, actions,
# layouts, scripts and panels. s2d_console_app is everything but main() (the tests link it).
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)

add_library(s2d_console_app STATIC
  action_lines.cpp actions.cpp export_actions.cpp overlay_actions.cpp layout.cpp script.cpp options.cpp
  study_actions.cpp frame.cpp panels.cpp map_panel.cpp overlay_panel.cpp study_panel.cpp
  video_actions.cpp video_panel.cpp
  label_actions.cpp agreement_actions.cpp label_script.cpp label_panels.cpp
  gl_render.cpp headless_mode.cpp window_mode.cpp bench_mode.cpp
  blind_order.cpp blind_actions.cpp blind_frame.cpp blind_script.cpp blind_mode.cpp
  live_link.cpp live_actions.cpp live_panel.cpp bench_live.cpp)
target_include_directories(s2d_console_app PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_console_app
  PUBLIC s2d_console_model s2d_console_dds s2d_plot s2d_db s2d_shared s2d_figures s2d_report
  PRIVATE PkgConfig::IMGUI PkgConfig::GLFW OpenGL::OpenGL OpenGL::EGL ${CMAKE_DL_LIBS}
          opencv_imgcodecs opencv_imgproc CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)

add_executable(s2d-console main.cpp)
target_link_libraries(s2d-console PRIVATE s2d_console_app fmt::fmt)
set_target_properties(s2d-console PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
