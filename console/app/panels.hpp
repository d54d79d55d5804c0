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

// The browser's mark on a trial whose label sources disagree.
inline constexpr plot::Color kDisagreementColor = plot::rgb(255, 40, 40);

struct PanelContext {
  AppState& s;  // read while drawing; changed only through `actions`
  const UiServices& services;
  Actions& actions;
  const TrialData* data = nullptr;  // nullptr: no trial open
  std::vector<plot::EventMark> events;
  std::vector<plot::BandMark> bands;  // the opened trial's annotations, on every time plot
};

void draw_panel(PanelContext& c, const PanelSpec& p, float width, float height);
void draw_browser(AppState& s, Actions& actions, float width, float height);

// label_panels.cpp: annotations as bands, the outcome prompt and the annotation form (over the
// frame), the Trial menu's labelling items, the keys 1-9 / 0 / Esc (off a domain) / N, the agreement panel.
plot::Color annotation_color(const std::string& kind);
std::vector<plot::BandMark> annotation_bands(const AppState& s);
void draw_label_menu(AppState& s, Actions& actions);
// Returns true while a modal-like prompt or form is open (the frame's other keys are then off).
bool draw_label_windows(AppState& s, Actions& actions);
void handle_label_keys(const AppState& s, Actions& actions);
void draw_agreement(PanelContext& c, const PanelSpec& p, float width, float height);

}  // namespace s2d::console
