// The live bar above the panels when the console is on a domain: the trial launcher, the E-STOP
// button and Clear (with its confirm), the agents on the domain with their status (stale ones
// greyed), and the recorder's counters. Everything the user does becomes a live action.
#include <fmt/format.h>
#include <imgui.h>

#include <cstring>

#include "console/app/live_actions.hpp"
#include "console/app/live_link.hpp"
#include "console/app/live_panel.hpp"

namespace s2d::console {
namespace {

const char* const kKinds[] = {"stair", "corridor", "line", "e2e"};
const char* const kCadences[] = {"settle", "continuous"};
const char* const kManeuvers[] = {"(default)", "split", "inplace"};

template <std::size_t N>
bool combo(const char* label, std::string& v, const char* const (&items)[N], float w) {
  bool changed = false;
  ImGui::SetNextItemWidth(w);
  if (ImGui::BeginCombo(label, v.empty() ? items[0] : v.c_str())) {
    for (const char* it : items) {
      const bool is_default = std::strcmp(it, "(default)") == 0;
      if (ImGui::Selectable(it, is_default ? v.empty() : v == it)) v = is_default ? "" : it, changed = true;
    }
    ImGui::EndCombo();
  }
  return changed;
}

bool text(const char* label, std::string& v, float w) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s", v.c_str());
  ImGui::SetNextItemWidth(w);
  if (!ImGui::InputText(label, buf, sizeof buf)) return false;
  v = buf;
  return true;
}

void draw_launcher(AppState& s, Actions& act) {
  LaunchForm f = s.live.launch;
  bool changed = false;
  ImGui::TextUnformatted("Trial launcher");
  changed |= combo("kind", f.kind, kKinds, 90);
  ImGui::SameLine();
  changed |= combo("cadence", f.cadence, kCadences, 100);
  ImGui::SameLine();
  changed |= combo("maneuver", f.maneuver, kManeuvers, 90);
  ImGui::SetNextItemWidth(70);
  changed |= ImGui::InputDouble("Hz", &f.rate_hz, 0, 0, "%g");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(60);
  changed |= ImGui::InputDouble("margin", &f.margin_deg, 0, 0, "%g");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(60);
  changed |= ImGui::InputDouble("speed", &f.speed_mps, 0, 0, "%g");
  ImGui::SameLine();
  int seed = static_cast<int>(f.seed);
  ImGui::SetNextItemWidth(60);
  if (ImGui::InputInt("seed", &seed, 0)) f.seed = seed, changed = true;
  std::string sets;
  for (const auto& x : f.settings) sets += (sets.empty() ? "" : " ") + x;
  if (text("--set", sets, 250)) {
    f.settings.clear();
    std::size_t a = 0;
    while (a < sets.size()) {
      const auto b = sets.find(' ', a);
      const std::string one = sets.substr(a, b == std::string::npos ? std::string::npos : b - a);
      if (!one.empty()) f.settings.push_back(one);
      if (b == std::string::npos) break;
      a = b + 1;
    }
    changed = true;
  }
  changed |= text("campaign", f.campaign, 110);
  ImGui::SameLine();
  changed |= text("cell", f.cell, 110);
  if (changed) act.push_back([f](AppState& st) { set_launch(st, f); });
  const bool busy = s.live.start_seq || s.live.launched_uid;
  ImGui::BeginDisabled(busy);
  if (ImGui::Button(watching_only(s) ? "Start (lease held by another console)" : "Start", ImVec2(0, 0)))
    act.push_back([](AppState& st) { start_trial(st); });
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!s.live.launched_uid);
  if (ImGui::Button("Stop")) act.push_back([](AppState& st) { stop_trial(st); });
  ImGui::EndDisabled();
  ImGui::SameLine();
  bool follow = s.live.follow;
  if (ImGui::Checkbox("follow", &follow)) act.push_back([follow](AppState& st) { set_follow(st, follow); });
  if (watching_only(s))
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "watching only: %s holds the lease", lease_holder(s).c_str());
  if (!s.live.refusal.empty()) ImGui::TextColored(ImVec4(1, 0.35f, 0.35f, 1), "%s", s.live.refusal.c_str());
}

void draw_estop(AppState& s, Actions& act, float h) {
  ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.75f, 0.05f, 0.05f, 1));
  ImGui::PushStyleColor(ImGuiCol_ButtonHovered, ImVec4(0.9f, 0.1f, 0.1f, 1));
  ImGui::PushStyleColor(ImGuiCol_ButtonActive, ImVec4(1, 0.2f, 0.2f, 1));
  if (ImGui::Button("E-STOP\n(Esc)", ImVec2(130, h * 0.62f))) act.push_back([](AppState& st) { estop(st); });
  ImGui::PopStyleColor(3);
  if (!s.live.clear_confirm) {
    if (ImGui::Button("Clear e-stop...", ImVec2(130, 0))) act.push_back([](AppState& st) { request_clear(st); });
  } else {
    if (ImGui::Button("Confirm", ImVec2(78, 0))) act.push_back([](AppState& st) { confirm_clear(st); });
    ImGui::SameLine();
    if (ImGui::Button("Cancel", ImVec2(48, 0))) act.push_back([](AppState& st) { cancel_clear(st); });
  }
}

