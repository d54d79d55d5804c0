// `s2d report`: the paper's Tables 5-8 and their tests from what a trial store holds. Counts come from
// the stored labels (the trace criterion for Table 8, the ground truth for success); the continuous
// metrics are recomputed from the stored streams with shared/analysis (as the paper re-derives its
// metrics from the raw traces, Section 6).
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "console/campaign/h3.hpp"
#include "console/campaign/study.hpp"
#include "shared/analysis/stats/ablation.hpp"
#include "shared/analysis/stats/stats.hpp"

namespace s2d::campaign {

// Descriptive statistics of a sample; NaN where undefined (sd needs n >= 2, the rest n >= 1).
struct Describe {
  std::int64_t n = 0;
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation (n - 1), as the paper's
  double min = 0.0;
  double max = 0.0;
};
Describe describe(const std::vector<double>& v);

// A test that may not exist on the data (an empty arm, every value tied): p absent and `error` says why.
struct TestOutcome {
  std::optional<double> p;
  std::optional<double> statistic;  // Mann-Whitney W (R's), none for Fisher
  std::string method;
  std::string error;
};

// Table 5.
struct E2eReport {
  std::int64_t trials = 0;
  std::int64_t successes = 0;  // ground truth: success
  stats::Interval wilson95;
  Describe completion_time_s;                         // successful trials: start to the first EXIT iteration
  Describe transitions;                               // upper-state transition events per trial, all trials
  std::map<std::string, std::int64_t> failure_modes;  // the trial's end note, failed trials
  std::map<std::string, std::int64_t> outcomes;       // ground-truth label counts
  std::int64_t intervention_trials = 0;               // any source labelled `intervention`
  std::int64_t contact_trials = 0;  // ground truth: the footprint touched a wall or the obstacle
};

// Table 6.
struct LineReport {
  std::int64_t trials = 0;
  std::int64_t successes = 0;
  stats::Interval wilson95;
  Describe traversal_time_s;  // successful trials
  std::int64_t trials_with_lost_line = 0;
  Describe lost_line_events;  // per trial, all trials
  Describe max_recovery_s;    // per-trial maximum recovery latency, all trials
  double max_recovery_overall_s = 0.0;
};

// Table 7, one column.
struct CorridorArm {
  std::string maneuver;
  std::int64_t trials = 0;
  std::int64_t successes = 0;  // ground truth: traversed (success or contact)
  std::int64_t failed = 0;
  std::int64_t wall_contact = 0;  // ground truth: any footprint contact in the corridor
  stats::Interval wilson95;       // of the success rate
  Describe corridor_time_s;       // traversals (ground truth success or contact) that entered the corridor
  Describe exit_heading_error_deg;
  Describe peak_heading_deviation_deg;
  double min_lateral_range_m = 0.0;  // smallest side range over every trial that entered; NaN if none
  std::vector<double> corridor_times_s, exit_errors_deg;  // the samples the tests compare
};

struct CorridorReport {
  std::vector<CorridorArm> arms;  // split first, then inplace, then any other
  // split vs inplace (absent unless both arms have trials)
  std::optional<TestOutcome> fisher_failure, fisher_contact, mw_exit_heading_error, mw_corridor_time;
};

// A trial in an agreement's lists: where it is, and what each of the two sources said.
struct AgreementTrial {
  std::int64_t trial_id = 0;
  std::string cell;                  // the campaign's cell key
  std::int64_t seed = 0;             // the trial's seed
  std::string outcome_a, outcome_b;  // the two sources' current outcomes
};

// Cohen's kappa between two label sources (a blind coder is "blind_coder:NAME", one source per coder)
// over the trials of one kind that both labelled, each source's current revision.
struct Agreement {
  std::string kind;
  std::optional<std::string> campaign;  // none: every campaign the report read
  std::string question;                 // "outcome" (the kind's outcomes) or "overshoot"
  std::string source_a, source_b;
  std::int64_t n = 0;                        // trials both sources scored (neither said unscorable)
  std::optional<stats::KappaResult> result;  // over the question's categories; none: `error` says why
  std::string error;
  std::vector<AgreementTrial> disagreements;  // scored by both, answered differently
  std::vector<AgreementTrial> unscorable;     // labelled by both, left out: one or both said unscorable
  // The scored trials' raw cross-tabulation: A's outcome -> B's outcome -> trials.
  std::map<std::string, std::map<std::string, std::int64_t>> outcomes;
};

// Table 8 and Section 6.4.
struct AblationReport {
  std::vector<StairCellCount> cells;  // matrix + sensitivity, by the trace criterion
  std::optional<stats::AblationResult> trace;
  std::string trace_error;
  std::vector<StairCellCount> pitch_only_cells;
  std::optional<stats::AblationResult> pitch_only;
  std::string pitch_only_error;
  std::vector<StairCellCount> legacy;                 // the legacy ~50 Hz batch, by the trace criterion
  std::optional<stats::LogisticFit> with_legacy_fit;  // every continuous cell plus the legacy batch
  std::string with_legacy_error;
  std::vector<H3Check> h3;
  std::vector<Agreement> kappa;  // stair, every campaign read, question "overshoot" (n > 0 only)
  std::int64_t stair_trials = 0;
  std::int64_t excluded = 0;  // trace criterion undefined (no stair segment), all stair cells
};

struct Report {
  Study study;
  AblationReport ablation;
  // Per campaign (and across them when the report reads several), per trial kind, per question, per
  // pair of sources that labelled the same trials.
  std::vector<Agreement> agreement;
  CorridorReport corridor;
  E2eReport e2e;
  LineReport line;
};

// The question an agreement asks of every label: the category the outcome answers, or none when the
// source could not score the trial.
struct AgreementQuestion {
  std::string name;
  std::vector<std::string> categories;
  std::optional<std::string> (*answer)(const std::string& outcome) = nullptr;
};
// The kind's outcomes as the store lists them, `unscorable` left out.
AgreementQuestion outcome_question(const db::TrialStore& store, const std::string& kind);
// Overshoot or not: the trace criterion's own question (every other scorable outcome is no_overshoot).
AgreementQuestion overshoot_question();
// Every pair of sources that labelled the same trials of `kind` in `campaign` (none: every campaign
// read), the trace criterion first, then trace_pitch_only, ground_truth, operator and the rest sorted.
std::vector<Agreement> agreement_pairs(const Study& s, const std::string& kind,
                                       const std::optional<std::string>& campaign,
                                       const AgreementQuestion& q);

// The agreement entries of `s2d report --json` (key `agreement`) for the store's campaigns (or one):
// per campaign, and across them when there are several, per trial kind and question.
std::vector<Agreement> store_agreement(const db::TrialStore& store, const std::optional<std::string>& campaign);

// Reads the streams of the corridor, line and end-to-end trials from `store`.
Report build_report(const db::TrialStore& store, Study study);

}  // namespace s2d::campaign
