#include "console/model/overlay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "db/schema/trace_columns.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

std::string condition_of(const TrialRow& r, const std::string& by) {
  if (by == "cadence") return r.cadence.empty() ? "?" : r.cadence;
  if (by == "rate") return r.rate_hz ? fmt::format("{:g} Hz", *r.rate_hz) : "?";
  if (by == "kind") return r.info.kind;
  if (by == "seed") return std::to_string(r.info.seed);
  if (by == "status") return std::string(db::to_string(r.info.status));
  return r.info.campaign.empty() ? "(none)" : r.info.campaign;  // campaign
}

}  // namespace

const std::vector<std::string>& overlay_conditions() {
  static const std::vector<std::string> c{"cadence", "rate", "kind", "seed", "status", "campaign"};
  return c;
}

Overlay build_overlay(const std::string& db_path, const std::vector<TrialRow>& rows, const std::string& channel,
                      const std::string& align, const std::string& color_by) {
  const auto cols = db::telemetry_columns();
  const int ci = db::column_index(cols, channel);
  if (ci < 0 || cols[static_cast<std::size_t>(ci)].type != db::ColumnType::real)
    throw ConfigError(fmt::format("overlay: channel: '{}' is not a real telemetry column", channel));
  const auto& conds = overlay_conditions();
  if (std::find(conds.begin(), conds.end(), color_by) == conds.end())
    throw ConfigError(fmt::format("overlay: by: '{}' is not one of cadence | rate | kind | seed | status | campaign",
                                  color_by));
  if (align.empty()) throw ConfigError("overlay: align: give an event kind (e.g. arrival)");
  const auto align_kind = parse_event_kind(align);
  if (!align_kind) throw ConfigError(fmt::format("overlay: align: '{}' is not an event kind", align));
  Overlay o{channel, align, color_by, {}, {}, {}, 0, 0, 0, 0};
  const auto store = db::TrialStore::open(db_path, db::TrialStore::Access::read_only);
  const auto& col = cols[static_cast<std::size_t>(ci)];
  for (const auto& r : rows) {
    const auto events = store.events(r.info.id);
    const auto ev = std::find_if(events.begin(), events.end(), [&](const TrialEvent& e) { return e.kind == *align_kind; });
    if (ev == events.end()) {
      o.without_event.push_back(r.info.id);
      continue;
    }
    OverlayTrace tr;
    tr.trial_id = r.info.id;
    tr.condition = condition_of(r, color_by);
    tr.align_t_s = ev->t_s;
    for (const auto& s : store.telemetry(r.info.id)) {
      tr.t_s.push_back(s.t_s - ev->t_s);
      tr.value.push_back(static_cast<float>(col.get(s)));
    }
    if (tr.t_s.empty()) continue;
    o.t_min = o.traces.empty() ? tr.t_s.front() : std::min(o.t_min, tr.t_s.front());
    o.t_max = o.traces.empty() ? tr.t_s.back() : std::max(o.t_max, tr.t_s.back());
    o.traces.push_back(std::move(tr));
  }
  if (o.traces.empty())
    throw ConfigError(fmt::format("overlay: align: none of the {} trials has a '{}' event", rows.size(), align));
  o.view_min = o.t_min;
  o.view_max = o.t_max > o.t_min ? o.t_max : o.t_min + 1;
  for (const auto& t : o.traces) o.conditions.push_back(t.condition);
  std::sort(o.conditions.begin(), o.conditions.end());
  o.conditions.erase(std::unique(o.conditions.begin(), o.conditions.end()), o.conditions.end());
  for (auto& t : o.traces)
    t.group = static_cast<int>(std::lower_bound(o.conditions.begin(), o.conditions.end(), t.condition) -
                               o.conditions.begin());
  return o;
}

}  // namespace s2d::console
