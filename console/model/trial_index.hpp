// The trial browser's rows: every trial in the store with what an operator filters and sorts by
// (campaign, kind, cadence, rate, seed, status, labels per source). Pure filter and sort.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "db/store/records.hpp"

namespace s2d::db {
class TrialStore;
}

namespace s2d::console {

struct TrialRow {
  db::TrialInfo info;
  std::string cadence;            // from the recorded configuration; "" if it does not say
  std::optional<double> rate_hz;  // the same
  std::map<std::string, std::string> labels;  // source -> current outcome (coders joined by '/')
  // Current outcome per rater: the source, or "blind_coder:NAME" for each blind coder (the report's raters).
  std::map<std::string, std::string> raters;
  bool disagreement = false;  // labels_disagree(raters)
  std::string label(const std::string& source) const;  // "" if none
  std::string blind_coders() const;  // "alice: safe, bob: overshoot" ("" if none)
};

// The raters' current labels disagree: two raters gave different outcomes. `unscorable` is no
// answer, and trace_pitch_only (a variant of the trace criterion, a robustness check) is left out.
bool labels_disagree(const std::map<std::string, std::string>& raters);

std::vector<TrialRow> load_trial_rows(const db::TrialStore& store);

// Empty / unset fields match everything. label_source + label_outcome: that source's outcome (any
// outcome if label_outcome is empty; "none" = the source has not labelled it).
struct TrialFilter {
  std::string campaign, kind, cadence, status, label_source, label_outcome;
  std::optional<double> rate_hz;
  std::optional<std::int64_t> seed;
  bool disagreements_only = false;  // only trials whose label sources disagree
};

enum class SortKey { id, campaign, kind, cadence, rate, seed, status, trace_criterion, ground_truth, operator_label,
                     blind_coder, disagreement };
const std::vector<std::string>& sort_key_names();  // in enum order
std::optional<SortKey> parse_sort_key(const std::string& s);

bool matches(const TrialRow& r, const TrialFilter& f);
// Indices of the rows that match, in sort order (ties by id).
std::vector<std::size_t> browse(const std::vector<TrialRow>& rows, const TrialFilter& f, SortKey key, bool ascending);

}  // namespace s2d::console
