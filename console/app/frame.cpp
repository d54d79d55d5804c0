// The frame: menu bar, trial browser, the layout's columns of panels, status line.
#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>
#include <cstring>

#include "console/app/actions.hpp"
#include "console/app/export_actions.hpp"
#include "db/store/wall_clock.hpp"
#include "console/app/live_panel.hpp"
#include "console/app/panels.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {

using plot::rgb;

namespace {

plot::Color event_color(EventKind kind) {
  switch (kind) {
    case EventKind::arrival:
      return rgb(255, 60, 60);
    case EventKind::transition:
      return rgb(200, 200, 200);
    case EventKind::sub_transition:
      return rgb(120, 120, 140);
    case EventKind::fall:
    case EventKind::aborted:
    case EventKind::trial_end:
    case EventKind::watchdog:
      return rgb(255, 80, 0);
    case EventKind::contact_begin:
    case EventKind::contact_end:
      return rgb(230, 80, 200);
    case EventKind::stumble:
      return rgb(255, 160, 0);
    case EventKind::lost_line:
    case EventKind::line_recovered:
      return rgb(60, 210, 200);
    default:
      return rgb(160, 160, 160);
  }
}

char g_save_name[64] = "my_layout";

void draw_menu(AppState& s, Actions& act) {
  if (!ImGui::BeginMenuBar()) return;
  if (ImGui::BeginMenu("Trial")) {
    if (ImGui::MenuItem("Refresh trial list")) act.push_back([](AppState& st) { refresh_trials(st); });
    if (ImGui::MenuItem("Fit whole trial", "F")) act.push_back([](AppState& st) { fit(st); });
    if (ImGui::MenuItem("Clear cursor B", nullptr, false, s.cursor2_t.has_value()))
      act.push_back([](AppState& st) { set_cursor2(st, std::nullopt); });
    ImGui::Separator();
    draw_label_menu(s, act);
    ImGui::Separator();
    if (ImGui::MenuItem("Export visible range as CSV", nullptr, false, s.selected_trial.has_value()))
      act.push_back([](AppState& st) { export_visible_csv(st, default_csv_path(st)); });
    if (ImGui::MenuItem("Back up the whole store"))
      act.push_back([](AppState& st) { backup_store_copy(st, default_backup_path(st, db::now_utc_ns())); });
    ImGui::Separator();
    if (ImGui::MenuItem("Quit")) act.push_back([](AppState& st) { quit(st); });
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Layout")) {
    for (const auto& [name, l] : s.layouts)
      if (ImGui::MenuItem(name.c_str(), nullptr, s.layout.name == name))
        act.push_back([n = name](AppState& st) { set_layout(st, n); });
    ImGui::Separator();
    ImGui::InputText("##savename", g_save_name, sizeof g_save_name);
    ImGui::SameLine();
    if (ImGui::Button("Save as")) act.push_back([n = std::string(g_save_name)](AppState& st) { save_layout(st, n); });
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Panels")) {
    for (auto& col : s.layout.columns)
      for (auto& p : col.panels) {
        bool v = p.visible;
        if (ImGui::Checkbox(p.id.c_str(), &v))
          act.push_back([id = p.id, v](AppState& st) { set_panel_visible(st, id, v); });
      }
    ImGui::EndMenu();
  }
  ImGui::TextDisabled("  drag: pan   ctrl-drag: annotate   N: note at A   wheel: zoom   right-drag: box zoom   click: cursor A   shift/right-click: cursor B   "
                      "double-click: fit");
  ImGui::EndMenuBar();
}

void draw_status(AppState& s) {
  std::string left;
  if (s.source) {
    const TrialData& d = s.source->data();
    left = fmt::format("trial {}  {}  ", d.info.id, d.info.kind);
    if (s.source->live())
      left += fmt::format("LIVE {} telemetry, {} truth, {} events, {} frames, t {:.2f} s  ", d.telemetry.ready(),
                          d.truth.ready(), d.events.size(), d.frame_t_s.size(), d.t_last());
    else if (!s.source->complete())
      left += fmt::format("loading {}/{} telemetry rows  ", d.telemetry.ready(), d.telemetry.capacity());
    else
      left += fmt::format("{} telemetry, {} truth, {} events, {} frames  ", d.telemetry.ready(), d.truth.ready(),
                          d.events.size(), d.frame_t_s.size());
  }
  left += fmt::format("view {:.3f}..{:.3f} s", s.view.min, s.view.max);
  if (s.cursor_t) left += fmt::format("  A {:.3f} s", *s.cursor_t);
  if (s.cursor2_t) left += fmt::format("  B {:.3f} s", *s.cursor2_t);
  if (s.cursor_t && s.cursor2_t) left += fmt::format("  B-A {:.3f} s", *s.cursor2_t - *s.cursor_t);
  left += fmt::format("  layout {}", s.layout.name);
  ImGui::TextUnformatted(left.c_str());
  if (!s.status.empty()) {
    ImGui::SameLine();
    ImGui::TextColored(s.status_error ? ImVec4(1, 0.35f, 0.35f, 1) : ImVec4(0.6f, 0.8f, 0.6f, 1), "  %s",
                       s.status.c_str());
  }
}

void handle_keys(Actions& act) {
  if (ImGui::GetIO().WantTextInput) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow)))
    act.push_back([](AppState& st) { pan(st, -0.1 * st.view.span()); });
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow)))
    act.push_back([](AppState& st) { pan(st, 0.1 * st.view.span()); });
  if (ImGui::IsKeyPressed('F')) act.push_back([](AppState& st) { fit(st); });
}

}  // namespace

