// One function per panel kind; each draws into the space it is given and turns what the user did
// into actions on the state. Internal to console/app (includes no ImGui itself).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "console/app/app_state.hpp"
#include "console/app/ui.hpp"
#include "console/plot/plot.hpp"

namespace s2d::console {

// What the user did this frame, as actions to run once the frame is drawn: every panel of a frame
// then sees the same state, and a refused action cannot leave ImGui's window stack half open.
using Actions = std::vector<std::function<void(AppState&)>>;

struct PanelContext {
  AppState& s;  // read while drawing; changed only through `actions`
  const UiServices& services;
  Actions& actions;
  const TrialData* data = nullptr;  // nullptr: no trial open
  std::vector<plot::EventMark> events;
};

void draw_panel(PanelContext& c, const PanelSpec& p, float width, float height);
void draw_browser(AppState& s, Actions& actions, float width, float height);

}  // namespace s2d::console
