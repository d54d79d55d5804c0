// The store's schema version and how a file is brought to it. Version k is the result of applying
// migrations 1..k to an empty file, so a fresh store and a migrated one are built by the same steps.
// History: v1 trials, telemetry, events, labels; v2 ground truth, ROI frames, annotations, per-stream
// counters and the writer's identity; v3 campaigns, cell membership, pre-registered predictions; v4
// typed column chunks of telemetry and truth, backfilled from the rows of every ended trial; v5 video
// files attached to trials (append-only revisions); v6 annotation revisions; v7 the ground truth's foot
// positions (truth chunks rewritten with the new, NULL, columns).
#pragma once
#include <cstdint>
#include <string>

namespace s2d::db {

// Video files attached to trials, append-only revisions.
inline constexpr int kVideosVersion = 5;
// Annotations become append-only revisions (edit and remove add a row; triggers refuse UPDATE/DELETE).
inline constexpr int kAnnotationRevisionsVersion = 6;
// The migration that adds the ground truth's foot positions (its number is kept in one place).
inline constexpr int kFootPositionsVersion = 7;
inline constexpr int kSchemaVersion = kFootPositionsVersion;
// PRAGMA application_id of every s2d store: "S2DT".
inline constexpr std::int32_t kApplicationId = 0x53324454;
// Page size of a new store. A telemetry row is ~250 bytes in a WITHOUT ROWID b-tree: with 16 KiB pages
// the recorder inserts ~25% more rows per CPU-second than with SQLite's default 4 KiB (fewer page splits
// and checkpointed pages per row). Fixed when the file is created.
inline constexpr int kNewStorePageSize = 16384;

namespace sql {
class Connection;
}

// SQL text of migration `to_version` (from to_version - 1). Frozen once released.
const char* migration_sql(int to_version);

// Reads the file's version and refuses what cannot be used: not an s2d store, or a newer schema
// (the message names the file and both versions). Returns the file's version (0 = empty file).
int checked_schema_version(const sql::Connection& c);

// Brings the file to `target` (default: current) in one transaction per step. Refuses if the file is
// newer. `target` below kSchemaVersion exists so tests can build files of older versions.
void migrate(const sql::Connection& c, int target = kSchemaVersion);

}  // namespace s2d::db
