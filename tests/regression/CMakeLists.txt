# The regression golden: the paper campaign at seed 1 and the README's `s2d run` figures, compared with
# committed JSON. A refactor must leave them unchanged; regenerate only deliberately
# (`S2D_UPDATE_GOLDEN=1 ctest --test-dir build -R Golden`, then review the diff).
s2d_add_test(test_regression_golden
  SOURCES test_golden.cpp
  LIBS nlohmann_json::nlohmann_json fmt::fmt
  TIMEOUT 900)
target_compile_definitions(test_regression_golden PRIVATE S2D_CLI="$<TARGET_FILE:s2d>"
                                                          S2D_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
add_dependencies(test_regression_golden s2d)
