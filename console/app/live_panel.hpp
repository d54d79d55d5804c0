// The live bar (launcher, E-STOP, agents, recorder counters) and the e-stop key. Internal to
// console/app; draws with ImGui in live_panel.cpp.
#pragma once
#include "console/app/panels.hpp"

namespace s2d::console {

float live_bar_height(const AppState& s);  // 0 when not on a domain
void draw_live_bar(AppState& s, Actions& actions, float width);
// The e-stop key (Escape), read every frame before any widget can take the keyboard.
void handle_live_keys(AppState& s, Actions& actions);

}  // namespace s2d::console
