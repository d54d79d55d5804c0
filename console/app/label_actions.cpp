#include "console/app/label_actions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <pwd.h>
#include <unistd.h>

#include "console/app/actions.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

db::TrialStore writable(const AppState& s) { return db::TrialStore::open(s.db_path, db::TrialStore::Access::read_write); }

const std::string& operator_name(const AppState& s) {
  if (s.labelling.operator_name.empty())
    throw ConfigError("no operator name: start s2d-console with --operator NAME (or set USER)");
  return s.labelling.operator_name;
}

std::int64_t opened_trial(const AppState& s, const char* what) {
  if (!s.selected_trial) throw ConfigError(fmt::format("{}: no trial open (select one first)", what));
  return *s.selected_trial;
}

// Labels and annotations change what the browser and the agreement view show.
void after_store_change(AppState& s) {
  refresh_trials(s);
  s.labelling.agreement.reset();
}

db::Annotation current(const AppState& s, std::int64_t id) {
  for (const auto& a : s.labelling.annotations)
    if (a.id == id) return a;
  throw ConfigError(fmt::format("annotation {}: not an annotation of the opened trial (or removed)", id));
}

}  // namespace

std::string login_user_name() {
  for (const char* v : {"USER", "LOGNAME"})
    if (const char* u = std::getenv(v); u && *u) return u;
  // a service or container often sets neither: the account the process runs as
  if (const passwd* pw = getpwuid(geteuid()); pw && pw->pw_name && *pw->pw_name) return pw->pw_name;
  return "";
}

void ask_outcome(AppState& s, std::int64_t trial_id) {
  const auto store = db::TrialStore::open(s.db_path, db::TrialStore::Access::read_only);
  const db::TrialInfo t = store.trial(trial_id);
  OutcomePrompt p{trial_id, t.kind, store.outcomes(t.kind)};
  if (p.outcomes.empty()) throw ConfigError(fmt::format("trial {}: the store lists no outcomes for kind '{}'", trial_id, t.kind));
  s.labelling.outcome_prompt = std::move(p);
}

void choose_outcome(AppState& s, const std::string& outcome) {
  if (!s.labelling.outcome_prompt) throw ConfigError("label: no outcome prompt is open (Trial > Label outcome...)");
  const OutcomePrompt& p = *s.labelling.outcome_prompt;
  if (std::find(p.outcomes.begin(), p.outcomes.end(), outcome) == p.outcomes.end())
    throw ConfigError(fmt::format("label: '{}' is not an outcome of a {} trial (one of: {})", outcome, p.kind,
                                  fmt::join(p.outcomes, ", ")));
  const std::string& coder = operator_name(s);
  const db::Label l = writable(s).add_label(p.trial_id, "operator", coder, outcome, "");
  s.status = fmt::format("trial {}: operator {} labelled it {} (revision {})", p.trial_id, coder, outcome, l.revision);
  s.status_error = false;
  s.labelling.outcome_prompt.reset();
  after_store_change(s);
}

void choose_outcome_key(AppState& s, int key) {
  if (!s.labelling.outcome_prompt) throw ConfigError("label: no outcome prompt is open (Trial > Label outcome...)");
  const auto& o = s.labelling.outcome_prompt->outcomes;
  if (key < 1 || key > 9 || static_cast<std::size_t>(key) > o.size())
    throw ConfigError(fmt::format("label: key {} chooses nothing (1..{})", key, std::min<std::size_t>(9, o.size())));
  choose_outcome(s, o[static_cast<std::size_t>(key - 1)]);
}

void skip_outcome(AppState& s) {
  if (!s.labelling.outcome_prompt) throw ConfigError("label: no outcome prompt is open (Trial > Label outcome...)");
  s.status = fmt::format("trial {}: left unlabelled by the operator", s.labelling.outcome_prompt->trial_id);
  s.status_error = false;
  s.labelling.outcome_prompt.reset();
}

void reload_annotations(AppState& s) {
  s.labelling.annotations.clear();
  if (!s.selected_trial) return;
  const auto store = db::TrialStore::open(s.db_path, db::TrialStore::Access::read_only);
  s.labelling.annotations = store.current_annotations(*s.selected_trial);
}

