# console/dds/: the console's DDS side — the recorder of every trial into the trial store and the
# trial client (lease heartbeats, commands, events). Used by `s2d record|trial|status` and by
# `s2d-console --domain`. Never linked by the agent.
file(GLOB S2D_CONSOLE_DDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(s2d_console_dds STATIC ${S2D_CONSOLE_DDS_SOURCES})
target_include_directories(s2d_console_dds PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_console_dds PUBLIC s2d_dds s2d_msg_convert s2d_db s2d_shared PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
