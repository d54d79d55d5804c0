#include "console/app/actions.hpp"
#include "console/app/study_actions.hpp"
#include "console/app/live_actions.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "console/app/label_actions.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

void require_finite(double v, const char* what) {
  if (!std::isfinite(v)) throw ConfigError(fmt::format("{}: {} is not a finite number", what, v));
}

constexpr double kMinSpan_s = 1e-4;  // below this, float time stamps stop resolving

}  // namespace

AppState open_app(const std::string& db_path, const std::string& layout_dir) {
  AppState s;
  s.db_path = db_path;
  s.layout_dir = layout_dir;
  (void)db::TrialStore::open(db_path, db::TrialStore::Access::create);  // created if missing, migrated
  s.layouts = load_layout_dir(layout_dir);
  if (s.layouts.empty()) throw ConfigError(fmt::format("{}: no layout files (*.json)", layout_dir));
  s.layout = s.layouts.count("stair") ? s.layouts.at("stair") : s.layouts.begin()->second;
  s.labelling.operator_name = login_user_name();  // s2d-console's --operator replaces it
  refresh_trials(s);
  return s;
}

void refresh_trials(AppState& s) {
  const auto store = db::TrialStore::open(s.db_path, db::TrialStore::Access::read_only);
  s.trials = load_trial_rows(store);
}

std::string layout_for_kind(const AppState& s, const std::string& kind) {
  for (const auto& [name, l] : s.layouts)
    for (const auto& k : l.kinds)
      if (k == kind) return name;
  return s.layouts.count("stair") ? "stair" : s.layouts.begin()->first;
}

plot::Range trial_extent(const AppState& s) {
  if (!s.source) return {0, 1};
  const TrialData& d = s.source->data();
  double t0 = d.t_first(), t1 = d.t_last();
  if (!s.source->complete() && d.info.end_utc_ns)
    t1 = std::max(t1, t0 + static_cast<double>(*d.info.end_utc_ns - d.info.start_utc_ns) * 1e-9);
  if (!(t1 - t0 > kMinSpan_s)) t1 = t0 + 1;
  return {t0, t1};
}

void select_trial(AppState& s, std::int64_t id) {
  bool known = false;
  for (const auto& r : s.trials) known = known || r.info.id == id;
  if (!known) refresh_trials(s);
  known = false;
  for (const auto& r : s.trials) known = known || r.info.id == id;
  if (!known) throw ConfigError(fmt::format("trial {}: no such trial in {}", id, s.db_path));
  s.source = open_recorded(s.db_path, id);
  s.selected_trial = id;
  const TrialData& d = s.source->data();
  if (s.layout_from_kind) {
    s.layout = s.layouts.at(layout_for_kind(s, d.info.kind));
    s.panels.clear();
  }
  s.cursor2_t.reset();
  s.view = trial_extent(s);
  s.cursor_t = s.view.min;
  s.fit_pending = true;
  reload_annotations(s);
  s.status = fmt::format("trial {} ({} {}, seed {})", id, d.info.kind, db::to_string(d.info.status), d.info.seed);
  for (const auto& n : d.context.notes) s.status += "; " + n;
  s.status_error = false;
}

void wait_loaded(AppState& s) {
  if (s.source && !s.source->live()) s.source->wait();  // a running trial loads until it ends
  if (s.study) wait_study(s);
  on_frame(s);
}

void on_frame(AppState& s) {
  adopt_study(s);
  on_live_frame(s);
  if (s.source) s.source->poll();
  if (s.fit_pending && s.source && s.source->complete()) {
    s.fit_pending = false;
    const auto& d = s.source->data();
    if (!d.error.empty()) {
      s.status = fmt::format("trial {}: loading failed: {}", d.info.id, d.error);
      s.status_error = true;
    }
    const bool cursor_at_start = s.cursor_t && *s.cursor_t == s.view.min;
    fit(s);
    if (cursor_at_start) s.cursor_t = s.view.min;
  }
}

