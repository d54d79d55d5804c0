// The operator's labelling as plain actions on the application state: the outcome prompt (asked when
// a live trial ends, or on demand for a recorded one) and annotations (intervals and points, edited
// and removed as new revisions in the store). Clicks, keys, script lines and tests call these.
// Refused actions throw ConfigError with the reason.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "console/app/app_state.hpp"

namespace s2d::console {

// Opens the outcome prompt for `trial_id` with its kind's outcomes from the store's vocabulary.
// Nothing is chosen and nothing recorded until the operator answers. The live console calls this
// when a trial ends.
void ask_outcome(AppState& s, std::int64_t trial_id);
// Answers the open prompt with its `key`-th outcome (1-9, as the keyboard), or by name. Records an
// `operator` label by the console's operator as a new revision, closes the prompt, refreshes the
// browser.
void choose_outcome_key(AppState& s, int key);
void choose_outcome(AppState& s, const std::string& outcome);
// Closes the prompt recording nothing: the trial stays unlabelled by the operator.
void skip_outcome(AppState& s);

// Re-reads the opened trial's current annotations (select_trial calls it).
void reload_annotations(AppState& s);
// Opens the annotation form for [t0, t1] of the opened trial (a Ctrl+drag), or a point at cursor A
// (the N key), or for editing annotation `id`.
void begin_annotation(AppState& s, double t_begin_s, double t_end_s);
void begin_point_annotation(AppState& s);
void begin_edit_annotation(AppState& s, std::int64_t id);
void set_annotation_kind(AppState& s, const std::string& kind);
void set_annotation_text(AppState& s, const std::string& text);
// Writes the form to the store (a new annotation, or a new revision of the one edited), closes it and
// returns the annotation's id.
std::int64_t submit_annotation(AppState& s);
void cancel_annotation(AppState& s);

// The same without the form (script lines). Each returns the annotation's id.
std::int64_t annotate(AppState& s, double t_begin_s, double t_end_s, const std::string& kind, const std::string& text);
// Changes what is given; the rest stays that of the current revision.
std::int64_t edit_annotation(AppState& s, std::int64_t id, std::optional<double> t_begin_s,
                             std::optional<double> t_end_s, const std::optional<std::string>& kind,
                             const std::optional<std::string>& text);
void remove_annotation(AppState& s, std::int64_t id);

// The login user's name: USER, else LOGNAME, else the account the process runs as; "" if none.
std::string login_user_name();

}  // namespace s2d::console
