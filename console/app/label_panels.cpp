// The operator's labelling drawn from the state: annotation bands on every time plot, the outcome
// prompt and the annotation form over the frame, the Trial menu's items, the keys, and the
// agreement panel. What the user does becomes actions (label_actions.hpp, agreement_actions.hpp).
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cstring>

#include "console/app/agreement_actions.hpp"
#include "console/app/label_actions.hpp"
#include "console/app/panels.hpp"

namespace s2d::console {

using plot::rgb;

plot::Color annotation_color(const std::string& kind) {
  // away from the cursors' yellow and cyan, readable at kBandAlpha on the dark background
  static const plot::Color colors[] = {rgb(255, 90, 90),   rgb(255, 120, 255), rgb(255, 150, 60), rgb(160, 160, 255),
                                       rgb(120, 255, 160), rgb(200, 160, 120), rgb(225, 225, 225)};
  const auto& k = annotation_kinds();
  const auto it = std::find(k.begin(), k.end(), kind);
  return it == k.end() ? rgb(200, 200, 200) : colors[static_cast<std::size_t>(it - k.begin()) % 7];
}

std::vector<plot::BandMark> annotation_bands(const AppState& s) {
  std::vector<plot::BandMark> out;
  for (const auto& a : s.labelling.annotations)
    out.push_back({a.t_begin_s, a.t_end_s,
                   fmt::format("annotation {}: {}{}{}\n{} (revision {})", a.id, a.kind, a.text.empty() ? "" : ": ",
                               a.text, a.author, a.revision),
                   annotation_color(a.kind)});
  return out;
}

void draw_label_menu(AppState& s, Actions& act) {
  const bool open = s.selected_trial.has_value();
  if (ImGui::MenuItem("Label outcome...", nullptr, false, open))
    act.push_back([id = *s.selected_trial](AppState& st) { ask_outcome(st, id); });
  if (ImGui::MenuItem("Annotate point at cursor A", "N", false, open && s.cursor_t.has_value()))
    act.push_back([](AppState& st) { begin_point_annotation(st); });
  if (ImGui::BeginMenu("Annotations", open && !s.labelling.annotations.empty())) {
    for (const auto& a : s.labelling.annotations) {
      ImGui::PushID(static_cast<int>(a.id));
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(annotation_color(a.kind)), "%lld %s %.2f..%.2f s",
                         static_cast<long long>(a.id), a.kind.c_str(), a.t_begin_s, a.t_end_s);
      ImGui::SameLine();
      if (ImGui::SmallButton("Edit")) act.push_back([id = a.id](AppState& st) { begin_edit_annotation(st, id); });
      ImGui::SameLine();
      if (ImGui::SmallButton("Remove")) act.push_back([id = a.id](AppState& st) { remove_annotation(st, id); });
      ImGui::PopID();
    }
    ImGui::EndMenu();
  }
}

void handle_label_keys(const AppState& s, Actions& act) {
  // On a domain Escape is the e-stop and nothing else (live_panel.hpp): a prompt that also took it
  // would make stopping the robot and skipping a label the same key.
  const bool esc_free = !s.live.link;
  const bool esc = esc_free && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
  if (s.labelling.outcome_prompt) {
    for (int k = 1; k <= 9; ++k)
      if (ImGui::IsKeyPressed('0' + k, false)) act.push_back([k](AppState& st) { choose_outcome_key(st, k); });
    if (esc || ImGui::IsKeyPressed('0', false)) act.push_back([](AppState& st) { skip_outcome(st); });
    return;
  }
  if (s.labelling.annotation_form) {
    if (esc) act.push_back([](AppState& st) { cancel_annotation(st); });
    return;
  }
  if (ImGui::GetIO().WantTextInput) return;
  if (s.selected_trial && ImGui::IsKeyPressed('N', false))
    act.push_back([](AppState& st) { begin_point_annotation(st); });
}

