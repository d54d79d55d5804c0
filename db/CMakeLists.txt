# db/: the SQLite trial store. May depend on shared/ only.
file(GLOB S2D_DB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(S2D_DB_SOURCES)
  add_library(s2d_db STATIC ${S2D_DB_SOURCES})
  target_include_directories(s2d_db PUBLIC ${S2D_ROOT})
  target_link_libraries(s2d_db PUBLIC s2d_shared SQLite::SQLite3 PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
endif()
