// Agreement between label sources: the pairs of sources that labelled the same trials, per campaign,
// trial kind and question, each with Cohen's kappa (shared/analysis/stats) and the trials they differ on.
#include <algorithm>
#include <set>
#include <tuple>

#include "console/report/report.hpp"
#include "console/report/report_detail.hpp"

namespace s2d::campaign {
namespace {

std::optional<std::string> as_outcome(const std::string& outcome) {
  if (outcome == "unscorable") return std::nullopt;
  return outcome;
}

std::optional<std::string> as_overshoot(const std::string& outcome) {
  if (outcome == "unscorable") return std::nullopt;
  return std::string(outcome == "overshoot" ? "overshoot" : "no_overshoot");
}

bool in_scope(const StudyTrial& t, const std::string& kind, const std::optional<std::string>& campaign) {
  return t.info.kind == kind && (!campaign || t.info.campaign == *campaign);
}

// The paper sets every other source against the trace criterion, so it comes first.
std::vector<std::string> source_order(const Study& s, const std::string& kind,
                                      const std::optional<std::string>& campaign) {
  std::set<std::string> sources;
  for (const auto& t : s.trials)
    if (in_scope(t, kind, campaign))
      for (const auto& [source, outcome] : t.outcome) sources.insert(source);
  std::vector<std::string> order;
  for (const char* r : {"trace_criterion", "trace_pitch_only", "ground_truth", "operator"})
    if (sources.erase(r)) order.emplace_back(r);
  order.insert(order.end(), sources.begin(), sources.end());
  return order;
}

// Lists in the campaign's cell order, then seed, then trial id: the order an experimenter reads a
// campaign in, and one that does not depend on the order the trials finished in.
void sort_trials(const Study& s, std::vector<AgreementTrial>& v) {
  const auto rank = [&](const AgreementTrial& t) {
    const auto it = std::find(s.cell_order.begin(), s.cell_order.end(), t.cell);
    return std::make_tuple(it - s.cell_order.begin(), t.seed, t.trial_id);
  };
  std::sort(v.begin(), v.end(),
            [&](const AgreementTrial& a, const AgreementTrial& b) { return rank(a) < rank(b); });
}

}  // namespace

AgreementQuestion outcome_question(const db::TrialStore& store, const std::string& kind) {
  AgreementQuestion q{"outcome", {}, &as_outcome};
  for (const auto& o : store.outcomes(kind))
    if (as_outcome(o)) q.categories.push_back(o);
  return q;
}

AgreementQuestion overshoot_question() {
  return {"overshoot", {"no_overshoot", "overshoot"}, &as_overshoot};
}

std::vector<Agreement> agreement_pairs(const Study& s, const std::string& kind,
                                       const std::optional<std::string>& campaign,
                                       const AgreementQuestion& q) {
  const std::vector<std::string> order = source_order(s, kind, campaign);
  std::vector<Agreement> out;
  for (std::size_t i = 0; i < order.size(); ++i)
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      Agreement g;
      g.kind = kind;
      g.campaign = campaign;
      g.question = q.name;
      g.source_a = order[i];
      g.source_b = order[j];
      std::vector<stats::LabelPair> pairs;
      bool shared = false;
      for (const auto& t : s.trials) {
        if (!in_scope(t, kind, campaign)) continue;
        const auto oa = t.outcome.find(g.source_a), ob = t.outcome.find(g.source_b);
        if (oa == t.outcome.end() || ob == t.outcome.end()) continue;
        shared = true;
        const AgreementTrial at{t.info.id, t.info.cell_key, t.info.seed, oa->second, ob->second};
        const auto qa = q.answer(oa->second), qb = q.answer(ob->second);
        if (!qa || !qb) {
          g.unscorable.push_back(at);
          continue;
        }
        pairs.push_back({*qa, *qb});
        ++g.outcomes[oa->second][ob->second];
        if (*qa != *qb) g.disagreements.push_back(at);
      }
      if (!shared) continue;  // no trial labelled by both: not a pair
      g.n = static_cast<std::int64_t>(pairs.size());
      if (pairs.empty()) {
        g.error = "no trial that both sources could score";
      } else {
        try {
          g.result = stats::cohen_kappa_over(pairs, q.categories);
        } catch (const std::exception& e) {
          g.error = e.what();
        }
      }
      sort_trials(s, g.disagreements);
      sort_trials(s, g.unscorable);
      out.push_back(std::move(g));
    }
  return out;
}

namespace detail {

std::vector<Agreement> agreement_report(const db::TrialStore& store, const Study& s) {
  std::vector<std::optional<std::string>> scopes;
  for (const auto& c : s.campaigns) scopes.emplace_back(c.name);
  if (s.campaigns.size() > 1) scopes.emplace_back(std::nullopt);
  std::vector<Agreement> out;
  for (const auto& scope : scopes)
    for (const auto& kind : store.trial_kinds()) {
      std::vector<AgreementQuestion> questions{outcome_question(store, kind)};
      if (kind == "stair") questions.push_back(overshoot_question());
      for (const auto& q : questions)
        for (auto& g : agreement_pairs(s, kind, scope, q)) out.push_back(std::move(g));
    }
  return out;
}

}  // namespace detail

std::vector<Agreement> store_agreement(const db::TrialStore& store, const std::optional<std::string>& campaign) {
  return detail::agreement_report(store, load_study(store, campaign));
}

}  // namespace s2d::campaign
