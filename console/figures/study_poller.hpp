// The study view's source: a thread that watches a trial store and recomputes the figures when the
// store's trials change. The UI thread never waits on it: latest() hands over the last published
// set (a pointer copy under a mutex held only for that copy).
//
// The poll is cheap: once a period it reads the store's trial list (ids and statuses, no samples)
// and recomputes only when the fingerprint (trial count, finished count, the largest id) differs
// from the last one, or the campaign asked for changed. Figure 5 does not depend on the trials and
// is computed once.
#pragma once
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "console/figures/figure_data.hpp"

namespace s2d::figures {

struct StudySnapshot {
  std::shared_ptr<const FigureSet> figures;  // none until the first computation ends
  std::vector<std::string> campaigns;        // every campaign in the store
  std::int64_t trials_in_store = 0;
  std::int64_t finished = 0;
  std::int64_t generation = 0;  // +1 per published set
  std::string error;            // the last computation's failure, if any
};

class StudyPoller {
 public:
  StudyPoller(std::string db_path, std::optional<std::string> campaign, double period_s = 1.0);
  ~StudyPoller();
  StudyPoller(const StudyPoller&) = delete;
  StudyPoller& operator=(const StudyPoller&) = delete;

  StudySnapshot latest() const;
  // The next computation uses this campaign (none: every campaign); takes effect at once.
  void set_campaign(std::optional<std::string> campaign);
  // Blocks until a set for the current campaign is published or `timeout_s` passes (scripts, tests).
  bool wait_published(double timeout_s) const;

 private:
  void run();

  const std::string db_path_;
  const double period_s_;
  mutable std::mutex m_;
  mutable std::condition_variable cv_;
  std::optional<std::string> campaign_;
  bool campaign_changed_ = true;
  bool stop_ = false;
  StudySnapshot snap_;
  std::optional<Fig5> fig5_;
  std::thread thread_;
};

}  // namespace s2d::figures
