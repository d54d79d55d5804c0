# Every cmd_*.cpp registers one subcommand of `s2d` through the command registry.
file(GLOB S2D_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(s2d main.cpp command_registry.cpp ${S2D_CLI_COMMANDS})
target_link_libraries(s2d PRIVATE s2d_cli_deps)
set_target_properties(s2d PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The libraries the commands use; each part appends itself when it exists.
add_library(s2d_cli_deps INTERFACE)
target_link_libraries(s2d_cli_deps INTERFACE s2d_shared CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
foreach(lib IN ITEMS s2d_stats s2d_feasibility s2d_labels s2d_sim_camera s2d_nav_line s2d_sim s2d_nav s2d_trial s2d_db s2d_campaign s2d_console_dds)
  if(TARGET ${lib})
    target_link_libraries(s2d_cli_deps INTERFACE ${lib})
  endif()
endforeach()
