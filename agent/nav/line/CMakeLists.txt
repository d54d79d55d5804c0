# s2d_nav_line: the line-following module (tape detection in the camera image, PD steering with
# lost-line recovery). Pure: no sleeps, threads, sockets or file I/O.
add_library(s2d_nav_line STATIC
  line_detect.cpp
  line_follow.cpp
  line_params.cpp
)
target_include_directories(s2d_nav_line PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_nav_line PUBLIC s2d_shared opencv_core PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
