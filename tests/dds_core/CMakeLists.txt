s2d_add_test(test_dds_wrapper SOURCES test_dds_wrapper.cpp LIBS s2d_dds
  ENV "CYCLONEDDS_URI=file://${S2D_ASSETS_DIR}/cyclonedds-loopback.xml")
