// The live console's part of the application state: the DDS link (nullptr when the console was not
// given --domain), the trial launcher's fields, what was sent and what the agent answered. Plain
// data, no ImGui; changed only by the actions in live_actions.hpp.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace s2d::console {

class LiveLink;  // live_link.hpp (DDS)

// The trial launcher's fields, as an operator fills them in (0 / "" = the agent's default).
struct LaunchForm {
  std::string kind = "stair";        // e2e | line | corridor | stair
  std::string cadence = "settle";    // settle | continuous ("" = default)
  double rate_hz = 15;               // imposed control-loop rate, Hz (0 = default)
  double margin_deg = 0;             // stair recovery margin, deg (0 = default)
  std::string maneuver;              // split | inplace ("" = default)
  double speed_mps = 0;              // stair climb speed, m/s (0 = default)
  std::int64_t seed = 1;             // simulator seed
  std::vector<std::string> settings; // --set section.key=value overrides, in order
  std::string campaign;              // the finished trial is filed under this campaign ("" = none)
  std::string cell;                  // and this cell key
};

struct LiveState {
  std::shared_ptr<LiveLink> link;  // the domain this console joined (nullptr: recorded trials only)
  LaunchForm launch;
  std::optional<std::uint64_t> start_seq;   // our start command, answer not yet seen
  std::optional<std::uint64_t> launched_uid;  // the trial our start began (accepted), until it ends
  LaunchForm launched;                      // the form it was started with (campaign, cell)
  std::optional<std::uint64_t> file_uid;    // our accepted trial, filed under `launched`'s campaign once stored
  std::optional<std::int64_t> shown_trial;  // store id of the live trial on screen
  bool follow = true;                       // the view follows the live trial's newest sample
  double follow_span_s = 20;                // shown span while following, s
  bool clear_confirm = false;               // Clear pressed once: waiting for the confirm
  std::string refusal;                      // the agent's last refusal, with its reason ("" none)
  std::string last_answer;                  // the agent's last answer to this console
  std::size_t events_seen = 0;              // events of the trial client already handled
  std::vector<std::int64_t> finished_trials;  // live trials closed in the store, in order
  bool estop_key_from_window = false;       // the window's key callback sends the e-stop key
  double stale_after_s = 2.0;               // an agent without status this long is greyed, s
};

}  // namespace s2d::console
