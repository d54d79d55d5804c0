// The frame: the whole UI drawn from the application state (immediate mode). Used by the window,
// the headless renderer and the benchmark alike, so a screenshot is exactly what the window shows.
#pragma once
#include <functional>

#include "console/app/app_state.hpp"

namespace s2d::console {

// What the frame needs from the renderer: a texture for a decoded ROI image (an ImTextureID).
struct UiServices {
  std::function<void*(const RoiImage&)> texture;
};

// Call between ImGui::NewFrame() and ImGui::Render().
void draw_frame(AppState& s, const UiServices& services);
// Dark style and sizes the console uses (once, after ImGui::CreateContext()).
void apply_console_style();

}  // namespace s2d::console
