#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "db/interchange/trial_csv.hpp"
#include "db/schema/trace_columns.hpp"
#include "db/store/store_error.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db::trial_csv {
namespace {

[[noreturn]] void fail(const std::string& origin, std::size_t line, std::string_view column,
                       const std::string& what) {
  throw ConfigError(fmt::format("{}:{}: column {}: {}", origin, line, column, what));
}

// Index of each expected column in the file; refuses unknown and missing ones.
std::vector<int> map_header(const csv::Table& t, const std::string& origin,
                            const std::vector<std::string>& known, const std::vector<bool>& required) {
  std::vector<int> index(known.size(), -1);
  for (std::size_t i = 0; i < t.header.size(); ++i) {
    auto it = std::find(known.begin(), known.end(), t.header[i]);
    if (it == known.end()) {
      throw ConfigError(
          fmt::format("{}:1: unknown column '{}' (known: {})", origin, t.header[i], fmt::join(known, ", ")));
    }
    index[static_cast<std::size_t>(it - known.begin())] = static_cast<int>(i);
  }
  for (std::size_t k = 0; k < known.size(); ++k) {
    if (index[k] < 0 && required[k]) {
      throw ConfigError(fmt::format("{}:1: missing required column '{}'", origin, known[k]));
    }
  }
  return index;
}

double number(const std::string& origin, std::size_t line, std::string_view column, const std::string& text,
              bool single) {
  std::optional<double> v;
  if (single) {
    if (auto f = csv::parse_float(text)) v = *f;
  } else {
    v = csv::parse_double(text);
  }
  if (!v) {
    fail(origin, line, column,
         text.empty() ? "empty value"
                      : fmt::format("'{}' is not a {} number", text, single ? "float" : "double"));
  }
  return *v;
}

std::int64_t integer(const std::string& origin, std::size_t line, std::string_view column,
                     const std::string& text, std::int64_t lo, std::int64_t hi) {
  auto v = csv::parse_int(text);
  if (!v)
    fail(origin, line, column, text.empty() ? "empty value" : fmt::format("'{}' is not an integer", text));
  if (*v < lo || *v > hi) fail(origin, line, column, fmt::format("{} is outside [{}, {}]", *v, lo, hi));
  return *v;
}

double finite_time(const std::string& origin, std::size_t line, std::string_view column,
                   const std::string& text) {
  double v = number(origin, line, column, text, false);
  if (!std::isfinite(v)) fail(origin, line, column, fmt::format("'{}' is not a finite time", text));
  return v;
}

std::int64_t utc(const std::string& origin, std::size_t line, std::string_view column,
                 const std::string& text) {
  auto v = parse_utc(text);
  if (!v)
    fail(origin, line, column,
         fmt::format("'{}' is not an ISO 8601 UTC time (YYYY-MM-DDTHH:MM:SS.fZ)", text));
  return *v;
}

double upper_state(const std::string& origin, std::size_t line, const std::string& text) {
  for (int s = 0; s <= 6; ++s) {
    if (text == to_string(static_cast<UpperState>(s))) return s;
  }
  if (auto n = csv::parse_int(text); n && *n >= 0 && *n <= 6) return static_cast<double>(*n);
  fail(origin, line, "upper_state",
       fmt::format("'{}' is not an upper state (LINE_FOLLOW ... EXIT or 0..6)", text));
}

template <class Sample>
std::vector<Sample> read_samples(const csv::Table& t, const std::string& origin,
                                 std::span<const TraceColumn<Sample>> cols, const std::vector<bool>& required,
                                 std::vector<bool>* present) {
  std::vector<std::string> names;
  for (const auto& c : cols) names.emplace_back(c.name);
  const auto index = map_header(t, origin, names, required);
  if (present) {
    present->clear();
    for (int i : index) present->push_back(i >= 0);
  }
  std::vector<Sample> out;
  out.reserve(t.records.size());
  double prev_t = -INFINITY;
  for (const auto& rec : t.records) {
    Sample s{};
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const auto& col = cols[k];
      if (index[k] < 0) {
        if (col.type == ColumnType::real) col.set(s, NAN);
        continue;
      }
      const std::string& text = rec.fields[static_cast<std::size_t>(index[k])];
      double v = 0.0;
      switch (col.type) {
        case ColumnType::time_s:
          v = finite_time(origin, rec.line, col.name, text);
          break;
        case ColumnType::real:
          v = number(origin, rec.line, col.name, text, true);
          break;
        case ColumnType::integer:
          v = static_cast<double>(integer(origin, rec.line, col.name, text, col.min, col.max));
          break;
        case ColumnType::upper_state:
          v = upper_state(origin, rec.line, text);
          break;
      }
      col.set(s, v);
    }
    const double ts = cols[0].get(s);
    if (!(ts > prev_t)) {
      fail(origin, rec.line, cols[0].name, fmt::format("{} is not after the previous row's {}", ts, prev_t));
    }
    prev_t = ts;
    out.push_back(s);
  }
  return out;
}

}  // namespace

