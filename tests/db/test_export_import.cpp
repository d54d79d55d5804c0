// Export and import: per-trial CSV that round-trips byte for byte, robot logs with missing optional
// columns, malformed input refused with file, line and column, export to an unwritable place failing
// cleanly with the store untouched, the campaign summary, and the online backup.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

#include "db/interchange/export.hpp"
#include "db/interchange/import.hpp"
#include "db/recording/recorder.hpp"
#include "db/schema/check.hpp"
#include "db/store/store_error.hpp"
#include "db/store/trial_store.hpp"
#include "db_test_support.hpp"

namespace s2d::db {
namespace {

using ::testing::HasSubstr;

const char* kCsvFiles[] = {"telemetry.csv", "truth.csv",       "events.csv",
                           "labels.csv",    "annotations.csv", "frames.csv"};

// A simulated trial with awkward values: NaN, float extremes, text needing quotes, frames.
std::int64_t record_awkward_trial(const std::string& db) {
  Recorder rec(db, test::stair_spec());
  for (int i = 0; i < 400; ++i) {
    TelemetrySample s = test::make_telemetry(i);
    if (i == 3) s.range_front_m = std::numeric_limits<float>::quiet_NaN();  // sensor gave nothing
    if (i == 4) s.imu_yaw_deg = std::numeric_limits<float>::max();
    if (i == 5) s.gyro_z_rps = std::numeric_limits<float>::min();
    if (i == 6) s.gyro_z_rps = std::numeric_limits<float>::denorm_min();
    if (i == 7) s.range_left_m = std::numeric_limits<float>::infinity();
    rec.record(s);
    rec.record(test::make_truth(i));
  }
  rec.record(TrialEvent{0.1, EventKind::transition, "LINE_FOLLOW -> STAIR_TRAVERSAL: pitch -8.5 deg < -8 deg"});
  rec.record(TrialEvent{0.1, EventKind::sub_transition, "climb, \"burst\" 1.0 s\nthen settle"});
  rec.record(TrialEvent{0.5, EventKind::arrival, ""});
  RoiFrame f{0.2, 4, 2, "jpeg", {0xFF, 0xD8, 0xFF, 0xE0, 0, 1, 2, 3}};
  rec.record(f);
  rec.finish();
  auto store = TrialStore::open(db, TrialStore::Access::read_write);
  store.add_label(rec.trial_id(), "operator", "", "safe", "fine, \"clean\" stop");
  store.add_label(rec.trial_id(), "operator", "", "overshoot", "on video: tipped");
  store.add_label(rec.trial_id(), "blind_coder", "alice", "overshoot", "");
  store.add_annotation(rec.trial_id(), 0.3, 0.35, "intervention", "leash, caught\nrear", "op");
  return rec.trial_id();
}

ImportRequest request_from_export(const std::string& dir) {
  ImportRequest r;
  r.telemetry_csv = dir + "/telemetry.csv";
  r.truth_csv = dir + "/truth.csv";
  r.events_csv = dir + "/events.csv";
  r.labels_csv = dir + "/labels.csv";
  r.annotations_csv = dir + "/annotations.csv";
  r.frames_csv = dir + "/frames.csv";
  r.spec = test::stair_spec();
  return r;
}

TEST(ExportImport, RoundTripIsByteIdenticalAndValuesEqual) {
  test::ScratchDir dir;
  const std::string db = dir.file("e.db");
  const auto original = record_awkward_trial(db);
  {
    auto ro = TrialStore::open(db, TrialStore::Access::read_only);
    export_trial_csv(ro, original, dir.file("a"));
  }
  auto store = TrialStore::open(db, TrialStore::Access::read_write);
  const auto copy = import_trial_csv(store, request_from_export(dir.file("a")));
  export_trial_csv(store, copy, dir.file("b"));
  for (const char* name : kCsvFiles) {
    EXPECT_EQ(test::read_text(dir.file("a/") + name), test::read_text(dir.file("b/") + name)) << name;
  }
  EXPECT_THAT(test::read_text(dir.file("a/telemetry.csv")), HasSubstr(",nan,"));
  auto t1 = store.telemetry(original), t2 = store.telemetry(copy);
  ASSERT_EQ(t1.size(), 400u);
  ASSERT_EQ(t1.size(), t2.size());
  for (std::size_t i = 0; i < t1.size(); ++i) test::expect_same(t1[i], t2[i]);
  EXPECT_TRUE(std::isnan(t2[3].range_front_m));
  EXPECT_EQ(t2[6].gyro_z_rps, std::numeric_limits<float>::denorm_min());
  auto g1 = store.truth(original), g2 = store.truth(copy);
  ASSERT_EQ(g1.size(), g2.size());
  for (std::size_t i = 0; i < g1.size(); ++i) test::expect_same(g1[i], g2[i]);
  auto e1 = store.events(copy);
  ASSERT_EQ(e1.size(), 3u);
  EXPECT_EQ(e1[1].detail, "climb, \"burst\" 1.0 s\nthen settle");
  auto l1 = store.labels(original), l2 = store.labels(copy);
  ASSERT_EQ(l2.size(), 3u);
  for (std::size_t i = 0; i < l1.size(); ++i) {
    EXPECT_EQ(l1[i].outcome, l2[i].outcome);
    EXPECT_EQ(l1[i].revision, l2[i].revision);
    EXPECT_EQ(l1[i].labelled_utc_ns, l2[i].labelled_utc_ns);
    EXPECT_EQ(l1[i].note, l2[i].note);
  }
  EXPECT_EQ(store.annotations(copy)[0].text, "leash, caught\nrear");
  const TrialInfo info = store.trial(copy);
  EXPECT_EQ(info.rows.telemetry, 400);
  EXPECT_TRUE(info.imported_utc_ns.has_value());
  EXPECT_EQ(info.status, TrialStatus::finished);
  EXPECT_EQ(test::read_text(dir.file("a/frames/000000.jpg")).substr(0, 3), "\xFF\xD8\xFF");
  auto meta = nlohmann::json::parse(test::read_text(dir.file("a/trial.json")));
  EXPECT_EQ(meta["kind"], "stair");
  EXPECT_EQ(meta["config"]["rate_hz"], 20);
  EXPECT_TRUE(check_store(db).ok());
}

TEST(ExportImport, RobotLogWithoutOptionalColumns) {
  test::ScratchDir dir;
  const std::string log = dir.file("robot.csv");
  test::write_text(log,
                   "t_s,imu_pitch_deg,foot_force_fr,foot_force_fl,foot_force_rr,foot_force_rl,upper_state\r\n"
                   "0.000,-2.5,31,30.5,29,28.25,5\r\n"
                   "0.066, -9.75 ,31,30.5,29,28.25,STAIR_TRAVERSAL\r\n"
                   "0.133,13.0,0.5,30.5,2,28.25,EXIT\r\n");
  auto store = TrialStore::open(dir.file("r.db"), TrialStore::Access::create);
  ImportRequest req;
  req.telemetry_csv = log;
  req.spec.kind = "stair";
  req.spec.origin = TrialOrigin::hardware;
  req.start_utc_ns = 1'781'000'000'000'000'000;
  const auto id = import_trial_csv(store, req);
  const TrialInfo t = store.trial(id);
  EXPECT_EQ(t.origin, TrialOrigin::hardware);
  EXPECT_EQ(t.start_utc_ns, 1'781'000'000'000'000'000);
  EXPECT_EQ(t.telemetry_columns,
            (std::vector<std::string>{"t_s", "upper_state", "imu_pitch_deg", "foot_force_fr", "foot_force_fl",
                                      "foot_force_rr", "foot_force_rl"}));
  auto rows = store.telemetry(id);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].imu_pitch_deg, -9.75f);
  EXPECT_EQ(rows[1].upper_state, UpperState::STAIR_TRAVERSAL);
  EXPECT_EQ(rows[0].upper_state, UpperState::STAIR_TRAVERSAL);
  EXPECT_EQ(rows[2].foot_force[kFR], 0.5f);
  EXPECT_TRUE(std::isnan(rows[2].imu_roll_deg));  // absent, not zero
  export_trial_csv(store, id, dir.file("out"));
  EXPECT_EQ(test::read_text(dir.file("out/telemetry.csv")),
            "t_s,upper_state,imu_pitch_deg,foot_force_fr,foot_force_fl,foot_force_rr,foot_force_rl\n"
            "0,STAIR_TRAVERSAL,-2.5,31,30.5,29,28.25\n"
            "0.066,STAIR_TRAVERSAL,-9.75,31,30.5,29,28.25\n"
            "0.133,EXIT,13,0.5,30.5,2,28.25\n");
  store.add_label(id, "operator", "", "overshoot", "hardware trial");
}

