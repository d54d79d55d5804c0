# cmake -DNPM=npm -DNODE=node -DDIR=build/node -P install_mcap_core.cmake
# Installs Foxglove's @mcap/core 2.x into DIR/node_modules unless it is there already, and prints its version.
set(pkg ${DIR}/node_modules/@mcap/core/package.json)
if(NOT EXISTS ${pkg})
  file(MAKE_DIRECTORY ${DIR})
  execute_process(COMMAND ${NPM} install --prefix ${DIR} --no-audit --no-fund @mcap/core@2
                  WORKING_DIRECTORY ${DIR} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0 OR NOT EXISTS ${pkg})
    message(FATAL_ERROR "npm install @mcap/core@2 into ${DIR} failed (${rc}): the npm registry must be reachable")
  endif()
endif()
file(READ ${pkg} text)
string(JSON version GET "${text}" version)
execute_process(COMMAND ${NODE} --version OUTPUT_VARIABLE node_version OUTPUT_STRIP_TRAILING_WHITESPACE)
message(STATUS "@mcap/core ${version} in ${DIR}, Node.js ${node_version}")
