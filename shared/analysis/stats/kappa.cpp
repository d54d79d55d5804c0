// Cohen's kappa for two raters (Section 7.4: blind video coder against the trace criterion).
#include <algorithm>
#include <map>
#include <string>

#include "shared/analysis/stats/detail.hpp"
#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {

namespace {

void finish(KappaResult& r) {
  const std::size_t k = r.table.size();
  std::int64_t n = 0, agree = 0;
  std::vector<double> rows(k, 0.0), cols(k, 0.0);
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      const std::int64_t v = r.table[i][j];
      n += v;
      rows[i] += static_cast<double>(v);
      cols[j] += static_cast<double>(v);
      if (i == j) agree += v;
    }
  }
  if (n <= 0) detail::bad("cohen_kappa", "no rated items");
  r.n = n;
  const double nn = static_cast<double>(n);
  r.po = static_cast<double>(agree) / nn;
  r.pe = 0.0;
  for (std::size_t i = 0; i < k; ++i) r.pe += rows[i] * cols[i] / (nn * nn);
  if (r.pe >= 1.0) {
    const auto only = static_cast<std::size_t>(std::max_element(rows.begin(), rows.end()) - rows.begin());
    throw std::domain_error("cohen_kappa: both raters used the single category '" + r.categories[only] +
                            "' for every item; kappa is undefined (expected agreement 1)");
  }
  r.kappa = (r.po - r.pe) / (1.0 - r.pe);
}

}  // namespace

KappaResult cohen_kappa(const std::vector<std::string>& rater_a, const std::vector<std::string>& rater_b) {
  if (rater_a.size() != rater_b.size()) {
    detail::bad("cohen_kappa", "rater A labelled " + std::to_string(rater_a.size()) + " items, rater B " +
                                   std::to_string(rater_b.size()));
  }
  if (rater_a.empty()) detail::bad("cohen_kappa", "no rated items");
  std::map<std::string, std::size_t> index;
  for (const auto& s : rater_a) index.emplace(s, 0);
  for (const auto& s : rater_b) index.emplace(s, 0);
  KappaResult r;
  for (auto& [name, i] : index) {
    i = r.categories.size();
    r.categories.push_back(name);
  }
  r.table.assign(r.categories.size(), std::vector<std::int64_t>(r.categories.size(), 0));
  for (std::size_t t = 0; t < rater_a.size(); ++t) ++r.table[index.at(rater_a[t])][index.at(rater_b[t])];
  finish(r);
  return r;
}

KappaResult cohen_kappa(const std::vector<std::vector<std::int64_t>>& table) {
  if (table.empty()) detail::bad("cohen_kappa", "empty table");
  KappaResult r;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i].size() != table.size()) {
      detail::bad("cohen_kappa", "the table is not square: row " + std::to_string(i + 1) + " has " +
                                     std::to_string(table[i].size()) + " entries, expected " +
                                     std::to_string(table.size()));
    }
    for (std::int64_t v : table[i]) detail::check_count("cohen_kappa", "a table entry", v);
    r.categories.push_back(std::to_string(i));
  }
  r.table = table;
  finish(r);
  return r;
}

}  // namespace s2d::stats
