// Cohen's kappa for two raters (Section 7.4: blind video coder against the trace criterion), with the
// large-sample standard error of Fleiss, Cohen & Everitt (1969) and its Wald interval.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "shared/analysis/stats/detail.hpp"
#include "shared/analysis/stats/stats.hpp"

namespace s2d::stats {

namespace {

// The asymptotic variance under the alternative (kappa need not be 0), so the interval is centred on
// the estimate; the null variance only serves a test of kappa = 0.
double fce_variance(const KappaResult& r, const std::vector<double>& rows, const std::vector<double>& cols) {
  const std::size_t k = r.table.size();
  const double nn = static_cast<double>(r.n);
  const double q = 1.0 - r.kappa;
  double a = 0.0, b = 0.0;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) {
      const double p = static_cast<double>(r.table[i][j]) / nn;
      if (p == 0.0) continue;
      if (i == j) {
        const double d = 1.0 - (rows[i] + cols[i]) * q;
        a += p * d * d;
      } else {
        const double s = cols[i] + rows[j];
        b += p * s * s;
      }
    }
  b *= q * q;
  const double c = r.kappa - r.pe * q;
  const double var = (a + b - c * c) / (nn * (1.0 - r.pe) * (1.0 - r.pe));
  return std::max(var, 0.0);  // 0 up to rounding at perfect agreement
}

void finish(KappaResult& r, double level) {
  detail::check_level("cohen_kappa", level);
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
  for (auto& v : rows) v /= nn;
  for (auto& v : cols) v /= nn;
  // Perfect agreement: the variance is 0, exactly rather than up to rounding.
  r.se = agree == n ? 0.0 : std::sqrt(fce_variance(r, rows, cols));
  r.level = level;
  const double z = detail::z_for_level(level);
  r.ci = {std::max(-1.0, r.kappa - z * r.se), std::min(1.0, r.kappa + z * r.se)};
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
  std::vector<std::string> categories;
  for (const auto& [name, i] : index) categories.push_back(name);
  std::vector<LabelPair> pairs;
  pairs.reserve(rater_a.size());
  for (std::size_t t = 0; t < rater_a.size(); ++t) pairs.push_back({rater_a[t], rater_b[t]});
  return cohen_kappa_over(pairs, categories);
}

KappaResult cohen_kappa(const std::vector<std::vector<std::int64_t>>& table, double level) {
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
  finish(r, level);
  return r;
}

KappaResult cohen_kappa_over(const std::vector<LabelPair>& pairs, const std::vector<std::string>& categories,
                             double level) {
  if (pairs.empty()) detail::bad("cohen_kappa", "no rated items");
  if (categories.empty()) detail::bad("cohen_kappa_over", "no categories");
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < categories.size(); ++i)
    if (!index.emplace(categories[i], i).second)
      detail::bad("cohen_kappa", "category '" + categories[i] + "' is listed twice");
  const auto at = [&](const std::string& label, const char* rater, std::size_t item) {
    const auto it = index.find(label);
    if (it == index.end()) {
      std::string list;
      for (const auto& c : categories) list += (list.empty() ? "" : ", ") + c;
      detail::bad("cohen_kappa", std::string("rater ") + rater + "'s label '" + label + "' of item " +
                                     std::to_string(item + 1) + " is not one of the categories (" + list +
                                     ")");
    }
    return it->second;
  };
  KappaResult r;
  r.categories = categories;
  r.table.assign(categories.size(), std::vector<std::int64_t>(categories.size(), 0));
  for (std::size_t t = 0; t < pairs.size(); ++t) ++r.table[at(pairs[t].a, "A", t)][at(pairs[t].b, "B", t)];
  finish(r, level);
  return r;
}

}  // namespace s2d::stats