namespace {

void centred_window(const char* title, float w) {
  const ImVec2 d = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(d.x * 0.5f, d.y * 0.4f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(w, 0));
  // Focused when it appears, not every frame: taking the focus each frame would clear the press of any
  // button behind it, and the E-STOP and Clear buttons must work while a prompt is open.
  ImGui::Begin(title, nullptr, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoSavedSettings);
}

void draw_prompt(const OutcomePrompt& p, const std::string& op, Actions& act) {
  centred_window(fmt::format("Outcome of trial {}###outcome_prompt", p.trial_id).c_str(), 420);
  ImGui::TextWrapped("What was the outcome of this %s trial? Choose one (keys 1-9 or click); nothing is chosen for you.",
                     p.kind.c_str());
  ImGui::TextDisabled("recorded as an operator label by %s", op.c_str());
  ImGui::Separator();
  for (std::size_t i = 0; i < p.outcomes.size(); ++i) {
    const std::string label = i < 9 ? fmt::format("{}  {}", i + 1, p.outcomes[i]) : fmt::format("   {}", p.outcomes[i]);
    if (ImGui::Button(label.c_str(), ImVec2(-1, 0)))
      act.push_back([o = p.outcomes[i]](AppState& st) { choose_outcome(st, o); });
  }
  ImGui::Separator();
  if (ImGui::Button("Skip (0): leave it unlabelled", ImVec2(-1, 0)))
    act.push_back([](AppState& st) { skip_outcome(st); });
  ImGui::End();
}

void draw_form(const AnnotationForm& f, Actions& act) {
  centred_window(f.editing ? fmt::format("Edit annotation {}###annotation_form", *f.editing).c_str()
                           : "New annotation###annotation_form",
                 440);
  if (f.t_end_s > f.t_begin_s)
    ImGui::Text("trial %lld, %.3f .. %.3f s (%.3f s)", static_cast<long long>(f.trial_id), f.t_begin_s, f.t_end_s,
                f.t_end_s - f.t_begin_s);
  else
    ImGui::Text("trial %lld, point at %.3f s", static_cast<long long>(f.trial_id), f.t_begin_s);
  ImGui::TextUnformatted("kind:");
  for (const auto& k : annotation_kinds()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::ColorConvertU32ToFloat4(annotation_color(k)));
    if (ImGui::RadioButton(k.c_str(), f.kind == k)) act.push_back([k](AppState& st) { set_annotation_kind(st, k); });
    ImGui::PopStyleColor();
  }
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s", f.text.c_str());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  if (ImGui::InputTextWithHint("##text", "what happened (e.g. operator caught it)", buf, sizeof buf))
    act.push_back([t = std::string(buf)](AppState& st) { set_annotation_text(st, t); });
  ImGui::BeginDisabled(f.kind.empty());
  if (ImGui::Button(f.editing ? "Save as a new revision" : "Save")) act.push_back([](AppState& st) { submit_annotation(st); });
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Cancel (Esc)")) act.push_back([](AppState& st) { cancel_annotation(st); });
  ImGui::End();
}

}  // namespace

bool draw_label_windows(AppState& s, Actions& act) {
  if (s.labelling.outcome_prompt) {
    draw_prompt(*s.labelling.outcome_prompt, s.labelling.operator_name, act);
    return true;
  }
  if (s.labelling.annotation_form) {
    draw_form(*s.labelling.annotation_form, act);
    return true;
  }
  return false;
}

void draw_agreement(PanelContext& c, const PanelSpec& p, float width, float height) {
  (void)width;
  ImGui::TextUnformatted(p.title.empty() ? "Agreement between label sources (Cohen's kappa, 95% CI)" : p.title.c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("Recompute")) c.actions.push_back([](AppState& st) { refresh_agreement(st); });
  const auto view = c.s.labelling.agreement;
  if (!view) {
    c.actions.push_back([](AppState& st) { refresh_agreement(st); });
    ImGui::TextDisabled("computing...");
    return;
  }
  if (!view->error.empty()) {
    ImGui::TextDisabled("%s", view->error.c_str());
    return;
  }
  ImGui::BeginChild((p.id + "_list").c_str(), ImVec2(0, height - ImGui::GetTextLineHeightWithSpacing() - 4), false);
  int n = 0;
  for (const auto& g : view->entries) {
    ImGui::PushID(n++);
    ImGui::Separator();
    ImGui::TextColored(ImVec4(0.75f, 0.85f, 1, 1), "%s  %s  %s:  %s vs %s", g.campaign ? g.campaign->c_str() : "all campaigns",
                       g.kind.c_str(), g.question.c_str(), g.source_a.c_str(), g.source_b.c_str());
    if (g.result) {
      const auto& k = *g.result;
      ImGui::Text("n %lld   kappa %.3f  95%% CI [%.3f, %.3f]   agreement %.1f%%", static_cast<long long>(g.n), k.kappa,
                  k.ci.lo, k.ci.hi, 100 * k.po);
      const int nc = static_cast<int>(k.categories.size());
      if (nc > 0 && ImGui::BeginTable("confusion", nc + 1,
                                      ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
        ImGui::TableSetupColumn((g.source_a + " \\ " + g.source_b).c_str());
        for (const auto& cat : k.categories) ImGui::TableSetupColumn(cat.c_str());
        ImGui::TableHeadersRow();
        for (int i = 0; i < nc; ++i) {
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(k.categories[static_cast<std::size_t>(i)].c_str());
          for (int j = 0; j < nc; ++j) {
            ImGui::TableNextColumn();
            const auto v = k.table[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
            if (v == 0) ImGui::TextDisabled("0");
            else if (i == j) ImGui::Text("%lld", static_cast<long long>(v));
            else ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%lld", static_cast<long long>(v));
          }
        }
        ImGui::EndTable();
      }
    } else {
      ImGui::TextColored(ImVec4(1, 0.6f, 0.3f, 1), "n %lld: %s", static_cast<long long>(g.n), g.error.c_str());
    }
    if (!g.disagreements.empty()) {
      ImGui::TextUnformatted("disagree (click to open):");
      for (const auto& t : g.disagreements) {
        ImGui::SameLine();
        const std::string b = fmt::format("{}##d{}", t.trial_id, t.trial_id);
        if (ImGui::SmallButton(b.c_str())) c.actions.push_back([id = t.trial_id](AppState& st) { open_disagreement(st, id); });
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("trial %lld  %s\n%s: %s\n%s: %s", static_cast<long long>(t.trial_id), t.cell.c_str(),
                            g.source_a.c_str(), t.outcome_a.c_str(), g.source_b.c_str(), t.outcome_b.c_str());
      }
    }
    ImGui::PopID();
  }
  ImGui::EndChild();
}

}  // namespace s2d::console
