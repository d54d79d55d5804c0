# console/: the batch CLI `s2d` (and, later, the operator console). May use agent/, db/, shared/.
add_subdirectory(campaign)
add_subdirectory(report)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dds/CMakeLists.txt)
  add_subdirectory(dds)
endif()
add_subdirectory(cli)
