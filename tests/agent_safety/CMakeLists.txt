s2d_add_test(test_agent_safety SOURCES test_command_limits.cpp test_sample_checks.cpp test_lease.cpp
  test_supervisor.cpp LIBS s2d_safety)