void begin_annotation(AppState& s, double t_begin_s, double t_end_s) {
  const std::int64_t trial = opened_trial(s, "annotate");
  if (!std::isfinite(t_begin_s) || !std::isfinite(t_end_s))
    throw ConfigError(fmt::format("annotate: [{}, {}] s is not a finite interval", t_begin_s, t_end_s));
  if (t_end_s < t_begin_s) std::swap(t_begin_s, t_end_s);
  s.labelling.annotation_form = AnnotationForm{trial, t_begin_s, t_end_s, std::nullopt, "", ""};
}

void begin_point_annotation(AppState& s) {
  if (!s.cursor_t) throw ConfigError("annotate: a point annotation is placed at cursor A; set it first (click a plot)");
  begin_annotation(s, *s.cursor_t, *s.cursor_t);
}

void begin_edit_annotation(AppState& s, std::int64_t id) {
  const db::Annotation a = current(s, id);
  s.labelling.annotation_form = AnnotationForm{a.trial_id, a.t_begin_s, a.t_end_s, a.id, a.kind, a.text};
}

void set_annotation_kind(AppState& s, const std::string& kind) {
  if (!s.labelling.annotation_form) throw ConfigError("annotate: no annotation form is open");
  s.labelling.annotation_form->kind = kind;
}

void set_annotation_text(AppState& s, const std::string& text) {
  if (!s.labelling.annotation_form) throw ConfigError("annotate: no annotation form is open");
  s.labelling.annotation_form->text = text;
}

std::int64_t submit_annotation(AppState& s) {
  if (!s.labelling.annotation_form) throw ConfigError("annotate: no annotation form is open");
  const AnnotationForm f = *s.labelling.annotation_form;
  if (f.kind.empty()) throw ConfigError("annotate: choose the annotation's kind");
  auto store = writable(s);
  const db::Annotation a = f.editing ? store.revise_annotation(*f.editing, f.t_begin_s, f.t_end_s, f.kind, f.text,
                                                               operator_name(s))
                                     : store.add_annotation(f.trial_id, f.t_begin_s, f.t_end_s, f.kind, f.text,
                                                            operator_name(s));
  s.labelling.annotation_form.reset();
  s.status = fmt::format("annotation {} ({} {:.3f}..{:.3f} s) saved as revision {}", a.id, a.kind, a.t_begin_s,
                         a.t_end_s, a.revision);
  s.status_error = false;
  reload_annotations(s);
  return a.id;
}

void cancel_annotation(AppState& s) { s.labelling.annotation_form.reset(); }

std::int64_t annotate(AppState& s, double t_begin_s, double t_end_s, const std::string& kind, const std::string& text) {
  begin_annotation(s, t_begin_s, t_end_s);
  s.labelling.annotation_form->kind = kind;
  s.labelling.annotation_form->text = text;
  try {
    return submit_annotation(s);
  } catch (...) {
    s.labelling.annotation_form.reset();  // a refused script line leaves no form open
    throw;
  }
}

std::int64_t edit_annotation(AppState& s, std::int64_t id, std::optional<double> t_begin_s,
                             std::optional<double> t_end_s, const std::optional<std::string>& kind,
                             const std::optional<std::string>& text) {
  const db::Annotation a = current(s, id);
  writable(s).revise_annotation(id, t_begin_s.value_or(a.t_begin_s), t_end_s.value_or(a.t_end_s), kind.value_or(a.kind),
                                text.value_or(a.text), operator_name(s));
  s.status = fmt::format("annotation {} edited (a new revision)", id);
  s.status_error = false;
  reload_annotations(s);
  return id;
}

void remove_annotation(AppState& s, std::int64_t id) {
  (void)current(s, id);
  writable(s).remove_annotation(id, operator_name(s));
  s.status = fmt::format("annotation {} removed (a new revision; the history keeps it)", id);
  s.status_error = false;
  reload_annotations(s);
}

}  // namespace s2d::console
