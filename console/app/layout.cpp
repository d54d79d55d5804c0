#include "console/app/layout.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "db/schema/trace_columns.hpp"
#include "shared/core/error.hpp"
#include "shared/core/json_reader.hpp"
#include "shared/course/course.hpp"

namespace s2d::console {

const std::vector<std::string>& panel_kind_names() {
  static const std::vector<std::string> n{"states", "pitch", "foot_force", "ranges", "velocity",
                                          "loop_period", "roi", "map", "events", "plot", "overlay", "study",
                                          "agreement", "video"};
  return n;
}

namespace {

bool known_channel(const std::string& c) {
  if (c.rfind("truth.", 0) == 0) return db::column_index(db::truth_columns(), c.substr(6)) > 0;
  return db::column_index(db::telemetry_columns(), c) > 0;
}

PanelSpec parse_panel(const JsonObject& o, std::set<std::string>& ids) {
  o.only_keys({"kind", "id", "title", "weight", "visible", "channels", "_what"});
  PanelSpec p;
  const std::string kind = o.one_of("kind", panel_kind_names());
  p.kind = static_cast<PanelKind>(
      std::find(panel_kind_names().begin(), panel_kind_names().end(), kind) - panel_kind_names().begin());
  p.id = o.has("id") ? o.string("id") : kind;
  if (p.id.empty()) o.fail("id", "must not be empty");
  if (!ids.insert(p.id).second)
    o.fail("id", fmt::format("'{}' is used by another panel (give one an \"id\")", p.id));
  if (o.has("title")) p.title = o.string("title");
  if (o.has("weight")) p.weight = o.number("weight", 0.05, 20.0);
  if (o.has("visible")) p.visible = o.boolean("visible");
  if (o.has("channels")) {
    if (p.kind != PanelKind::plot) o.fail("channels", "only a panel of kind 'plot' takes channels");
    p.channels = o.strings("channels");
    for (std::size_t i = 0; i < p.channels.size(); ++i)
      if (!known_channel(p.channels[i]))
        o.fail("channels", fmt::format("[{}]: unknown channel '{}' (a telemetry column such as imu_pitch_deg, "
                                       "or truth.<column> such as truth.x_m)",
                                       i, p.channels[i]));
  }
  if (p.kind == PanelKind::plot && p.channels.empty()) o.fail("channels", "a 'plot' panel needs at least one channel");
  return p;
}

}  // namespace

Layout parse_layout(const std::string& text, const std::string& origin) {
  const nlohmann::json j = parse_json_text(text, origin);
  if (!j.is_object()) throw ConfigError(fmt::format("{}: expected a JSON object", origin));
  const JsonObject top(j, origin, "");
  top.only_keys({"name", "description", "kinds", "browser", "columns", "_what"});
  Layout l;
  l.name = top.string("name");
  if (l.name.empty() || l.name.find_first_of("/\\ ") != std::string::npos)
    top.fail("name", "must be a non-empty word (it is also the file name)");
  if (top.has("description")) l.description = top.string("description");
  if (top.has("kinds")) {
    l.kinds = top.strings("kinds");
    for (std::size_t i = 0; i < l.kinds.size(); ++i)
      if (l.kinds[i] != "stair" && l.kinds[i] != "corridor" && l.kinds[i] != "line" && l.kinds[i] != "e2e")
        top.fail("kinds", fmt::format("[{}]: unknown trial kind '{}' (stair | corridor | line | e2e)", i, l.kinds[i]));
  }
  if (top.has("browser")) l.browser = top.boolean("browser");
  const auto cols = top.objects("columns");
  if (cols.empty()) top.fail("columns", "needs at least one column");
  std::set<std::string> ids;
  for (const auto& c : cols) {
    c.only_keys({"width", "panels", "_what"});
    LayoutColumn col;
    if (c.has("width")) col.width = c.number("width", 0.05, 20.0);
    const auto panels = c.objects("panels");
    if (panels.empty()) c.fail("panels", "needs at least one panel");
    for (const auto& p : panels) col.panels.push_back(parse_panel(p, ids));
    l.columns.push_back(std::move(col));
  }
  l.source_file = origin;
  return l;
}

Layout load_layout(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(fmt::format("{}: cannot read the layout file", path));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Layout l = parse_layout(text, path);
  const std::string stem = std::filesystem::path(path).stem().string();
  if (l.name != stem)
    throw ConfigError(fmt::format("{}: name: '{}' differs from the file name '{}'", path, l.name, stem));
  return l;
}

std::map<std::string, Layout> load_layout_dir(const std::string& dir) {
  std::map<std::string, Layout> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw ConfigError(fmt::format("{}: no layout folder", dir));
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    Layout l = load_layout(e.path().string());
    out.emplace(l.name, std::move(l));
  }
  return out;
}

std::string layout_to_json(const Layout& l) {
  nlohmann::ordered_json j;
  j["name"] = l.name;
  if (!l.description.empty()) j["description"] = l.description;
  j["kinds"] = l.kinds;
  j["browser"] = l.browser;
  j["columns"] = nlohmann::ordered_json::array();
  for (const auto& c : l.columns) {
    nlohmann::ordered_json jc;
    jc["width"] = c.width;
    jc["panels"] = nlohmann::ordered_json::array();
    for (const auto& p : c.panels) {
      nlohmann::ordered_json jp;
      const std::string kind = panel_kind_names()[static_cast<std::size_t>(p.kind)];
      jp["kind"] = kind;
      if (p.id != kind) jp["id"] = p.id;
      if (!p.title.empty()) jp["title"] = p.title;
      jp["weight"] = p.weight;
      if (!p.visible) jp["visible"] = false;
      if (!p.channels.empty()) jp["channels"] = p.channels;
      jc["panels"].push_back(jp);
    }
    j["columns"].push_back(jc);
  }
  return j.dump(2) + "\n";
}

void save_layout_file(const Layout& l, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw ConfigError(fmt::format("{}: cannot write the layout", path));
    out << layout_to_json(l);
    if (!out) throw ConfigError(fmt::format("{}: write failed", path));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw ConfigError(fmt::format("{}: cannot rename the written layout: {}", path, ec.message()));
}

std::string default_layout_dir() { return assets_dir() + "/layouts"; }

}  // namespace s2d::console
