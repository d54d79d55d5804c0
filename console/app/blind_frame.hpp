// The blind coder's frame: drawn from BlindView alone (blind_state.hpp), so nothing the view does
// not hold can reach the screen. Clicks and keys come back as actions on the session, applied by
// the caller after the frame.
#pragma once
#include <functional>
#include <vector>

#include "console/app/blind_state.hpp"

namespace s2d::console {

struct BlindServices {
  std::function<void*(const BlindImage&)> texture;  // an ImTextureID for the video frame
};

using BlindActions = std::vector<std::function<void(BlindSession&)>>;

// Call between ImGui::NewFrame() and ImGui::Render(). Every string drawn is also put in report.texts.
BlindActions draw_blind_frame(const BlindView& v, const BlindServices& services, BlindFrameReport& report);

// Runs the frame's actions; one that is refused puts its reason in the status line (red).
void apply_blind_actions(BlindSession& s, const BlindActions& actions);

}  // namespace s2d::console
