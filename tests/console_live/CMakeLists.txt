# The live console over real Cyclone DDS on loopback against s2d-sim and s2d-agent child processes
# (domain ids 180-199). SERIAL: real-time trials; label `dds` like the other link tests.
set(_dds_env "CYCLONEDDS_URI=file://${S2D_ASSETS_DIR}/cyclonedds-loopback.xml")
if(TARGET s2d-agent AND TARGET s2d-sim)
  s2d_add_test(test_console_live SERIAL SOURCES test_console_live.cpp
    LIBS s2d_console_app s2d_dds_record_testutil fmt::fmt
    ENV "${_dds_env}" TIMEOUT 150 PROPERTIES LABELS dds)
  add_dependencies(test_console_live s2d-agent s2d-sim s2d-console)
endif()

# A real window on Xvfb, driven by xdotool (needs Xvfb, xdotool, xdpyinfo, ImageMagick's import).
find_program(S2D_XVFB Xvfb)
find_program(S2D_XDOTOOL xdotool)
if(TARGET s2d-agent AND TARGET s2d-sim AND S2D_XVFB AND S2D_XDOTOOL)
  s2d_add_test(test_console_window SERIAL SOURCES test_console_window.cpp
    LIBS s2d_console_dds s2d_db s2d_dds_record_testutil fmt::fmt
    ENV "${_dds_env}" TIMEOUT 200 PROPERTIES LABELS dds)
  add_dependencies(test_console_window s2d-agent s2d-sim s2d-console)
endif()