void apply_console_style() {
  ImGui::StyleColorsDark();
  ImGuiStyle& st = ImGui::GetStyle();
  st.WindowRounding = 0;
  st.WindowPadding = ImVec2(4, 4);
  st.ItemSpacing = ImVec2(4, 3);
  st.CellPadding = ImVec2(3, 1);
  // The main window draws no background: the renderer's clear colour is it. On a software
  // rasterizer every full-screen layer costs a full pass of blended fragments, so none is drawn twice.
  st.Colors[ImGuiCol_WindowBg] = ImVec4(0.08f, 0.085f, 0.1f, 1);  // popups, menus, tooltips
}

void draw_frame(AppState& s, const UiServices& services) {
  s.report.plots.clear();
  s.report.panels.clear();
  ++s.report.frame;
  on_frame(s);
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(io.DisplaySize);
  ImGui::Begin("s2d-console", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_NoBackground |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse);
  Actions actions;
  {
    draw_menu(s, actions);
    handle_live_keys(s, actions);
    if (s.labelling.outcome_prompt || s.labelling.annotation_form)
      handle_label_keys(s, actions);  // 1-9, 0 (Esc off a domain) answer the prompt; the view's keys wait
    else
      handle_keys(actions), handle_label_keys(s, actions);
    draw_live_bar(s, actions, ImGui::GetContentRegionAvail().x);
    const float status_h = ImGui::GetTextLineHeightWithSpacing() + 2;
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float body_h = avail.y - status_h;
    float x_left = 0;
    if (s.layout.browser) {
      const float bw = std::min(390.0f, avail.x * 0.3f);
      ImGui::BeginChild("browser", ImVec2(bw, body_h), true);
      draw_browser(s, actions, bw - 8, body_h - 8);
      ImGui::EndChild();
      ImGui::SameLine();
      x_left = bw + ImGui::GetStyle().ItemSpacing.x;
    }
    PanelContext c{s, services, actions, s.source ? &s.source->data() : nullptr, {}};
    if (c.data && c.data->events_ready.load(std::memory_order_acquire))
      for (const auto& e : c.data->events)
        c.events.push_back({e.t_s, to_string(e.kind), e.detail, event_color(e.kind)});
    c.bands = annotation_bands(s);
    double total_w = 0;
    for (const auto& col : s.layout.columns) total_w += col.width;
    const float panels_w = avail.x - x_left;
    const float spacing = ImGui::GetStyle().ItemSpacing.x;
    for (std::size_t ci = 0; ci < s.layout.columns.size(); ++ci) {
      const auto& col = s.layout.columns[ci];
      const float cw = static_cast<float>(col.width / total_w) * (panels_w - spacing * (s.layout.columns.size() - 1));
      if (ci > 0) ImGui::SameLine();
      ImGui::BeginChild(fmt::format("col{}", ci).c_str(), ImVec2(cw, body_h), false,
                        ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
      double weights = 0;
      int shown = 0;
      for (const auto& p : col.panels)
        if (p.visible) weights += p.weight, ++shown;
      const float ph_total = body_h - ImGui::GetStyle().ItemSpacing.y * std::max(0, shown - 1);
      for (const auto& p : col.panels) {
        if (!p.visible) continue;
        const float ph = std::floor(static_cast<float>(p.weight / weights) * ph_total);
        ImGui::BeginChild(p.id.c_str(), ImVec2(cw, ph), false, ImGuiWindowFlags_NoScrollbar |
                                                                   ImGuiWindowFlags_NoScrollWithMouse);
        draw_panel(c, p, cw, ph);
        ImGui::EndChild();
      }
      ImGui::EndChild();
    }
    draw_status(s);
  }
  ImGui::End();
  draw_label_windows(s, actions);
  for (const auto& a : actions) {
    try {
      a(s);
    } catch (const std::exception& e) {  // an action the user triggered could not be done
      s.status = e.what();
      s.status_error = true;
    }
  }
}

void draw_browser(AppState& s, Actions& act, float width, float height) {
  (void)width;
  ImGui::Text("Trials in %s", s.db_path.c_str());
  TrialFilter f = s.filter;
  bool changed = false;
  const auto combo = [&](const char* label, std::string& v, const std::vector<std::string>& options) {
    ImGui::SetNextItemWidth(110);
    if (ImGui::BeginCombo(label, v.empty() ? "any" : v.c_str())) {
      if (ImGui::Selectable("any", v.empty())) v.clear(), changed = true;
      for (const auto& o : options)
        if (ImGui::Selectable(o.c_str(), v == o)) v = o, changed = true;
      ImGui::EndCombo();
    }
  };
  std::vector<std::string> campaigns, kinds{"stair", "corridor", "line", "e2e"};
  for (const auto& r : s.trials)
    if (!r.info.campaign.empty() && std::find(campaigns.begin(), campaigns.end(), r.info.campaign) == campaigns.end())
      campaigns.push_back(r.info.campaign);
  combo("campaign", f.campaign, campaigns);
  ImGui::SameLine();
  combo("kind", f.kind, kinds);
  combo("cadence", f.cadence, {"settle", "continuous"});
  ImGui::SameLine();
  combo("status", f.status, {"running", "finished", "aborted", "interrupted"});
  combo("label src", f.label_source, {std::begin(db::kLabelSources), std::end(db::kLabelSources)});
  ImGui::SameLine();
  char outcome[32];
  std::snprintf(outcome, sizeof outcome, "%s", f.label_outcome.c_str());
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputText("outcome", outcome, sizeof outcome)) f.label_outcome = outcome, changed = true;
  double rate = f.rate_hz.value_or(0);
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputDouble("Hz (0 any)", &rate, 0, 0, "%g")) f.rate_hz = rate > 0 ? std::optional<double>(rate) : std::nullopt, changed = true;
  ImGui::SameLine();
  int seed = static_cast<int>(f.seed.value_or(-1));
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputInt("seed (-1 any)", &seed, 0)) f.seed = seed >= 0 ? std::optional<std::int64_t>(seed) : std::nullopt, changed = true;
  if (ImGui::Checkbox("disagreements only", &f.disagreements_only)) changed = true;
  if (changed) act.push_back([f](AppState& st) { set_filter(st, f); });

  const std::vector<std::size_t> rows = browse(s.trials, s.filter, s.sort, s.sort_ascending);
  ImGui::Text("%zu of %zu trials", rows.size(), s.trials.size());
  const ImGuiTableFlags flags = ImGuiTableFlags_ScrollY | ImGuiTableFlags_ScrollX | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_Sortable | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_Resizable;
  const float table_h = std::max(50.0f, height - ImGui::GetCursorPosY());
  if (!ImGui::BeginTable("trials", 12, flags | ImGuiTableFlags_SizingFixedFit, ImVec2(0, table_h))) return;
  ImGui::TableSetupScrollFreeze(1, 1);
  // labels next to the trial's identity; campaign last (long names)
  struct Col {
    const char* head;
    SortKey key;
  };
  static const Col cols[] = {{"id", SortKey::id},
                             {"kind", SortKey::kind},
                             {"!=", SortKey::disagreement},
                             {"trace", SortKey::trace_criterion},
                             {"truth", SortKey::ground_truth},
                             {"operator", SortKey::operator_label},
                             {"blind coders", SortKey::blind_coder},
                             {"cadence", SortKey::cadence},
                             {"Hz", SortKey::rate},
                             {"seed", SortKey::seed},
                             {"status", SortKey::status},
                             {"campaign", SortKey::campaign}};
  for (int i = 0; i < 12; ++i)
    ImGui::TableSetupColumn(cols[i].head,
                            i == 0 ? (ImGuiTableColumnFlags_DefaultSort | ImGuiTableColumnFlags_PreferSortDescending) : 0,
                            0.0f, static_cast<ImGuiID>(cols[i].key));
  ImGui::TableHeadersRow();
  if (ImGuiTableSortSpecs* spec = ImGui::TableGetSortSpecs(); spec && spec->SpecsDirty && spec->SpecsCount > 0) {
    act.push_back([key = static_cast<SortKey>(spec->Specs[0].ColumnUserID),
                   asc = spec->Specs[0].SortDirection == ImGuiSortDirection_Ascending](AppState& st) {
      set_sort(st, key, asc);
    });
    spec->SpecsDirty = false;
  }
  for (const std::size_t i : rows) {
    const TrialRow& r = s.trials[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    char id[32];
    std::snprintf(id, sizeof id, "%lld", static_cast<long long>(r.info.id));
    if (ImGui::Selectable(id, s.selected_trial == r.info.id, ImGuiSelectableFlags_SpanAllColumns))
      act.push_back([tid = r.info.id](AppState& st) { select_trial(st, tid); });
    const std::string rate_s = r.rate_hz ? fmt::format("{:g}", *r.rate_hz) : "";
    const std::string seed_s = fmt::format("{}", r.info.seed);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.info.kind.c_str());
    // label sources side by side; a red mark where their current labels disagree
    ImGui::TableNextColumn();
    if (r.disagreement) {
      const ImVec2 p = ImGui::GetCursorScreenPos();
      const float h = ImGui::GetTextLineHeight();
      ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(p.x + 2, p.y + 2), ImVec2(p.x + h - 2, p.y + h - 2),
                                                kDisagreementColor);
      ImGui::Dummy(ImVec2(h, h));
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("the label sources disagree on this trial");
    }
    for (const char* src : {"trace_criterion", "ground_truth"}) {
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(r.label(src).c_str());
    }
    ImGui::TableNextColumn();
    if (r.label("operator").empty())
      ImGui::TextColored(ImVec4(1.0f, 0.62f, 0.2f, 1), "unlabelled");  // a skipped or never-asked trial
    else
      ImGui::TextUnformatted(r.label("operator").c_str());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.blind_coders().c_str());
    const std::string cells[] = {r.cadence, rate_s, seed_s, db::to_string(r.info.status)};
    for (const auto& cell : cells) {
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(cell.c_str());
    }
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.info.campaign.empty() ? "" : (r.info.campaign + " " + r.info.cell_key).c_str());
  }
  ImGui::EndTable();
}

}  // namespace s2d::console