struct BadLog {
  const char* text;
  const char* message;  // what the error must say
};

TEST(ExportImport, MalformedLogsAreRefusedNamingLineAndColumn) {
  const std::string header = "t_s,imu_pitch_deg,foot_force_fr,foot_force_fl,foot_force_rr,foot_force_rl";
  const BadLog cases[] = {
      {"t_s,imu_pitch_deg,foot_force_fr,foot_force_fl,foot_force_rr,foot_force_rl,pitch\n0,1,1,1,1,1,1\n",
       ":1: unknown column 'pitch'"},
      {"t_s,foot_force_fr,foot_force_fl,foot_force_rr,foot_force_rl\n0,1,1,1,1\n",
       ":1: missing required column 'imu_pitch_deg'"},
      {"HDR\n0,1,1,1,1,1\n0.1,1,1,1,1,1\n0.2,abc,1,1,1,1\n",
       ":4: column imu_pitch_deg: 'abc' is not a float"},
      {"HDR\n0,1,1,1,1,1\n0.1,1,1,,1,1\n", ":3: column foot_force_fl: empty value"},
      {"HDR\n0,1,1,1,1,1\n0,1,1,1,1,1\n", ":3: column t_s: 0 is not after the previous row's 0"},
      {"HDR\n0,1,1,1,1,1\n0.1,1,1,1,1\n", ":3: 5 fields, the header has 6"},
      {"HDR\n0,1e999,1,1,1,1\n", ":2: column imu_pitch_deg: '1e999' is not a float"},
      {"HDR,line_valid\n0,1,1,1,1,1,2\n", ":2: column line_valid: 2 is outside [0, 1]"},
      {"HDR,upper_state\n0,1,1,1,1,1,CLIMBING\n", ":2: column upper_state: 'CLIMBING' is not an upper state"},
      {"HDR\n0,1,1,1,1,1\n\"0.1,1,1,1,1,1\n", ":3: unterminated quoted field"},
      {"HDR\ninf,1,1,1,1,1\n", ":2: column t_s: 'inf' is not a finite time"},
  };
  test::ScratchDir dir;
  const std::string db = dir.file("m.db");
  auto store = TrialStore::open(db, TrialStore::Access::create);
  for (const auto& c : cases) {
    std::string text = c.text;
    if (auto at = text.find("HDR"); at != std::string::npos) text.replace(at, 3, header);
    const std::string log = dir.file("bad.csv");
    test::write_text(log, text);
    ImportRequest req;
    req.telemetry_csv = log;
    req.spec.kind = "stair";
    try {
      import_trial_csv(store, req);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(log + c.message)) << c.text;
    }
  }
  // Bad events or labels beside a good trace: nothing is written at all.
  test::write_text(dir.file("good.csv"), header + "\n0,1,1,1,1,1\n");
  test::write_text(dir.file("events.csv"), "t_s,kind,detail\n0,transition,x\n0.5,teleport,y\n");
  test::write_text(
      dir.file("labels.csv"),
      "source,coder,revision,outcome,labelled_utc,note\noperator,,1,success,2026-06-10T08:00:00Z,\n");
  ImportRequest req;
  req.telemetry_csv = dir.file("good.csv");
  req.spec.kind = "stair";
  req.events_csv = dir.file("events.csv");
  EXPECT_THROW(
      {
        try {
          import_trial_csv(store, req);
        } catch (const ConfigError& e) {
          EXPECT_THAT(e.what(), HasSubstr("events.csv:3: column kind: 'teleport' is not an event kind"));
          throw;
        }
      },
      ConfigError);
  req.events_csv.clear();
  req.labels_csv = dir.file("labels.csv");
  EXPECT_THROW(
      {
        try {
          import_trial_csv(store, req);
        } catch (const ConfigError& e) {
          EXPECT_THAT(e.what(),
                      HasSubstr("labels.csv:2: column outcome: 'success' is not valid for a stair trial"));
          throw;
        }
      },
      ConfigError);
  req.labels_csv.clear();
  req.spec.kind = "stairs";
  EXPECT_THROW(import_trial_csv(store, req), ConfigError);
  EXPECT_TRUE(store.trials().empty());
}

