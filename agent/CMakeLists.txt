# agent/: the robot-side agent. May depend on shared/ only (never db/ or console/).
foreach(part IN ITEMS sim nav trial safety robot runtime agent_app sim_dds)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
