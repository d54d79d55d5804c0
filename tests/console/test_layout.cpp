// Layout files: the shipped ones load; a bad one is refused naming the file, the field and the reason.
#include <gtest/gtest.h>

#include <fstream>

#include "console/app/layout.hpp"
#include "console_fixture.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

std::string refusal(const std::string& text, const std::string& name = "bad") {
  test::ScratchDir d;
  const std::string path = d.file(name + ".json");
  std::ofstream(path) << text;
  try {
    load_layout(path);
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << "names the file: " << m;
    return m;
  }
  ADD_FAILURE() << "accepted: " << text;
  return "";
}

TEST(Layout, ShippedLayoutsLoadOnePerTrialKind) {
  const auto all = load_layout_dir(default_layout_dir());
  for (const char* kind : {"stair", "corridor", "e2e", "line"}) {
    ASSERT_TRUE(all.count(kind)) << kind;
    const Layout& l = all.at(kind);
    EXPECT_EQ(l.kinds, std::vector<std::string>{kind});
    EXPECT_FALSE(l.columns.empty());
  }
  bool has_pitch = false;
  for (const auto& c : all.at("stair").columns)
    for (const auto& p : c.panels) has_pitch = has_pitch || p.kind == PanelKind::pitch;
  EXPECT_TRUE(has_pitch);
}

TEST(Layout, RoundTripsThroughItsJson) {
  const Layout a = load_layout(default_layout_dir() + "/corridor.json");
  const Layout b = parse_layout(layout_to_json(a), "again");
  EXPECT_EQ(layout_to_json(a), layout_to_json(b));
}

TEST(Layout, BadFilesAreRefusedWithFieldAndReason) {
  const std::string head = R"({"name": "bad", "columns": [{"panels": [)";
  const std::string tail = "]}]}";
  std::string m = refusal(head + R"({"kind": "pitch"}, {"kind": "pich"})" + tail);
  EXPECT_NE(m.find("columns[0].panels[1].kind"), std::string::npos) << m;
  EXPECT_NE(m.find("'pich' is not one of"), std::string::npos) << m;

  m = refusal(head + R"({"kind": "pitch", "weight": 0})" + tail);
  EXPECT_NE(m.find("columns[0].panels[0].weight"), std::string::npos) << m;
  EXPECT_NE(m.find("outside the allowed range"), std::string::npos) << m;

  m = refusal(head + R"({"kind": "pitch"}, {"kind": "pitch"})" + tail);
  EXPECT_NE(m.find("columns[0].panels[1].id"), std::string::npos) << m;
  EXPECT_NE(m.find("used by another panel"), std::string::npos) << m;

  m = refusal(head + R"({"kind": "plot", "channels": ["imu_pitch_deg", "warp_drive"]})" + tail);
  EXPECT_NE(m.find("columns[0].panels[0].channels"), std::string::npos) << m;
  EXPECT_NE(m.find("warp_drive"), std::string::npos) << m;

  m = refusal(head + R"({"kind": "pitch", "colour": "red"})" + tail);
  EXPECT_NE(m.find("columns[0].panels[0].colour"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown field"), std::string::npos) << m;

  m = refusal(R"({"name": "bad", "kinds": ["stairs"], "columns": [{"panels": [{"kind": "pitch"}]}]})");
  EXPECT_NE(m.find("kinds"), std::string::npos) << m;
  EXPECT_NE(m.find("'stairs'"), std::string::npos) << m;

  m = refusal(R"({"name": "bad", "columns": []})");
  EXPECT_NE(m.find("columns: needs at least one column"), std::string::npos) << m;

  m = refusal(R"({"name": "other", "columns": [{"panels": [{"kind": "pitch"}]}]})");
  EXPECT_NE(m.find("differs from the file name"), std::string::npos) << m;

  m = refusal("{\"name\": \"bad\",\n  \"columns\": [ }");
  EXPECT_NE(m.find(":2:"), std::string::npos) << "malformed JSON names the line: " << m;
}

TEST(Layout, ABadFileInTheFolderStopsTheFolderLoading) {
  test::ScratchDir d;
  std::ofstream(d.file("good.json")) << R"({"name": "good", "columns": [{"panels": [{"kind": "map"}]}]})";
  std::ofstream(d.file("broken.json")) << R"({"name": "broken", "columns": [{"panels": [{"kind": 3}]}]})";
  try {
    load_layout_dir(d.path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace s2d::console
