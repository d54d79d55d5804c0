# GoogleTest suites, one subfolder per part of the project; run with ctest.
find_package(GTest REQUIRED)
set(S2D_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})
include(GoogleTest)

# s2d_add_test(NAME [SERIAL] SOURCES src... LIBS lib... [TIMEOUT s] [ENV k=v...] [PROPERTIES k v...]): one
# test executable, its cases discovered for ctest; SERIAL runs each case alone; PROPERTIES are more ctest
# properties of every case (e.g. FIXTURES_REQUIRED).
function(s2d_add_test name)
  cmake_parse_arguments(T "SERIAL" "TIMEOUT" "SOURCES;LIBS;ENV;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE S2D_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             S2D_ASSETS_DIR="${S2D_ASSETS_DIR}"
                                             S2D_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  set(serial)
  if(T_SERIAL)
    set(serial RUN_SERIAL TRUE)  # real-time tests: no other ctest test competes for the cores
  endif()
  # ENV reaches the test through the executable itself (test_env.cpp sets each NAME=value before main,
  # unless the caller's environment has it): gtest_discover_tests hands set_tests_properties an
  # ENVIRONMENT list as separate words, so every entry past the first was read as a property name and
  # dropped (CYCLONEDDS_URI was). A generated file per test, so no other source's flags change.
  list(JOIN T_ENV "|" _env)
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${name}_env.cpp
       CONTENT "extern const char* const kS2dTestEnv;\nconst char* const kS2dTestEnv = R\"s2d(${_env})s2d\";\n")
  target_sources(${name} PRIVATE ${S2D_TESTS_DIR}/test_env.cpp ${CMAKE_CURRENT_BINARY_DIR}/${name}_env.cpp)
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES TIMEOUT ${T_TIMEOUT} ${serial} ${T_PROPERTIES} ENVIRONMENT "S2D_ASSETS=${S2D_ASSETS_DIR}")
endfunction()

file(GLOB _suites LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(s IN LISTS _suites)
  if(IS_DIRECTORY ${s} AND EXISTS ${s}/CMakeLists.txt)
    add_subdirectory(${s})
  endif()
endforeach()
