// What the video panel does, as plain functions on the state (a click, a script and a test call the
// same): open the selected trial's video, play and pause it at real time, step it frame by frame.
// Scrubbing is cursor A itself (set_cursor): the panel shows the frame at the cursor.
#pragma once
#include "console/app/app_state.hpp"

namespace s2d::console {

// Opens the selected trial's video unless it is already open: a simulated trial's side and top views
// rendered from its ground truth. A trial without one keeps the reason in s.video->error.
void open_video(AppState& s);
void play_video(AppState& s, bool playing);
// Moves cursor A by `frames` of the video's frame period (clamped to the video) and pauses.
void step_video(AppState& s, int frames);
// While playing: cursor A advances by dt_s of trial time (real time); at the video's end it stops.
void advance_video(AppState& s, double dt_s);
// The frame at cursor A (the video's first before a cursor is set), kept in s.video->frame; nullptr
// when no video is open.
const RoiImage* video_frame_at_cursor(AppState& s);

}  // namespace s2d::console
