# Fault tests: the robot vanishing at every loop rate, the recorder killed, a full disk, the wall clock
# stepped back. Real processes over Cyclone on loopback, domain ids 191-199 (tests/README.md).
set(_dds_env "CYCLONEDDS_URI=file://${S2D_ASSETS_DIR}/cyclonedds-loopback.xml")

if(TARGET s2d-agent AND TARGET s2d-sim)
  s2d_add_test(test_stop_latency SERIAL SOURCES test_stop_latency.cpp
    LIBS s2d_dds s2d_msg_convert s2d_dds_record_testutil nlohmann_json::nlohmann_json TIMEOUT 60 ENV "${_dds_env}")
  target_include_directories(test_stop_latency PRIVATE ${S2D_ROOT})
  add_dependencies(test_stop_latency s2d-agent s2d-sim)
endif()

if(TARGET s2d)
  s2d_add_test(test_recorder_kill SERIAL SOURCES test_recorder_kill.cpp
    LIBS s2d_dds s2d_db s2d_dds_record_testutil TIMEOUT 120 ENV "${_dds_env}")
  target_include_directories(test_recorder_kill PRIVATE ${S2D_ROOT})
  target_compile_definitions(test_recorder_kill PRIVATE S2D_TEST_PUBLISHER="$<TARGET_FILE:dds_test_publisher>")
  add_dependencies(test_recorder_kill s2d dds_test_publisher)
endif()

# Mounts a 2 MiB tmpfs (root only; skips otherwise, with the reason).
s2d_add_test(test_disk_full SOURCES test_disk_full.cpp
  LIBS s2d_db s2d_dds_record_testutil TIMEOUT 90 ENV "${_dds_env}")
target_compile_definitions(test_disk_full PRIVATE S2D_TEST_PUBLISHER="$<TARGET_FILE:dds_test_publisher>")
add_dependencies(test_disk_full dds_test_publisher s2d)

# The wall clock stepped for the processes under test only (clock_step_shim.c says why).
add_library(s2d_clock_step_shim SHARED clock_step_shim.c)
target_link_libraries(s2d_clock_step_shim PRIVATE dl)
if(TARGET s2d-agent AND TARGET s2d-sim)
  s2d_add_test(test_clock_step SERIAL SOURCES test_clock_step.cpp
    LIBS s2d_dds s2d_msg_convert s2d_db s2d_dds_record_testutil nlohmann_json::nlohmann_json TIMEOUT 90
    ENV "${_dds_env}")
  target_include_directories(test_clock_step PRIVATE ${S2D_ROOT})
  target_compile_definitions(test_clock_step PRIVATE S2D_CLOCK_STEP_SHIM="$<TARGET_FILE:s2d_clock_step_shim>")
  add_dependencies(test_clock_step s2d-agent s2d-sim s2d s2d_clock_step_shim)
endif()

# The truth clock across a wall-clock step, without DDS.
s2d_add_test(test_truth_clock_step SOURCES test_truth_clock_step.cpp LIBS s2d_console_dds)
