# The trial runner (lockstep and real time), trial summaries on the simulated Go2 (shipped course, robot and parameters).
s2d_add_test(test_trial SOURCES test_trial_summary.cpp test_e2e_trial.cpp test_trial_run.cpp LIBS s2d_trial nlohmann_json::nlohmann_json)
