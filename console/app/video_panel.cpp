// The video panel: the selected trial's video at cursor A, with play/pause and frame steps. A
// simulated trial's video is the side and top views rendered from its ground truth, so an operator
// sees the feet against the stair edges at the moment the plots' cursor marks.
#include <imgui.h>

#include <algorithm>

#include "console/app/panels.hpp"
#include "console/app/video_actions.hpp"

namespace s2d::console {

void draw_video(PanelContext& c, const PanelSpec& p, float w, float h) {
  ImGui::TextUnformatted(p.title.empty() ? "Video at cursor A" : p.title.c_str());
  AppState& s = c.s;
  if (s.source && s.source->live()) {  // its ground truth is still arriving: rendered once it is stored
    ImGui::TextDisabled("the video is rendered from the ground truth once this trial is in the store");
    return;
  }
  if (!s.video || !s.selected_trial || s.video->trial_id != *s.selected_trial) {
    c.actions.push_back([](AppState& st) { open_video(st); });
    ImGui::TextDisabled("opening the video...");
    return;
  }
  if (!s.video->source) {
    ImGui::TextDisabled("no video: %s", s.video->error.c_str());
    return;
  }
  const VideoSource& v = *s.video->source;
  ImGui::SameLine();
  const bool playing = s.video->playing;
  if (ImGui::SmallButton(playing ? "pause" : "play"))
    c.actions.push_back([playing](AppState& st) { play_video(st, !playing); });
  ImGui::SameLine();
  if (ImGui::SmallButton("< frame")) c.actions.push_back([](AppState& st) { step_video(st, -1); });
  ImGui::SameLine();
  if (ImGui::SmallButton("frame >")) c.actions.push_back([](AppState& st) { step_video(st, +1); });
  if (playing) c.actions.push_back([dt = ImGui::GetIO().DeltaTime](AppState& st) { advance_video(st, dt); });
  const RoiImage* img = video_frame_at_cursor(s);
  ImGui::SameLine();
  ImGui::TextDisabled(" %s", v.describe().c_str());
  void* tex = img && c.services.video_texture ? c.services.video_texture(*img) : nullptr;
  if (!tex) return;
  const float avail_h = h - ImGui::GetTextLineHeightWithSpacing() - 4;
  const float scale = std::min(w / img->width, avail_h / img->height);
  if (scale <= 0) return;
  ImGui::Image(tex, ImVec2(img->width * scale, img->height * scale));
  const ImVec2 at = ImGui::GetItemRectMin();
  s.report.images[p.id] = plot::Rect{at.x, at.y, img->width * scale, img->height * scale};
}

}  // namespace s2d::console
