#include "db/store/sample_chunks.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <tuple>

#include "db/schema/trace_columns.hpp"
#include "db/store/sample_rows.hpp"
#include "db/store/store_error.hpp"

namespace s2d::db::chunks {

// Chunks are the in-memory arrays byte for byte; a big-endian host would need a swap on each side.
static_assert(std::endian::native == std::endian::little, "column chunks are stored little-endian");

namespace {

const char* encoding_name(ChunkEncoding e) {
  return e == ChunkEncoding::f64le ? "f64le" : e == ChunkEncoding::f32le ? "f32le" : "i16le";
}

std::optional<ChunkEncoding> parse_encoding(const std::string& s) {
  if (s == "f64le") return ChunkEncoding::f64le;
  if (s == "f32le") return ChunkEncoding::f32le;
  if (s == "i16le") return ChunkEncoding::i16le;
  return std::nullopt;
}

ChunkEncoding encoding_of(ColumnType t) {
  return t == ColumnType::time_s ? ChunkEncoding::f64le : t == ColumnType::real ? ChunkEncoding::f32le
                                                                                 : ChunkEncoding::i16le;
}

template <class Sample>
std::span<const TraceColumn<Sample>> columns_for();
template <>
std::span<const TraceColumn<TelemetrySample>> columns_for<TelemetrySample>() {
  return telemetry_columns();
}
template <>
std::span<const TraceColumn<TruthSample>> columns_for<TruthSample>() {
  return truth_columns();
}

// One column of `block` in its chunk encoding.
template <class Sample>
std::vector<std::byte> encode(const TraceColumn<Sample>& col, std::span<const Sample> block) {
  const ChunkEncoding e = encoding_of(col.type);
  std::vector<std::byte> out(block.size() * encoding_bytes(e));
  for (std::size_t i = 0; i < block.size(); ++i) {
    const double v = col.get(block[i]);
    std::byte* dst = out.data() + i * encoding_bytes(e);
    if (e == ChunkEncoding::f64le) {
      std::memcpy(dst, &v, 8);
    } else if (e == ChunkEncoding::f32le) {
      const float f = static_cast<float>(v);
      std::memcpy(dst, &f, 4);
    } else {
      const auto k = static_cast<std::int16_t>(v);
      std::memcpy(dst, &k, 2);
    }
  }
  return out;
}

double value_at(const ColumnChunk& ch, std::size_t i) {
  const std::byte* p = ch.data.data() + i * encoding_bytes(ch.encoding);
  if (ch.encoding == ChunkEncoding::f64le) {
    double v;
    std::memcpy(&v, p, 8);
    return v;
  }
  if (ch.encoding == ChunkEncoding::f32le) {
    float f;
    std::memcpy(&f, p, 4);
    return f;
  }
  std::int16_t k;
  std::memcpy(&k, p, 2);
  return k;
}

template <class Sample>
void write_stream(const sql::Connection& c, std::int64_t trial_id, SampleStream stream, const char* table) {
  const auto cols = columns_for<Sample>();
  sql::Statement del(c, "DELETE FROM sample_chunks WHERE trial_id = ? AND stream = ?");
  del.bind(1, trial_id).bind(2, std::string_view(stream_name(stream))).run();
  sql::Statement ins(c,
                     "INSERT INTO sample_chunks (trial_id, stream, first_row, column_name, first_t_s, last_t_s, "
                     "n_rows, encoding, data) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
  std::vector<Sample> block;
  block.reserve(kRowsPerChunk);
  std::int64_t first_row = 0;
  auto flush = [&] {
    if (block.empty()) return;
    for (const auto& col : cols) {
      const auto bytes = encode<Sample>(col, block);
      ins.bind(1, trial_id).bind(2, std::string_view(stream_name(stream))).bind(3, first_row);
      ins.bind(4, std::string_view(col.name)).bind(5, block.front().t_s).bind(6, block.back().t_s);
      ins.bind(7, static_cast<std::int64_t>(block.size()));
      ins.bind(8, std::string_view(encoding_name(encoding_of(col.type))));
      ins.bind_blob(9, bytes.data(), bytes.size());
      ins.run();
    }
    first_row += static_cast<std::int64_t>(block.size());
    block.clear();
  };
  rows::visit_rows<Sample>(c, table, cols, trial_id, -rows::kAllTime, rows::kAllTime, [&](const Sample& s) {
    block.push_back(s);
    if (block.size() == kRowsPerChunk) flush();
  });
  flush();
  sql::Statement mark(c, fmt::format("UPDATE trials SET chunked_{} = ? WHERE id = ?", stream_name(stream)));
  mark.bind(1, first_row).bind(2, trial_id).run();
}

// Decodes the chunks into samples, keeping those inside [from_s, to_s].
template <class Sample>
std::optional<std::vector<Sample>> read_stream(const sql::Connection& c, std::int64_t trial_id,
                                               SampleStream stream, double from_s, double to_s) {
  if (!chunked_rows(c, trial_id, stream)) return std::nullopt;
  const auto cols = columns_for<Sample>();
  std::vector<Sample> out, block;
  std::size_t block_first = 0;
  bool open = false;
  auto flush = [&] {
    for (const Sample& s : block)
      if (s.t_s >= from_s && s.t_s <= to_s) out.push_back(s);
    block.clear();
  };
  for_each_chunk(c, trial_id, stream, from_s, to_s, [&](const ColumnChunk& ch) {
    if (!open || ch.first_row != block_first) {
      flush();
      block.assign(ch.n_rows, Sample{});
      block_first = ch.first_row;
      open = true;
    }
    if (ch.n_rows != block.size())
      throw StoreError(fmt::format("{}: trial {}: {} chunk at row {} has {} rows, its block {}", c.file(),
                                   trial_id, cols[ch.column].name, ch.first_row, ch.n_rows, block.size()));
    for (std::size_t i = 0; i < ch.n_rows; ++i) cols[ch.column].set(block[i], value_at(ch, i));
  });
  flush();
  return out;
}

// Compares the stream's chunks with its rows value by value (bits, so NaN equals NaN).
template <class Sample>
void check_stream(const sql::Connection& c, std::int64_t trial_id, SampleStream stream, const char* table,
                  std::int64_t chunked, std::vector<std::string>& out) {
  const auto cols = columns_for<Sample>();
  std::vector<Sample> row_samples;
  rows::visit_rows<Sample>(c, table, cols, trial_id, -rows::kAllTime, rows::kAllTime,
                           [&](const Sample& s) { row_samples.push_back(s); });
  const std::string what = fmt::format("trial {}: {} chunks", trial_id, stream_name(stream));
  if (static_cast<std::int64_t>(row_samples.size()) != chunked) {
    out.push_back(fmt::format("{} say {} rows, the table holds {}", what, chunked, row_samples.size()));
  }
  std::size_t expected_first = 0, reported = 0;
  std::vector<int> seen(cols.size(), 0);
  std::size_t block_first = 0;
  bool open = false;
  auto close_block = [&] {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      if (open && seen[k] != 1 && reported++ < 5)
        out.push_back(fmt::format("{}: row block {} has {} chunks of column {}", what, block_first, seen[k],
                                  cols[k].name));
      seen[k] = 0;
    }
  };
  std::size_t block_n = 0;
  for_each_chunk(c, trial_id, stream, -rows::kAllTime, rows::kAllTime, [&](const ColumnChunk& ch) {
    if (!open || ch.first_row != block_first) {
      close_block();
      if (open) expected_first = block_first + block_n;
      if (ch.first_row != expected_first && reported++ < 5)
        out.push_back(fmt::format("{}: a row block starts at row {}, expected {}", what, ch.first_row,
                                  expected_first));
      block_first = ch.first_row;
      block_n = ch.n_rows;
      open = true;
    }
    ++seen[static_cast<std::size_t>(ch.column)];
    for (std::size_t i = 0; i < ch.n_rows; ++i) {
      const std::size_t r = ch.first_row + i;
      const double want = r < row_samples.size() ? cols[ch.column].get(row_samples[r]) : std::nan("");
      const double got = value_at(ch, i);
      const bool same = r < row_samples.size() &&
                        (std::memcmp(&want, &got, sizeof want) == 0 || (std::isnan(want) && std::isnan(got)));
      if (!same) {
        if (reported++ < 5)
          out.push_back(fmt::format("{}: column {} row {} holds {}, the row says {}", what, cols[ch.column].name,
                                    r, got, r < row_samples.size() ? fmt::format("{}", want) : "nothing"));
        return;
      }
    }
  });
  close_block();
  if (open && block_first + block_n != row_samples.size() && reported++ < 5)
    out.push_back(fmt::format("{} end at row {}, the table holds {}", what, block_first + block_n,
                              row_samples.size()));
}

}  // namespace

const char* stream_name(SampleStream s) {
  return s == SampleStream::telemetry ? "telemetry" : "truth";
}

void write_trial_chunks(const sql::Connection& c, std::int64_t trial_id) {
  write_stream<TelemetrySample>(c, trial_id, SampleStream::telemetry, "telemetry");
  write_stream<TruthSample>(c, trial_id, SampleStream::truth, "truth");
}

std::optional<std::int64_t> chunked_rows(const sql::Connection& c, std::int64_t trial_id, SampleStream s) {
  sql::Statement st(c, fmt::format("SELECT chunked_{} FROM trials WHERE id = ?", stream_name(s)));
  st.bind(1, trial_id);
  if (!st.step() || st.is_null(0)) return std::nullopt;
  return st.integer(0);
}

void for_each_chunk(const sql::Connection& c, std::int64_t trial_id, SampleStream s, double from_s,
                    double to_s, const std::function<void(const ColumnChunk&)>& fn) {
  const auto names = [&] {
    std::vector<std::string> n;
    if (s == SampleStream::telemetry)
      for (const auto& col : telemetry_columns()) n.emplace_back(col.name);
    else
      for (const auto& col : truth_columns()) n.emplace_back(col.name);
    return n;
  }();
  sql::Statement st(c,
                    "SELECT column_name, first_row, n_rows, encoding, data FROM sample_chunks "
                    "WHERE trial_id = ? AND stream = ? AND last_t_s >= ? AND first_t_s <= ? ORDER BY first_row");
  st.bind(1, trial_id).bind(2, std::string_view(stream_name(s))).bind(3, from_s).bind(4, to_s);
  while (st.step()) {
    const std::string name = st.text(0);
    int column = -1;
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) column = static_cast<int>(i);
    const auto enc = parse_encoding(st.text(3));
    if (column < 0 || !enc)
      throw StoreError(fmt::format("{}: trial {}: a {} chunk names unknown column '{}' or encoding '{}'", c.file(),
                                   trial_id, stream_name(s), name, st.text(3)));
    ColumnChunk ch;
    ch.column = column;
    ch.first_row = static_cast<std::size_t>(st.integer(1));
    ch.n_rows = static_cast<std::size_t>(st.integer(2));
    ch.encoding = *enc;
    const auto* p = static_cast<const std::byte*>(sqlite3_column_blob(st.get(), 4));
    const auto n = static_cast<std::size_t>(sqlite3_column_bytes(st.get(), 4));
    if (n != ch.n_rows * encoding_bytes(ch.encoding))
      throw StoreError(fmt::format("{}: trial {}: {} chunk of {} at row {} holds {} bytes for {} rows", c.file(),
                                   trial_id, stream_name(s), name, ch.first_row, n, ch.n_rows));
    ch.data = {p, n};
    fn(ch);
  }
}

