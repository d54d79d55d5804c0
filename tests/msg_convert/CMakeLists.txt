s2d_add_test(test_msg_convert SOURCES test_msg_convert.cpp LIBS s2d_msg_convert s2d_dds
  ENV "CYCLONEDDS_URI=file://${S2D_ASSETS_DIR}/cyclonedds-loopback.xml")
