// One function per panel kind; each draws into the space it is given and turns what the user did
// into actions on the state. Internal to console/app (includes no ImGui itself).
#pragma once
#include <string>
#include <vector>

#include "console/app/app_state.hpp"
#include "console/app/ui.hpp"
#include "console/plot/plot.hpp"

namespace s2d::console {

struct PanelContext {
  AppState& s;
  const UiServices& services;
  const TrialData* data = nullptr;  // nullptr: no trial open
  std::vector<plot::EventMark> events;
};

void draw_panel(PanelContext& c, const PanelSpec& p, float width, float height);
void draw_browser(AppState& s, float width, float height);

}  // namespace s2d::console
