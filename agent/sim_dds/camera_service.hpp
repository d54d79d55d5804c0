// The videohub service (api 1001 GetImageSample): renders the simulated front camera at the pose
// the request arrived at and replies with one JPEG in Response_.binary. Rendering runs on its own
// thread so the 500 Hz sim thread is never held up by it.
#pragma once
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "agent/sim/camera/camera_geometry.hpp"
#include "agent/sim/camera/camera_model.hpp"
#include "agent/sim/camera/floor_texture.hpp"
#include "shared/dds/dds.hpp"
#include "shared/go2/go2_api.hpp"
#include "unitree_api.h"

namespace s2d::sim_dds {

// One full camera frame, JPEG-encoded.
std::vector<std::uint8_t> render_jpeg(const CameraModel& model, const FloorTexture& floor,
                                      const BodyPose& pose, std::uint64_t frame_seed, int quality);

class CameraService {
 public:
  CameraService(const CameraModel& model, std::shared_ptr<const FloorTexture> floor,
                dds::Writer<unitree_api_msg_dds__Response_>& responses);
  ~CameraService();
  CameraService(const CameraService&) = delete;
  CameraService& operator=(const CameraService&) = delete;

  // Queues a request (sim thread); the reply goes out from the service thread.
  void submit(const go2::Request& req, const BodyPose& pose, std::uint64_t frame_seed);
  // Queues a ready reply (an error): every videohub response leaves from the one service thread.
  void submit_reply(go2::Response reply);
  std::uint64_t served() const;

 private:
  struct Job {
    go2::Request request;
    BodyPose pose;
    std::uint64_t frame_seed = 0;
    bool render = true;  // false: send `reply` as it is
    go2::Response reply;
  };
  void serve();

  CameraModel model_;
  std::shared_ptr<const FloorTexture> floor_;
  dds::Writer<unitree_api_msg_dds__Response_>& responses_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> jobs_;
  bool stopping_ = false;
  std::uint64_t served_ = 0;
  std::thread worker_;
};

}  // namespace s2d::sim_dds
