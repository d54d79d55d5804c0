#include "console/app/blind_actions.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "console/app/blind_order.hpp"
#include "console/model/trial_video.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

// Frame times are k * period; a playhead computed from them must not fall a hair short of frame k.
constexpr double kFrameTolerance = 1e-6;

std::string my_label(const db::TrialStore& store, std::int64_t trial, const std::string& coder) {
  std::string out;
  for (const auto& l : store.current_labels(trial))
    if (l.source == kBlindLabelSource && l.coder == coder) out = l.outcome;
  return out;
}

void refresh_image(BlindSession& s) {
  BlindView& v = s.view;
  if (!v.has_video) return;
  const VideoFrame f = s.video->frame_at(s.video->t_begin_s() + v.play_s);
  if (s.image_valid && f.t_s == s.held_frame_t_s) return;
  v.image.width = f.width;
  v.image.height = f.height;
  v.image.rgba = f.rgba;
  ++v.image.index;
  s.held_frame_t_s = f.t_s;
  s.image_valid = true;
}

void update_counts(BlindSession& s) {
  s.view.count = static_cast<int>(s.order.size());
  s.view.coded = static_cast<int>(std::count(s.coded.begin(), s.coded.end(), true));
  s.view.all_coded = s.view.coded == s.view.count;
}

void show(BlindSession& s, std::size_t pos) {
  BlindView& v = s.view;
  s.current = pos;
  const std::int64_t id = s.order[pos];
  v.position = static_cast<int>(pos) + 1;
  v.outcomes = s.store->outcomes(s.store->trial(id).kind);
  v.my_outcome = my_label(*s.store, id, v.coder);
  v.playing = false;
  v.play_s = 0;
  s.video.reset();
  s.image_valid = false;
  v.image.rgba.clear();
  v.image.width = v.image.height = 0;
  v.has_video = false;
  v.video_problem.clear();
  v.duration_s = v.frame_period_s = 0;
  try {
    s.video = open_trial_video(s.db_path, id);
    v.duration_s = std::max(0.0, s.video->t_end_s() - s.video->t_begin_s());
    v.frame_period_s = s.video->frame_period_s();
    v.has_video = true;
    refresh_image(s);
  } catch (const ConfigError&) {
    // The reason names the trial and the file; the coder gets only what to do.
    s.video.reset();
    v.has_video = false;
    v.video_problem = "no video for this trial: choose unscorable, or skip it and tell the experimenter";
  }
  update_counts(s);
}

// The first position at or after `from` (wrapping) this coder has not labelled, if any.
std::optional<std::size_t> next_uncoded(const BlindSession& s, std::size_t from) {
  for (std::size_t i = 0; i < s.order.size(); ++i) {
    const std::size_t p = (from + i) % s.order.size();
    if (!s.coded[p]) return p;
  }
  return std::nullopt;
}

void require_video(const BlindSession& s) {
  if (!s.view.has_video) throw ConfigError(s.view.video_problem);
}

void set_playhead(BlindSession& s, double video_s) {
  s.view.play_s = std::clamp(video_s, 0.0, s.view.duration_s);
  refresh_image(s);
}

}  // namespace

