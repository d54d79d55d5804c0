# console/figures: the paper's figures from a trial store. s2d_figures_data is pure (no ImGui, no GL):
# the series and their CSVs. s2d_figures draws them with the plot engine; s2d_figures_files renders
# them headless (the console's EGL renderer) into PNG files.
add_library(s2d_figures_data STATIC figure_data.cpp figure_csv.cpp study_poller.cpp)
target_include_directories(s2d_figures_data PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_figures_data PUBLIC s2d_report s2d_campaign s2d_console_model s2d_db s2d_stats s2d_labels
                      s2d_feasibility s2d_trial PRIVATE fmt::fmt)

find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(s2d_figures STATIC figure_draw.cpp)
target_link_libraries(s2d_figures PUBLIC s2d_figures_data s2d_plot PRIVATE PkgConfig::IMGUI fmt::fmt)

add_library(s2d_figures_files STATIC figure_files.cpp)
target_link_libraries(s2d_figures_files PUBLIC s2d_figures s2d_console_app PRIVATE PkgConfig::IMGUI fmt::fmt)
find_package(Threads REQUIRED)
target_link_libraries(s2d_figures_data PRIVATE Threads::Threads)
