// The report as text: Tables 5-8 in the paper's order of Section 6, then the stair checks.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "console/report/report_output.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::campaign {
namespace {

std::string num(double v, const char* spec = "{:.2f}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(spec), v) : std::string("-");
}

std::string pct(std::int64_t k, std::int64_t n) {
  return n > 0 ? fmt::format("{:.1f}%", 100.0 * static_cast<double>(k) / static_cast<double>(n)) : "-";
}

std::string ci(const stats::Interval& iv) {
  return std::isfinite(iv.lo) ? fmt::format("[{:.1f}, {:.1f}]%", 100.0 * iv.lo, 100.0 * iv.hi) : "-";
}

std::string mean_sd(const Describe& d, const char* unit, const char* spec = "{:.2f}") {
  if (d.n == 0) return "- (no trials)";
  return fmt::format("{} +- {}{} (n = {})", num(d.mean, spec), num(d.sd, spec), unit, d.n);
}

std::string min_max(const Describe& d, const char* unit) {
  return d.n == 0 ? "-" : fmt::format("{} / {}{}", num(d.min), num(d.max), unit);
}

std::string test_line(const std::optional<TestOutcome>& t) {
  if (!t) return "-";
  if (!t->p) return "not defined: " + t->error;
  return fmt::format("p = {}{} ({})", num(*t->p, "{:.3g}"),
                     t->statistic ? fmt::format(", W = {:g}", *t->statistic) : "", t->method);
}

void row(std::string& out, const std::string& label, const std::string& value) {
  out += fmt::format("  {:<44} {}\n", label, value);
}

void e2e_text(std::string& out, const E2eReport& e) {
  out += "Table 5. End-to-end integrated course\n";
  row(out, "Total trials", fmt::format("{}", e.trials));
  row(out, "Successful trials", fmt::format("{}", e.successes));
  row(out, "Success rate (Wilson 95%)", fmt::format("{} {}", pct(e.successes, e.trials), ci(e.wilson95)));
  row(out, "Mean completion time", mean_sd(e.completion_time_s, " s"));
  row(out, "Min / max completion time", min_max(e.completion_time_s, " s"));
  row(out, "Upper-state transitions per trial", mean_sd(e.transitions, ""));
  row(out, "Operator-intervention trials", fmt::format("{}", e.intervention_trials));
  row(out, "Contact trials (ground truth)", fmt::format("{}", e.contact_trials));
  for (const auto& [mode, n] : e.failure_modes) row(out, "Failure: " + mode, fmt::format("{}", n));
  out += "\n";
}

void line_text(std::string& out, const LineReport& l) {
  out += "Table 6. Line following in isolation\n";
  row(out, "Total trials", fmt::format("{}", l.trials));
  row(out, "Successful trials", fmt::format("{}", l.successes));
  row(out, "Success rate (Wilson 95%)", fmt::format("{} {}", pct(l.successes, l.trials), ci(l.wilson95)));
  row(out, "Mean traversal time (successful trials)", mean_sd(l.traversal_time_s, " s"));
  row(out, "Trials with lost-line events", fmt::format("{}", l.trials_with_lost_line));
  row(out, "Mean lost-line events per trial", mean_sd(l.lost_line_events, ""));
  row(out, "Mean max recovery time per trial", mean_sd(l.max_recovery_s, " s"));
  row(out, "Maximum observed recovery time", l.trials > 0 ? num(l.max_recovery_overall_s) + " s" : "-");
  out += "\n";
}

void corridor_text(std::string& out, const CorridorReport& c) {
  out += "Table 7. Narrow-corridor maneuver\n";
  if (c.arms.empty()) {
    out += "  (no corridor trials)\n\n";
    return;
  }
  for (const auto& a : c.arms) {
    out += fmt::format("  {}:\n", a.maneuver);
    row(out, "  Total / successful / failed trials",
        fmt::format("{} / {} / {}", a.trials, a.successes, a.failed));
    row(out, "  Success rate (Wilson 95%)", fmt::format("{} {}", pct(a.successes, a.trials), ci(a.wilson95)));
    row(out, "  Wall-contact trials", fmt::format("{}", a.wall_contact));
    row(out, "  Corridor time", mean_sd(a.corridor_time_s, " s"));
    row(out, "  Min / max corridor time", min_max(a.corridor_time_s, " s"));
    row(out, "  Exit heading error", mean_sd(a.exit_heading_error_deg, " deg"));
    row(out, "  Peak heading deviation", mean_sd(a.peak_heading_deviation_deg, " deg"));
    row(out, "  Minimum lateral range",
        std::isfinite(a.min_lateral_range_m) ? num(a.min_lateral_range_m, "{:.3f}") + " m" : "-");
  }
  row(out, "Fisher, failure rate (split vs inplace)", test_line(c.fisher_failure));
  row(out, "Fisher, wall-contact rate", test_line(c.fisher_contact));
  row(out, "Mann-Whitney, exit heading error", test_line(c.mw_exit_heading_error));
  row(out, "Mann-Whitney, corridor time", test_line(c.mw_corridor_time));
  out += "\n";
}

void count_lines(std::string& out, const std::vector<StairCellCount>& cells) {
  for (const auto& c : cells) {
    std::string truth;
    for (const auto& [o, n] : c.truth) truth += fmt::format("{}{} {}", truth.empty() ? "" : ", ", o, n);
    out += fmt::format("  {:<36} trace {}/{}{}   ground truth: {}\n", c.cell.key(), c.overshoot, c.n,
                       c.excluded ? fmt::format(" ({} undefined)", c.excluded) : "",
                       truth.empty() ? "-" : truth);
  }
}

void h3_text(std::string& out, const std::vector<H3Check>& checks) {
  out += "H3. Pre-registered predictions vs the validation cells\n";
  if (checks.empty()) out += "  (no prediction registered)\n";
  for (const auto& h : checks) {
    out +=
        fmt::format("  {} prediction {}: registered {}, first validation trial {}: {}; hash {}\n", h.campaign,
                    h.seq, h.registered_utc, h.first_trial_utc.empty() ? "none yet" : h.first_trial_utc,
                    h.registered_before ? "registered before" : "NOT PROVEN BEFORE",
                    h.hash_ok ? "verifies" : "DOES NOT VERIFY");
    for (const char* fit : {"protocol_clean_fit", "sensitivity_fit"}) {
      if (!h.body.is_object() || !h.body.contains(fit)) continue;
      const auto& f = h.body[fit];
      if (f.contains("error"))
        out += fmt::format("    {}: no fit ({})\n", fit, f["error"].get<std::string>());
      else if (f.contains("x_star_m") && f["x_star_m"].is_number())
        out += fmt::format("    {}: alpha {:.3f}, beta {:.1f} per m, x* {:.4f} m, n {}\n", fit,
                           f["alpha"].get<double>(), f["beta"].get<double>(), f["x_star_m"].get<double>(),
                           f["n"].get<std::int64_t>());
    }
    for (const auto& c : h.cells) {
      std::string obs =
          c.n > 0 ? fmt::format("{}/{} = {} {}", c.overshoot, c.n, pct(c.overshoot, c.n), ci(c.wilson95))
                  : "not run";
      auto pred = [](const std::optional<double>& p, const std::optional<stats::Interval>& iv) {
        if (!p) return std::string("no fit");
        return fmt::format("{:.0f}%{}", 100.0 * *p,
                           iv ? fmt::format(" [{:.0f}, {:.0f}]%", 100 * iv->lo, 100 * iv->hi) : "");
      };
      if (c.cadence == "continuous") {
        out += fmt::format("    {}: observed {}; predicted protocol-clean {}, sensitivity {}", c.cell, obs,
                           pred(c.protocol_clean_p, c.protocol_clean_80),
                           pred(c.sensitivity_p, c.sensitivity_80));
        if (c.paper_protocol_clean_p)
          out += fmt::format("; paper {:.0f}% / {:.0f}%", 100 * *c.paper_protocol_clean_p,
                             100 * c.paper_sensitivity_p.value_or(NAN));
        out += "\n";
      } else if (c.max_rate) {
        out +=
            fmt::format("    {}: observed {}; predicted at most {:.0f}%\n", c.cell, obs, 100 * *c.max_rate);
      }
    }
  }
  out += "\n";
}

std::string kappa_ci(const stats::KappaResult& k) {
  return fmt::format("kappa = {:.3f} [{:.3f}, {:.3f}]", k.kappa, k.ci.lo, k.ci.hi);
}

void kappa_text(std::string& out, const std::vector<Agreement>& pairs) {
  out +=
      "Agreement between label sources on stair trials (overshoot vs no overshoot), Cohen's kappa [95% CI]\n";
  if (pairs.empty()) out += "  (no two sources labelled the same trials)\n";
  for (const auto& k : pairs) {
    out += fmt::format("  {} vs {}: n = {}, ", k.source_a, k.source_b, k.n);
    if (k.result)
      out += fmt::format("agreement {:.1f}%, {}\n", 100 * k.result->po, kappa_ci(*k.result));
    else
      out += "kappa undefined (" + k.error + ")\n";
  }
  out += "\n";
}

std::string trial_list(const std::vector<AgreementTrial>& v) {
  std::string s;
  for (const auto& t : v)
    s += fmt::format("{}{} ({} / {})", s.empty() ? "" : ", ", t.trial_id, t.outcome_a, t.outcome_b);
  return s;
}

void agreement_text(std::string& out, const std::vector<Agreement>& entries) {
  out +=
      "Agreement between every pair of label sources on the trials both labelled (current revisions), "
      "Cohen's kappa\n"
      "with the 95% CI from the large-sample SE of Fleiss, Cohen & Everitt (1969); unscorable left out\n";
  if (entries.empty()) out += "  (no two sources labelled the same trials)\n";
  for (const auto& g : entries) {
    out += fmt::format("  {} trials, {}, {}: {} (rows) vs {} (columns)\n", g.kind,
                       g.campaign ? "campaign " + *g.campaign : std::string("all campaigns"),
                       g.question == "outcome" ? "outcomes" : "overshoot or not", g.source_a, g.source_b);
    out += fmt::format("    n = {}, ", g.n);
    if (!g.result) {
      out += "kappa undefined (" + g.error + ")\n";
    } else {
      const auto& k = *g.result;
      out += fmt::format("agreement {:.1f}%, {}, SE {:.3f}{}\n", 100 * k.po, kappa_ci(k), k.se,
                         k.po == 1.0 ? " (perfect agreement: the large-sample interval is degenerate)" : "");
      std::size_t w = 6;
      for (const auto& c : k.categories) w = std::max(w, c.size());
      out += fmt::format("    {:<{}}", "", w + 2);
      for (const auto& c : k.categories) out += fmt::format(" {:>{}}", c, w);
      out += "\n";
      for (std::size_t i = 0; i < k.categories.size(); ++i) {
        out += fmt::format("    {:<{}}", k.categories[i], w + 2);
        for (const auto v : k.table[i]) out += fmt::format(" {:>{}}", v, w);
        out += "\n";
      }
    }
    if (!g.disagreements.empty())
      out += fmt::format("    disagreements (trial id, row / column outcome): {}\n",
                         trial_list(g.disagreements));
    if (!g.unscorable.empty()) out += fmt::format("    left out, unscorable: {}\n", trial_list(g.unscorable));
  }
  out += "\n";
}

void ablation_text(std::string& out, const AblationReport& a) {
  out +=
      "Table 8. Stair-detector ablation (trace criterion: nose-down > 12 deg and four-foot dwell < 1.0 s)\n";
  if (a.trace)
    out += stats::format_ablation_text(*a.trace);
  else
    out += "  no analysis: " + a.trace_error + "\n";
  out += fmt::format("\nCounts per cell ({} stair trials; {} with the trace criterion undefined, left out)\n",
                     a.stair_trials, a.excluded);
  count_lines(out, a.cells);
  out += "\nPitch-only robustness check (nose-down > 12 deg alone)\n";
  for (const auto& c : a.pitch_only_cells)
    out += fmt::format("  {:<36} {}/{}\n", c.cell.key(), c.overshoot, c.n);
  if (a.pitch_only && a.pitch_only->pooled)
    out +=
        fmt::format("  pooled: continuous {}/{}, settle {}/{}, Fisher p = {}; CMH chi2 (cc) = {}, p = {}\n",
                    a.pitch_only->pooled->continuous_k, a.pitch_only->pooled->continuous_n,
                    a.pitch_only->pooled->settle_k, a.pitch_only->pooled->settle_n,
                    num(a.pitch_only->pooled->fisher_p, "{:.3g}"), num(a.pitch_only->pooled->cmh.chi2_cc),
                    num(a.pitch_only->pooled->cmh.p_cc, "{:.3g}"));
  out +=
      "\nSensitivity conditions beside the matrix: the 10 Hz 0.35 m/s pair is in the table above (not "
      "pooled);\n"
      "the legacy batch (not in the pooled tests nor the fit above):\n";
  if (a.legacy.empty()) out += "  (none)\n";
  count_lines(out, a.legacy);
  if (a.with_legacy_fit)
    out += fmt::format(
        "  fit with the legacy batch: alpha {:.4g}, beta {:.4g} per m, x* = {:.4g} m, {:.4g} Hz at 0.30 m/s, "
        "n = {}\n",
        a.with_legacy_fit->alpha, a.with_legacy_fit->beta, a.with_legacy_fit->x_star(),
        a.with_legacy_fit->critical_rate_hz(0.30), a.with_legacy_fit->n_trials);
  else if (!a.legacy.empty())
    out += "  fit with the legacy batch: none (" + a.with_legacy_error + ")\n";
  out += "\n";
}

}  // namespace

std::string format_report_text(const Report& r) {
  const Study& s = r.study;
  std::string out = fmt::format("s2d report: {}\n", s.db_path);
  for (const auto& c : s.campaigns)
    out += fmt::format("  campaign {} (preset {}, created {})\n", c.name, c.preset,
                       db::format_utc(c.created_utc_ns));
  out += fmt::format(
      "  {} trials in the store, {} analysed ({} not finished, {} outside these campaigns, {} in undescribed "
      "cells)\n\n",
      s.trials_in_store, s.trials.size(), s.not_finished, s.outside_campaigns, s.undescribed_cells);
  e2e_text(out, r.e2e);
  line_text(out, r.line);
  corridor_text(out, r.corridor);
  ablation_text(out, r.ablation);
  h3_text(out, r.ablation.h3);
  kappa_text(out, r.ablation.kappa);
  agreement_text(out, r.agreement);
  return out;
}

}  // namespace s2d::campaign
