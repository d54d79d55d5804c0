#include "db/interchange/csv.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "db/store/store_error.hpp"

namespace s2d::db::csv {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

template <class T>
std::optional<T> parse_number(std::string_view s) {
  s = trim(s);
  if (s.empty()) return std::nullopt;
  T v{};
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

void append_field(std::string& out, std::string_view field, bool last) {
  if (field.find_first_of(",\"\r\n") == std::string_view::npos) {
    out += field;
  } else {
    out += '"';
    for (char ch : field) {
      if (ch == '"') out += '"';
      out += ch;
    }
    out += '"';
  }
  out += last ? '\n' : ',';
}

std::string format_float(float v) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{}", v);
}

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  return fmt::format("{}", v);
}

std::optional<float> parse_float(std::string_view s) {
  // from_chars reports out-of-range for values beyond float; "inf" and "nan" are accepted as written.
  return parse_number<float>(s);
}
std::optional<double> parse_double(std::string_view s) {
  return parse_number<double>(s);
}
std::optional<std::int64_t> parse_int(std::string_view s) {
  return parse_number<std::int64_t>(s);
}

Table parse(std::string_view text, const std::string& origin) {
  std::vector<Record> all;
  std::size_t line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    Record rec;
    rec.line = line;
    std::string field;
    bool quoted = false;
    bool record_done = false;
    while (!record_done) {
      if (i >= text.size()) {
        if (quoted) throw ConfigError(fmt::format("{}:{}: unterminated quoted field", origin, rec.line));
        rec.fields.push_back(std::move(field));
        break;
      }
      char ch = text[i++];
      if (quoted) {
        if (ch == '"') {
          if (i < text.size() && text[i] == '"') {
            field += '"';
            ++i;
          } else {
            quoted = false;
          }
        } else {
          if (ch == '\n') ++line;
          field += ch;
        }
      } else if (ch == '"' && trim(field).empty()) {
        field.clear();
        quoted = true;
      } else if (ch == ',') {
        rec.fields.push_back(std::move(field));
        field.clear();
      } else if (ch == '\n') {
        ++line;
        if (!field.empty() && field.back() == '\r') field.pop_back();
        rec.fields.push_back(std::move(field));
        record_done = true;
      } else {
        field += ch;
      }
    }
    const bool blank = rec.fields.size() == 1 && trim(rec.fields[0]).empty();
    if (!blank) all.push_back(std::move(rec));
  }
  if (all.empty()) throw ConfigError(fmt::format("{}: empty file, expected a header row", origin));
  Table t;
  std::set<std::string> seen;
  for (auto& name : all.front().fields) {
    std::string n(trim(name));
    if (n.empty()) throw ConfigError(fmt::format("{}:1: empty column name in the header", origin));
    if (!seen.insert(n).second) throw ConfigError(fmt::format("{}:1: column '{}' appears twice", origin, n));
    t.header.push_back(n);
  }
  for (std::size_t r = 1; r < all.size(); ++r) {
    if (all[r].fields.size() != t.header.size()) {
      throw ConfigError(fmt::format("{}:{}: {} fields, the header has {}", origin, all[r].line,
                                    all[r].fields.size(), t.header.size()));
    }
    t.records.push_back(std::move(all[r]));
  }
  return t;
}

Table read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(fmt::format("{}: cannot open file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw StoreError(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
  bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  int err = ok ? 0 : errno;
  if (std::fclose(f) != 0 && ok) {
    ok = false;
    err = errno;
  }
  if (ok && std::rename(tmp.c_str(), path.c_str()) != 0) {
    ok = false;
    err = errno;
  }
  if (!ok) {
    std::remove(tmp.c_str());
    throw StoreError(fmt::format("{}: cannot write: {}", path, std::strerror(err)));
  }
}

}  // namespace s2d::db::csv