void draw_agents(AppState& s) {
  const LiveLink& l = *s.live.link;
  const auto agents = l.client().agents();
  ImGui::Text("Agents on domain %d%s%s  (this console: %s)", l.domain(), l.iface().empty() ? "" : " via ",
              l.iface().c_str(), l.client().console_id().c_str());
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  if (ImGui::BeginTable("agents", 10, flags)) {
    for (const char* h : {"agent", "backend", "loop Hz tgt/meas", "worst ms", "lowstate/sport/range/cam age s",
                          "hostile", "lease", "e-stop", "trial", "status age s"})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const auto& a : agents) {
      const bool stale = a.age_s > s.live.stale_after_s;
      const ImVec4 col = stale ? ImVec4(0.45f, 0.45f, 0.45f, 1) : ImVec4(0.9f, 0.9f, 0.9f, 1);
      const auto& st = a.status;
      const std::string cells[] = {
          st.agent_id,
          st.robot_backend,
          fmt::format("{:g} / {:.1f}", st.loop_rate_target_hz, st.loop_rate_measured_hz),
          fmt::format("{:.1f}", st.loop_period_max_s * 1e3),
          fmt::format("{:.2f} {:.2f} {:.2f} {:.2f}", st.lowstate_age_s, st.sportstate_age_s, st.range_age_s,
                      st.camera_age_s),
          fmt::format("{}", st.hostile_samples),
          st.lease_holder.empty() ? "-" : st.lease_holder,
          st.estop_latched ? "LATCHED" : "-",
          st.trial_uid ? fmt::format("{} {}", st.trial_uid, st.trial_kind) : "idle",
          fmt::format("{:.1f}{}", a.age_s, stale ? " stale" : "")};
      ImGui::TableNextRow();
      for (int i = 0; i < 10; ++i) {
        ImGui::TableNextColumn();
        const bool red = i == 7 && st.estop_latched && !stale;
        ImGui::TextColored(red ? ImVec4(1, 0.3f, 0.3f, 1) : col, "%s", cells[i].c_str());
      }
    }
    ImGui::EndTable();
  }
  if (agents.empty()) ImGui::TextColored(ImVec4(0.6f, 0.6f, 0.6f, 1), "no agent status yet");
  const DdsRecorderStats r = l.recorder_stats();
  std::int64_t dropped = 0, rejected = 0;
  for (const auto& t : l.recordings()) {
    dropped += t.dropped.telemetry + t.dropped.frames + t.dropped.truth + t.dropped.events;
    rejected += t.rejected.telemetry + t.rejected.frames + t.rejected.truth + t.rejected.events;
  }
  ImGui::Text("recorder: %d open, %d closed trials; taken %lld telemetry, %lld ROI, %lld truth; dropped %lld, "
              "rejected %lld, hostile %lld, held overflow %lld",
              r.open_trials, r.closed_trials, static_cast<long long>(r.taken.telemetry),
              static_cast<long long>(r.taken.frames), static_cast<long long>(r.taken.truth),
              static_cast<long long>(dropped), static_cast<long long>(rejected),
              static_cast<long long>(r.hostile.total()), static_cast<long long>(r.held_overflow));
  if (!r.last_error.empty()) ImGui::TextColored(ImVec4(1, 0.35f, 0.35f, 1), "recorder: %s", r.last_error.c_str());
}

}  // namespace

float live_bar_height(const AppState& s) { return s.live.link ? 168.0f : 0.0f; }

void draw_live_bar(AppState& s, Actions& act, float width) {
  if (!s.live.link) return;
  const float h = live_bar_height(s);
  ImGui::BeginChild("live", ImVec2(width, h), true, ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  ImGui::BeginChild("launcher", ImVec2(560, h - 10), false, ImGuiWindowFlags_NoScrollbar);
  draw_launcher(s, act);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("estop", ImVec2(140, h - 10), false, ImGuiWindowFlags_NoScrollbar);
  draw_estop(s, act, h - 10);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("agents", ImVec2(0, h - 10), false);
  draw_agents(s);
  ImGui::EndChild();
  ImGui::EndChild();
}

void handle_live_keys(AppState& s, Actions& act) {
  // The window takes Escape from GLFW's key callback (window_mode.cpp), so no tap is lost between
  // frames; this path serves a frame driven without that loop (ImGui's key state alone).
  if (s.live.link && !s.live.estop_key_from_window && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false))
    act.push_back([](AppState& st) { estop(st); });
}

}  // namespace s2d::console
