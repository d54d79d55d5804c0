# Tests of the SQLite trial store (db/).
add_executable(db_crash_child crash_child.cpp)
target_link_libraries(db_crash_child PRIVATE s2d_db)
target_compile_definitions(db_crash_child PRIVATE S2D_BINARY_DIR="${CMAKE_BINARY_DIR}")

s2d_add_test(test_db SOURCES
  test_sha256.cpp
  test_schema.cpp
  test_recorder.cpp
  test_labels.cpp
  test_predictions.cpp
  test_export_import.cpp
  test_check.cpp
  test_queries.cpp
  test_crash.cpp
  test_chunks.cpp
  test_annotation_revisions.cpp
  LIBS s2d_db nlohmann_json::nlohmann_json)
target_compile_definitions(test_db PRIVATE S2D_CRASH_CHILD="$<TARGET_FILE:db_crash_child>")
add_dependencies(test_db db_crash_child)

# The `s2d db ...` commands, run as a user would: exit codes and one-line errors.
s2d_add_test(test_db_cli SOURCES test_db_cli.cpp LIBS s2d_db nlohmann_json::nlohmann_json)
target_compile_definitions(test_db_cli PRIVATE S2D_CLI="$<TARGET_FILE:s2d>")
add_dependencies(test_db_cli s2d)

if(S2D_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_recorder bench_recorder.cpp)
  target_link_libraries(bench_recorder PRIVATE s2d_db benchmark::benchmark)
  target_compile_definitions(bench_recorder PRIVATE S2D_BINARY_DIR="${CMAKE_BINARY_DIR}")
endif()
