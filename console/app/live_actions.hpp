// The live console's user actions, plain functions on the application state like actions.hpp: a
// click on Start or E-STOP, the e-stop key, a script's `start`/`estop`/`clear` line and a test all
// call these. Commands go to the agent through the TrialClient (whose own thread keeps the lease's
// heartbeat); the agent's answers arrive as events and are taken by on_live_frame, so no action
// waits on the agent. Refused here (no domain, bad field): ConfigError with the reason. Refused by
// the agent: shown in LiveState::refusal and the status line with the agent's reason.
#pragma once
#include <cstdint>
#include <string>

#include "console/app/app_state.hpp"

namespace s2d::console {

// Joins the agents' DDS domain (0..232) on `iface` ("" = default): starts recording every trial seen
// into the console's store and watching every agent's status. Throws ConfigError (bad domain or iface).
void join_domain(AppState& s, int domain, const std::string& iface, const std::string& console_id = "");
bool on_domain(const AppState& s);
// This console's id to the agent ("" when not on a domain).
std::string console_id(const AppState& s);
// The lease holder named by the newest agent status ("" if none or no status).
std::string lease_holder(const AppState& s);
// True when another console holds the lease: this one watches only (Start and Clear are refused by
// the agent; E-STOP is always sent).
bool watching_only(const AppState& s);

void set_launch(AppState& s, const LaunchForm& f);  // validated: kind, cadence, maneuver, ranges
// Sends `start` with the launcher's fields; the agent's accepted/rejected answer comes as an event.
void start_trial(AppState& s);
void estop(AppState& s);          // latches on the agent whoever holds the lease
void request_clear(AppState& s);  // first step: asks for the confirm
void confirm_clear(AppState& s);  // second step: sends `clear`
void cancel_clear(AppState& s);
void stop_trial(AppState& s);     // the lease holder's stop (robot holds, trial aborted)
void set_follow(AppState& s, bool follow);
// Blocks the UI thread for `ms` (a hung frame, for tests and demos): the heartbeat goes on.
void stall(AppState& s, int ms);
// Blocks until the live trial on screen reaches trial time t_s (or ends); ConfigError after
// timeout_s or when no live trial is shown (scripts: `wait-live t=S`).
void wait_live(AppState& s, double t_s, double timeout_s);
// Blocks until an agent's status shows a fresh robot state and it reads this console's commands (scripts:
// `wait-agent`); ConfigError after timeout_s.
void wait_agent(AppState& s, double timeout_s);
// Blocks until no trial launched or shown by this console is running and the last one is in the
// store (scripts: `wait-trial`); ConfigError after timeout_s.
void wait_trial(AppState& s, double timeout_s);

// Once per frame (from on_frame): takes the agent's answers, shows the newest live trial and follows
// it, and hands every live trial that closed in the store to on_live_trial_finished.
void on_live_frame(AppState& s);
// A live trial this console launched or watched has ended and is in the store: refreshes the browser,
// and, for a trial this console launched, asks the operator for its outcome (ask_outcome).
void on_live_trial_finished(AppState& s, std::int64_t trial_id, bool launched_here);

}  // namespace s2d::console
