// The trial store: one SQLite file with campaigns, trials and everything recorded about them
// (telemetry, ground truth, events, ROI frames), their labels, annotations and pre-registered
// predictions. This is the editing and reading side; recording goes through db/recording/recorder.hpp, on its
// own thread and connection. SQLite stays behind the pimpl: this header does not include sqlite3.h.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "db/store/column_chunks.hpp"
#include "db/store/records.hpp"
#include "db/store/sample_range.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::db {

class TrialStore {
 public:
  enum class Access {
    read_only,   // never changes the file; an older schema is refused with the command that upgrades it
    read_write,  // the file must exist; migrates older schemas and marks 'running' trials whose
                 // recording process is gone as 'interrupted'
    create,      // as read_write, creating an empty store if the file does not exist
  };
  // Throws ConfigError if the file cannot be used (missing for read_only, not an s2d store, newer schema).
  static TrialStore open(const std::string& path, Access access);
  ~TrialStore();
  TrialStore(TrialStore&&) noexcept;
  TrialStore& operator=(TrialStore&&) noexcept;

  const std::string& path() const;
  int schema_version() const;
  // Trials this open found 'running' with their writer gone and marked 'interrupted'.
  const std::vector<std::int64_t>& marked_interrupted() const;

  // Trials. trial() throws ConfigError naming the file and id if there is no such trial.
  std::vector<TrialInfo> trials() const;
  TrialInfo trial(std::int64_t id) const;
  std::vector<std::string> trial_kinds() const;

  // Per-iteration streams in time order, read through the (trial, t) keys. Telemetry columns the trial
  // did not carry (TrialInfo::telemetry_columns) read as NaN (real fields) or 0 (integer fields).
  std::vector<TelemetrySample> telemetry(std::int64_t trial_id, TimeRange range = {}) const;
  std::vector<TruthSample> truth(std::int64_t trial_id, TimeRange range = {}) const;
  // The stream's typed column chunks overlapping `range`, in row order, straight from the file (no
  // per-row decoding). Returns false, calling nothing, if the trial has none yet (it is still
  // being recorded): read telemetry()/truth() then. Chunks hold exactly the stream's rows.
  bool read_chunks(std::int64_t trial_id, SampleStream stream, const std::function<void(const ColumnChunk&)>& fn,
                   TimeRange range = {}) const;
  std::vector<TrialEvent> events(std::int64_t trial_id, TimeRange range = {}) const;
  std::vector<RoiFrame> frames(std::int64_t trial_id, TimeRange range = {}, bool with_data = true) const;

  // Labels: several sources side by side; a second label from the same source and coder is a new
  // revision and the old one stays. The outcome must be one of the trial kind's outcomes.
  std::vector<std::string> outcomes(const std::string& kind) const;
  Label add_label(std::int64_t trial_id, const std::string& source, const std::string& coder,
                  const std::string& outcome, const std::string& note);
  std::vector<Label> labels(std::int64_t trial_id) const;          // every revision, oldest first
  std::vector<Label> current_labels(std::int64_t trial_id) const;  // latest revision per source and coder

  // Video files attached to a trial: append-only, attaching again is a new revision and the old one
  // stays. The store checks the values (absolute resolved path, finite offset, frames > 0, fps > 0);
  // whether the file opens is the caller's check (the store does not link a video library).
  VideoAttachment attach_video(const VideoAttachment& video);
  std::vector<VideoAttachment> videos(std::int64_t trial_id) const;            // every revision, oldest first
  std::optional<VideoAttachment> current_video(std::int64_t trial_id) const;  // the latest revision

  // Annotations: intervals (or points, t_end_s == t_begin_s) with a kind and text, in revisions like
  // labels. add_annotation writes revision 1; revise_annotation and remove_annotation add a revision
  // of annotation `id` (Annotation::id); nothing is overwritten. ConfigError for an unknown or
  // removed annotation, a bad interval or kind.
  Annotation add_annotation(std::int64_t trial_id, double t_begin_s, double t_end_s, const std::string& kind,
                            const std::string& text, const std::string& author);
  Annotation revise_annotation(std::int64_t id, double t_begin_s, double t_end_s, const std::string& kind,
                               const std::string& text, const std::string& author);
  Annotation remove_annotation(std::int64_t id, const std::string& author);
  // The latest revision of each annotation of the trial that is not removed, in time order.
  std::vector<Annotation> current_annotations(std::int64_t trial_id) const;
  // Every revision of every annotation of the trial, oldest first.
  std::vector<Annotation> annotation_history(std::int64_t trial_id) const;
  // What the trial is annotated with now (current_annotations): what exports write.
  std::vector<Annotation> annotations(std::int64_t trial_id) const { return current_annotations(trial_id); }

  // Campaigns and the cell each trial belongs to.
  Campaign create_campaign(const std::string& name, const std::string& preset,
                           const std::string& config_json = "{}");
  std::optional<Campaign> campaign(const std::string& name) const;
  std::vector<Campaign> campaigns() const;
  void assign_to_campaign(std::int64_t trial_id, const std::string& campaign, const std::string& cell_key);
  std::vector<CampaignMember> campaign_members(const std::string& campaign) const;

  // Pre-registered predictions: append-only, hash-chained, refused once any of their cells has a trial.
  Prediction register_prediction(const std::string& campaign, const std::vector<std::string>& cells,
                                 const std::string& body);
  std::vector<Prediction> predictions(const std::string& campaign) const;
  std::vector<PredictionCheck> verify_predictions(const std::string& campaign) const;

  // EXPLAIN QUERY PLAN of each per-trial read, one string per statement.
  std::vector<std::string> read_query_plans() const;

  struct Impl;
  Impl& impl() const { return *impl_; }

 private:
  explicit TrialStore(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace s2d::db