BlindSession open_blind(const std::string& db_path, const std::string& coder, const std::string& campaign) {
  if (coder.empty() || std::isspace(static_cast<unsigned char>(coder.front())) ||
      std::isspace(static_cast<unsigned char>(coder.back())))
    throw ConfigError(fmt::format("--coder: '{}' is not a name (empty, or leading/trailing spaces)", coder));
  for (const char c : coder)
    if (static_cast<unsigned char>(c) < 0x20)
      throw ConfigError(fmt::format("--coder: '{}' contains a control character", coder));
  BlindSession s;
  s.db_path = db_path;
  s.campaign = campaign;
  s.view.coder = coder;
  s.store.emplace(db::TrialStore::open(db_path, db::TrialStore::Access::read_write));
  if (!campaign.empty() && !s.store->campaign(campaign)) {
    std::vector<std::string> names;
    for (const auto& c : s.store->campaigns()) names.push_back(c.name);
    throw ConfigError(fmt::format("--campaign: {} has no campaign '{}' (campaigns: {})", db_path, campaign,
                                  names.empty() ? "none" : fmt::format("{}", fmt::join(names, ", "))));
  }
  std::vector<std::int64_t> ids;
  for (const auto& t : s.store->trials())
    if (t.status != db::TrialStatus::running && (campaign.empty() || t.campaign == campaign)) ids.push_back(t.id);
  if (ids.empty())
    throw ConfigError(campaign.empty() ? fmt::format("{}: no recorded trials to code", db_path)
                                       : fmt::format("{}: campaign '{}' has no recorded trials to code", db_path, campaign));
  s.order = blind_order(std::move(ids), coder);
  for (const auto id : s.order) s.coded.push_back(!my_label(*s.store, id, coder).empty());
  show(s, next_uncoded(s, 0).value_or(0));
  if (s.view.all_coded) s.view.status = fmt::format("every one of the {} trials has your label", s.view.count);
  return s;
}

void play_blind(BlindSession& s) {
  require_video(s);
  if (s.view.play_s >= s.view.duration_s) set_playhead(s, 0);  // at the end, play starts over
  s.view.playing = true;
}

void pause_blind(BlindSession& s) { s.view.playing = false; }

void toggle_play_blind(BlindSession& s) {
  if (s.view.playing)
    pause_blind(s);
  else
    play_blind(s);
}

void step_blind(BlindSession& s, int frames) {
  require_video(s);
  s.view.playing = false;
  const double period = s.view.frame_period_s;
  const double k = std::floor(s.view.play_s / period + kFrameTolerance) + frames;
  set_playhead(s, k * period);
}

void seek_blind(BlindSession& s, double video_s) {
  require_video(s);
  if (!std::isfinite(video_s)) throw ConfigError(fmt::format("seek: {} is not a time", video_s));
  set_playhead(s, video_s);
}

void tick_blind(BlindSession& s, double dt_s) {
  if (!s.view.playing || !s.view.has_video) return;
  const double t = s.view.play_s + dt_s;
  if (t >= s.view.duration_s) s.view.playing = false;  // hold the last frame
  set_playhead(s, t);
}

void code_blind(BlindSession& s, const std::string& outcome_ref) {
  const std::string outcome = outcome_ref;  // may refer into view.outcomes, which the next trial replaces
  const auto& allowed = s.view.outcomes;
  if (std::find(allowed.begin(), allowed.end(), outcome) == allowed.end())
    throw ConfigError(fmt::format("outcome '{}' is not one of: {}", outcome, fmt::join(allowed, ", ")));
  const auto l = s.store->add_label(s.order[s.current], kBlindLabelSource, s.view.coder, outcome, "");
  s.coded[s.current] = true;
  const int coded_position = s.view.position;
  const auto next = next_uncoded(s, s.current + 1);
  if (next) {
    show(s, *next);
  } else {
    s.view.my_outcome = outcome;
    update_counts(s);
  }
  s.view.status = fmt::format("trial {} of {}: {}{}", coded_position, s.view.count, outcome,
                              l.revision > 1 ? fmt::format(" (changed: revision {})", l.revision) : "");
  if (!next) s.view.status += fmt::format("; all {} trials coded", s.view.count);
  s.view.status_error = false;
}

void next_blind(BlindSession& s) {
  const auto next = next_uncoded(s, s.current + 1);
  if (!next || *next == s.current) {
    s.view.status = s.view.all_coded ? "every trial has your label" : "this is the only trial left without your label";
    s.view.status_error = false;
    return;
  }
  show(s, *next);
  s.view.status.clear();
}

void previous_blind(BlindSession& s) {
  if (s.current == 0) throw ConfigError("this is the first trial in your order");
  show(s, s.current - 1);
  s.view.status.clear();
}

void quit_blind(BlindSession& s) { s.view.quit = true; }

}  // namespace s2d::console
