#include "console/app/video_actions.hpp"

#include <algorithm>
#include <exception>

#include "console/app/actions.hpp"
#include "console/model/trial_video.hpp"

namespace s2d::console {

void open_video(AppState& s) {
  if (!s.selected_trial) {
    s.video.reset();
    return;
  }
  if (s.video && s.video->trial_id == *s.selected_trial) return;
  TrialVideo v;
  v.trial_id = *s.selected_trial;
  try {
    v.source = open_trial_video(s.db_path, v.trial_id);  // the attached file, else the rendered views
  } catch (const std::exception& e) {
    v.error = e.what();  // shown in the panel; the rest of the console goes on
  }
  s.video = std::move(v);
}

void play_video(AppState& s, bool playing) {
  if (!s.video || !s.video->source) return;
  s.video->playing = playing;
  // Play from the start again once the end was reached.
  if (playing && (!s.cursor_t || *s.cursor_t >= s.video->source->t_end_s()))
    set_cursor(s, s.video->source->t_begin_s());
}

void step_video(AppState& s, int frames) {
  if (!s.video || !s.video->source) return;
  const VideoSource& v = *s.video->source;
  s.video->playing = false;
  const double from = s.cursor_t.value_or(v.t_begin_s());
  set_cursor(s, std::clamp(from + frames * v.frame_period_s(), v.t_begin_s(), v.t_end_s()));
}

void advance_video(AppState& s, double dt_s) {
  if (!s.video || !s.video->source || !s.video->playing) return;
  const VideoSource& v = *s.video->source;
  const double t = std::clamp(s.cursor_t.value_or(v.t_begin_s()) + dt_s, v.t_begin_s(), v.t_end_s());
  set_cursor(s, t);
  if (t >= v.t_end_s()) s.video->playing = false;
}

const RoiImage* video_frame_at_cursor(AppState& s) {
  if (!s.video || !s.video->source) return nullptr;
  VideoSource& v = *s.video->source;
  const VideoFrame f = v.frame_at(s.cursor_t.value_or(v.t_begin_s()));
  RoiImage& img = s.video->frame;
  if (img.rgba.empty() || f.t_s != img.t_s) {
    img.index += 1;  // a new frame: the texture re-uploads it
    img.t_s = f.t_s;
    img.width = f.width;
    img.height = f.height;
    img.rgba = f.rgba;
  }
  return &img;
}

}  // namespace s2d::console
