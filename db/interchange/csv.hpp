// Internal to db/: CSV as the exports write it and the imports read it (RFC 4180: comma separated,
// fields with commas, quotes or line breaks quoted, quotes doubled). Numbers are written in their
// shortest exact form, so parsing them back gives the same float or double bit for bit.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace s2d::db::csv {

// Appends one field (quoted if needed) and a separator or the line end.
void append_field(std::string& out, std::string_view field, bool last);
std::string format_float(float v);    // shortest form that reads back as the same float; nan, inf, -inf
std::string format_double(double v);  // same for double

struct Record {
  std::size_t line = 0;  // line of the file where the record starts (1-based)
  std::vector<std::string> fields;
};

struct Table {
  std::vector<std::string> header;
  std::vector<Record> records;
};

// Parses a whole file. Throws ConfigError("file:line: ...") on a malformed file (unterminated quote,
// a record whose field count differs from the header's, an empty or duplicated header name).
Table read_file(const std::string& path);
Table parse(std::string_view text, const std::string& origin);

// Field parsers; nullopt if the text is not exactly one value of the type (surrounding spaces allowed).
std::optional<float> parse_float(std::string_view s);
std::optional<double> parse_double(std::string_view s);
std::optional<std::int64_t> parse_int(std::string_view s);

// Writes `content` to `path` through a temporary file in the same directory and a rename, so a failed
// export never leaves a half-written file. Throws StoreError naming the path and the reason.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace s2d::db::csv
