# Trial labels and metrics from the recorded streams (issue 4 section 2.1-2.2).
add_library(s2d_labels STATIC stair_labels.cpp corridor_metrics.cpp line_metrics.cpp)
target_include_directories(s2d_labels PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_labels PUBLIC s2d_shared)
