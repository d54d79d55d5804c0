// One trial -> one MCAP file. Channels (JSON messages, each with a JSON Schema):
//   /telemetry    s2d.Telemetry             one message per telemetry row, every column the trial carried
//   /truth        s2d.Truth                 one per ground-truth row
//   /events       foxglove.Log              one per event: name = kind, message = detail
//   /roi          foxglove.CompressedImage  one per ROI frame, the stored jpeg/png bytes
//   /annotations  foxglove.Event            one per annotation, [t_begin_s, t_end_s]
// Metadata records: "s2d.trial" (the trial row), one "s2d.label" per label revision, one
// "s2d.annotation" per annotation. A stream without rows gets no channel.
// Time: log_time = publish_time = the trial's start UTC (ns) + trial time t_s, so Foxglove shows the
// wall-clock time of a recording and each message still carries t_s.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>

#include "db/interchange/export.hpp"
#include "db/interchange/mcap_json.hpp"
#include "db/interchange/mcap_schemas.hpp"
#include "db/interchange/mcap_writer.hpp"
#include "db/schema/trace_columns.hpp"
#include "db/store/store_error.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db {
namespace {

namespace fs = std::filesystem;
using mcap::StringMap;

std::uint64_t log_time(const TrialInfo& t, double t_s) {
  const std::int64_t ns = mcap_log_time_ns(t.start_utc_ns, t_s);
  if (ns < 0)
    throw StoreError(fmt::format("trial {}: trial time {} s before 1970 cannot be an MCAP time", t.id, t_s));
  return static_cast<std::uint64_t>(ns);
}

template <class Sample>
void append_columns(std::string& out, const Sample& s, std::span<const TraceColumn<Sample>> columns,
                    const std::vector<char>* carried) {
  out.push_back('{');
  bool first = true;
  const auto key = [&](const char* name) {
    if (!first) out.push_back(',');
    first = false;
    mcap::append_json_string(out, name);
    out.push_back(':');
  };
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (carried && !(*carried)[i]) continue;
    const auto& c = columns[i];
    const double v = c.get(s);
    switch (c.type) {
      case ColumnType::time_s:
        key(c.name);
        fmt::format_to(std::back_inserter(out), "{}", v);
        break;
      case ColumnType::real:
        if (!std::isfinite(v)) break;  // missing: JSON has no NaN
        key(c.name);
        fmt::format_to(std::back_inserter(out), "{}", static_cast<float>(v));
        break;
      case ColumnType::integer:
        key(c.name);
        fmt::format_to(std::back_inserter(out), "{}", static_cast<long long>(v));
        break;
      case ColumnType::upper_state:
        key(c.name);
        fmt::format_to(std::back_inserter(out), "{}", static_cast<long long>(v));
        key("upper_state_name");
        mcap::append_json_string(out, to_string(static_cast<UpperState>(static_cast<int>(v))));
        break;
    }
  }
  out.push_back('}');
}

int log_level(EventKind kind) {
  switch (kind) {
    case EventKind::fall:
    case EventKind::aborted:
    case EventKind::trial_end:
      return 4;  // ERROR
    case EventKind::watchdog:
    case EventKind::lost_line:
    case EventKind::stumble:
    case EventKind::contact_begin:
      return 3;  // WARNING
    default:
      return 2;  // INFO
  }
}

StringMap trial_metadata(const TrialStore& store, const TrialInfo& t) {
  const auto counts = [](const StreamCounts& c) {
    return fmt::format("telemetry={},truth={},events={},frames={}", c.telemetry, c.truth, c.events, c.frames);
  };
  std::string columns;
  for (const auto& c : t.telemetry_columns) columns += (columns.empty() ? "" : ",") + c;
  return {
      {"trial_id", std::to_string(t.id)},
      {"kind", t.kind},
      {"origin", to_string(t.origin)},
      {"seed", std::to_string(t.seed)},
      {"software_version", t.software_version},
      {"course_name", t.course_name},
      {"campaign", t.campaign},
      {"cell_key", t.cell_key},
      {"status", to_string(t.status)},
      {"status_note", t.status_note},
      {"start_utc", format_utc(t.start_utc_ns)},
      {"start_utc_ns", std::to_string(t.start_utc_ns)},
      {"end_utc", t.end_utc_ns ? format_utc(*t.end_utc_ns) : ""},
      {"rows", counts(t.rows)},
      {"dropped", counts(t.dropped)},
      {"rejected", counts(t.rejected)},
      {"telemetry_columns", columns},
      {"config_json", t.config_json},
      {"store", store.path()},
      {"schema_version", std::to_string(store.schema_version())},
      {"time_base", "log_time = publish_time = start_utc_ns + t_s * 1e9 (ns since the Unix epoch)"},
  };
}

