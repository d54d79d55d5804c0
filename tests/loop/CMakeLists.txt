# The loop driver and trial summaries on the simulated Go2 (shipped course, robot and parameters).
s2d_add_test(test_loop SOURCES test_trial_summary.cpp test_e2e_trial.cpp LIBS s2d_loop nlohmann_json::nlohmann_json)
