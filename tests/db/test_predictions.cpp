// Pre-registered predictions: refused once a cell has run, append-only and hash-chained, and checked
// against the first trial start of their cells ("registered at T, first trial started at T2 > T").
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "db/interchange/export.hpp"
#include "db/interchange/import.hpp"
#include "db/recording/recorder.hpp"
#include "db/schema/check.hpp"
#include "db/store/trial_store.hpp"
#include "db_test_support.hpp"

namespace s2d::db {
namespace {

using ::testing::HasSubstr;

std::int64_t run_cell(const std::string& db, const std::string& cell) {
  Recorder rec(db, test::stair_spec("abl", cell));
  rec.record(test::make_telemetry(0));
  rec.finish();
  return rec.trial_id();
}

TEST(Predictions, RegisteredBeforeTheirCellsRunAndProvablySo) {
  test::ScratchDir dir;
  const std::string db = dir.file("p.db");
  {
    auto store = TrialStore::open(db, TrialStore::Access::create);
    store.create_campaign("abl", "ablation");
  }
  const auto fit = run_cell(db, "rate_hz=30,cadence=continuous");  // the fitting data come first
  Prediction p1, p2;
  {
    auto store = TrialStore::open(db, TrialStore::Access::read_write);
    p1 = store.register_prediction("abl", {"rate_hz=40,cadence=continuous"}, R"({"overshoot_rate": 0.43})");
    p2 = store.register_prediction("abl", {"rate_hz=15,cadence=continuous"}, "62% overshoot at 15 Hz");
  }
  EXPECT_EQ(p1.seq, 1);
  EXPECT_EQ(p1.prev_hash, std::string(64, '0'));
  EXPECT_EQ(p2.prev_hash, p1.hash);
  const auto v40 = run_cell(db, "rate_hz=40,cadence=continuous");
  run_cell(db, "rate_hz=40,cadence=continuous");

  auto store = TrialStore::open(db, TrialStore::Access::read_only);
  auto checks = store.verify_predictions("abl");
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_TRUE(checks[0].hash_ok);
  EXPECT_TRUE(checks[0].registered_before);
  ASSERT_TRUE(checks[0].first_trial_id.has_value());
  EXPECT_EQ(*checks[0].first_trial_id, v40);
  EXPECT_GT(*checks[0].first_trial_start_utc_ns, checks[0].prediction.registered_utc_ns);
  EXPECT_TRUE(checks[1].registered_before);  // its cell has not run yet
  EXPECT_FALSE(checks[1].first_trial_id.has_value());
  EXPECT_NE(*checks[0].first_trial_id, fit);

  auto summary = nlohmann::json::parse(campaign_summary_json(store, "abl"));
  ASSERT_EQ(summary["predictions"].size(), 2u);
  EXPECT_EQ(summary["predictions"][0]["registered_before_first_trial"], true);
  EXPECT_EQ(summary["predictions"][0]["first_trial_id"], v40);
  EXPECT_EQ(summary["prediction_chain_head"], p2.hash);
  EXPECT_TRUE(check_store(db).ok());
}

TEST(Predictions, RefusedOnceACellHasATrial) {
  test::ScratchDir dir;
  const std::string db = dir.file("p.db");
  TrialStore::open(db, TrialStore::Access::create).create_campaign("abl", "ablation");
  const auto ran = run_cell(db, "rate_hz=40,cadence=continuous");
  auto store = TrialStore::open(db, TrialStore::Access::read_write);
  try {
    store.register_prediction("abl", {"rate_hz=15,cadence=continuous", "rate_hz=40,cadence=continuous"},
                              "late");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr(fmt::format("trial {}", ran)));
    EXPECT_THAT(e.what(), HasSubstr("before its cells run"));
  }
  EXPECT_TRUE(store.predictions("abl").empty());
  EXPECT_THROW(store.register_prediction("nope", {"x"}, "y"), ConfigError);
  EXPECT_THROW(store.register_prediction("abl", {}, "y"), ConfigError);
  EXPECT_THROW(store.register_prediction("abl", {"x"}, ""), ConfigError);
}

TEST(Predictions, TrialsStartingBeforeTheRegistrationCannotJoinThePredictedCell) {
  test::ScratchDir dir;
  const std::string db = dir.file("p.db");
  const std::string log = dir.file("robot.csv");
  test::write_text(
      log, "t_s,imu_pitch_deg,foot_force_fr,foot_force_fl,foot_force_rr,foot_force_rl\n0,1,30,30,30,30\n");
  std::int64_t earlier = 0;
  {
    Recorder rec(db, test::stair_spec());  // recorded before the prediction, outside the campaign
    rec.finish();
    earlier = rec.trial_id();
  }
  auto store = TrialStore::open(db, TrialStore::Access::read_write);
  store.create_campaign("abl", "ablation");
  const auto p = store.register_prediction("abl", {"rate_hz=40,cadence=continuous"}, "43%");
  ImportRequest req;
  req.telemetry_csv = log;
  req.spec = test::stair_spec("abl", "rate_hz=40,cadence=continuous");
  req.spec.origin = TrialOrigin::hardware;
  req.start_utc_ns = p.registered_utc_ns - 1'000'000'000;  // data collected a second before the prediction
  try {
    import_trial_csv(store, req);
    FAIL() << "a trial older than its cell's prediction was imported into that cell";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("prediction 1 for that cell was registered later"));
  }
  EXPECT_THROW(store.assign_to_campaign(earlier, "abl", "rate_hz=40,cadence=continuous"), ConfigError);
  store.assign_to_campaign(earlier, "abl", "rate_hz=30,cadence=continuous");  // an unpredicted cell is fine
  req.start_utc_ns = p.registered_utc_ns + 1;
  const auto later = import_trial_csv(store, req);
  EXPECT_EQ(store.trial(later).cell_key, "rate_hz=40,cadence=continuous");
  EXPECT_TRUE(store.verify_predictions("abl")[0].registered_before);
}

