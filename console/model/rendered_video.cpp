#include "console/model/rendered_video.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "agent/sim/robot_model.hpp"
#include "console/model/trial_context.hpp"
#include "console/model/truth_render.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

// The robot file the trial ran with (its configuration's robot_file), else the shipped one.
RobotShape robot_shape(const db::TrialInfo& info) {
  std::string file = sim::default_robot_file();
  const auto j = nlohmann::json::parse(info.config_json, nullptr, false);
  if (j.is_object() && j.contains("robot_file") && j["robot_file"].is_string() &&
      !j["robot_file"].get<std::string>().empty())
    file = j["robot_file"].get<std::string>();
  const sim::RobotModel rm = sim::load_robot_model(file);
  RobotShape r;
  // The footprint the simulator checks wall contact with, so a touching wall reads as one.
  r.body_length_m = rm.body.footprint_length_m;
  r.body_width_m = rm.body.footprint_width_m;
  r.foot_span_x_m = rm.body.foot_span_x_m;
  r.foot_row_y_m = rm.body.foot_row_y_m;
  r.foot_radius_m = rm.body.foot_radius_m;
  return r;
}

// The usual spacing of the truth samples (the median, so a dropped row does not change it).
double sample_period_s(const std::vector<TruthSample>& t) {
  if (t.size() < 2) return 1.0 / 30.0;
  std::vector<double> dt;
  dt.reserve(t.size() - 1);
  for (std::size_t i = 1; i < t.size(); ++i) dt.push_back(t[i].t_s - t[i - 1].t_s);
  std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
  const double p = dt[dt.size() / 2];
  return p > 0 ? p : 1.0 / 30.0;
}

class RenderedVideo final : public VideoSource {
 public:
  RenderedVideo(RenderScene scene, std::vector<TruthSample> truth)
      : scene_(std::move(scene)),
        layout_(render_layout(scene_.course)),
        background_(render_background(scene_, layout_)),
        truth_(std::move(truth)),
        period_s_(sample_period_s(truth_)) {}

  double t_begin_s() const override { return truth_.front().t_s; }
  double t_end_s() const override { return truth_.back().t_s; }
  double frame_period_s() const override { return period_s_; }

  VideoFrame frame_at(double t_s) override {
    // The last sample at or before t, clamped to the recording.
    const auto it = std::upper_bound(truth_.begin(), truth_.end(), t_s,
                                     [](double t, const TruthSample& g) { return t < g.t_s; });
    const std::size_t k = it == truth_.begin() ? 0 : static_cast<std::size_t>(it - truth_.begin()) - 1;
    if (k != cached_) {
      render_truth_frame(scene_, layout_, background_, truth_[k], frame_.rgba);
      frame_.t_s = truth_[k].t_s;
      frame_.width = layout_.width_px;
      frame_.height = layout_.height_px;
      cached_ = k;
    }
    return frame_;
  }

  std::string describe() const override {
    return fmt::format("rendered from the ground truth ({} samples{})", truth_.size(),
                       has_foot_positions(truth_.front()) ? "" : ", no foot positions recorded");
  }

 private:
  RenderScene scene_;
  RenderLayout layout_;
  std::vector<std::uint8_t> background_;
  std::vector<TruthSample> truth_;
  double period_s_;
  std::size_t cached_ = static_cast<std::size_t>(-1);
  VideoFrame frame_;
};

}  // namespace

std::unique_ptr<VideoSource> open_rendered_video(const std::string& db_path, std::int64_t trial_id) {
  const auto store = db::TrialStore::open(db_path, db::TrialStore::Access::read_only);
  const db::TrialInfo info = store.trial(trial_id);
  std::vector<TruthSample> truth = store.truth(trial_id);
  if (truth.empty())
    throw ConfigError(fmt::format("{}: trial {} has no ground truth to render (a {} trial); attach a video file "
                                  "instead (s2d db attach-video)",
                                  db_path, trial_id, info.origin == db::TrialOrigin::hardware ? "hardware" : "simulated"));
  TrialContext ctx = trial_context(info);
  if (!ctx.course)
    throw ConfigError(fmt::format("{}: trial {}: its course cannot be loaded to render it ({})", db_path, trial_id,
                                  ctx.notes.empty() ? "no course" : ctx.notes.back()));
  RenderScene scene{std::move(*ctx.course), robot_shape(info)};
  return std::make_unique<RenderedVideo>(std::move(scene), std::move(truth));
}

}  // namespace s2d::console
