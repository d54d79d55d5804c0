# The MCAP export (db/interchange/mcap_*): the encodings against known bytes, and exported files of a
# recorded trial read by a peer, Foxglove's @mcap/core, which the fixture below installs with npm.
s2d_add_test(test_mcap_encoding SOURCES test_mcap_encoding.cpp LIBS s2d_db)

find_program(S2D_NODE NAMES node nodejs)
find_program(S2D_NPM NAMES npm)
if(NOT S2D_NODE OR NOT S2D_NPM)
  message(FATAL_ERROR "tests/mcap needs Node.js and npm (the MCAP export is checked with Foxglove's @mcap/core): "
                      "scripts/install-deps.sh installs the Debian packages nodejs and npm")
endif()
set(S2D_NODE_DIR ${CMAKE_BINARY_DIR}/node)
configure_file(read_mcap.mjs ${S2D_NODE_DIR}/read_mcap.mjs COPYONLY)
# Installs @mcap/core 2.x into build/node once (the first run needs the npm registry); every peer test needs it.
add_test(NAME mcap_node_modules
         COMMAND ${CMAKE_COMMAND} -DNPM=${S2D_NPM} -DNODE=${S2D_NODE} -DDIR=${S2D_NODE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_mcap_core.cmake)
set_tests_properties(mcap_node_modules PROPERTIES FIXTURES_SETUP mcap_node TIMEOUT 600)

s2d_add_test(test_mcap_peer SOURCES test_mcap_peer.cpp
  LIBS s2d_campaign s2d_db nlohmann_json::nlohmann_json
  TIMEOUT 300
  PROPERTIES FIXTURES_REQUIRED mcap_node)
target_compile_definitions(test_mcap_peer PRIVATE S2D_CLI="$<TARGET_FILE:s2d>")
add_dependencies(test_mcap_peer s2d)

if(S2D_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_mcap_export bench_mcap_export.cpp)
  target_link_libraries(bench_mcap_export PRIVATE s2d_db benchmark::benchmark)
  target_compile_definitions(bench_mcap_export PRIVATE S2D_BINARY_DIR="${CMAKE_BINARY_DIR}")
endif()
