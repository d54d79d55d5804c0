// Tables 5-7 from the stored labels and the stored streams.
#include <algorithm>
#include <cmath>
#include <limits>

#include "console/report/report.hpp"
#include "console/report/report_detail.hpp"
#include "shared/analysis/labels/corridor_metrics.hpp"
#include "shared/analysis/labels/line_metrics.hpp"

namespace s2d::campaign {

Describe describe(const std::vector<double>& v) {
  Describe d;
  d.n = static_cast<std::int64_t>(v.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  d.mean = d.sd = d.min = d.max = nan;
  if (v.empty()) return d;
  double sum = 0.0;
  for (double x : v) sum += x;
  d.mean = sum / static_cast<double>(v.size());
  if (v.size() >= 2) {
    double ss = 0.0;
    for (double x : v) ss += (x - d.mean) * (x - d.mean);
    d.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  d.min = *std::min_element(v.begin(), v.end());
  d.max = *std::max_element(v.begin(), v.end());
  return d;
}

namespace {

std::string outcome_of(const StudyTrial& t, const char* rater = "ground_truth") {
  const auto o = t.outcome.find(rater);
  return o == t.outcome.end() ? "unlabelled" : o->second;
}

bool any_label(const StudyTrial& t, const std::string& outcome) {
  return std::any_of(t.outcome.begin(), t.outcome.end(),
                     [&](const auto& kv) { return kv.second == outcome; });
}

stats::Interval wilson_or_nan(std::int64_t k, std::int64_t n) {
  if (n == 0) return {std::nan(""), std::nan("")};
  return stats::wilson_interval(k, n);
}

TestOutcome fisher(std::int64_t k1, std::int64_t n1, std::int64_t k2, std::int64_t n2) {
  TestOutcome t;
  t.method = "Fisher's exact test (two-sided)";
  try {
    t.p = stats::fisher_exact_p(stats::Table2x2::from_counts(k1, n1, k2, n2));
  } catch (const std::exception& e) {
    t.error = e.what();
  }
  return t;
}

TestOutcome mann_whitney(const std::vector<double>& x, const std::vector<double>& y) {
  TestOutcome t;
  t.method = "Wilcoxon rank sum (Mann-Whitney U)";
  if (x.empty() || y.empty()) {
    t.error = "an arm has no corridor traversal";
    return t;
  }
  try {
    const auto r = stats::mann_whitney(x, y);
    t.p = r.p;
    t.statistic = r.w;
    t.method = r.method_name();
  } catch (const std::exception& e) {
    t.error = e.what();
  }
  return t;
}

}  // namespace

namespace detail {

E2eReport e2e_report(const db::TrialStore& store, const Study& s) {
  E2eReport r;
  std::vector<double> times, transitions;
  for (const StudyTrial* t : trials_with_role(s, CellRole::e2e)) {
    ++r.trials;
    const std::string outcome = outcome_of(*t);
    ++r.outcomes[outcome];
    const auto telemetry = store.telemetry(t->info.id);
    const auto truth = store.truth(t->info.id);
    const auto events = store.events(t->info.id);
    if (outcome == "success") {
      ++r.successes;
      const auto exit = std::find_if(telemetry.begin(), telemetry.end(), [](const TelemetrySample& x) {
        return x.upper_state == UpperState::EXIT;
      });
      if (exit != telemetry.end()) times.push_back(exit->t_s);
    } else {
      ++r.failure_modes[t->info.status_note.empty() ? outcome : t->info.status_note];
    }
    transitions.push_back(static_cast<double>(std::count_if(
        events.begin(), events.end(), [](const TrialEvent& e) { return e.kind == EventKind::transition; })));
    if (any_label(*t, "intervention")) ++r.intervention_trials;
    if (std::any_of(truth.begin(), truth.end(), [](const TruthSample& x) { return x.contact != 0; }))
      ++r.contact_trials;
  }
  r.wilson95 = wilson_or_nan(r.successes, r.trials);
  r.completion_time_s = describe(times);
  r.transitions = describe(transitions);
  return r;
}

LineReport line_report(const db::TrialStore& store, const Study& s) {
  LineReport r;
  std::vector<double> traversal, events_per_trial, max_recovery;
  for (const StudyTrial* t : trials_with_role(s, CellRole::line)) {
    ++r.trials;
    const LineMetrics m = line_metrics(store.telemetry(t->info.id), store.events(t->info.id));
    if (outcome_of(*t) == "success") {
      ++r.successes;
      traversal.push_back(m.traversal_time_s);
    }
    if (m.lost_line_events > 0) ++r.trials_with_lost_line;
    events_per_trial.push_back(m.lost_line_events);
    max_recovery.push_back(m.max_recovery_s);
    r.max_recovery_overall_s = std::max(r.max_recovery_overall_s, m.max_recovery_s);
  }
  r.wilson95 = wilson_or_nan(r.successes, r.trials);
  r.traversal_time_s = describe(traversal);
  r.lost_line_events = describe(events_per_trial);
  r.max_recovery_s = describe(max_recovery);
  return r;
}

CorridorReport corridor_report(const db::TrialStore& store, const Study& s) {
  CorridorReport r;
  std::vector<std::string> order{"split", "inplace"};
  std::map<std::string, CorridorArm> arms;
  std::map<std::string, std::vector<double>> peak;
  for (const StudyTrial* t : trials_with_role(s, CellRole::corridor)) {
    const std::string maneuver = t->cell.maneuver.value_or("default");
    if (std::find(order.begin(), order.end(), maneuver) == order.end()) order.push_back(maneuver);
    CorridorArm& a = arms[maneuver];
    a.maneuver = maneuver;
    if (a.trials == 0) a.min_lateral_range_m = std::numeric_limits<double>::quiet_NaN();
    ++a.trials;
    const std::string outcome = outcome_of(*t);
    const bool traversed = outcome == "success" || outcome == "contact";
    if (traversed)
      ++a.successes;
    else
      ++a.failed;
    const CorridorMetrics m = corridor_metrics(store.telemetry(t->info.id), store.truth(t->info.id));
    if (m.wall_contact) ++a.wall_contact;
    if (m.seen)
      a.min_lateral_range_m = std::isnan(a.min_lateral_range_m)
                                  ? m.min_lateral_range_m
                                  : std::min(a.min_lateral_range_m, m.min_lateral_range_m);
    // Timing and heading over the traversals the trace shows completed (the corridor segment ended
    // after the turn) and the ground truth agrees (success or contact).
    if (m.seen && m.completed && traversed) {
      a.corridor_times_s.push_back(m.corridor_time_s);
      a.exit_errors_deg.push_back(m.exit_heading_error_deg);
      peak[maneuver].push_back(m.peak_heading_deviation_deg);
    }
  }
  for (const auto& name : order) {
    if (!arms.count(name)) continue;
    CorridorArm a = arms[name];
    a.wilson95 = wilson_or_nan(a.successes, a.trials);
    a.corridor_time_s = describe(a.corridor_times_s);
    a.exit_heading_error_deg = describe(a.exit_errors_deg);
    a.peak_heading_deviation_deg = describe(peak[name]);
    r.arms.push_back(std::move(a));
  }
  if (arms.count("split") && arms.count("inplace")) {
    const CorridorArm& x = arms["split"];
    const CorridorArm& y = arms["inplace"];
    r.fisher_failure = fisher(x.failed, x.trials, y.failed, y.trials);
    r.fisher_contact = fisher(x.wall_contact, x.trials, y.wall_contact, y.trials);
    r.mw_exit_heading_error = mann_whitney(x.exit_errors_deg, y.exit_errors_deg);
    r.mw_corridor_time = mann_whitney(x.corridor_times_s, y.corridor_times_s);
  }
  return r;
}

}  // namespace detail

Report build_report(const db::TrialStore& store, Study study) {
  Report r;
  r.ablation = detail::ablation_report(study);
  r.agreement = detail::agreement_report(store, study);
  r.corridor = detail::corridor_report(store, study);
  r.e2e = detail::e2e_report(store, study);
  r.line = detail::line_report(store, study);
  r.study = std::move(study);
  return r;
}

}  // namespace s2d::campaign
