// The labelling part of the application state: the outcome prompt, the annotation form, the opened
// trial's annotations and the agreement view. Plain data; the actions in label_actions.hpp and
// agreement_actions.hpp change it, the frame draws it.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "db/store/records.hpp"

namespace s2d::console {

// "What was this trial's outcome?" asked of the operator. No answer is pre-selected: the prompt holds
// only the question; an answer is recorded when it is chosen (a click, keys 1-9, a script line).
struct OutcomePrompt {
  std::int64_t trial_id = 0;
  std::string kind;                   // the trial's kind
  std::vector<std::string> outcomes;  // the kind's outcomes, in the store's order (key 1 = the first)
};

// The small form an annotation is written in, opened by a Ctrl+drag across a plot (an interval), the
// N key (a point at cursor A) or Edit in the annotation list.
struct AnnotationForm {
  std::int64_t trial_id = 0;
  double t_begin_s = 0;
  double t_end_s = 0;                  // == t_begin_s: a point annotation
  std::optional<std::int64_t> editing;  // the annotation a submit revises; none: a new one
  std::string kind;                     // one of kAnnotationKinds, chosen (empty until then)
  std::string text;                     // free text
};

// The kinds the form offers (the store takes any lower-case word; these are the ones operators use).
inline const std::vector<std::string>& annotation_kinds() {
  static const std::vector<std::string> k{"wall_contact", "operator_caught", "intervention", "stumble",
                                          "foot_over_edge", "occluded_view", "note"};
  return k;
}

struct AgreementView;  // agreement_actions.hpp: the report's agreement entries for the store

struct LabelState {
  std::string operator_name;                     // --operator: coder of operator labels, author of annotations
  std::optional<OutcomePrompt> outcome_prompt;   // shown over everything while set
  std::optional<AnnotationForm> annotation_form;  // shown while set
  std::vector<db::Annotation> annotations;       // the opened trial's current annotations
  std::shared_ptr<const AgreementView> agreement;  // computed when the agreement panel is shown
};

}  // namespace s2d::console
