#include "agent/sim_dds/camera_service.hpp"

#include <opencv2/imgcodecs.hpp>

#include "agent/sim/camera/render_camera.hpp"

namespace s2d::sim_dds {

std::vector<std::uint8_t> render_jpeg(const CameraModel& model, const FloorTexture& floor,
                                      const BodyPose& pose, std::uint64_t frame_seed, int quality) {
  cv::Mat image;
  render_camera(model, floor, pose, frame_seed, image);
  std::vector<std::uint8_t> jpeg;
  cv::imencode(".jpg", image, jpeg, {cv::IMWRITE_JPEG_QUALITY, quality});
  return jpeg;
}

CameraService::CameraService(const CameraModel& model, std::shared_ptr<const FloorTexture> floor,
                             dds::Writer<unitree_api_msg_dds__Response_>& responses)
    : model_(model), floor_(std::move(floor)), responses_(responses), worker_([this] { serve(); }) {}

CameraService::~CameraService() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  worker_.join();
}

void CameraService::submit(const go2::Request& req, const BodyPose& pose, std::uint64_t frame_seed) {
  {
    std::lock_guard lock(mutex_);
    // A flood of requests must not grow memory without bound: keep the newest few.
    if (jobs_.size() >= 8) jobs_.pop_front();
    jobs_.push_back({req, pose, frame_seed, true, {}});
  }
  wake_.notify_one();
}

void CameraService::submit_reply(go2::Response reply) {
  {
    std::lock_guard lock(mutex_);
    if (jobs_.size() >= 8) jobs_.pop_front();
    jobs_.push_back({{}, {}, 0, false, std::move(reply)});
  }
  wake_.notify_one();
}

std::uint64_t CameraService::served() const {
  std::lock_guard lock(mutex_);
  return served_;
}

void CameraService::serve() {
  while (true) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (stopping_) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    go2::Response resp = std::move(job.reply);
    if (job.render) {
      resp = go2::make_response(job.request, go2::status_code::kOk);
      resp.binary = render_jpeg(model_, *floor_, job.pose, job.frame_seed, 90);
    }
    unitree_api_msg_dds__Response_ wire;
    go2::to_wire(resp, wire);
    responses_.write(wire);
    std::lock_guard lock(mutex_);
    ++served_;
  }
}

}  // namespace s2d::sim_dds
