# s2d_campaign: campaigns of simulated trials into the trial store (the report is console/report).
file(GLOB S2D_CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(Threads REQUIRED)
add_library(s2d_campaign STATIC ${S2D_CAMPAIGN_SOURCES})
target_include_directories(s2d_campaign PUBLIC ${S2D_ROOT})
target_link_libraries(s2d_campaign PUBLIC s2d_trial s2d_db s2d_stats s2d_labels nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt Threads::Threads)
target_compile_definitions(s2d_campaign PRIVATE S2D_VERSION="${PROJECT_VERSION}")
