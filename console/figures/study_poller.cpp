#include "console/figures/study_poller.hpp"

#include <chrono>
#include <tuple>

#include "db/store/trial_store.hpp"

namespace s2d::figures {

StudyPoller::StudyPoller(std::string db_path, std::optional<std::string> campaign, double period_s)
    : db_path_(std::move(db_path)), period_s_(period_s), campaign_(std::move(campaign)) {
  thread_ = std::thread([this] { run(); });
}

StudyPoller::~StudyPoller() {
  {
    std::lock_guard<std::mutex> l(m_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

StudySnapshot StudyPoller::latest() const {
  std::lock_guard<std::mutex> l(m_);
  return snap_;
}

void StudyPoller::set_campaign(std::optional<std::string> campaign) {
  {
    std::lock_guard<std::mutex> l(m_);
    if (campaign == campaign_) return;
    campaign_ = std::move(campaign);
    campaign_changed_ = true;
  }
  cv_.notify_all();
}

bool StudyPoller::wait_published(double timeout_s) const {
  std::unique_lock<std::mutex> l(m_);
  return cv_.wait_for(l, std::chrono::duration<double>(timeout_s), [&] {
    return stop_ || (!campaign_changed_ && (snap_.figures || !snap_.error.empty()));
  });
}

void StudyPoller::run() {
  std::tuple<std::int64_t, std::int64_t, std::int64_t> seen{-1, -1, -1};
  std::unique_lock<std::mutex> l(m_);
  while (!stop_) {
    const std::optional<std::string> campaign = campaign_;
    const bool changed = campaign_changed_;
    l.unlock();
    // the store is opened per poll: a read-only connection sees what recorders committed since
    StudySnapshot next;
    std::shared_ptr<FigureSet> set;
    std::string error;
    bool publish = false;
    try {
      const db::TrialStore store = db::TrialStore::open(db_path_, db::TrialStore::Access::read_only);
      std::int64_t n = 0, finished = 0, max_id = 0;
      for (const auto& t : store.trials()) {
        ++n;
        finished += t.status == db::TrialStatus::finished;
        max_id = std::max(max_id, t.id);
      }
      for (const auto& c : store.campaigns()) next.campaigns.push_back(c.name);
      next.trials_in_store = n;
      next.finished = finished;
      const auto fingerprint = std::make_tuple(n, finished, max_id);
      if (changed || fingerprint != seen) {
        FigureOptions o;
        o.campaign = campaign;
        set = std::make_shared<FigureSet>(compute_figures(store, o, !fig5_));
        if (!fig5_ && set->fig5) fig5_ = set->fig5;
        if (fig5_) {
          set->fig5 = fig5_;
          set->skipped.erase("fig5");
        }
        seen = fingerprint;
        publish = true;
      }
    } catch (const std::exception& e) {
      error = e.what();
      publish = true;
    }
    l.lock();
    if (publish && campaign == campaign_) {
      if (set) snap_.figures = std::move(set);
      snap_.error = error;
      ++snap_.generation;
    }
    snap_.campaigns = next.campaigns.empty() ? snap_.campaigns : next.campaigns;
    if (error.empty()) snap_.trials_in_store = next.trials_in_store, snap_.finished = next.finished;
    if (campaign == campaign_ && changed) campaign_changed_ = false;
    cv_.notify_all();
    cv_.wait_for(l, std::chrono::duration<double>(period_s_), [&] { return stop_ || campaign_changed_; });
  }
}

}  // namespace s2d::figures