void set_cursor(AppState& s, double t_s) {
  require_finite(t_s, "cursor t");
  s.cursor_t = t_s;
}

void set_cursor2(AppState& s, std::optional<double> t_s) {
  if (t_s) require_finite(*t_s, "cursor2 t");
  s.cursor2_t = t_s;
}

void zoom(AppState& s, double t0_s, double t1_s) {
  require_finite(t0_s, "zoom t0");
  require_finite(t1_s, "zoom t1");
  if (!(t1_s - t0_s >= kMinSpan_s))
    throw ConfigError(fmt::format("zoom: t1 ({}) must exceed t0 ({}) by at least {} s", t1_s, t0_s, kMinSpan_s));
  s.view = {t0_s, t1_s};
}

void zoom_about(AppState& s, double t_s, double factor) {
  require_finite(t_s, "zoom about t");
  if (!(factor > 0) || !std::isfinite(factor)) throw ConfigError(fmt::format("zoom factor {} must be > 0", factor));
  const double span = std::max(kMinSpan_s, s.view.span() * factor);
  const double frac = (t_s - s.view.min) / s.view.span();
  s.view = {t_s - frac * span, t_s - frac * span + span};
}

void pan(AppState& s, double dt_s) {
  require_finite(dt_s, "pan dt");
  s.view = {s.view.min + dt_s, s.view.max + dt_s};
}

void fit(AppState& s) {
  s.view = trial_extent(s);
  for (auto& [id, v] : s.panels) v.y_auto = true;
}

void set_panel_y(AppState& s, const std::string& panel, double lo, double hi) {
  require_finite(lo, "panel y min");
  require_finite(hi, "panel y max");
  if (!(hi > lo)) throw ConfigError(fmt::format("panel {}: y max ({}) must exceed y min ({})", panel, hi, lo));
  bool known = false;
  for (const auto& c : s.layout.columns)
    for (const auto& p : c.panels) known = known || p.id == panel;
  if (!known) throw ConfigError(fmt::format("panel '{}': not in layout '{}'", panel, s.layout.name));
  s.panels[panel] = PanelView{false, {lo, hi}};
}

void set_panel_auto(AppState& s, const std::string& panel) { s.panels[panel].y_auto = true; }

void set_layout(AppState& s, const std::string& name) {
  const auto it = s.layouts.find(name);
  if (it == s.layouts.end()) {
    std::string known;
    for (const auto& [n, l] : s.layouts) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError(fmt::format("layout '{}': not found in {} (known: {})", name, s.layout_dir, known));
  }
  s.layout = it->second;
  s.layout_from_kind = false;
  s.panels.clear();
}

void set_panel_visible(AppState& s, const std::string& panel, bool visible) {
  for (auto& c : s.layout.columns)
    for (auto& p : c.panels)
      if (p.id == panel) {
        p.visible = visible;
        return;
      }
  throw ConfigError(fmt::format("panel '{}': not in layout '{}'", panel, s.layout.name));
}

std::string save_layout(AppState& s, const std::string& name_or_path) {
  std::filesystem::path path;
  Layout l = s.layout;
  if (name_or_path.size() > 5 && name_or_path.ends_with(".json")) {
    path = name_or_path;
  } else {
    path = std::filesystem::path(s.layout_dir) / (name_or_path + ".json");
  }
  l.name = path.stem().string();
  // validate what we write by parsing it back exactly as a load would
  const Layout check = parse_layout(layout_to_json(l), path.string());
  (void)check;
  save_layout_file(l, path.string());
  l.source_file = path.string();
  s.layouts[l.name] = l;
  s.layout = l;
  s.status = fmt::format("layout saved to {}", path.string());
  s.status_error = false;
  return path.string();
}

void set_filter(AppState& s, const TrialFilter& f) { s.filter = f; }

void set_sort(AppState& s, SortKey key, bool ascending) {
  s.sort = key;
  s.sort_ascending = ascending;
}

void quit(AppState& s) { s.quit = true; }

}  // namespace s2d::console
