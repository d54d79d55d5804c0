# shared/msg/: DDS wire types, compiled by Cyclone's idlc into C (one static library so the type
# descriptors exist once). unitree_*.idl: Unitree's types exactly as the Go2 speaks them;
# s2d.idl: the project's own topics under rt/s2d/.
find_package(CycloneDDS REQUIRED)
file(GLOB S2D_IDL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/idl/*.idl)
idlc_generate(TARGET s2d_msgs_idl FILES ${S2D_IDL_FILES} DEFAULT_EXTENSIBILITY final)
# Linked PRIVATE: the INTERFACE target carries the generated .c files, which must compile once.
add_library(s2d_msgs STATIC ${CMAKE_CURRENT_SOURCE_DIR}/msgs.c)
target_link_libraries(s2d_msgs PRIVATE s2d_msgs_idl PUBLIC CycloneDDS::ddsc)
target_include_directories(s2d_msgs PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
set_target_properties(s2d_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)

# shared/dds/: the typed C++ layer over the C API.
add_library(s2d_dds STATIC ${S2D_ROOT}/shared/dds/dds.cpp ${S2D_ROOT}/shared/dds/keep_awake.cpp)
target_include_directories(s2d_dds PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_dds PUBLIC s2d_msgs CycloneDDS::ddsc fmt::fmt)

# s2d_msg_convert: the project's records (shared/trace) <-> the rt/s2d/ wire types (s2d_convert.hpp).
add_library(s2d_msg_convert STATIC ${CMAKE_CURRENT_SOURCE_DIR}/s2d_convert.cpp)
target_include_directories(s2d_msg_convert PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_msg_convert PUBLIC s2d_msgs s2d_shared PRIVATE fmt::fmt)
