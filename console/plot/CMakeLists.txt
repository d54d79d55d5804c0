# console/plot: the plot engine. s2d_plot_core is pure (decimation, state runs, transforms; no ImGui),
# s2d_plot draws with ImGui's draw list.
add_library(s2d_plot_core STATIC decimate.cpp runs.cpp)
target_include_directories(s2d_plot_core PUBLIC ${S2D_ROOT})

find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(s2d_plot STATIC plot.cpp plot_items.cpp)
target_link_libraries(s2d_plot PUBLIC s2d_plot_core PRIVATE PkgConfig::IMGUI)
