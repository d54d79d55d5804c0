// The study view's actions: plain functions on the state, like actions.hpp. The script line is
// `study [campaign=NAME|all] [figure=fig1|fig5|fig7|fig8|fig9|fig10]`; it waits for the figures.
#pragma once
#include <optional>
#include <string>

#include "console/app/app_state.hpp"

namespace s2d::console {

// Starts the study view on the store (its poller, once a second) if it is not running, for
// `campaign` (none: every campaign). ConfigError for a campaign the store does not have.
void open_study(AppState& s, const std::optional<std::string>& campaign = std::nullopt);
// Shows another campaign's figures (none: every campaign); ConfigError for an unknown name.
void set_study_campaign(AppState& s, const std::optional<std::string>& campaign);
// Shows figure `name`; ConfigError naming the figures for an unknown one.
void set_study_figure(AppState& s, const std::string& name);
// Takes the poller's latest set into the state when it is newer (each frame; never waits).
void adopt_study(AppState& s);
// Waits (scripts, screenshots) until the figures for the current campaign are in; ConfigError after
// `timeout_s`.
void wait_study(AppState& s, double timeout_s = 60.0);

}  // namespace s2d::console
