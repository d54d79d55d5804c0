#include "console/app/live_link.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "shared/core/error.hpp"
#include "shared/dds/dds.hpp"

namespace s2d::console {
namespace {

// A 10-minute 500 Hz trial is 300k rows; the columns are allocated untouched, so the room costs
// address space until rows are written.
constexpr std::size_t kLiveCapacityRows = std::size_t{1} << 20;  // > 600 s (the agent's longest) at 1 kHz

// Points CYCLONEDDS_URI at a configuration selecting `iface` (before the participant is made).
void select_interface(const std::string& iface) {
  const auto path = std::filesystem::temp_directory_path() / fmt::format("s2d-console-cyclone-{}.xml", getpid());
  std::ofstream out(path);
  out << "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain Id=\"any\"><General><Interfaces>"
      << "<NetworkInterface name=\"" << iface << "\" priority=\"default\" multicast=\"default\"/>"
      << "</Interfaces></General></Domain></CycloneDDS>\n";
  if (!out) throw ConfigError(fmt::format("--iface {}: cannot write {}", iface, path.string()));
  setenv("CYCLONEDDS_URI", ("file://" + path.string()).c_str(), 1);
}

}  // namespace

void validate_iface(const std::string& iface) {
  if (!std::regex_match(iface, std::regex("[A-Za-z0-9_.:-]{1,15}")))
    throw ConfigError(fmt::format("--iface '{}': not a network interface name", iface));
  if (!std::filesystem::exists("/sys/class/net/" + iface))
    throw ConfigError(fmt::format("--iface {}: no such network interface on this machine (see `ip link`)", iface));
}

std::string default_console_id() {
  char host[64] = "host";
  gethostname(host, sizeof host - 1);
  return fmt::format("s2d-console-{}-{}", host, getpid()).substr(0, 63);
}

LiveLink::LiveLink(int domain, const std::string& iface, const std::string& db_path, const std::string& console_id)
    : domain_(domain), iface_(iface), db_path_(db_path) {
  if (domain < 0 || domain > 232) throw ConfigError(fmt::format("--domain {}: use 0..232 (0 on a real Go2)", domain));
  if (!iface.empty()) {
    validate_iface(iface);
    select_interface(iface);
  }
  pp_ = std::make_unique<dds::Participant>(domain);
  client_ = std::make_unique<TrialClient>(*pp_, console_id);
  DdsRecorderOptions o;
  o.db_path = db_path;
  o.tap = this;
  recorder_ = std::make_unique<DdsRecorder>(*pp_, std::move(o));
}

LiveLink::~LiveLink() {
  if (recorder_) recorder_->stop();
  recorder_.reset();
  client_.reset();
}

DdsRecorderStats LiveLink::recorder_stats() const { return recorder_->stats(); }
std::vector<TrialRecording> LiveLink::recordings() const { return recorder_->trials(); }

std::shared_ptr<LiveSource> LiveLink::by_uid(std::uint64_t uid) const {
  std::lock_guard lock(m_);
  const auto it = sources_.find(uid);
  return it == sources_.end() ? nullptr : it->second;
}

std::shared_ptr<LiveSource> LiveLink::newest() const {
  std::lock_guard lock(m_);
  const auto it = sources_.find(newest_uid_);
  return it == sources_.end() ? nullptr : it->second;
}

std::optional<std::int64_t> LiveLink::newest_id() const {
  const auto s = newest();
  if (!s) return std::nullopt;
  return s->data().info.id;
}

std::shared_ptr<LiveSource> LiveLink::source_of(std::int64_t trial_id) const {
  std::lock_guard lock(m_);
  const auto it = uid_of_.find(trial_id);
  if (it == uid_of_.end()) return nullptr;
  const auto s = sources_.find(it->second);
  return s == sources_.end() ? nullptr : s->second;
}

std::vector<LiveTrialEnd> LiveLink::take_ended() {
  std::lock_guard lock(m_);
  return std::exchange(ended_, {});
}

void LiveLink::forget(std::int64_t trial_id) {
  std::lock_guard lock(m_);
  const auto it = uid_of_.find(trial_id);
  if (it == uid_of_.end()) return;
  if (it->second != newest_uid_) sources_.erase(it->second);
  else sources_.at(it->second).reset();  // newest() is then nullptr until the next trial opens
  uid_of_.erase(it);
}

void LiveLink::trial_opened(std::uint64_t uid, std::int64_t trial_id, const std::string& kind,
                            const std::string& config_json) {
  db::TrialInfo info;
  info.id = trial_id;
  info.kind = kind;
  info.config_json = config_json;
  info.status = db::TrialStatus::running;
  auto src = std::make_shared<LiveSource>(std::move(info), kLiveCapacityRows);
  std::lock_guard lock(m_);
  sources_[uid] = std::move(src);
  uid_of_[trial_id] = uid;
  newest_uid_ = uid;
}

void LiveLink::telemetry(std::uint64_t uid, const TelemetrySample& s, std::int64_t stamp_ns) {
  if (auto src = by_uid(uid)) src->add_telemetry(s, stamp_ns);
}
void LiveLink::truth(std::uint64_t uid, const TruthSample& s) {
  if (auto src = by_uid(uid)) src->add_truth(s);
}
void LiveLink::frame(std::uint64_t uid, const db::RoiFrame& f) {
  if (auto src = by_uid(uid)) src->add_frame(f);
}
void LiveLink::event(std::uint64_t uid, const TrialEvent& e) {
  if (auto src = by_uid(uid)) src->add_event(e);
}

void LiveLink::trial_closed(const TrialRecording& r) {
  if (auto src = by_uid(r.trial_uid)) src->finish(r.status, r.note);
  std::lock_guard lock(m_);
  ended_.push_back({r.trial_id, r.trial_uid, r.status, r.note});
}

}  // namespace s2d::console
