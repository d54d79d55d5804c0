// The MCAP export read back by a peer: Foxglove's @mcap/core (installed into build/node by the
// mcap_node_modules fixture) reads a real recorded trial's file with CRC validation, through both its
// linear and its indexed reader, and read_mcap.mjs prints what it found. This test compares every
// channel's count, first and last log time, and every message's values with the store; the Metadata
// records with the trial, its labels and annotations; and checks that corrupted copies are refused.
// The trials are recorded by the campaign runner (lockstep trial + db::Recorder) into a scratch store.
#include <gtest/gtest.h>
#include <unistd.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "console/campaign/campaign_runner.hpp"
#include "db/interchange/export.hpp"
#include "db/schema/trace_columns.hpp"
#include "db/store/sha256.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::db {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kNodeDir = std::string(S2D_BINARY_DIR) + "/node";

struct CmdRun {
  int exit_code = -1;
  std::string out, err;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CmdRun run(const std::string& cmd, const std::string& scratch) {
  const std::string err_file = scratch + "/stderr.txt";
  std::FILE* p = popen((cmd + " 2>" + err_file).c_str(), "r");
  CmdRun r;
  char buf[65536];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_text(err_file);
  return r;
}

// One store for the whole suite: a campaign of two end-to-end trials (telemetry, truth, events, ROI
// frames, ground-truth labels), plus an operator label in two revisions and two annotations on the first.
class McapPeer : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs each case as its own process, two at a time.
    dir_ = std::string(S2D_BINARY_DIR) + "/tests/mcap/scratch-peer-" + std::to_string(::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    db_ = dir_ + "/store.sqlite";
    campaign::CampaignRunOptions o;
    o.db_path = db_;
    o.preset = "e2e";
    o.name = "mcap-e2e";
    o.jobs = 2;
    o.seed = 3;
    campaign::run_campaign(campaign::preset_cells("e2e", 2), o);
    auto store = TrialStore::open(db_, TrialStore::Access::read_write);
    trial_ = store.trials().front().id;
    store.add_label(trial_, "operator", "ana", "success", "first look");
    store.add_label(trial_, "operator", "ana", "failure", "rear foot \"stayed\" on L2");
    store.add_annotation(trial_, 10.0, 12.5, "wall_contact", "operator caught it", "ana");
    store.add_annotation(trial_, 20.25, 20.25, "note", "point", "ben");
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static CmdRun s2d(const std::string& args) { return run(std::string(S2D_CLI) + " " + args, dir_); }
  // @mcap/core's view of the file; fails the test if the reader rejects it.
  static json peer_read(const std::string& file) {
    const CmdRun r = run("cd " + kNodeDir + " && node read_mcap.mjs " + file, dir_);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? json::parse(r.out) : json();
  }

  static std::string dir_, db_;
  static std::int64_t trial_;
};
std::string McapPeer::dir_, McapPeer::db_;
std::int64_t McapPeer::trial_ = 0;

std::uint64_t log_ns(const TrialInfo& t, double t_s) {
  return static_cast<std::uint64_t>(t.start_utc_ns + std::llround(t_s * 1e9));
}

const json* channel(const json& f, const std::string& topic) {
  for (const auto& c : f["channels"])
    if (c["topic"] == topic) return &c;
  return nullptr;
}

// A float column's value as the message carries it: the JSON number must read back as the same float.
template <class Sample>
void expect_columns(const json& v, const Sample& s, std::span<const TraceColumn<Sample>> columns,
                    const std::set<std::string>& carried) {
  for (const auto& c : columns) {
    if (!carried.count(c.name)) {
      EXPECT_FALSE(v.contains(c.name)) << c.name;
      continue;
    }
    const double want = c.get(s);
    if (c.type == ColumnType::real && !std::isfinite(want)) {
      EXPECT_FALSE(v.contains(c.name)) << c.name;
      continue;
    }
    ASSERT_TRUE(v.contains(c.name)) << c.name;
    if (c.type == ColumnType::real) {
      EXPECT_EQ(static_cast<float>(v[c.name].template get<double>()), static_cast<float>(want)) << c.name;
    } else if (c.type == ColumnType::time_s) {
      EXPECT_EQ(v[c.name].template get<double>(), want) << c.name;
    } else {
      EXPECT_EQ(v[c.name].template get<long long>(), static_cast<long long>(want)) << c.name;
    }
  }
}

std::set<std::string> schema_properties(const json& ch) {
  std::set<std::string> p;
  for (const auto& [k, v] : ch["schema"]["properties"].items()) p.insert(k);
  return p;
}

TEST_F(McapPeer, EveryChannelMatchesTheStoreThroughMcapCore) {
  const std::string file = dir_ + "/trial.mcap";
  const CmdRun e = s2d("db export --db " + db_ + " --format mcap --trial " + std::to_string(trial_) +
                       " --out " + file + " --chunk-size 65536");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const json f = peer_read(file);
  ASSERT_FALSE(f.is_null());
  const auto store = TrialStore::open(db_, TrialStore::Access::read_only);
  const TrialInfo t = store.trial(trial_);
  const auto tel = store.telemetry(trial_);
  const auto tru = store.truth(trial_);
  const auto ev = store.events(trial_);
  const auto fr = store.frames(trial_);
  const auto ann = store.annotations(trial_);
  ASSERT_GT(tel.size(), 100u);
  ASSERT_EQ(tru.size(), tel.size());
  ASSERT_GT(ev.size(), 0u);
  ASSERT_GT(fr.size(), 0u);
  ASSERT_EQ(ann.size(), 2u);

  EXPECT_EQ(f["header"]["profile"], "");
  EXPECT_EQ(f["header"]["library"], "s2d");
  EXPECT_GT(f["chunks"].get<int>(), 10);  // 64 KiB chunks: the indexes span many chunks
  ASSERT_EQ(f["channels"].size(), 5u);
  const std::size_t total = tel.size() + tru.size() + ev.size() + fr.size() + ann.size();
  EXPECT_EQ(f["statistics"]["message_count"], std::to_string(total));
  EXPECT_EQ(f["statistics"]["chunk_count"], f["chunks"]);
  EXPECT_EQ(f["statistics"]["channel_count"], 5);
  EXPECT_EQ(f["statistics"]["schema_count"], 5);

  const std::map<std::string, std::pair<std::string, std::size_t>> expected = {
      {"/telemetry", {"s2d.Telemetry", tel.size()}},
      {"/truth", {"s2d.Truth", tru.size()}},
      {"/events", {"foxglove.Log", ev.size()}},
      {"/roi", {"foxglove.CompressedImage", fr.size()}},
      {"/annotations", {"foxglove.Event", ann.size()}}};
  for (const auto& [topic, want] : expected) {
    SCOPED_TRACE(topic);
    const json* c = channel(f, topic);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ((*c)["schema_name"], want.first);
    EXPECT_EQ((*c)["schema_encoding"], "jsonschema");
    EXPECT_EQ((*c)["message_encoding"], "json");
    EXPECT_EQ((*c)["schema"]["type"], "object");
    EXPECT_EQ((*c)["count"].get<std::size_t>(), want.second);
    EXPECT_EQ((*c)["linear_count"].get<std::size_t>(), want.second);
    EXPECT_EQ(f["statistics"]["channel_message_counts"][std::to_string((*c)["id"].get<int>())],
              std::to_string(want.second));
    EXPECT_TRUE((*c)["publish_equals_log"].get<bool>());
    EXPECT_TRUE((*c)["log_time_sorted"].get<bool>());
    EXPECT_EQ((*c)["metadata"]["s2d.trial_id"], std::to_string(trial_));
  }

  // Telemetry: every column of the trial, every row.
  const json& ct = *channel(f, "/telemetry");
  EXPECT_EQ(ct["first_log_time"], std::to_string(log_ns(t, tel.front().t_s)));
  EXPECT_EQ(ct["last_log_time"], std::to_string(log_ns(t, tel.back().t_s)));
  std::set<std::string> all_tel;
  for (const auto& c : telemetry_columns()) all_tel.insert(c.name);
  std::set<std::string> tel_schema = schema_properties(ct);
  EXPECT_EQ(tel_schema.erase("upper_state_name"), 1u);
  EXPECT_EQ(tel_schema, all_tel);
  const std::set<std::string> carried(t.telemetry_columns.begin(), t.telemetry_columns.end());
  EXPECT_EQ(carried, all_tel);
  for (std::size_t i = 0; i < tel.size(); ++i) {
    const json& m = ct["messages"][i];
    ASSERT_EQ(m["log_time"], std::to_string(log_ns(t, tel[i].t_s))) << i;
    expect_columns(m["value"], tel[i], telemetry_columns(), carried);
    EXPECT_EQ(m["value"]["upper_state_name"], to_string(tel[i].upper_state));
  }

  // Ground truth: every column, every row.
  const json& cg = *channel(f, "/truth");
  EXPECT_EQ(cg["first_log_time"], std::to_string(log_ns(t, tru.front().t_s)));
  EXPECT_EQ(cg["last_log_time"], std::to_string(log_ns(t, tru.back().t_s)));
  std::set<std::string> all_truth;
  for (const auto& c : truth_columns()) all_truth.insert(c.name);
  EXPECT_EQ(schema_properties(cg), all_truth);
  for (std::size_t i = 0; i < tru.size(); ++i) {
    const json& m = cg["messages"][i];
    ASSERT_EQ(m["log_time"], std::to_string(log_ns(t, tru[i].t_s))) << i;
    expect_columns(m["value"], tru[i], truth_columns(), all_truth);
  }

  // Events as foxglove.Log: kind as the name, detail as the message, the time in the timestamp.
  const json& ce = *channel(f, "/events");
  EXPECT_EQ(ce["first_log_time"], std::to_string(log_ns(t, ev.front().t_s)));
  EXPECT_EQ(ce["last_log_time"], std::to_string(log_ns(t, ev.back().t_s)));
  for (std::size_t i = 0; i < ev.size(); ++i) {
    const json& v = ce["messages"][i]["value"];
    const std::uint64_t ns = log_ns(t, ev[i].t_s);
    EXPECT_EQ(v["name"], to_string(ev[i].kind));
    EXPECT_EQ(v["message"], ev[i].detail);
    EXPECT_EQ(v["timestamp"]["sec"].get<std::uint64_t>(), ns / 1000000000u);
    EXPECT_EQ(v["timestamp"]["nsec"].get<std::uint64_t>(), ns % 1000000000u);
    EXPECT_GE(v["level"].get<int>(), 2);
  }

  // ROI frames: the stored bytes, unchanged, as foxglove.CompressedImage.
  const json& cr = *channel(f, "/roi");
  EXPECT_EQ(cr["first_log_time"], std::to_string(log_ns(t, fr.front().t_s)));
  EXPECT_EQ(cr["last_log_time"], std::to_string(log_ns(t, fr.back().t_s)));
  for (std::size_t i = 0; i < fr.size(); ++i) {
    const json& v = cr["messages"][i]["value"];
    const std::string bytes(fr[i].data.begin(), fr[i].data.end());
    EXPECT_EQ(v["format"], fr[i].encoding);
    EXPECT_EQ(v["data"]["bytes"].get<std::size_t>(), bytes.size());
    EXPECT_EQ(v["data"]["sha256"], sha256_hex(bytes)) << i;
    EXPECT_EQ(v["timestamp"]["sec"].get<std::uint64_t>(), log_ns(t, fr[i].t_s) / 1000000000u);
  }

  // Annotations as foxglove.Event intervals.
  const json& ca = *channel(f, "/annotations");
  for (std::size_t i = 0; i < ann.size(); ++i) {
    const json& v = ca["messages"][i]["value"];
    const std::uint64_t b = log_ns(t, ann[i].t_begin_s), e = log_ns(t, ann[i].t_end_s);
    EXPECT_EQ(ca["messages"][i]["log_time"], std::to_string(b));
    EXPECT_EQ(v["start_time"]["sec"].get<std::uint64_t>() * 1000000000u +
                  v["start_time"]["nsec"].get<std::uint64_t>(),
              b);
    EXPECT_EQ(
        v["end_time"]["sec"].get<std::uint64_t>() * 1000000000u + v["end_time"]["nsec"].get<std::uint64_t>(),
        e);
    std::map<std::string, std::string> kv;
    for (const auto& p : v["metadata"]) kv[p["key"]] = p["value"];
    EXPECT_EQ(kv["kind"], ann[i].kind);
    EXPECT_EQ(kv["text"], ann[i].text);
    EXPECT_EQ(kv["author"], ann[i].author);
  }

  // Metadata records: the trial, every label revision, every annotation; all listed in the index.
  const auto labels = store.labels(trial_);
  ASSERT_EQ(f["metadata"].size(), 1 + labels.size() + ann.size());
  EXPECT_EQ(f["metadata_indexed"].size(), f["metadata"].size());
  EXPECT_EQ(f["statistics"]["metadata_count"].get<std::size_t>(), f["metadata"].size());
  const json& m0 = f["metadata"][0];
  EXPECT_EQ(m0["name"], "s2d.trial");
  EXPECT_EQ(m0["metadata"]["trial_id"], std::to_string(trial_));
  EXPECT_EQ(m0["metadata"]["kind"], t.kind);
  EXPECT_EQ(m0["metadata"]["seed"], std::to_string(t.seed));
  EXPECT_EQ(m0["metadata"]["campaign"], "mcap-e2e");
  EXPECT_EQ(m0["metadata"]["start_utc_ns"], std::to_string(t.start_utc_ns));
  EXPECT_EQ(json::parse(m0["metadata"]["config_json"].get<std::string>()), json::parse(t.config_json));
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const json& m = f["metadata"][1 + i];
    EXPECT_EQ(m["name"], "s2d.label");
    EXPECT_EQ(m["metadata"]["source"], labels[i].source);
    EXPECT_EQ(m["metadata"]["coder"], labels[i].coder);
    EXPECT_EQ(m["metadata"]["revision"], std::to_string(labels[i].revision));
    EXPECT_EQ(m["metadata"]["outcome"], labels[i].outcome);
    EXPECT_EQ(m["metadata"]["note"], labels[i].note);
  }
  EXPECT_EQ(f["metadata"][1 + labels.size()]["name"], "s2d.annotation");
  EXPECT_EQ(f["metadata"][1 + labels.size()]["metadata"]["t_end_s"], "12.5");
}

