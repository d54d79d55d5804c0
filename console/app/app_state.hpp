// The console's one application state. Each frame the UI is drawn from it; every user action is a
// function in actions.hpp that changes it, so a click, a key, a test and a script line do the same.
// Kept free of ImGui and GL. The live part (DDS agents, launcher, e-stop) is `live` (live_state.hpp);
// a live trial's source is a LiveSource beside the RecordedSource.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "console/app/label_state.hpp"
#include "console/app/layout.hpp"
#include "console/app/study_state.hpp"
#include "console/app/live_state.hpp"
#include "console/model/overlay.hpp"
#include "console/model/trial_index.hpp"
#include "console/model/trial_source.hpp"
#include "console/model/video_source.hpp"
#include "console/plot/transform.hpp"

namespace s2d::console {

// A panel's own view: the x range is shared by every panel, the y range is per panel.
struct PanelView {
  bool y_auto = true;  // fit y over what the panel shows in the current x range
  plot::Range y;       // when !y_auto (box zoom, a script's panel-y)
};

// What the last frame drew, for tests and scripts (pixels predicted by the same transforms).
struct FrameReport {
  std::map<std::string, plot::Transform> plots;  // panel id (+ "/lane" for sub-plots) -> transform
  std::map<std::string, plot::Rect> panels;      // panel id -> its whole rectangle
  std::map<std::string, plot::Rect> images;      // panel id -> where its image was drawn (the ROI)
  int frame = 0;
};

// The selected trial's video as the video panel plays it at cursor A (a simulated trial's: rendered
// from its ground truth).
struct TrialVideo {
  std::int64_t trial_id = 0;
  std::shared_ptr<VideoSource> source;  // null when it could not be opened: `error` says why
  std::string error;
  bool playing = false;                 // cursor A advances at real time while set
  RoiImage frame;                       // the frame shown, as the texture service takes it
};

struct AppState {
  std::string db_path;
  std::map<std::string, Layout> layouts;  // the library (assets/layouts plus saved ones)
  std::string layout_dir;                 // where save_layout writes by default

  // trial browser
  std::vector<TrialRow> trials;
  TrialFilter filter;
  SortKey sort = SortKey::id;
  bool sort_ascending = false;  // newest first

  // the opened trial
  std::optional<std::int64_t> selected_trial;
  std::shared_ptr<TrialSource> source;
  bool fit_pending = false;  // fit the view once the trial has loaded

  Layout layout;  // the current layout, with the user's changes
  bool layout_from_kind = true;  // the layout follows the trial kind until the user picks one

  plot::Range view{0, 1};               // linked x range, trial time s
  std::optional<double> cursor_t;       // cursor A, trial time s (readouts hold the last sample)
  std::optional<double> cursor2_t;      // cursor B
  std::map<std::string, PanelView> panels;

  std::optional<Overlay> overlay;  // the browser's trials aligned on an event (overlay_actions.hpp)
  std::optional<StudyView> study;  // the paper's figures from the store (study_actions.hpp)
  LabelState labelling;            // outcome prompt, annotations, agreement (label_actions.hpp)

  std::optional<TrialVideo> video;  // the video panel's trial video (video_actions.hpp)
  LiveState live;                  // the agents' domain, the launcher, e-stop (live_actions.hpp)

  std::string status;  // the last action's message (errors in red)
  bool status_error = false;
  bool quit = false;

  FrameReport report;  // written by draw_frame
};

}  // namespace s2d::console
