// The study view: the paper's figures from the store (console/figures), for the campaign picked at
// the top, redrawn from whatever set the study's poller last published. Picking a campaign or a
// figure is an action (study_actions.hpp); the panel itself only reads the state.
#include <fmt/format.h>
#include <imgui.h>

#include "console/app/panels.hpp"
#include "console/app/study_actions.hpp"
#include "console/figures/figure_draw.hpp"

namespace s2d::console {

void draw_study(PanelContext& c, const PanelSpec& p, float w, float h) {
  if (!c.s.study) {  // the layout shows a study panel: start watching the store
    c.actions.push_back([](AppState& s) { open_study(s); });
    ImGui::TextDisabled("%s: opening the study view", p.id.c_str());
    return;
  }
  const StudyView& v = *c.s.study;
  const ImVec2 top = ImGui::GetCursorScreenPos();
  ImGui::SetNextItemWidth(220);
  const std::string current = v.campaign ? *v.campaign : "all campaigns";
  if (ImGui::BeginCombo("campaign", current.c_str())) {
    if (ImGui::Selectable("all campaigns", !v.campaign))
      c.actions.push_back([](AppState& s) { set_study_campaign(s, std::nullopt); });
    for (const auto& name : v.campaigns)
      if (ImGui::Selectable(name.c_str(), v.campaign == name))
        c.actions.push_back([name](AppState& s) { set_study_campaign(s, name); });
    ImGui::EndCombo();
  }
  for (const auto& name : figures::figure_names()) {
    ImGui::SameLine();
    const bool on = name == v.figure;
    if (on) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyleColorVec4(ImGuiCol_ButtonActive));
    if (ImGui::Button(name.c_str())) c.actions.push_back([name](AppState& s) { set_study_figure(s, name); });
    if (on) ImGui::PopStyleColor();
  }
  ImGui::SameLine();
  ImGui::TextDisabled("%lld trials in the store, %lld finished%s", static_cast<long long>(v.trials_in_store),
                      static_cast<long long>(v.finished), v.figures ? "" : " - computing the figures");
  if (!v.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "study: %s", v.error.c_str());
  const float used = ImGui::GetCursorScreenPos().y - top.y;
  if (!v.figures) return;
  figures::PlotTransforms t;
  if (!figures::draw_figure(*v.figures, v.figure, w, h - used, &t)) {
    ImGui::TextWrapped("%s", figures::figure_caption(*v.figures, v.figure).c_str());
    return;
  }
  for (const auto& [name, tr] : t) c.s.report.plots[p.id + "/" + name] = tr;
  c.s.report.panels[p.id] = plot::Rect{top.x, top.y, w, h};
}

}  // namespace s2d::console
