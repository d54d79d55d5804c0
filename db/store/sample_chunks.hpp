// Internal to db/: writing, reading and checking the typed column chunks of column_chunks.hpp.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "db/store/column_chunks.hpp"
#include "db/store/records.hpp"
#include "db/store/sqlite_util.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::db::chunks {

const char* stream_name(SampleStream s);

// Replaces the trial's chunks of both streams with ones built from its rows, and records in
// trials.chunked_<stream> how many rows they hold. Runs inside the caller's transaction.
void write_trial_chunks(const sql::Connection& c, std::int64_t trial_id);

// Rows the chunks of this stream hold, or none if the trial has no chunks (read its rows then).
std::optional<std::int64_t> chunked_rows(const sql::Connection& c, std::int64_t trial_id, SampleStream s);

// Every chunk overlapping [from_s, to_s], in row order (all columns of one row block, then the next).
void for_each_chunk(const sql::Connection& c, std::int64_t trial_id, SampleStream s, double from_s,
                    double to_s, const std::function<void(const ColumnChunk&)>& fn);

// Samples with from_s <= t_s <= to_s decoded from the chunks; none if the trial has no chunks.
std::optional<std::vector<TelemetrySample>> read_telemetry(const sql::Connection& c, std::int64_t trial_id,
                                                           double from_s, double to_s);
std::optional<std::vector<TruthSample>> read_truth(const sql::Connection& c, std::int64_t trial_id,
                                                   double from_s, double to_s);

// Problems found comparing each chunked trial's chunks with its rows, one line each (empty: agree).
std::vector<std::string> check_chunks(const sql::Connection& c);

}  // namespace s2d::db::chunks