TEST(ExportImport, UnwritablePlaceFailsClearlyAndLeavesTheStoreUntouched) {
  test::ScratchDir dir;
  const std::string db = dir.file("e.db");
  const auto id = record_awkward_trial(db);
  const std::string before = test::file_sha256(db);
  const bool had_wal = std::filesystem::exists(db + "-wal");
  test::write_text(dir.file("plain-file"), "not a directory");
  const std::string target = dir.file("plain-file") + "/export";
  {
    auto ro = TrialStore::open(db, TrialStore::Access::read_only);
    try {
      export_trial_csv(ro, id, target);
      FAIL() << "exported into a file";
    } catch (const StoreError& e) {
      EXPECT_THAT(e.what(), HasSubstr(target));
      EXPECT_THAT(e.what(), HasSubstr("cannot create the export directory"));
    }
    // A directory where a file must go: the write fails, no partial file is left behind.
    std::filesystem::create_directories(dir.file("x/telemetry.csv"));
    EXPECT_THROW(export_trial_csv(ro, id, dir.file("x")), StoreError);
    EXPECT_FALSE(std::filesystem::exists(dir.file("x/telemetry.csv.tmp")));
    EXPECT_THROW(backup_store(db, target), StoreError);
  }
  EXPECT_EQ(test::file_sha256(db), before);
  // A read-only reader may leave an empty -wal beside the file; it must hold nothing.
  if (!had_wal && std::filesystem::exists(db + "-wal")) {
    EXPECT_EQ(std::filesystem::file_size(db + "-wal"), 0u);
  }
  EXPECT_TRUE(check_store(db).ok());
}

