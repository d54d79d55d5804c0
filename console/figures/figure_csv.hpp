// Each figure's data as CSV files (name, text): exactly the series figure_draw draws. Numbers are
// written in their shortest exact form (a float column reads back bit for bit), one header line each.
#pragma once
#include <string>
#include <vector>

#include "console/figures/figure_data.hpp"

namespace s2d::figures {

struct CsvFile {
  std::string name;  // e.g. "fig7.csv"
  std::string text;
};

std::vector<CsvFile> fig7_csv(const Fig7& f);
std::vector<CsvFile> fig8_csv(const Fig8& f);
std::vector<CsvFile> fig9_csv(const FigPair& f);
std::vector<CsvFile> fig10_csv(const FigPair& f);
std::vector<CsvFile> fig5_csv(const Fig5& f);
std::vector<CsvFile> fig1_csv(const Fig1& f);

// The CSV files of figure `name` (figure_names()) in the set; empty when it was skipped.
std::vector<CsvFile> figure_csv(const FigureSet& s, const std::string& name);

}  // namespace s2d::figures
