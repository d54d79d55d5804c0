#include "agent/sim/command_script.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "shared/core/error.hpp"

namespace s2d::sim {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\r')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    out.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

std::vector<ScriptRow> parse_command_script(const std::string& text, const std::string& origin) {
  std::vector<ScriptRow> rows;
  std::stringstream in(text);
  std::string line;
  int line_no = 0;
  bool header_seen = false;
  const std::vector<std::string> header{"t_s", "command", "vx", "vy", "vyaw"};
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const auto cells = split(line);
    if (!header_seen) {
      if (cells != header)
        throw ConfigError(fmt::format("{}:{}:1: expected the header 't_s,command,vx,vy,vyaw', found '{}'", origin,
                                      line_no, line));
      header_seen = true;
      continue;
    }
    if (cells.size() != 5)
      throw ConfigError(fmt::format("{}:{}:1: expected 5 columns, found {}", origin, line_no, cells.size()));
    auto col_of = [&](int c) {
      std::size_t col = 1;
      for (int i = 0; i < c; ++i) col += cells[i].size() + 1;
      return col;
    };
    auto number = [&](int c, const char* name) {
      const std::string& v = cells[c];
      std::size_t used = 0;
      double x = 0;
      try {
        x = std::stod(v, &used);
      } catch (...) {
        used = 0;
      }
      if (v.empty() || used != v.size() || !std::isfinite(x))
        throw ConfigError(fmt::format("{}:{}:{}: {} '{}' is not a finite number", origin, line_no, col_of(c), name, v));
      return x;
    };
    ScriptRow r{};
    r.t_s = number(0, "t_s");
    if (r.t_s < 0) throw ConfigError(fmt::format("{}:{}:1: t_s {} is negative", origin, line_no, r.t_s));
    if (!rows.empty() && r.t_s < rows.back().t_s)
      throw ConfigError(fmt::format("{}:{}:1: t_s {} goes back in time (previous row {})", origin, line_no, r.t_s,
                                    rows.back().t_s));
    const std::string& c = cells[1];
    if (c == "move") r.command.kind = SportCommandKind::move;
    else if (c == "stop") r.command.kind = SportCommandKind::stop_move;
    else if (c == "stand") r.command.kind = SportCommandKind::stand_up;
    else if (c == "balance") r.command.kind = SportCommandKind::balance_stand;
    else if (c == "damp") r.command.kind = SportCommandKind::damp;
    else
      throw ConfigError(fmt::format("{}:{}:{}: command '{}' is not one of: move, stop, stand, balance, damp", origin,
                                    line_no, col_of(1), c));
    r.command.vx_mps = number(2, "vx");
    r.command.vy_mps = number(3, "vy");
    r.command.vyaw_rps = number(4, "vyaw");
    if (r.command.vx_mps < SportLimits::vx_min_mps || r.command.vx_mps > SportLimits::vx_max_mps)
      throw ConfigError(fmt::format("{}:{}:{}: vx {} is outside the Go2's limits [-2.5, 3.8] m/s", origin, line_no,
                                    col_of(2), r.command.vx_mps));
    if (std::abs(r.command.vy_mps) > SportLimits::vy_max_mps)
      throw ConfigError(fmt::format("{}:{}:{}: vy {} is outside the Go2's limits [-1, 1] m/s", origin, line_no,
                                    col_of(3), r.command.vy_mps));
    if (std::abs(r.command.vyaw_rps) > SportLimits::vyaw_max_rps)
      throw ConfigError(fmt::format("{}:{}:{}: vyaw {} is outside the Go2's limits [-4, 4] rad/s", origin, line_no,
                                    col_of(4), r.command.vyaw_rps));
    rows.push_back(r);
  }
  if (!header_seen) throw ConfigError(fmt::format("{}: empty command script (needs the header t_s,command,vx,vy,vyaw)", origin));
  if (rows.empty()) throw ConfigError(fmt::format("{}: the command script has no rows", origin));
  return rows;
}

std::vector<ScriptRow> load_command_script(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(fmt::format("{}: cannot open the command script", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_command_script(ss.str(), path);
}

}  // namespace s2d::sim