TEST(Predictions, RewritingARowBreaksTheChain) {
  test::ScratchDir dir;
  const std::string db = dir.file("p.db");
  {
    auto store = TrialStore::open(db, TrialStore::Access::create);
    store.create_campaign("abl", "ablation");
    store.register_prediction("abl", {"rate_hz=40,cadence=continuous"}, "43%");
    store.register_prediction("abl", {"rate_hz=15,cadence=continuous"}, "62%");
  }
  EXPECT_THAT(test::raw_sql(db, "UPDATE predictions SET body = '33%' WHERE seq = 1"),
              HasSubstr("append-only"));
  EXPECT_THAT(test::raw_sql(db, "DELETE FROM predictions"), HasSubstr("append-only"));
  // A tamperer who drops the trigger can rewrite the row, but not its hash.
  ASSERT_EQ(test::raw_sql(
                db, "DROP TRIGGER predictions_no_update; UPDATE predictions SET body = '33%' WHERE seq = 1"),
            "");
  auto store = TrialStore::open(db, TrialStore::Access::read_only);
  auto checks = store.verify_predictions("abl");
  EXPECT_FALSE(checks[0].hash_ok);
  EXPECT_FALSE(checks[0].registered_before);
  EXPECT_TRUE(checks[1].hash_ok);  // its own link is intact
  auto report = check_store(db);
  EXPECT_FALSE(report.ok());
  std::string all;
  for (const auto& p : report.problems) all += p + "\n";
  EXPECT_THAT(all, HasSubstr("prediction 1: hash chain does not verify"));
  EXPECT_THAT(all, HasSubstr("trigger predictions_no_update is missing"));
}

TEST(Predictions, ATrialBackdatedBeforeTheRegistrationIsReported) {
  test::ScratchDir dir;
  const std::string db = dir.file("p.db");
  {
    auto store = TrialStore::open(db, TrialStore::Access::create);
    store.create_campaign("abl", "ablation");
    store.register_prediction("abl", {"rate_hz=40,cadence=continuous"}, "43%");
  }
  const auto id = run_cell(db, "rate_hz=40,cadence=continuous");
  EXPECT_THAT(test::raw_sql(db, "UPDATE trials SET start_utc_ns = 0"), HasSubstr("fixed once recorded"));
  ASSERT_EQ(
      test::raw_sql(db,
                    "DROP TRIGGER trials_start_fixed; UPDATE trials SET start_utc_ns = 5, end_utc_ns = 6 "
                    "WHERE id = " +
                        std::to_string(id)),
      "");
  auto checks = TrialStore::open(db, TrialStore::Access::read_only).verify_predictions("abl");
  EXPECT_TRUE(checks[0].hash_ok);
  EXPECT_FALSE(checks[0].registered_before);
  auto report = check_store(db);
  std::string all;
  for (const auto& p : report.problems) all += p + "\n";
  EXPECT_THAT(all, HasSubstr(fmt::format("but trial {} of its cells started at 1970-01-01", id)));
}

}  // namespace
}  // namespace s2d::db