// Byte positions of a file's records: walks opcode + length from `from` while the opcode is not `stop`.
std::size_t find_record(const std::string& bytes, std::size_t from, unsigned char op) {
  std::size_t at = from;
  while (at + 9 <= bytes.size()) {
    std::uint64_t len = 0;
    for (int i = 7; i >= 0; --i) len = len << 8 | static_cast<unsigned char>(bytes[at + 1 + i]);
    if (static_cast<unsigned char>(bytes[at]) == op) return at;
    at += 9 + len;
  }
  return std::string::npos;
}

TEST_F(McapPeer, CorruptedCopiesAreRefusedByTheirCrcs) {
  const std::string file = dir_ + "/good.mcap";
  ASSERT_EQ(
      s2d("db export --db " + db_ + " --format mcap --trial " + std::to_string(trial_) + " --out " + file)
          .exit_code,
      0);
  const std::string good = read_text(file);
  std::uint64_t summary_start = 0;
  for (int i = 7; i >= 0; --i)
    summary_start = summary_start << 8 | static_cast<unsigned char>(good[good.size() - 8 - 29 + 9 + i]);
  const std::size_t chunk = find_record(good, 8, 0x06);
  const std::size_t meta = find_record(good, 8, 0x0C);
  const std::size_t stats = find_record(good, summary_start, 0x0B);
  ASSERT_NE(chunk, std::string::npos);
  ASSERT_NE(meta, std::string::npos);
  ASSERT_NE(stats, std::string::npos);
  const auto flipped = [&](std::size_t at, const std::string& want_error) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x01);
    const std::string path = dir_ + "/bad.mcap";
    std::ofstream(path, std::ios::binary) << bad;
    const CmdRun r = run("cd " + kNodeDir + " && node read_mcap.mjs " + path, dir_);
    EXPECT_EQ(r.exit_code, 1) << "flipped byte " << at;
    EXPECT_NE(r.err.find(want_error), std::string::npos) << r.err;
  };
  flipped(chunk + 9 + 44 + 200, "Incorrect chunk CRC");  // inside the first chunk's records
  flipped(stats + 9, "Incorrect summary CRC");           // Statistics' message count
  flipped(meta + 20, "data section CRC");                // inside the trial's Metadata record
  // And the untouched file passes the same script.
  EXPECT_FALSE(peer_read(file).is_null());
}

