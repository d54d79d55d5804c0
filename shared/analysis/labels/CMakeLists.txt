# Trial labels and metrics from the recorded streams (paper Sections 5.4 and 6).
add_library(s2d_labels STATIC stair_labels.cpp corridor_metrics.cpp line_metrics.cpp)
target_include_directories(s2d_labels PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_labels PUBLIC s2d_shared)