// Where each message comes from, merged into one time order so each chunk covers a short span.
enum class Stream : std::uint8_t { telemetry, truth, event, frame, annotation };
struct Slot {
  std::uint64_t log_time;
  Stream stream;
  std::uint32_t index;
};

}  // namespace

std::int64_t mcap_log_time_ns(std::int64_t start_utc_ns, double t_s) {
  return start_utc_ns + std::llround(t_s * 1e9);
}

McapExport export_trial_mcap(const TrialStore& store, std::int64_t trial_id, const std::string& path,
                             const McapExportOptions& options) {
  const TrialInfo t = store.trial(trial_id);
  const auto telemetry = store.telemetry(trial_id);
  const auto truth = store.truth(trial_id);
  const auto events = store.events(trial_id);
  const auto frames = store.frames(trial_id);
  const auto labels = store.labels(trial_id);
  const auto annotations = store.annotations(trial_id);

  std::vector<char> carried(telemetry_columns().size(), 0);
  for (const auto& name : t.telemetry_columns) {
    const int i = column_index(telemetry_columns(), name);
    if (i >= 0) carried[static_cast<std::size_t>(i)] = 1;
  }

  mcap::WriterOptions wo;
  wo.chunk_bytes = options.chunk_bytes;
  mcap::Writer w(path, wo);
  w.add_metadata("s2d.trial", trial_metadata(store, t));
  for (const auto& l : labels)
    w.add_metadata("s2d.label", {{"label_id", std::to_string(l.id)},
                                 {"source", l.source},
                                 {"coder", l.coder},
                                 {"revision", std::to_string(l.revision)},
                                 {"outcome", l.outcome},
                                 {"labelled_utc", format_utc(l.labelled_utc_ns)},
                                 {"note", l.note}});
  for (const auto& a : annotations)
    w.add_metadata("s2d.annotation", {{"annotation_id", std::to_string(a.id)},
                                      {"t_begin_s", fmt::format("{}", a.t_begin_s)},
                                      {"t_end_s", fmt::format("{}", a.t_end_s)},
                                      {"kind", a.kind},
                                      {"text", a.text},
                                      {"author", a.author},
                                      {"created_utc", format_utc(a.created_utc_ns)}});

  const StringMap channel_meta = {{"s2d.trial_id", std::to_string(t.id)}};
  const auto channel = [&](bool used, const char* topic, const char* schema_name, std::string schema) {
    if (!used) return std::uint16_t{0};
    const auto s = w.add_schema(schema_name, "jsonschema", std::move(schema));
    return w.add_channel(s, topic, "json", channel_meta);
  };
  const auto ch_tel =
      channel(!telemetry.empty(), "/telemetry", mcap::kTelemetrySchemaName, mcap::telemetry_schema());
  const auto ch_truth = channel(!truth.empty(), "/truth", mcap::kTruthSchemaName, mcap::truth_schema());
  const auto ch_events = channel(!events.empty(), "/events", mcap::kLogSchemaName, mcap::log_schema());
  const auto ch_roi =
      channel(!frames.empty(), "/roi", mcap::kImageSchemaName, mcap::compressed_image_schema());
  const auto ch_ann =
      channel(!annotations.empty(), "/annotations", mcap::kEventSchemaName, mcap::event_schema());

  std::vector<Slot> order;
  order.reserve(telemetry.size() + truth.size() + events.size() + frames.size() + annotations.size());
  const auto add = [&](const auto& rows, Stream s, auto time_of) {
    for (std::size_t i = 0; i < rows.size(); ++i)
      order.push_back({log_time(t, time_of(rows[i])), s, static_cast<std::uint32_t>(i)});
  };
  add(telemetry, Stream::telemetry, [](const TelemetrySample& x) { return x.t_s; });
  add(truth, Stream::truth, [](const TruthSample& x) { return x.t_s; });
  add(events, Stream::event, [](const TrialEvent& x) { return x.t_s; });
  add(frames, Stream::frame, [](const RoiFrame& x) { return x.t_s; });
  add(annotations, Stream::annotation, [](const Annotation& x) { return x.t_begin_s; });
  std::stable_sort(order.begin(), order.end(),
                   [](const Slot& a, const Slot& b) { return a.log_time < b.log_time; });

  std::string msg;
  for (const Slot& s : order) {
    msg.clear();
    std::uint16_t ch = 0;
    switch (s.stream) {
      case Stream::telemetry:
        append_columns(msg, telemetry[s.index], telemetry_columns(), &carried);
        ch = ch_tel;
        break;
      case Stream::truth:
        append_columns<TruthSample>(msg, truth[s.index], truth_columns(), nullptr);
        ch = ch_truth;
        break;
      case Stream::event: {
        const auto& e = events[s.index];
        msg += "{\"timestamp\":";
        mcap::append_json_time(msg, s.log_time);
        fmt::format_to(std::back_inserter(msg), ",\"level\":{},\"message\":", log_level(e.kind));
        mcap::append_json_string(msg, e.detail);
        msg += ",\"name\":";
        mcap::append_json_string(msg, to_string(e.kind));
        msg += ",\"file\":\"\",\"line\":0}";
        ch = ch_events;
        break;
      }
      case Stream::frame: {
        const auto& f = frames[s.index];
        msg += "{\"timestamp\":";
        mcap::append_json_time(msg, s.log_time);
        msg += ",\"frame_id\":\"roi_camera\",\"data\":\"";
        mcap::append_base64(msg, f.data.data(), f.data.size());
        msg += "\",\"format\":";
        mcap::append_json_string(msg, f.encoding);
        msg.push_back('}');
        ch = ch_roi;
        break;
      }
      case Stream::annotation: {
        const auto& a = annotations[s.index];
        msg += "{\"start_time\":";
        mcap::append_json_time(msg, s.log_time);
        msg += ",\"end_time\":";
        mcap::append_json_time(msg, log_time(t, a.t_end_s));
        msg += ",\"metadata\":[";
        const std::pair<const char*, std::string> kv[] = {{"kind", a.kind},
                                                          {"text", a.text},
                                                          {"author", a.author},
                                                          {"annotation_id", std::to_string(a.id)}};
        for (std::size_t i = 0; i < std::size(kv); ++i) {
          msg += i ? ",{\"key\":" : "{\"key\":";
          mcap::append_json_string(msg, kv[i].first);
          msg += ",\"value\":";
          mcap::append_json_string(msg, kv[i].second);
          msg.push_back('}');
        }
        msg += "]}";
        ch = ch_ann;
        break;
      }
    }
    w.add_message(ch, s.log_time, s.log_time, msg);
  }
  const mcap::WriteSummary sum = w.finish();
  return {path, sum.messages, sum.chunks, sum.metadata, sum.file_bytes};
}

std::vector<McapExport> export_campaign_mcap(const TrialStore& store, const std::string& campaign,
                                             const std::string& out_dir, const McapExportOptions& options) {
  if (!store.campaign(campaign))
    throw ConfigError(fmt::format("{}: no campaign named '{}' (see `s2d db list`)", store.path(), campaign));
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw StoreError(fmt::format("{}: cannot create the export directory: {}", out_dir, ec.message()));
  std::vector<McapExport> written;
  for (const auto& m : store.campaign_members(campaign)) {
    written.push_back(export_trial_mcap(
        store, m.trial_id, (fs::path(out_dir) / mcap_trial_file_name(m.trial_id, m.cell_key)).string(),
        options));
  }
  return written;
}

std::string mcap_trial_file_name(std::int64_t trial_id, const std::string& cell_key) {
  std::string name = fmt::format("trial-{:06}", trial_id);
  if (!cell_key.empty()) {
    name += '_';
    for (const char c : cell_key) {
      const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                        c == '.' || c == '-' || c == '=';
      name += keep ? c : '_';
    }
  }
  return name + ".mcap";
}

}  // namespace s2d::db
