// The frame: the whole UI drawn from the application state (immediate mode). Used by the window,
// the headless renderer and the benchmark alike, so a screenshot is exactly what the window shows.
#pragma once
#include <functional>

#include "console/app/app_state.hpp"

namespace s2d::console {

// What the frame needs from the renderer: a texture for a decoded ROI image (an ImTextureID).
struct UiServices {
  std::function<void*(const RoiImage&)> texture;
  std::function<void*(const RoiImage&)> video_texture;  // its own texture: a layout shows both at once
};

// How often the window draws: 60 frames/s, but 20 while a recorded trial loads, so that on a 2-core
// machine the loader thread gets the CPU rather than frames that only show rows coming in. A live
// trial is drawn at 60: its rows come at the agent's pace and its latency to the screen counts.
inline double frame_period_s(const AppState& s) {
  return s.source && !s.source->complete() && !s.source->live() ? 1.0 / 20 : 1.0 / 60;
}

// Call between ImGui::NewFrame() and ImGui::Render().
void draw_frame(AppState& s, const UiServices& services);
// Dark style and sizes the console uses (once, after ImGui::CreateContext()).
void apply_console_style();
// The colour the renderer clears to: the console's background (its main window draws none).
inline constexpr float kClearColor[4] = {0.08f, 0.085f, 0.1f, 1.0f};

}  // namespace s2d::console
