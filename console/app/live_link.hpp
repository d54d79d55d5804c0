// The console on an agents' DDS domain: one participant, the DdsRecorder that `s2d record` uses
// (every trial seen goes into the console's store), the TrialClient (lease heartbeats on its own
// thread, commands, events, every agent's status) and a LiveSource per trial the recorder opens, fed
// from the recorder's tap with exactly the samples it hands the store. No ImGui here.
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "console/dds/dds_recorder.hpp"
#include "console/dds/trial_client.hpp"
#include "console/model/live_source.hpp"

namespace s2d::dds {
class Participant;
}

namespace s2d::console {

// A trial the recorder has closed in the store (for the frame loop to pick up).
struct LiveTrialEnd {
  std::int64_t trial_id = 0;
  std::uint64_t trial_uid = 0;
  db::TrialStatus status = db::TrialStatus::finished;
  std::string note;
};

class LiveLink final : public RecorderTap {
 public:
  // domain 0..232; iface "" = Cyclone's default (else CYCLONEDDS_URI is pointed at a configuration
  // selecting it; validate_iface first). Throws ConfigError / dds::DdsError.
  LiveLink(int domain, const std::string& iface, const std::string& db_path, const std::string& console_id);
  ~LiveLink() override;

  int domain() const { return domain_; }
  const std::string& iface() const { return iface_; }
  TrialClient& client() { return *client_; }
  const TrialClient& client() const { return *client_; }
  DdsRecorderStats recorder_stats() const;
  std::vector<TrialRecording> recordings() const;

  // The newest trial the recorder opened (nullptr if none yet) and its store id.
  std::shared_ptr<LiveSource> newest() const;
  std::optional<std::int64_t> newest_id() const;
  std::shared_ptr<LiveSource> source_of(std::int64_t trial_id) const;
  std::vector<LiveTrialEnd> take_ended();  // trials closed in the store since the last call
  void forget(std::int64_t trial_id);      // drops the link's hold on a closed trial's source

  // RecorderTap (the recorder's threads)
  void trial_opened(std::uint64_t uid, std::int64_t trial_id, const std::string& kind,
                    const std::string& config_json) override;
  void telemetry(std::uint64_t uid, const TelemetrySample& s, std::int64_t stamp_ns) override;
  void truth(std::uint64_t uid, const TruthSample& s) override;
  void frame(std::uint64_t uid, const db::RoiFrame& f) override;
  void event(std::uint64_t uid, const TrialEvent& e) override;
  void trial_closed(const TrialRecording& r) override;

 private:
  std::shared_ptr<LiveSource> by_uid(std::uint64_t uid) const;

  int domain_;
  std::string iface_;
  std::string db_path_;
  mutable std::mutex m_;
  std::map<std::uint64_t, std::shared_ptr<LiveSource>> sources_;  // by the agent's trial uid
  std::map<std::int64_t, std::uint64_t> uid_of_;                  // store id -> uid
  std::uint64_t newest_uid_ = 0;
  std::vector<LiveTrialEnd> ended_;
  std::unique_ptr<dds::Participant> pp_;
  std::unique_ptr<TrialClient> client_;
  std::unique_ptr<DdsRecorder> recorder_;  // last: stopped first, while the sources still exist
};

// Checks --iface: a plausible name and an interface this machine has; throws ConfigError naming it.
void validate_iface(const std::string& iface);
// This console's id to the agent: s2d-console-HOST-PID (1..63 characters).
std::string default_console_id();

}  // namespace s2d::console
