# GoogleTest suites, one subfolder per part of the project; run with ctest.
find_package(GTest REQUIRED)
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
  # ${serial} and ${T_PROPERTIES} before ENVIRONMENT: with an ENV of its own, ENVIRONMENT's list reaches set_tests_properties
  # as separate words, and whatever follows it is lost.
  # The ENVIRONMENT list goes to set_tests_properties as one value: its ';' escaped, or every entry past
  # the first would be read as a property name and dropped (CYCLONEDDS_URI was, before).
  set(_env "S2D_ASSETS=${S2D_ASSETS_DIR}")
  foreach(e IN LISTS T_ENV)
    string(APPEND _env "\\\\\\;${e}")
  endforeach()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES TIMEOUT ${T_TIMEOUT} ${serial} ${T_PROPERTIES} ENVIRONMENT "${_env}")
endfunction()

file(GLOB _suites LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(s IN LISTS _suites)
  if(IS_DIRECTORY ${s} AND EXISTS ${s}/CMakeLists.txt)
    add_subdirectory(${s})
  endif()
endforeach()
