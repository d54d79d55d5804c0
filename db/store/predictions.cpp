// TrialStore's pre-registered predictions (the paper's H3, written before the validation cells ran).
// The store proves "before" three ways: a prediction is refused once any of its cells has a trial;
// rows are append-only (triggers) and hash-chained (a rewritten row no longer verifies); and
// verify_predictions() compares each registration time with the first start among its cells' trials.
// The chain head can be published elsewhere (a commit, an e-mail) to anchor it outside the file.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "db/store/sha256.hpp"
#include "db/store/store_error.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db {
namespace {

const std::string kGenesisHash(64, '0');

std::string cells_json(const std::vector<std::string>& cells) {
  return nlohmann::json(cells).dump();
}

// Everything a prediction says, in a fixed layout, chained to the previous row.
std::string prediction_hash(const Prediction& p) {
  return sha256_hex(fmt::format("s2d-prediction-v1\n{}\n{}\n{}\n{}\n{}\n{}", p.campaign, p.seq,
                                p.registered_utc_ns, cells_json(p.cells), p.prev_hash, p.body));
}

struct FirstTrial {
  std::optional<std::int64_t> start_utc_ns;
  std::optional<std::int64_t> trial_id;
};

FirstTrial first_trial_in(const sql::Connection& c, std::int64_t campaign_id,
                          const std::vector<std::string>& cells) {
  sql::Statement st(
      c,
      "SELECT min(t.start_utc_ns), t.id FROM trials t JOIN campaign_trials m ON m.trial_id = t.id "
      "WHERE m.campaign_id = ? AND m.cell_key IN (SELECT value FROM json_each(?))");
  st.bind(1, campaign_id).bind(2, cells_json(cells));
  FirstTrial f;
  if (st.step() && !st.is_null(0)) {
    f.start_utc_ns = st.integer(0);
    f.trial_id = st.integer(1);
  }
  return f;
}

}  // namespace

Prediction TrialStore::register_prediction(const std::string& campaign_name,
                                           const std::vector<std::string>& cells, const std::string& body) {
  impl_->require_writable("register a prediction");
  const auto& c = impl_->conn;
  if (cells.empty()) throw ConfigError("a prediction must name the cells it predicts");
  for (const auto& cell : cells) {
    if (cell.empty()) throw ConfigError("a predicted cell key is empty");
  }
  if (body.empty()) throw ConfigError("the prediction's text is empty");
  sql::Transaction tx(c);
  const std::int64_t campaign_id = impl_->campaign_id(campaign_name);
  FirstTrial first = first_trial_in(c, campaign_id, cells);
  if (first.trial_id) {
    throw ConfigError(fmt::format(
        "{}: campaign '{}' already has trial {} (started {}) in a predicted cell; a prediction must be "
        "registered before its cells run",
        path(), campaign_name, *first.trial_id, format_utc(*first.start_utc_ns)));
  }
  sql::Statement last(c,
                      "SELECT seq, hash, registered_utc_ns FROM predictions WHERE campaign_id = ? "
                      "ORDER BY seq DESC LIMIT 1");
  last.bind(1, campaign_id);
  Prediction p;
  p.campaign = campaign_name;
  p.seq = 1;
  p.prev_hash = kGenesisHash;
  p.registered_utc_ns = now_utc_ns();
  if (last.step()) {
    p.seq = static_cast<int>(last.integer(0)) + 1;
    p.prev_hash = last.text(1);
    if (p.registered_utc_ns <= last.integer(2)) {
      throw StoreError(fmt::format("{}: the system clock ({}) is not after the previous prediction's ({})",
                                   path(), format_utc(p.registered_utc_ns), format_utc(last.integer(2))));
    }
  }
  p.cells = cells;
  p.body = body;
  p.hash = prediction_hash(p);
  sql::Statement ins(
      c,
      "INSERT INTO predictions (campaign_id, seq, registered_utc_ns, cells_json, body, prev_hash, "
      "hash) VALUES (?, ?, ?, ?, ?, ?, ?)");
  ins.bind(1, campaign_id).bind(2, p.seq).bind(3, p.registered_utc_ns).bind(4, cells_json(cells));
  ins.bind(5, body).bind(6, p.prev_hash).bind(7, p.hash).run();
  p.id = sqlite3_last_insert_rowid(c.get());
  tx.commit();
  return p;
}

std::vector<Prediction> TrialStore::predictions(const std::string& campaign_name) const {
  const std::int64_t campaign_id = impl_->campaign_id(campaign_name);
  sql::Statement st(impl_->conn,
                    "SELECT id, seq, registered_utc_ns, cells_json, body, prev_hash, hash FROM predictions "
                    "WHERE campaign_id = ? ORDER BY seq");
  st.bind(1, campaign_id);
  std::vector<Prediction> out;
  while (st.step()) {
    Prediction p;
    p.id = st.integer(0);
    p.campaign = campaign_name;
    p.seq = static_cast<int>(st.integer(1));
    p.registered_utc_ns = st.integer(2);
    auto cells = nlohmann::json::parse(st.text(3), nullptr, false);
    if (cells.is_array()) {
      for (const auto& cell : cells) {
        if (cell.is_string()) p.cells.push_back(cell.get<std::string>());
      }
    }
    p.body = st.text(4);
    p.prev_hash = st.text(5);
    p.hash = st.text(6);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<PredictionCheck> TrialStore::verify_predictions(const std::string& campaign_name) const {
  const std::int64_t campaign_id = impl_->campaign_id(campaign_name);
  std::vector<PredictionCheck> out;
  std::string expected_prev = kGenesisHash;
  int expected_seq = 1;
  std::int64_t prev_registered = 0;
  for (auto& p : predictions(campaign_name)) {
    PredictionCheck chk;
    chk.hash_ok = p.seq == expected_seq && p.prev_hash == expected_prev && prediction_hash(p) == p.hash &&
                  p.registered_utc_ns > prev_registered;
    FirstTrial first = first_trial_in(impl_->conn, campaign_id, p.cells);
    chk.first_trial_start_utc_ns = first.start_utc_ns;
    chk.first_trial_id = first.trial_id;
    chk.registered_before = chk.hash_ok && (!first.start_utc_ns || p.registered_utc_ns < *first.start_utc_ns);
    expected_prev = p.hash;
    expected_seq = p.seq + 1;
    prev_registered = p.registered_utc_ns;
    chk.prediction = std::move(p);
    out.push_back(std::move(chk));
  }
  return out;
}

}  // namespace s2d::db
