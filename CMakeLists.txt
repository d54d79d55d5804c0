cmake_minimum_required(VERSION 3.25)
project(s2d VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

add_compile_options(-Wall -Wextra)

option(S2D_BUILD_TESTS "Build the GoogleTest suites" ON)
option(S2D_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(SQLite3 REQUIRED)

# Everything includes from the project root: "shared/course/course.hpp", "agent/sim/sim.hpp", ...
set(S2D_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
set(S2D_ASSETS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/assets)

add_subdirectory(shared)
add_subdirectory(agent)
add_subdirectory(db)
add_subdirectory(console)

if(S2D_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
