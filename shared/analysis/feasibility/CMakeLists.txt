# shared/analysis/feasibility: the corridor-corner feasibility analysis (paper Section 4.3, Figure 5).
add_library(s2d_feasibility STATIC
  sweep.cpp
  feasibility.cpp
)
target_include_directories(s2d_feasibility PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_feasibility PUBLIC s2d_shared)