const std::vector<std::string>& known_event_kinds() {
  static const std::vector<std::string> kinds(kEventKindNames.names().begin(), kEventKindNames.names().end());
  return kinds;
}

TelemetryTable read_telemetry(const csv::Table& t, const std::string& origin) {
  std::vector<bool> required;
  for (const auto& c : telemetry_columns()) required.push_back(telemetry_column_required(c.name));
  TelemetryTable out;
  out.rows = read_samples(t, origin, telemetry_columns(), required, &out.present);
  for (std::size_t k = 0; k < out.present.size(); ++k) {
    if (out.present[k]) out.columns.emplace_back(telemetry_columns()[k].name);
  }
  return out;
}

std::vector<TruthSample> read_truth(const csv::Table& t, const std::string& origin) {
  std::vector<bool> required;
  for (const auto& c : truth_columns()) required.push_back(!truth_column_optional(c.name));
  return read_samples(t, origin, truth_columns(), required, nullptr);
}

std::vector<TrialEvent> read_events(const csv::Table& t, const std::string& origin) {
  const auto index = map_header(t, origin, {"t_s", "kind", "detail"}, {true, true, true});
  std::vector<TrialEvent> out;
  double prev_t = -INFINITY;
  for (const auto& rec : t.records) {
    TrialEvent e;
    e.t_s = finite_time(origin, rec.line, "t_s", rec.fields[index[0]]);
    if (e.t_s < prev_t)
      fail(origin, rec.line, "t_s", fmt::format("{} is before the previous event's {}", e.t_s, prev_t));
    prev_t = e.t_s;
    const std::string& kind = rec.fields[index[1]];
    const auto& kinds = known_event_kinds();
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) {
      fail(origin, rec.line, "kind",
           fmt::format("'{}' is not an event kind ({})", kind, fmt::join(kinds, ", ")));
    }
    const double t_s = e.t_s;
    e = event_from_text(t_s, kind, rec.fields[index[2]]);
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<Label> read_labels(const csv::Table& t, const std::string& origin) {
  const auto index = map_header(t, origin, {"source", "coder", "revision", "outcome", "labelled_utc", "note"},
                                {true, true, true, true, true, true});
  std::vector<Label> out;
  for (const auto& rec : t.records) {
    Label l;
    l.source = rec.fields[index[0]];
    if (std::find(std::begin(kLabelSources), std::end(kLabelSources), l.source) == std::end(kLabelSources)) {
      fail(origin, rec.line, "source", fmt::format("'{}' is not a label source", l.source));
    }
    l.coder = rec.fields[index[1]];
    l.revision = static_cast<int>(integer(origin, rec.line, "revision", rec.fields[index[2]], 1, 1'000'000));
    l.outcome = rec.fields[index[3]];
    if (l.outcome.empty()) fail(origin, rec.line, "outcome", "empty value (no outcome has a default)");
    l.labelled_utc_ns = utc(origin, rec.line, "labelled_utc", rec.fields[index[4]]);
    l.note = rec.fields[index[5]];
    // Revisions must continue the source and coder's sequence: 1, 2, ... in file order.
    int expected = 1;
    for (const auto& prev : out) {
      if (prev.source == l.source && prev.coder == l.coder) expected = prev.revision + 1;
    }
    if (l.revision != expected) {
      fail(origin, rec.line, "revision",
           fmt::format("{} does not follow revision {} of {}/{}", l.revision, expected - 1, l.source,
                       l.coder));
    }
    l.id = static_cast<std::int64_t>(rec.line);  // where it came from, for the import's error messages
    out.push_back(std::move(l));
  }
  return out;
}

std::vector<Annotation> read_annotations(const csv::Table& t, const std::string& origin) {
  const auto index = map_header(t, origin, {"t_begin_s", "t_end_s", "kind", "text", "author", "created_utc"},
                                {true, true, true, true, true, true});
  std::vector<Annotation> out;
  for (const auto& rec : t.records) {
    Annotation a;
    a.t_begin_s = finite_time(origin, rec.line, "t_begin_s", rec.fields[index[0]]);
    a.t_end_s = finite_time(origin, rec.line, "t_end_s", rec.fields[index[1]]);
    if (a.t_end_s < a.t_begin_s) fail(origin, rec.line, "t_end_s", "ends before t_begin_s");
    a.kind = rec.fields[index[2]];
    if (a.kind.empty() ||
        a.kind.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) {
      fail(origin, rec.line, "kind", fmt::format("'{}' must be lower-case letters, digits and '_'", a.kind));
    }
    a.text = rec.fields[index[3]];
    a.author = rec.fields[index[4]];
    a.created_utc_ns = utc(origin, rec.line, "created_utc", rec.fields[index[5]]);
    a.id = static_cast<std::int64_t>(rec.line);
    out.push_back(std::move(a));
  }
  return out;
}

std::vector<RoiFrame> read_frames(const csv::Table& t, const std::string& origin) {
  const auto index =
      map_header(t, origin, {"t_s", "width", "height", "encoding", "file"}, {true, true, true, true, true});
  const auto base = std::filesystem::path(origin).parent_path();
  std::vector<RoiFrame> out;
  double prev_t = -INFINITY;
  for (const auto& rec : t.records) {
    RoiFrame f;
    f.t_s = finite_time(origin, rec.line, "t_s", rec.fields[index[0]]);
    if (!(f.t_s > prev_t))
      fail(origin, rec.line, "t_s", fmt::format("{} is not after the previous frame's {}", f.t_s, prev_t));
    prev_t = f.t_s;
    f.width = static_cast<int>(integer(origin, rec.line, "width", rec.fields[index[1]], 1, 65535));
    f.height = static_cast<int>(integer(origin, rec.line, "height", rec.fields[index[2]], 1, 65535));
    f.encoding = rec.fields[index[3]];
    if (f.encoding != "jpeg" && f.encoding != "png") {
      fail(origin, rec.line, "encoding", fmt::format("'{}' is not jpeg or png", f.encoding));
    }
    const auto file = base / rec.fields[index[4]];
    std::ifstream in(file, std::ios::binary);
    if (!in) fail(origin, rec.line, "file", fmt::format("cannot open '{}'", file.string()));
    f.data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    static const std::vector<std::uint8_t> kJpeg{0xFF, 0xD8, 0xFF},
        kPng{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    const auto& magic = f.encoding == "jpeg" ? kJpeg : kPng;
    if (f.data.size() < magic.size() || !std::equal(magic.begin(), magic.end(), f.data.begin())) {
      fail(origin, rec.line, "file",
           fmt::format("'{}' does not start like a {} image", file.string(), f.encoding));
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace s2d::db::trial_csv
