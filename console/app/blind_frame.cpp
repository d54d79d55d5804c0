// The blind coder's screen: the position in the order, the video with its transport (play/pause,
// frame steps, scrub slider) and one button per outcome of the trial's kind. Keys: Space play/pause,
// Left/Right one frame, Home the first frame, 1-9 an outcome, N skip, P previous.
#include "console/app/blind_frame.hpp"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>

#include "console/app/blind_actions.hpp"

namespace s2d::console {
namespace {

// Each drawing helper records what it shows, so a test can read the whole screen's text.
void text(BlindFrameReport& r, const std::string& s) {
  r.texts.push_back(s);
  ImGui::TextUnformatted(s.c_str());
}

bool button(BlindFrameReport& r, const std::string& label) {
  r.texts.push_back(label);
  return ImGui::Button(label.c_str());
}

void draw_video(const BlindView& v, const BlindServices& sv, BlindFrameReport& r, float w, float h) {
  if (!v.has_video) {
    text(r, v.video_problem);
    return;
  }
  if (v.image.width <= 0 || v.image.height <= 0 || !sv.texture) return;
  const float scale = std::min(w / static_cast<float>(v.image.width), h / static_cast<float>(v.image.height));
  const float iw = v.image.width * scale, ih = v.image.height * scale;
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const ImVec2 p0(std::floor(at.x + (w - iw) / 2), std::floor(at.y + (h - ih) / 2));
  ImGui::GetWindowDrawList()->AddImage(sv.texture(v.image), p0, ImVec2(p0.x + iw, p0.y + ih));
  r.video = plot::Rect{p0.x, p0.y, iw, ih};
  ImGui::Dummy(ImVec2(w, h));
}

void draw_transport(const BlindView& v, BlindActions& act, BlindFrameReport& r) {
  if (!v.has_video) return;
  if (button(r, "|<")) act.push_back([](BlindSession& s) { seek_blind(s, 0); });
  ImGui::SameLine();
  if (button(r, "< frame")) act.push_back([](BlindSession& s) { step_blind(s, -1); });
  ImGui::SameLine();
  if (button(r, v.playing ? "Pause" : "Play")) act.push_back([](BlindSession& s) { toggle_play_blind(s); });
  ImGui::SameLine();
  if (button(r, "frame >")) act.push_back([](BlindSession& s) { step_blind(s, 1); });
  ImGui::SameLine();
  float t = static_cast<float>(v.play_s);
  const std::string shown = fmt::format("{:.2f} / {:.2f} s", v.play_s, v.duration_s);
  r.texts.push_back(shown);
  ImGui::SetNextItemWidth(std::max(200.0f, ImGui::GetContentRegionAvail().x));
  if (ImGui::SliderFloat("##scrub", &t, 0.0f, static_cast<float>(v.duration_s), shown.c_str()))
    act.push_back([t](BlindSession& s) { seek_blind(s, t); });
}

void draw_outcomes(const BlindView& v, BlindActions& act, BlindFrameReport& r) {
  text(r, "Outcome:");
  for (std::size_t i = 0; i < v.outcomes.size(); ++i) {
    ImGui::SameLine();
    const std::string label = i < 9 ? fmt::format("{} {}", i + 1, v.outcomes[i]) : v.outcomes[i];
    if (button(r, label)) act.push_back([o = v.outcomes[i]](BlindSession& s) { code_blind(s, o); });
  }
  text(r, v.my_outcome.empty() ? std::string("your label: none yet") : "your label: " + v.my_outcome);
  ImGui::SameLine();
  if (button(r, "Skip (N)")) act.push_back([](BlindSession& s) { next_blind(s); });
  ImGui::SameLine();
  if (button(r, "Previous (P)")) act.push_back([](BlindSession& s) { previous_blind(s); });
  ImGui::SameLine();
  if (button(r, "Quit")) act.push_back([](BlindSession& s) { quit_blind(s); });
}

void handle_keys(const BlindView& v, BlindActions& act) {
  if (ImGui::GetIO().WantTextInput) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false))
    act.push_back([](BlindSession& s) { toggle_play_blind(s); });
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow)))
    act.push_back([](BlindSession& s) { step_blind(s, -1); });
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow)))
    act.push_back([](BlindSession& s) { step_blind(s, 1); });
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Home), false))
    act.push_back([](BlindSession& s) { seek_blind(s, 0); });
  for (std::size_t i = 0; i < v.outcomes.size() && i < 9; ++i)
    if (ImGui::IsKeyPressed('1' + static_cast<int>(i), false))
      act.push_back([o = v.outcomes[i]](BlindSession& s) { code_blind(s, o); });
  if (ImGui::IsKeyPressed('N', false)) act.push_back([](BlindSession& s) { next_blind(s); });
  if (ImGui::IsKeyPressed('P', false)) act.push_back([](BlindSession& s) { previous_blind(s); });
}

}  // namespace

BlindActions draw_blind_frame(const BlindView& v, const BlindServices& sv, BlindFrameReport& r) {
  r.texts.clear();
  r.video.reset();
  ++r.frame;
  BlindActions act;
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(io.DisplaySize);
  ImGui::Begin("##blind", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBackground |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollWithMouse);
  text(r, fmt::format("Blind coding    coder {}    trial {} of {}    coded {} of {}", v.coder, v.position, v.count,
                      v.coded, v.count));
  const float line = ImGui::GetFrameHeightWithSpacing();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float video_h = std::max(50.0f, avail.y - 4 * line);
  ImGui::BeginChild("video", ImVec2(avail.x, video_h), false, ImGuiWindowFlags_NoScrollbar |
                                                                ImGuiWindowFlags_NoScrollWithMouse);
  draw_video(v, sv, r, avail.x, video_h);
  ImGui::EndChild();
  draw_transport(v, act, r);
  draw_outcomes(v, act, r);
  handle_keys(v, act);
  const std::string keys = "keys: Space play/pause   Left/Right one frame   Home first frame   1-9 outcome   N skip   P previous";
  r.texts.push_back(keys);
  ImGui::TextDisabled("%s", keys.c_str());
  if (!v.status.empty()) {
    ImGui::SameLine();
    r.texts.push_back(v.status);
    ImGui::TextColored(v.status_error ? ImVec4(1, 0.35f, 0.35f, 1) : ImVec4(0.6f, 0.8f, 0.6f, 1), "   %s",
                       v.status.c_str());
  }
  ImGui::End();
  return act;
}

void apply_blind_actions(BlindSession& s, const BlindActions& actions) {
  for (const auto& a : actions) {
    try {
      a(s);
    } catch (const std::exception& e) {
      s.view.status = e.what();
      s.view.status_error = true;
    }
  }
}

}  // namespace s2d::console
