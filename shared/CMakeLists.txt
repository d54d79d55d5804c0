# shared/: code both the agent and the console use. Depends on nothing else in the project.
add_library(s2d_shared STATIC
  core/json_reader.cpp
  core/param_table.cpp
  math/geometry.cpp
  course/course.cpp
  trace/trace.cpp
  robot/robot_io.cpp
)
target_include_directories(s2d_shared PUBLIC ${S2D_ROOT})
target_compile_definitions(s2d_shared PRIVATE S2D_ASSETS_DIR="${S2D_ASSETS_DIR}")
target_link_libraries(s2d_shared PUBLIC fmt::fmt PRIVATE nlohmann_json::nlohmann_json)

# Analysis libraries (statistics, labels, corridor feasibility), one folder each.
foreach(part IN ITEMS analysis msg go2)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
