s2d_add_test(test_agent_runtime SOURCES test_sensor_intake.cpp test_trial_config.cpp test_realtime_trial.cpp test_pacer.cpp
  LIBS s2d_runtime s2d_robot_sim TIMEOUT 60)