std::optional<std::vector<TelemetrySample>> read_telemetry(const sql::Connection& c, std::int64_t trial_id,
                                                           double from_s, double to_s) {
  return read_stream<TelemetrySample>(c, trial_id, SampleStream::telemetry, from_s, to_s);
}
std::optional<std::vector<TruthSample>> read_truth(const sql::Connection& c, std::int64_t trial_id,
                                                   double from_s, double to_s) {
  return read_stream<TruthSample>(c, trial_id, SampleStream::truth, from_s, to_s);
}

std::vector<std::string> check_chunks(const sql::Connection& c) {
  std::vector<std::string> out;
  sql::Statement st(c, "SELECT id, chunked_telemetry, chunked_truth FROM trials ORDER BY id");
  std::vector<std::tuple<std::int64_t, std::optional<std::int64_t>, std::optional<std::int64_t>>> trials;
  while (st.step()) {
    trials.emplace_back(st.integer(0), st.is_null(1) ? std::nullopt : std::optional(st.integer(1)),
                        st.is_null(2) ? std::nullopt : std::optional(st.integer(2)));
  }
  for (const auto& [id, tel, tru] : trials) {
    if (tel) check_stream<TelemetrySample>(c, id, SampleStream::telemetry, "telemetry", *tel, out);
    if (tru) check_stream<TruthSample>(c, id, SampleStream::truth, "truth", *tru, out);
    if (!tel || !tru) {
      sql::Statement orphan(c, "SELECT count(*) FROM sample_chunks WHERE trial_id = ? AND stream = ?");
      for (auto [s, have] : {std::pair{SampleStream::telemetry, tel.has_value()}, std::pair{SampleStream::truth, tru.has_value()}}) {
        if (have) continue;
        orphan.reset();
        orphan.bind(1, id).bind(2, std::string_view(stream_name(s)));
        if (orphan.step() && orphan.integer(0) > 0)
          out.push_back(fmt::format("trial {}: {} chunks exist but the trial is not marked chunked", id,
                                    stream_name(s)));
      }
    }
  }
  return out;
}

}  // namespace s2d::db::chunks
