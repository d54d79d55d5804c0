// Every blind coder's action as a plain function on the blind session. Keys, clicks, script lines
// and tests call the same functions. A refused action throws ConfigError with a reason that names
// no trial (the message reaches the coder's status line).
#pragma once
#include <string>

#include "console/app/blind_state.hpp"

namespace s2d::console {

// The label source the blind coder's labels are stored under (the store's `label_sources`).
inline constexpr const char* kBlindLabelSource = "blind_coder";

// Opens the store for writing (it must exist), takes every trial that is not being recorded (only
// the campaign's when `campaign` is not empty), orders them for this coder (blind_order.hpp) and
// shows the first one this coder has not labelled, so a restart resumes where the coder stopped.
// Throws ConfigError naming the option or the file.
BlindSession open_blind(const std::string& db_path, const std::string& coder, const std::string& campaign);

void play_blind(BlindSession& s);
void pause_blind(BlindSession& s);
void toggle_play_blind(BlindSession& s);
void step_blind(BlindSession& s, int frames);       // pauses; n frames on (negative: back)
void seek_blind(BlindSession& s, double video_s);   // playhead to this time since the first frame, clamped
void tick_blind(BlindSession& s, double dt_s);      // real time passing: moves a playing playhead
// Records this coder's label for the shown trial (a new revision if it had one) and shows the next
// trial in the order that this coder has not labelled.
void code_blind(BlindSession& s, const std::string& outcome);
void next_blind(BlindSession& s);      // skip: the next trial not yet labelled, leaving this one unlabelled
void previous_blind(BlindSession& s);  // back one place in the order (to look again or change a label)
void quit_blind(BlindSession& s);

}  // namespace s2d::console
