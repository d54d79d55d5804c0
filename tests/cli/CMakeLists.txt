# The `s2d` command line itself: subcommand words, registration, exit codes, run as a user runs them.
s2d_add_test(test_cli SOURCES test_cli.cpp test_subcommand_words.cpp LIBS s2d_cli_core fmt::fmt)
target_compile_definitions(test_cli PRIVATE S2D_CLI="$<TARGET_FILE:s2d>")
add_dependencies(test_cli s2d)
