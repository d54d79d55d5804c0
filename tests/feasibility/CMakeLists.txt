# Corridor-corner feasibility (shared/analysis/feasibility) and `s2d feasibility`.
s2d_add_test(test_feasibility SOURCES test_feasibility.cpp LIBS s2d_feasibility)
# The CLI itself: exit code 2 with one line on bad input; JSON and the grid on the paper's values.
foreach(mode IN ITEMS bad_input json grid)
  add_test(NAME feasibility_cli_${mode}
           COMMAND ${CMAKE_COMMAND} -DS2D=$<TARGET_FILE:s2d> -DMODE=${mode}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  set_tests_properties(feasibility_cli_${mode} PROPERTIES TIMEOUT 120)
endforeach()
