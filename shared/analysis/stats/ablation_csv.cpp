// Reading ablation cells from CSV, strictly: every error names the file, the line and the column.
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "shared/analysis/stats/ablation.hpp"
#include "shared/core/error.hpp"

namespace s2d::stats {

namespace {

constexpr std::array<const char*, 5> kColumns{"rate_hz", "speed_mps", "cadence", "overshoot", "n"};
enum Col { kRate = 0, kSpeed = 1, kCadence = 2, kOvershoot = 3, kN = 4 };

std::string trim(const std::string& s) {
  const char* ws = " \t\r";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char ch : line) {
    if (ch == ',') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(trim(cur));
  return out;
}

struct Where {
  const std::string& file;
  int line;
  [[noreturn]] void fail(const std::string& what) const {
    throw ConfigError(file + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail_col(int col, const char* name, const std::string& what) const {
    throw ConfigError(file + ":" + std::to_string(line) + ": column " + std::to_string(col + 1) + " (" +
                      name + "): " + what);
  }
};

double parse_positive(const Where& w, int col, const char* name, const std::string& v) {
  double d = 0.0;
  const char* end = v.data() + v.size();
  const auto [ptr, ec] = std::from_chars(v.data(), end, d);
  if (v.empty() || ec != std::errc() || ptr != end)
    w.fail_col(col, name, "expected a number, got '" + v + "'");
  if (!std::isfinite(d) || d <= 0.0) w.fail_col(col, name, "must be positive and finite, got '" + v + "'");
  return d;
}

std::int64_t parse_count(const Where& w, int col, const char* name, const std::string& v, bool positive) {
  std::int64_t n = 0;
  const char* end = v.data() + v.size();
  const auto [ptr, ec] = std::from_chars(v.data(), end, n);
  if (v.empty() || ec != std::errc() || ptr != end) {
    w.fail_col(
        col, name,
        std::string("expected a ") + (positive ? "positive" : "non-negative") + " integer, got '" + v + "'");
  }
  if (n < 0 || (positive && n == 0)) {
    w.fail_col(col, name,
               std::string("must be ") + (positive ? "positive" : "non-negative") + ", got '" + v + "'");
  }
  return n;
}

}  // namespace

std::vector<AblationCell> parse_ablation_csv(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  std::array<int, 5> field_of{-1, -1, -1, -1, -1};  // column -> field index
  std::size_t fields = 0;
  bool have_header = false;
  std::vector<AblationCell> cells;
  std::map<std::tuple<double, double, int>, int> seen;  // (rate, speed, cadence) -> line
  while (std::getline(in, raw)) {
    ++line_no;
    if (line_no == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);  // UTF-8 BOM
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    const Where w{name, line_no};
    const std::vector<std::string> f = split(line);
    if (!have_header) {
      for (std::size_t i = 0; i < f.size(); ++i) {
        int col = -1;
        for (std::size_t c = 0; c < kColumns.size(); ++c) {
          if (f[i] == kColumns[c]) col = static_cast<int>(c);
        }
        if (col < 0) {
          w.fail("column " + std::to_string(i + 1) + ": unknown header '" + f[i] +
                 "' (expected rate_hz,speed_mps,cadence,overshoot,n)");
        }
        if (field_of[static_cast<std::size_t>(col)] >= 0)
          w.fail("column " + std::to_string(i + 1) + ": header '" + f[i] + "' appears twice");
        field_of[static_cast<std::size_t>(col)] = static_cast<int>(i);
      }
      for (std::size_t c = 0; c < kColumns.size(); ++c) {
        if (field_of[c] < 0) {
          w.fail(std::string("header lacks column '") + kColumns[c] +
                 "' (expected rate_hz,speed_mps,cadence,overshoot,n)");
        }
      }
      fields = f.size();
      have_header = true;
      continue;
    }
    if (f.size() != fields)
      w.fail("expected " + std::to_string(fields) + " fields, got " + std::to_string(f.size()));
    auto at = [&](Col c) { return field_of[c]; };
    auto val = [&](Col c) { return f[static_cast<std::size_t>(field_of[c])]; };
    AblationCell cell;
    cell.line = line_no;
    cell.rate_hz = parse_positive(w, at(kRate), "rate_hz", val(kRate));
    cell.speed_mps = parse_positive(w, at(kSpeed), "speed_mps", val(kSpeed));
    const std::string cad = val(kCadence);
    if (cad == "continuous") {
      cell.cadence = Cadence::kContinuous;
    } else if (cad == "settle") {
      cell.cadence = Cadence::kSettle;
    } else {
      w.fail_col(at(kCadence), "cadence", "expected 'continuous' or 'settle', got '" + cad + "'");
    }
    cell.overshoot = parse_count(w, at(kOvershoot), "overshoot", val(kOvershoot), false);
    cell.n = parse_count(w, at(kN), "n", val(kN), true);
    if (cell.overshoot > cell.n) {
      w.fail_col(at(kOvershoot), "overshoot",
                 std::to_string(cell.overshoot) + " exceeds n = " + std::to_string(cell.n));
    }
    const auto key = std::make_tuple(cell.rate_hz, cell.speed_mps, static_cast<int>(cell.cadence));
    const auto [it, fresh] = seen.emplace(key, line_no);
    if (!fresh) {
      w.fail("duplicate cell: " + val(kRate) + " Hz, " + val(kSpeed) + " m/s, " + cad + " already on line " +
             std::to_string(it->second));
    }
    cells.push_back(cell);
  }
  if (!have_header)
    throw ConfigError(name + ": empty file (expected the header rate_hz,speed_mps,cadence,overshoot,n)");
  if (cells.empty()) throw ConfigError(name + ": no cells after the header");
  return cells;
}

std::vector<AblationCell> read_ablation_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open: " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": read error");
  return parse_ablation_csv(ss.str(), path);
}

}  // namespace s2d::stats
