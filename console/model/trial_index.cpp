#include "console/model/trial_index.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "agent/trial/trial_options.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::console {

std::string TrialRow::label(const std::string& source) const {
  const auto it = labels.find(source);
  return it == labels.end() ? "" : it->second;
}

std::string TrialRow::blind_coders() const {
  std::string out;
  for (const auto& [rater, outcome] : raters)
    if (rater.rfind("blind_coder:", 0) == 0) out += (out.empty() ? "" : ", ") + rater.substr(12) + ": " + outcome;
  return out;
}

bool labels_disagree(const std::map<std::string, std::string>& raters) {
  const std::string* first = nullptr;
  for (const auto& [rater, outcome] : raters) {
    if (rater == "trace_pitch_only" || outcome == "unscorable") continue;
    if (first && *first != outcome) return true;
    if (!first) first = &outcome;
  }
  return false;
}

std::vector<TrialRow> load_trial_rows(const db::TrialStore& store) {
  std::vector<TrialRow> out;
  // what a configuration that does not name them ran with: the shipped parameters
  std::optional<nav::NavParams> shipped;
  bool shipped_tried = false;
  for (auto& info : store.trials()) {
    TrialRow r;
    const auto j = nlohmann::json::parse(info.config_json, nullptr, false);
    if (j.is_object()) {
      if (j.contains("cadence") && j["cadence"].is_string()) r.cadence = j["cadence"].get<std::string>();
      for (const char* k : {"rate_hz", "loop_rate_hz"})
        if (!r.rate_hz && j.contains(k) && j[k].is_number()) r.rate_hz = j[k].get<double>();
    }
    if (!r.rate_hz || (r.cadence.empty() && parse_trial_kind(info.kind) == TrialKind::stair)) {
      if (!shipped_tried) {
        shipped_tried = true;
        try {
          shipped = trial::resolve_params(trial::TrialOptions{});
        } catch (const std::exception&) {  // left blank rather than guessed
        }
      }
      if (shipped && !r.rate_hz) r.rate_hz = shipped->loop.rate_hz;
      if (shipped && r.cadence.empty() && parse_trial_kind(info.kind) == TrialKind::stair)
        r.cadence = shipped->stair.cadence == nav::Cadence::settle ? "settle" : "continuous";
    }
    for (const auto& l : store.current_labels(info.id)) {
      auto& v = r.labels[l.source];
      v = v.empty() ? l.outcome : v + "/" + l.outcome;
      r.raters[l.source == "blind_coder" ? "blind_coder:" + l.coder : l.source] = l.outcome;
    }
    r.disagreement = labels_disagree(r.raters);
    r.info = std::move(info);
    out.push_back(std::move(r));
  }
  return out;
}

const std::vector<std::string>& sort_key_names() {
  static const std::vector<std::string> n{"id",     "campaign",        "kind",         "cadence",  "rate",
                                          "seed",   "status",          "trace_criterion", "ground_truth", "operator",
                                          "blind_coder", "disagreement"};
  return n;
}

std::optional<SortKey> parse_sort_key(const std::string& s) {
  const auto& n = sort_key_names();
  const auto it = std::find(n.begin(), n.end(), s);
  if (it == n.end()) return std::nullopt;
  return static_cast<SortKey>(it - n.begin());
}

bool matches(const TrialRow& r, const TrialFilter& f) {
  if (!f.campaign.empty() && r.info.campaign != f.campaign) return false;
  if (!f.kind.empty() && r.info.kind != f.kind) return false;
  if (!f.cadence.empty() && r.cadence != f.cadence) return false;
  if (!f.status.empty() && db::to_string(r.info.status) != f.status) return false;
  if (f.rate_hz && (!r.rate_hz || std::fabs(*r.rate_hz - *f.rate_hz) > 1e-9)) return false;
  if (f.seed && r.info.seed != *f.seed) return false;
  if (f.disagreements_only && !r.disagreement) return false;
  if (!f.label_source.empty()) {
    const std::string v = r.label(f.label_source);
    if (f.label_outcome == "none") return v.empty();
    if (v.empty()) return false;
    if (!f.label_outcome.empty() && v != f.label_outcome) return false;
  }
  return true;
}

std::vector<std::size_t> browse(const std::vector<TrialRow>& rows, const TrialFilter& f, SortKey key, bool ascending) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (matches(rows[i], f)) idx.push_back(i);
  const auto text = [&](const TrialRow& r) -> std::string {
    switch (key) {
      case SortKey::campaign: return r.info.campaign;
      case SortKey::kind: return r.info.kind;
      case SortKey::cadence: return r.cadence;
      case SortKey::status: return db::to_string(r.info.status);
      case SortKey::trace_criterion: return r.label("trace_criterion");
      case SortKey::ground_truth: return r.label("ground_truth");
      case SortKey::operator_label: return r.label("operator");
      case SortKey::blind_coder: return r.blind_coders();
      case SortKey::disagreement: return r.disagreement ? "1" : "0";
      default: return "";
    }
  };
  const auto number = [&](const TrialRow& r) -> double {
    switch (key) {
      case SortKey::rate: return r.rate_hz.value_or(-1);
      case SortKey::seed: return static_cast<double>(r.info.seed);
      default: return static_cast<double>(r.info.id);
    }
  };
  const bool numeric = key == SortKey::id || key == SortKey::rate || key == SortKey::seed;
  std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
    const TrialRow &ra = rows[a], &rb = rows[b];
    int c = 0;
    if (numeric) {
      const double x = number(ra), y = number(rb);
      c = x < y ? -1 : x > y ? 1 : 0;
    } else {
      c = text(ra).compare(text(rb));
    }
    if (c == 0) return ra.info.id < rb.info.id;
    return ascending ? c < 0 : c > 0;
  });
  return idx;
}

}  // namespace s2d::console
