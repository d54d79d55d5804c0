// Typed column chunks: the read form of a trial's per-iteration streams. Each chunk holds one column
// of up to kRowsPerChunk consecutive rows as a little-endian array in the column's natural width, so
// a reader copies arrays instead of decoding rows. The rows stay the record; chunks are written from
// them once no more rows can come (the recorder's last commit, an import, a reopen that marks a dead
// recording interrupted, the v4 migration) and `check` compares the two.
#pragma once
#include <cstddef>
#include <cstdint>
#include <span>

namespace s2d::db {

enum class SampleStream { telemetry, truth };

// Natural width of a chunk's values: time as f64, real columns as f32 (the samples' own float),
// integer and state columns as i16 (every range fits).
enum class ChunkEncoding { f64le, f32le, i16le };

inline constexpr std::size_t kRowsPerChunk = 4096;

struct ColumnChunk {
  int column = 0;              // index into telemetry_columns() / truth_columns()
  std::size_t first_row = 0;   // row index of the chunk's first value within the trial
  std::size_t n_rows = 0;
  ChunkEncoding encoding = ChunkEncoding::f64le;
  std::span<const std::byte> data;  // n_rows values, little-endian; valid only inside the callback
};

inline std::size_t encoding_bytes(ChunkEncoding e) {
  return e == ChunkEncoding::f64le ? 8 : e == ChunkEncoding::f32le ? 4 : 2;
}

}  // namespace s2d::db
