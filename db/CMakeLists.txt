# db/: the SQLite trial store. May depend on shared/ only.
# One library over four rooms: store/ (the file and its tables), schema/ (migrations, check, columns),
# recording/ (the recorder and its queues), interchange/ (CSV, export, import, backup).
set(S2D_DB_ROOMS store schema recording interchange)
set(S2D_DB_SOURCES)
foreach(room IN LISTS S2D_DB_ROOMS)
  file(GLOB room_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  if(NOT room_sources)
    message(FATAL_ERROR "db/${room}/ has no sources")
  endif()
  list(APPEND S2D_DB_SOURCES ${room_sources})
endforeach()
add_library(s2d_db STATIC ${S2D_DB_SOURCES})
target_include_directories(s2d_db PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_db PUBLIC s2d_shared SQLite::SQLite3 PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
