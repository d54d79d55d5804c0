# s2d-agent as a child process over DDS (loopback). Domain ids 120-149 (engineer H2's range).
s2d_add_test(test_agent_sim SOURCES test_agent_sim.cpp LIBS s2d_dds s2d_msg_convert nlohmann_json::nlohmann_json
  TIMEOUT 60 ENV "CYCLONEDDS_URI=file://${S2D_ASSETS_DIR}/cyclonedds-loopback.xml")
target_include_directories(test_agent_sim PRIVATE ${S2D_ROOT})
add_dependencies(test_agent_sim s2d-agent)

if(TARGET s2d-sim)
  # SERIAL, and up to three runs of a comparison when s2d-sim fell behind real time: never a skip.
  s2d_add_test(test_agent_go2 SERIAL SOURCES test_agent_go2.cpp LIBS s2d_dds s2d_msg_convert s2d_trial s2d_go2
    nlohmann_json::nlohmann_json TIMEOUT 300 ENV "CYCLONEDDS_URI=file://${S2D_ASSETS_DIR}/cyclonedds-loopback.xml")
  target_include_directories(test_agent_go2 PRIVATE ${S2D_ROOT})
  add_dependencies(test_agent_go2 s2d-agent s2d-sim)
endif()
