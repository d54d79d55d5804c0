#include "console/app/live_actions.hpp"

#include <fmt/format.h>

#include <chrono>
#include <thread>

#include "console/app/actions.hpp"
#include "console/app/label_actions.hpp"
#include "console/app/live_link.hpp"
#include "console/dds/trial_request.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"
#include "shared/dds/dds.hpp"

namespace s2d::console {
namespace {

LiveLink& link(AppState& s, const char* what) {
  if (!s.live.link) throw ConfigError(fmt::format("{}: needs --domain (the console is not on an agents' domain)", what));
  return *s.live.link;
}

void refused(AppState& s, std::string why) {
  s.live.refusal = why;
  s.status = std::move(why);
  s.status_error = true;
}

void said(AppState& s, std::string what) {
  s.live.last_answer = what;
  s.status = std::move(what);
  s.status_error = false;
}

TrialRequest request_of(const LaunchForm& f) {
  TrialRequest r;
  r.kind = *parse_trial_kind(f.kind);  // check_form checked it
  r.seed = static_cast<std::uint64_t>(f.seed);
  if (!f.cadence.empty()) r.cadence = f.cadence;
  if (f.rate_hz > 0) r.rate_hz = f.rate_hz;
  if (f.margin_deg > 0) r.margin_deg = f.margin_deg;
  if (f.speed_mps > 0) r.speed_mps = f.speed_mps;
  if (!f.maneuver.empty()) r.maneuver = f.maneuver;
  r.settings = f.settings;
  return r;
}

void check_form(const LaunchForm& f) {
  const auto one_of = [](const char* field, const std::string& v, std::initializer_list<const char*> ok) {
    std::string list;
    for (const char* o : ok) {
      if (v == o) return;
      list += (list.empty() ? "" : " | ") + std::string(o);
    }
    throw ConfigError(fmt::format("launcher: {}: '{}' is not one of {}", field, v, list));
  };
  one_of("kind", f.kind, {"stair", "corridor", "line", "e2e"});
  if (!f.cadence.empty()) one_of("cadence", f.cadence, {"settle", "continuous"});
  if (!f.maneuver.empty()) one_of("maneuver", f.maneuver, {"split", "inplace"});
  const auto range = [](const char* field, double v, double lo, double hi) {
    if (v != 0 && !(v >= lo && v <= hi))
      throw ConfigError(fmt::format("launcher: {}: {} is outside [{}, {}] (0 = the agent's default)", field, v, lo, hi));
  };
  range("rate", f.rate_hz, 0.5, 1000);
  range("margin", f.margin_deg, 0.1, 89);
  range("speed", f.speed_mps, 0.01, 3.8);
  if (f.seed < 0) throw ConfigError(fmt::format("launcher: seed: {} must be >= 0", f.seed));
  for (const auto& st : f.settings)
    if (st.find('=') == std::string::npos || st.find('.') > st.find('='))
      throw ConfigError(fmt::format("launcher: set: '{}' is not section.key=value", st));
  if (!f.cell.empty() && f.campaign.empty()) throw ConfigError("launcher: cell: needs a campaign");
}

// Files a finished trial this console launched under the launcher's campaign and cell.
void file_in_campaign(AppState& s, std::int64_t trial_id, const LaunchForm& f) {
  if (f.campaign.empty()) return;
  auto store = db::TrialStore::open(s.db_path, db::TrialStore::Access::read_write);
  if (!store.campaign(f.campaign)) store.create_campaign(f.campaign, "console");
  store.assign_to_campaign(trial_id, f.campaign, f.cell.empty() ? "live" : f.cell);
}

void take_answers(AppState& s, LiveLink& l) {
  const auto events = l.client().events_from(s.live.events_seen);
  s.live.events_seen += events.size();
  const std::string& me = l.client().console_id();
  for (const auto& e : events) {
    const bool ours = e.console_id == me;
    if (ours && s.live.start_seq && e.command_seq == *s.live.start_seq) {
      if (e.kind == "accepted") {
        s.live.launched_uid = e.trial_uid;
        s.live.file_uid = e.trial_uid;
        s.live.start_seq.reset();
        s.live.refusal.clear();
        said(s, fmt::format("trial {} accepted: {}", e.trial_uid, e.detail));
      } else if (e.kind == "rejected") {
        s.live.start_seq.reset();
        refused(s, fmt::format("start rejected by the agent: {}", e.detail));
      }
      continue;
    }
    if (ours && e.kind == "rejected") {
      refused(s, fmt::format("rejected by the agent: {}", e.detail));
      continue;
    }
    if (e.kind == "aborted" || e.kind == "finished") {
      if (s.live.launched_uid && e.trial_uid == *s.live.launched_uid) s.live.launched_uid.reset();
      const std::string m = fmt::format("trial {} {}: {}", e.trial_uid, e.kind, e.detail);
      if (e.kind == "aborted")
        refused(s, m);
      else
        said(s, m);
      continue;
    }
    if (ours && (e.kind == "estop" || e.kind == "cleared" || e.kind == "accepted"))
      said(s, fmt::format("{}: {}", e.kind, e.detail));
    else if (e.kind == "estop")
      said(s, fmt::format("e-stop latched on the agent: {}", e.detail));
  }
}

}  // namespace

void join_domain(AppState& s, int domain, const std::string& iface, const std::string& id) {
  if (s.live.link) throw ConfigError(fmt::format("already on domain {}", s.live.link->domain()));
  s.live.link = std::make_shared<LiveLink>(domain, iface, s.db_path, id.empty() ? default_console_id() : id);
  said(s, fmt::format("on DDS domain {}{}: recording every trial into {}", domain,
                      iface.empty() ? "" : " via " + iface, s.db_path));
}

bool on_domain(const AppState& s) { return s.live.link != nullptr; }

std::string console_id(const AppState& s) { return s.live.link ? s.live.link->client().console_id() : ""; }

std::string lease_holder(const AppState& s) {
  if (!s.live.link) return "";
  const auto st = s.live.link->client().latest_status();
  return st ? st->lease_holder : "";
}

bool watching_only(const AppState& s) {
  const std::string h = lease_holder(s);
  return !h.empty() && h != console_id(s);
}

void set_launch(AppState& s, const LaunchForm& f) {
  check_form(f);
  s.live.launch = f;
}

void start_trial(AppState& s) {
  LiveLink& l = link(s, "start");
  check_form(s.live.launch);
  if (s.live.start_seq) throw ConfigError("start: the agent has not answered the previous start yet");
  if (!l.client().wait_for_agent(std::chrono::milliseconds(0)))
    throw ConfigError(fmt::format("start: no agent on domain {} reads commands", l.domain()));
  const std::string json = start_config_json(request_of(s.live.launch));
  s.live.start_seq = l.client().send("start", json);
  s.live.launched = s.live.launch;
  s.live.follow = true;
  said(s, fmt::format("start sent ({} {} {:g} Hz seed {}), waiting for the agent", s.live.launch.kind,
                      s.live.launch.cadence, s.live.launch.rate_hz, s.live.launch.seed));
}

void estop(AppState& s) {
  LiveLink& l = link(s, "estop");
  l.client().send("estop");
  s.live.clear_confirm = false;
  said(s, "E-STOP sent");
}

void request_clear(AppState& s) {
  link(s, "clear");
  s.live.clear_confirm = true;
  said(s, "clear the e-stop latch? confirm to send");
}

void confirm_clear(AppState& s) {
  LiveLink& l = link(s, "clear");
  l.client().send("clear");
  s.live.clear_confirm = false;
  said(s, "clear sent");
}

void cancel_clear(AppState& s) { s.live.clear_confirm = false; }

void stop_trial(AppState& s) {
  link(s, "stop").client().send("stop");
  said(s, "stop sent");
}

void set_follow(AppState& s, bool follow) { s.live.follow = follow; }

void stall(AppState& s, int ms) {
  if (ms < 0 || ms > 60000) throw ConfigError(fmt::format("stall: ms {} is outside [0, 60000]", ms));
  (void)s;
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

void wait_agent(AppState& s, double timeout_s) {
  LiveLink& l = link(s, "wait-agent");
  const auto ms = std::chrono::milliseconds(static_cast<std::int64_t>(timeout_s * 1000));
  if (!l.client().wait_status(ms) || !l.client().wait_for_agent(ms))
    throw ConfigError(fmt::format("wait-agent: no agent on domain {} within {} s", l.domain(), timeout_s));
  // An agent starts a trial only on a fresh robot state stream: wait for a status sent after this call
  // began (an older one may predate a robot that went away) that shows one.
  const auto until = std::chrono::steady_clock::now() + ms;
  const std::int64_t since_ns = dds::wall_clock_ns();
  while (true) {
    const auto st = l.client().latest_status();
    if (st && st->stamp_ns > since_ns && st->lowstate_age_s >= 0 && st->lowstate_age_s < 0.5) break;
    if (std::chrono::steady_clock::now() > until)
      throw ConfigError(fmt::format("wait-agent: the agent on domain {} has no fresh robot state within {} s", l.domain(),
                                    timeout_s));
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  on_frame(s);
}

void wait_live(AppState& s, double t_s, double timeout_s) {
  link(s, "wait-live");
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    on_frame(s);
    const bool pending = s.live.start_seq.has_value();
    if (!pending && s.source && (!s.source->live() || s.source->data().t_last() >= t_s)) return;
    if (!pending && !s.live.launched_uid && !(s.source && s.source->live()))
      throw ConfigError(fmt::format("wait-live: no live trial is running{}",
                                    s.live.refusal.empty() ? "" : " (" + s.live.refusal + ")"));
    if (std::chrono::steady_clock::now() > until)
      throw ConfigError(fmt::format("wait-live: the live trial did not reach {} s within {} s", t_s, timeout_s));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void wait_trial(AppState& s, double timeout_s) {
  link(s, "wait-trial");
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  // First until our start is answered and a trial is shown, then until it is in the store.
  while (true) {
    on_frame(s);
    const bool running = s.live.start_seq || s.live.launched_uid || (s.source && s.source->live());
    if (!running) return;
    if (std::chrono::steady_clock::now() > until)
      throw ConfigError(fmt::format("wait-trial: the trial did not end within {} s", timeout_s));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void on_live_frame(AppState& s) {
  if (!s.live.link) return;
  LiveLink& l = *s.live.link;
  take_answers(s, l);
  // Show the newest trial the recorder opened, as it runs.
  if (const auto id = l.newest_id(); id && s.live.shown_trial != id) {
    s.live.shown_trial = id;
    auto src = l.newest();
    s.source = src;
    s.selected_trial = *id;
    s.fit_pending = false;
    if (s.layout_from_kind) {
      s.layout = s.layouts.at(layout_for_kind(s, src->data().info.kind));
      s.panels.clear();
    }
    s.cursor2_t.reset();
    s.view = {0, s.live.follow_span_s};
    s.cursor_t = 0.0;
    refresh_trials(s);
  }
  if (s.live.follow && s.source && s.source->live()) {
    const double t1 = s.source->data().t_last();
    const double span = s.live.follow_span_s;
    s.view = {std::max(0.0, t1 - span * 0.95), std::max(span, t1 + span * 0.05)};
    s.cursor_t = t1;
  }
  for (const auto& end : l.take_ended()) {
    if (s.live.launched_uid && end.trial_uid == *s.live.launched_uid) s.live.launched_uid.reset();
    const bool launched_here = s.live.file_uid == end.trial_uid;
    if (launched_here) {  // ours: filed as launched; a watched trial is not
      s.live.file_uid.reset();
      try {
        file_in_campaign(s, end.trial_id, s.live.launched);
      } catch (const std::exception& e) {
        refused(s, fmt::format("trial {}: filing under campaign '{}': {}", end.trial_id, s.live.launched.campaign,
                               e.what()));
      }
    }
    // The link lets go of it: the UI's source (if it still shows it) is then its only owner, and the
    // columns' memory goes when the operator opens another trial.
    l.forget(end.trial_id);
    s.live.finished_trials.push_back(end.trial_id);
    on_live_trial_finished(s, end.trial_id, launched_here);
  }
}

void on_live_trial_finished(AppState& s, std::int64_t trial_id, bool launched_here) {
  refresh_trials(s);
  if (s.video && s.video->trial_id == trial_id) s.video.reset();  // opened while it ran: reopen from the store
  if (s.live.shown_trial == trial_id && s.source) {
    s.fit_pending = true;  // the whole trial, once its indexes are built
  }
  // The operator who launched it watched it: ask them now, while they remember (label_actions.hpp).
  // A trial another console launched is that operator's to label.
  if (!launched_here) return;
  try {
    ask_outcome(s, trial_id);
  } catch (const std::exception& e) {
    refused(s, fmt::format("trial {}: cannot ask for its outcome: {}", trial_id, e.what()));
  }
}

}  // namespace s2d::console
