# Campaigns and the report (console/campaign, console/report): presets, seeds and order, a small
# campaign recorded into a scratch store and reported, agreement between label sources on a store
# labelled by hand, and the `s2d campaign run` / `s2d report` command lines.
s2d_add_test(test_campaign
  SOURCES test_plan.cpp test_campaign.cpp test_campaign_cli.cpp test_agreement.cpp
  LIBS s2d_campaign s2d_report nlohmann_json::nlohmann_json fmt::fmt
  TIMEOUT 120)
target_compile_definitions(test_campaign PRIVATE S2D_CLI="$<TARGET_FILE:s2d>")
add_dependencies(test_campaign s2d)
