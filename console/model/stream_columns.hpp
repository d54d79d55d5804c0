// One recorded per-iteration stream (telemetry or truth) as contiguous typed arrays, one per
// column of db/trace_columns.hpp: reals as float, integers and states as int16, time as double.
// The arrays are sized once to the trial's row count; a loader thread fills rows in order and then
// publishes how many are valid (`ready`, release/acquire), so the UI can draw a trial while it loads
// without locks and without ever seeing a half-written row.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "console/plot/decimate.hpp"

namespace s2d::console {

// Frees the columns' mapping (munmap of `bytes`).
struct ColumnArenaUnmap {
  std::size_t bytes = 0;
  void operator()(std::byte* p) const;
};

class StreamColumns {
 public:
  struct Column {
    std::string name;  // as in db/trace_columns.hpp (e.g. imu_pitch_deg, foot_force_fr)
    bool real = true;  // float array; otherwise int16
    std::size_t slot = 0;
  };

  // Columns in descriptor order; `capacity` rows are allocated up front.
  void allocate(std::vector<Column> columns, std::size_t capacity);
  std::size_t capacity() const { return capacity_; }
  std::size_t ready() const { return ready_.load(std::memory_order_acquire); }
  const std::vector<Column>& columns() const { return columns_; }
  int find(std::string_view name) const;  // column index or -1

  // Views of the published rows. Unknown names throw std::out_of_range naming the column.
  std::span<const double> time() const { return {t_s_, ready()}; }
  std::span<const float> real(std::string_view name) const;
  std::span<const std::int16_t> integer(std::string_view name) const;
  bool is_real(std::string_view name) const;
  // The channel's block min/max index (plot/decimate.hpp), once build_indexes() has run; else nullptr.
  const plot::MinMaxIndex* index(std::string_view name) const;

  // Loader side: write row `i` (< capacity), then publish(n) once rows [0, n) are written.
  double* time_data() { return t_s_; }
  float* real_data(std::size_t slot) { return reals_[slot]; }
  std::int16_t* integer_data(std::size_t slot) { return ints_[slot]; }
  void publish(std::size_t n) { ready_.store(n, std::memory_order_release); }
  // Loader side, after the last publish: builds every real column's min/max index, then publishes it.
  void build_indexes();

  std::size_t bytes_allocated() const;  // heap bytes of the arrays and their indexes
  std::size_t raw_bytes(std::size_t rows) const;  // the same rows in the store's natural widths (int 1 byte)

 private:
  // Every array lives in one anonymous mapping, left untouched: allocating 300k rows x 28 columns
  // must not touch 36 MB of pages on the UI thread; the loader's writes touch them. The mapping is
  // advised as transparent huge pages, so the loader takes a fault per 2 MiB instead of per 4 KiB
  // (~9k faults for a 10-minute 500 Hz trial; measured as most of the copy from the store's chunks).
  std::vector<Column> columns_;
  std::size_t capacity_ = 0;
  std::unique_ptr<std::byte, ColumnArenaUnmap> arena_;
  double* t_s_ = nullptr;
  std::vector<float*> reals_;
  std::vector<std::int16_t*> ints_;
  std::vector<plot::MinMaxIndex> indexes_;  // per real slot
  std::atomic<std::size_t> ready_{0};
  std::atomic<bool> indexed_{false};
};

}  // namespace s2d::console
