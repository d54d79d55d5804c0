# s2d-sim over real Cyclone on loopback; the binary runs as a child process (domain ids 101-119).
set(_dds_env "CYCLONEDDS_URI=file://${S2D_ASSETS_DIR}/cyclonedds-loopback.xml")
s2d_add_test(test_sim_dds_streams SOURCES test_sim_dds_streams.cpp LIBS s2d_go2 s2d_dds ENV ${_dds_env})
s2d_add_test(test_sim_dds_services SOURCES test_sim_dds_services.cpp
  LIBS s2d_go2 s2d_dds s2d_sim_camera opencv_imgcodecs nlohmann_json::nlohmann_json ENV ${_dds_env})
s2d_add_test(test_sim_dds_cli SOURCES test_sim_dds_cli.cpp LIBS s2d_sim_dds ENV ${_dds_env})
foreach(t test_sim_dds_streams test_sim_dds_services test_sim_dds_cli)
  add_dependencies(${t} s2d-sim)  # the tests launch the binary
endforeach()
