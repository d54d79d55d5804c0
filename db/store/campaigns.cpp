// TrialStore's campaigns: a named run of a protocol preset, and the cell each of its trials belongs to.
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "db/store/store_error.hpp"
#include "db/store/store_impl.hpp"
#include "db/store/trial_rows.hpp"
#include "db/store/wall_clock.hpp"

namespace s2d::db {
namespace {

Campaign campaign_from_row(const sql::Statement& st) {
  return {st.integer(0), st.text(1), st.text(2), st.integer(3), st.text(4)};
}

}  // namespace

Campaign TrialStore::create_campaign(const std::string& name, const std::string& preset,
                                     const std::string& config_json) {
  impl_->require_writable("create a campaign");
  if (name.empty()) throw ConfigError("campaign name is empty");
  if (!nlohmann::json::accept(config_json)) {
    throw ConfigError(fmt::format("campaign '{}': configuration is not valid JSON", name));
  }
  if (campaign(name)) throw ConfigError(fmt::format("{}: campaign '{}' already exists", path(), name));
  Campaign c{0, name, preset, now_utc_ns(), config_json};
  sql::Statement ins(impl_->conn,
                     "INSERT INTO campaigns (name, preset, created_utc_ns, config_json) VALUES (?, ?, ?, ?)");
  ins.bind(1, name).bind(2, preset).bind(3, c.created_utc_ns).bind(4, config_json).run();
  c.id = sqlite3_last_insert_rowid(impl_->conn.get());
  return c;
}

std::optional<Campaign> TrialStore::campaign(const std::string& name) const {
  sql::Statement st(impl_->conn,
                    "SELECT id, name, preset, created_utc_ns, config_json FROM campaigns WHERE name = ?");
  st.bind(1, name);
  if (!st.step()) return std::nullopt;
  return campaign_from_row(st);
}

std::vector<Campaign> TrialStore::campaigns() const {
  sql::Statement st(impl_->conn,
                    "SELECT id, name, preset, created_utc_ns, config_json FROM campaigns ORDER BY id");
  std::vector<Campaign> out;
  while (st.step()) out.push_back(campaign_from_row(st));
  return out;
}

void TrialStore::assign_to_campaign(std::int64_t trial_id, const std::string& campaign_name,
                                    const std::string& cell_key) {
  impl_->require_writable("assign a trial to a campaign");
  const TrialInfo t = trial(trial_id);
  if (!t.campaign.empty()) {
    throw ConfigError(fmt::format("{}: trial {} already belongs to campaign '{}' (cell {})", path(), trial_id,
                                  t.campaign, t.cell_key));
  }
  if (cell_key.empty()) throw ConfigError("cell key is empty");
  const std::int64_t id = impl_->campaign_id(campaign_name);
  rows::require_start_after_predictions(impl_->conn, id, campaign_name, cell_key, t.start_utc_ns);
  sql::Statement ins(impl_->conn,
                     "INSERT INTO campaign_trials (campaign_id, trial_id, cell_key) VALUES (?, ?, ?)");
  ins.bind(1, id).bind(2, trial_id).bind(3, cell_key).run();
}

std::vector<CampaignMember> TrialStore::campaign_members(const std::string& campaign_name) const {
  const std::int64_t id = impl_->campaign_id(campaign_name);
  sql::Statement st(impl_->conn,
                    "SELECT trial_id, cell_key FROM campaign_trials WHERE campaign_id = ? ORDER BY trial_id");
  st.bind(1, id);
  std::vector<CampaignMember> out;
  while (st.step()) out.push_back({st.integer(0), st.text(1)});
  return out;
}

}  // namespace s2d::db
