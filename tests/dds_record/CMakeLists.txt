# The console's DDS recorder and trial client over real Cyclone DDS on loopback (domain ids 150-179).
set(_dds_env "CYCLONEDDS_URI=file://${S2D_ASSETS_DIR}/cyclonedds-loopback.xml")

# The tests' stand-in agent, a separate process.
add_executable(dds_test_publisher dds_test_publisher.cpp)
target_link_libraries(dds_test_publisher PRIVATE s2d_dds s2d_shared)
target_include_directories(dds_test_publisher PRIVATE ${S2D_ROOT})

add_library(s2d_dds_record_testutil STATIC child_process.cpp)
target_include_directories(s2d_dds_record_testutil PUBLIC ${S2D_ROOT})

s2d_add_test(test_dds_recorder SOURCES test_dds_recorder.cpp
  LIBS s2d_console_dds s2d_labels s2d_dds_record_testutil ENV "${_dds_env}" TIMEOUT 60)
target_compile_definitions(test_dds_recorder PRIVATE S2D_TEST_PUBLISHER="$<TARGET_FILE:dds_test_publisher>")
add_dependencies(test_dds_recorder dds_test_publisher)

# The link under its target load, 500 Hz telemetry plus 30 Hz ROI JPEGs (10 minutes by default); a program, not a ctest test.
if(S2D_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_dds_link bench_dds_link.cpp)
  target_link_libraries(bench_dds_link PRIVATE s2d_console_dds s2d_dds_record_testutil opencv_imgcodecs
                        benchmark::benchmark)
endif()

s2d_add_test(test_trial_client SOURCES test_trial_client.cpp LIBS s2d_console_dds ENV "${_dds_env}" TIMEOUT 60)

# Needs the other engineers' programs: s2d-sim, s2d-agent and the s2d CLI itself.
if(TARGET s2d-agent AND TARGET s2d-sim)
  s2d_add_test(test_record_agent SOURCES test_record_agent.cpp
    LIBS s2d_console_dds s2d_dds_record_testutil nlohmann_json::nlohmann_json ENV "${_dds_env}" TIMEOUT 60)
  add_dependencies(test_record_agent s2d-agent s2d-sim s2d)
endif()
