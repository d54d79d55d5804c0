// Per-trial CSV export. The CSV layout is what import_trial_csv reads back, so export -> import ->
// export gives the same bytes.
#include <fmt/format.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "db/interchange/csv.hpp"
#include "db/interchange/export.hpp"
#include "db/interchange/trial_csv.hpp"
#include "db/schema/trace_columns.hpp"
#include "db/store/store_error.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db {
namespace {

namespace fs = std::filesystem;

nlohmann::json counts_json(const StreamCounts& c) {
  return {{"telemetry", c.telemetry}, {"truth", c.truth}, {"events", c.events}, {"frames", c.frames}};
}

nlohmann::json trial_json(const TrialStore& store, const TrialInfo& t) {
  nlohmann::json j;
  j["trial_id"] = t.id;
  j["kind"] = t.kind;
  j["origin"] = to_string(t.origin);
  j["config"] = nlohmann::json::parse(t.config_json, nullptr, false);
  j["seed"] = t.seed;
  j["software_version"] = t.software_version;
  j["course_name"] = t.course_name;
  j["start_utc"] = format_utc(t.start_utc_ns);
  j["end_utc"] = t.end_utc_ns ? nlohmann::json(format_utc(*t.end_utc_ns)) : nlohmann::json(nullptr);
  j["status"] = to_string(t.status);
  j["status_note"] = t.status_note;
  j["rows"] = counts_json(t.rows);
  j["dropped"] = counts_json(t.dropped);
  j["rejected"] = counts_json(t.rejected);
  j["telemetry_columns"] = t.telemetry_columns;
  j["campaign"] = t.campaign.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.campaign);
  j["cell_key"] = t.cell_key.empty() ? nlohmann::json(nullptr) : nlohmann::json(t.cell_key);
  j["store"] = store.path();
  j["schema_version"] = store.schema_version();
  return j;
}

std::string frame_file_name(std::size_t index, const RoiFrame& f) {
  return fmt::format("frames/{:06}.{}", index, f.encoding == "jpeg" ? "jpg" : "png");
}

}  // namespace

std::vector<std::string> export_trial_csv(const TrialStore& store, std::int64_t trial_id,
                                          const std::string& out_dir) {
  const TrialInfo t = store.trial(trial_id);
  std::error_code ec;
  fs::create_directories(fs::path(out_dir) / "frames", ec);
  if (ec) throw StoreError(fmt::format("{}: cannot create the export directory: {}", out_dir, ec.message()));

  std::vector<std::pair<std::string, std::string>> files;  // relative name, content
  files.emplace_back("telemetry.csv", trial_csv::telemetry(store.telemetry(trial_id), t.telemetry_columns));
  files.emplace_back("truth.csv", trial_csv::truth(store.truth(trial_id)));
  files.emplace_back("events.csv", trial_csv::events(store.events(trial_id)));
  files.emplace_back("labels.csv", trial_csv::labels(store.labels(trial_id)));
  files.emplace_back("annotations.csv", trial_csv::annotations(store.annotations(trial_id)));

  auto frames = store.frames(trial_id);
  std::string index;
  for (const char* h : {"t_s", "width", "height", "encoding"}) csv::append_field(index, h, false);
  csv::append_field(index, "file", true);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& f = frames[i];
    csv::append_field(index, csv::format_double(f.t_s), false);
    csv::append_field(index, std::to_string(f.width), false);
    csv::append_field(index, std::to_string(f.height), false);
    csv::append_field(index, f.encoding, false);
    csv::append_field(index, frame_file_name(i, f), true);
    files.emplace_back(frame_file_name(i, f), std::string(f.data.begin(), f.data.end()));
  }
  files.emplace_back("frames.csv", std::move(index));
  files.emplace_back("trial.json", trial_json(store, t).dump(2) + "\n");

  std::vector<std::string> written;
  for (const auto& [name, content] : files) {
    const std::string path = (fs::path(out_dir) / name).string();
    csv::write_file_atomically(path, content);
    written.push_back(path);
  }
  return written;
}

}  // namespace s2d::db
