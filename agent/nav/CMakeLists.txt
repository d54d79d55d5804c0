# agent/nav: pure navigation logic (no sleeps, threads, sockets or files). The OpenCV line pipeline
# has its own subfolder.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/line/CMakeLists.txt)
  add_subdirectory(line)
endif()
file(GLOB S2D_NAV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(S2D_NAV_SOURCES)
  add_library(s2d_nav STATIC ${S2D_NAV_SOURCES})
  target_include_directories(s2d_nav PUBLIC ${S2D_ROOT})
  target_link_libraries(s2d_nav PUBLIC s2d_shared PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
  if(TARGET s2d_nav_line)
    target_link_libraries(s2d_nav PUBLIC s2d_nav_line)
  endif()
endif()