TEST(ExportImport, CampaignSummary) {
  test::ScratchDir dir;
  const std::string db = dir.file("c.db");
  TrialStore::open(db, TrialStore::Access::create).create_campaign("abl", "ablation", R"({"n_per_cell": 2})");
  std::vector<std::int64_t> ids;
  for (const char* cell :
       {"rate_hz=20,cadence=continuous", "rate_hz=20,cadence=continuous", "rate_hz=20,cadence=settle"}) {
    Recorder rec(db, test::stair_spec("abl", cell));
    rec.record(test::make_telemetry(0));
    rec.finish();
    ids.push_back(rec.trial_id());
  }
  auto store = TrialStore::open(db, TrialStore::Access::read_write);
  store.add_label(ids[0], "trace_criterion", "v1", "overshoot", "");
  store.add_label(ids[1], "trace_criterion", "v1", "safe", "");
  store.add_label(ids[1], "blind_coder", "alice", "overshoot", "");
  store.add_label(ids[2], "trace_criterion", "v1", "safe", "");
  auto j = nlohmann::json::parse(campaign_summary_json(store, "abl"));
  EXPECT_EQ(j["preset"], "ablation");
  EXPECT_EQ(j["config"]["n_per_cell"], 2);
  ASSERT_EQ(j["trials"].size(), 3u);
  ASSERT_EQ(j["cells"].size(), 2u);
  const auto& cont = j["cells"][0];
  EXPECT_EQ(cont["cell"], "rate_hz=20,cadence=continuous");
  EXPECT_EQ(cont["trials"], 2);
  EXPECT_EQ(cont["status"]["finished"], 2);
  EXPECT_EQ(cont["outcomes"]["trace_criterion:v1"]["overshoot"], 1);
  EXPECT_EQ(cont["outcomes"]["trace_criterion:v1"]["safe"], 1);
  EXPECT_EQ(cont["outcomes"]["blind_coder:alice"]["overshoot"], 1);
  EXPECT_EQ(j["cells"][1]["outcomes"]["trace_criterion:v1"]["safe"], 1);
  EXPECT_EQ(j["trials"][1]["labels"]["blind_coder:alice"]["outcome"], "overshoot");
  EXPECT_THROW(campaign_summary_json(store, "other"), ConfigError);
}

TEST(Backup, ConsistentCopyWhileRecording) {
  test::ScratchDir dir;
  const std::string db = dir.file("live.db");
  RecorderOptions opt;
  opt.batch_rows = 200;
  Recorder rec(db, test::stair_spec(), opt);
  std::atomic<bool> stop{false};
  std::thread producer([&] {
    for (int i = 0; !stop; ++i) {
      rec.record(test::make_telemetry(i));
      if (i % 100 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  while (rec.progress().commits < 5) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  backup_store(db, dir.file("copy1.db"));
  while (rec.progress().commits < 10) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  backup_store(db, dir.file("copy2.db"));
  stop = true;
  producer.join();
  rec.finish();
  for (const char* copy : {"copy1.db", "copy2.db"}) {
    auto report = check_store(dir.file(copy));  // includes: counters equal the rows in the copy
    EXPECT_TRUE(report.ok()) << copy << ": " << (report.problems.empty() ? "" : report.problems[0]);
    auto store = TrialStore::open(dir.file(copy), TrialStore::Access::read_only);
    const auto t = store.trial(rec.trial_id());
    EXPECT_EQ(t.status, TrialStatus::running);  // a snapshot taken mid-trial
    EXPECT_GT(t.rows.telemetry, 0);
    EXPECT_EQ(static_cast<std::int64_t>(store.telemetry(t.id).size()), t.rows.telemetry);
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("copy1.db.tmp")));
  try {
    backup_store(db, dir.file("copy1.db"));
    FAIL() << "overwrote an existing file";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("already exists"));
  }
}

}  // namespace
}  // namespace s2d::db
