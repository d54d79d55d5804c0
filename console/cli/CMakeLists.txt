# Every cmd_*.cpp registers one subcommand of `s2d` through the command registry.
file(GLOB S2D_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
# The registry and the subcommand-word check, apart so the tests can link them.
add_library(s2d_cli_core STATIC command_registry.cpp subcommand_words.cpp)
target_include_directories(s2d_cli_core PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_cli_core PUBLIC CLI11::CLI11 PRIVATE fmt::fmt)
add_executable(s2d main.cpp ${S2D_CLI_COMMANDS})
target_link_libraries(s2d PRIVATE s2d_cli_core s2d_cli_deps)
set_target_properties(s2d PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The libraries the commands use. Every one is a part of s2d: a missing one is a configure error,
# never a command quietly left out.
add_library(s2d_cli_deps INTERFACE)
target_link_libraries(s2d_cli_deps INTERFACE s2d_shared CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
foreach(lib IN ITEMS s2d_stats s2d_feasibility s2d_labels s2d_sim_camera s2d_nav_line s2d_sim s2d_nav s2d_trial
                     s2d_db s2d_campaign s2d_report s2d_console_dds s2d_console_model s2d_figures_files)
  if(NOT TARGET ${lib})
    message(FATAL_ERROR "s2d needs the library ${lib}, which the build did not define (its folder or its "
                        "CMakeLists.txt is missing)")
  endif()
  target_link_libraries(s2d_cli_deps INTERFACE ${lib})
endforeach()
