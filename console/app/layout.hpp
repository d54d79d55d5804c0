// Layouts: which panels show, in which columns, how tall, as diffable JSON text files under
// assets/layouts/ (one per trial kind, plus whatever the user saves). Loaded and validated once;
// a bad file is refused naming the file, the field and the reason.
#pragma once
#include <map>
#include <string>
#include <vector>

namespace s2d::console {

enum class PanelKind {
  states, pitch, foot_force, ranges, velocity, loop_period, roi, map, events, plot, overlay, study, agreement,
  video
};
const std::vector<std::string>& panel_kind_names();  // in enum order

struct PanelSpec {
  std::string id;        // unique in the layout (default: the kind name)
  PanelKind kind = PanelKind::plot;
  std::string title;     // "" = the kind's title
  double weight = 1.0;   // share of its column's height
  bool visible = true;
  std::vector<std::string> channels;  // kind plot: telemetry columns, or truth.<column>
};

struct LayoutColumn {
  double width = 1.0;  // share of the window width
  std::vector<PanelSpec> panels;
};

struct Layout {
  std::string name;
  std::string description;
  std::vector<std::string> kinds;  // trial kinds that open with this layout
  bool browser = true;             // show the trial browser beside the panels
  std::vector<LayoutColumn> columns;
  std::string source_file;         // where it was loaded from ("" if made in the app)
};

// Throws ConfigError "file: field: reason" (malformed JSON as file:line:col).
Layout load_layout(const std::string& path);
Layout parse_layout(const std::string& json_text, const std::string& origin);
// Every *.json in `dir`, by name; a bad file throws (the console refuses to start on it).
std::map<std::string, Layout> load_layout_dir(const std::string& dir);
std::string layout_to_json(const Layout& l);  // pretty, stable key order
// Writes to a temporary name and renames; throws ConfigError naming the path on failure.
void save_layout_file(const Layout& l, const std::string& path);
std::string default_layout_dir();  // assets/layouts

}  // namespace s2d::console
