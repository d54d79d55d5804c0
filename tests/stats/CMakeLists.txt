# The statistics library against reference values computed with R (the R command is beside each).
s2d_add_test(test_stats
  SOURCES test_binomial.cpp test_fisher.cpp test_cmh.cpp test_logistic.cpp test_bootstrap.cpp
          test_mann_whitney.cpp test_kappa.cpp test_ablation.cpp test_table8.cpp
  LIBS s2d_stats)

# The `s2d stats ablation` command line: exit 2 and one line on a malformed CSV, JSON on table8.csv.
add_test(NAME stats_cli_ablation
  COMMAND ${CMAKE_COMMAND} -DS2D=$<TARGET_FILE:s2d> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
set_tests_properties(stats_cli_ablation PROPERTIES TIMEOUT 60)
