#include <fmt/format.h>

#include "db/interchange/trial_csv.hpp"
#include "db/schema/trace_columns.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db::trial_csv {
namespace {

template <class Sample>
std::string value_text(const TraceColumn<Sample>& col, const Sample& s) {
  const double v = col.get(s);
  switch (col.type) {
    case ColumnType::time_s:
      return csv::format_double(v);
    case ColumnType::real:
      return csv::format_float(static_cast<float>(v));
    case ColumnType::integer:
      return std::to_string(static_cast<long long>(v));
    case ColumnType::upper_state:
      return to_string(static_cast<UpperState>(static_cast<int>(v)));
  }
  return {};
}

template <class Sample>
std::string samples_csv(std::span<const TraceColumn<Sample>> all, const std::vector<Sample>& rows,
                        const std::vector<std::string>& names) {
  std::vector<const TraceColumn<Sample>*> cols;
  for (const auto& c : all) {
    for (const auto& n : names) {
      if (n == c.name) cols.push_back(&c);
    }
  }
  std::string out;
  for (std::size_t i = 0; i < cols.size(); ++i) csv::append_field(out, cols[i]->name, i + 1 == cols.size());
  for (const auto& s : rows) {
    for (std::size_t i = 0; i < cols.size(); ++i)
      csv::append_field(out, value_text(*cols[i], s), i + 1 == cols.size());
  }
  return out;
}

void header(std::string& out, std::initializer_list<const char*> names) {
  std::size_t i = 0;
  for (const char* n : names) csv::append_field(out, n, ++i == names.size());
}

}  // namespace

std::string telemetry(const std::vector<TelemetrySample>& rows, const std::vector<std::string>& columns) {
  return samples_csv(telemetry_columns(), rows, columns);
}

std::string truth(const std::vector<TruthSample>& rows) {
  std::vector<std::string> names;
  for (const auto& c : truth_columns()) names.emplace_back(c.name);
  return samples_csv(truth_columns(), rows, names);
}

std::string events(const std::vector<TrialEvent>& rows) {
  std::string out;
  header(out, {"t_s", "kind", "detail"});
  for (const auto& e : rows) {
    csv::append_field(out, csv::format_double(e.t_s), false);
    csv::append_field(out, to_string(e.kind), false);
    csv::append_field(out, e.detail, true);
  }
  return out;
}

std::string labels(const std::vector<Label>& rows) {
  std::string out;
  header(out, {"source", "coder", "revision", "outcome", "labelled_utc", "note"});
  for (const auto& l : rows) {
    csv::append_field(out, l.source, false);
    csv::append_field(out, l.coder, false);
    csv::append_field(out, std::to_string(l.revision), false);
    csv::append_field(out, l.outcome, false);
    csv::append_field(out, format_utc(l.labelled_utc_ns), false);
    csv::append_field(out, l.note, true);
  }
  return out;
}

std::string annotations(const std::vector<Annotation>& rows) {
  std::string out;
  header(out, {"t_begin_s", "t_end_s", "kind", "text", "author", "created_utc"});
  for (const auto& a : rows) {
    csv::append_field(out, csv::format_double(a.t_begin_s), false);
    csv::append_field(out, csv::format_double(a.t_end_s), false);
    csv::append_field(out, a.kind, false);
    csv::append_field(out, a.text, false);
    csv::append_field(out, a.author, false);
    csv::append_field(out, format_utc(a.created_utc_ns), true);
  }
  return out;
}

}  // namespace s2d::db::trial_csv
