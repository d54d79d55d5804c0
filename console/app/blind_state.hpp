// Blind coding (Sections 5.4, 7.4): a second coder labels each trial from its video alone. Two parts:
//  - BlindView is everything the blind frame may draw. It holds no condition: no cadence, rate,
//    margin, seed, trial id, kind-specific setting, trace, state lane or other coder's label; only
//    an opaque position in this coder's order, the video frame, the playhead, and the outcome
//    vocabulary of the trial's kind. draw_blind_frame takes this struct and nothing else.
//  - BlindSession holds what the actions need to act (the store, the trial ids in this coder's
//    order, the video source). The frame never sees it.
// Kept free of ImGui and GL, like AppState.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "console/model/video_source.hpp"
#include "console/plot/transform.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::console {

// The video frame on screen (RGBA8, row-major). `index` changes whenever the pixels do, so the
// renderer re-uploads its texture only then.
struct BlindImage {
  std::size_t index = 0;
  int width = 0, height = 0;  // px
  std::vector<std::uint8_t> rgba;
};

struct BlindView {
  std::string coder;            // this coder's name, as given with --coder
  int position = 0;             // 1-based place of the shown trial in this coder's order
  int count = 0;                // trials to code
  int coded = 0;                // of those, how many this coder has labelled
  bool all_coded = false;       // every trial has this coder's label
  std::vector<std::string> outcomes;  // the shown trial kind's outcomes, in the store's order
  std::string my_outcome;       // this coder's latest label on the shown trial ("" = none yet)

  bool has_video = false;       // false: `video_problem` says why (never which trial)
  std::string video_problem;
  double play_s = 0;            // playhead, s since the video's first frame
  double duration_s = 0;        // last frame's time since the first, s
  double frame_period_s = 0;    // one step, s
  bool playing = false;         // real-time playback (advanced by tick_blind)
  BlindImage image;

  std::string status;           // the last action's message (errors in red)
  bool status_error = false;
  bool quit = false;
};

// What the last blind frame drew, for tests: every string it put on screen, and where the video went.
struct BlindFrameReport {
  std::vector<std::string> texts;
  std::optional<plot::Rect> video;  // the image's rectangle, px
  int frame = 0;
};

struct BlindSession {
  BlindView view;  // the only part the frame reads

  std::string db_path;
  std::string campaign;                   // "" = every trial in the store
  std::optional<db::TrialStore> store;    // read-write: labels are saved one by one
  std::vector<std::int64_t> order;        // trial ids in this coder's order
  std::vector<bool> coded;                // per position: this coder has labelled it
  std::size_t current = 0;                // position shown (0-based)
  std::unique_ptr<VideoSource> video;     // the shown trial's
  double held_frame_t_s = 0;              // trial time of the frame in view.image
  bool image_valid = false;
  BlindFrameReport report;                // written by draw_blind_frame's caller
};

}  // namespace s2d::console
