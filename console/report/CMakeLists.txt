# s2d_report: a trial store's campaigns turned into the paper's Tables 5-8, the H1-H3 tests and kappa.
file(GLOB S2D_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(s2d_report STATIC ${S2D_REPORT_SOURCES})
target_include_directories(s2d_report PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_report PUBLIC s2d_campaign s2d_db s2d_stats s2d_labels nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt)