TEST_F(McapPeer, CampaignWritesOneFilePerTrial) {
  const std::string out = dir_ + "/campaign";
  const CmdRun e = s2d("db export --db " + db_ + " --format mcap --campaign mcap-e2e --out " + out);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const auto store = TrialStore::open(db_, TrialStore::Access::read_only);
  const auto members = store.campaign_members("mcap-e2e");
  ASSERT_EQ(members.size(), 2u);
  for (const auto& m : members) {
    const std::string file = out + "/" + mcap_trial_file_name(m.trial_id, m.cell_key);
    ASSERT_TRUE(fs::exists(file)) << file;
    const json f = peer_read(file);
    ASSERT_FALSE(f.is_null());
    EXPECT_EQ(f["metadata"][0]["metadata"]["trial_id"], std::to_string(m.trial_id));
    EXPECT_EQ(channel(f, "/telemetry")->at("count").get<std::int64_t>(),
              store.trial(m.trial_id).rows.telemetry);
  }
  EXPECT_NE(e.out.find("messages"), std::string::npos);
}

TEST_F(McapPeer, BadValuesGetOneLineAndExit2) {
  const std::string trial = " --trial " + std::to_string(trial_);
  const std::string base = "db export --db " + db_;
  const std::pair<std::string, std::string> cases[] = {
      {base + " --format mcap --out " + dir_ + "/x.mcap", "exactly one of --trial ID and --campaign C"},
      {base + " --format mcap" + trial + " --campaign mcap-e2e --out " + dir_ + "/x.mcap", "exactly one of"},
      {base + " --format mcap" + trial + " --out " + dir_ + "/x.txt", "must end in .mcap"},
      {base + " --format mcap" + trial + " --out " + dir_ + "/no-such-folder/x.mcap", "does not exist"},
      {base + " --format mcap --campaign mcap-e2e --out " + dir_ + "/c.mcap", "is a folder"},
      {base + " --format mcap --campaign no-such --out " + dir_ + "/c", "no campaign named 'no-such'"},
      {base + " --format mcap --trial 999 --out " + dir_ + "/x.mcap", "999"},
      {base + " --format mcap" + trial + " --chunk-size 10 --out " + dir_ + "/x.mcap", "--chunk-size"},
      {base + " --format xml" + trial + " --out " + dir_ + "/x", "--format"},
      {base + " --campaign mcap-e2e --out " + dir_ + "/csv", "the CSV export writes one trial"},
      {base + trial + " --chunk-size 4096 --out " + dir_ + "/csv", "--format mcap only"},
  };
  for (const auto& [args, want] : cases) {
    const CmdRun r = s2d(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(want), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ + "/x.mcap"));
  EXPECT_FALSE(fs::exists(dir_ + "/c.mcap"));
}

TEST_F(McapPeer, CsvStaysTheDefaultFormat) {
  const std::string out = dir_ + "/csv-default";
  const CmdRun r = s2d("db export --db " + db_ + " --trial " + std::to_string(trial_) + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out + "/telemetry.csv"));
  EXPECT_TRUE(fs::exists(out + "/trial.json"));
  EXPECT_FALSE(fs::exists(out + ".mcap"));
}

}  // namespace
}  // namespace s2d::db
