// The ablation CSV reader (every error names file, line and column) and the analysis' edge cases.
#include <gtest/gtest.h>

#include <string>

#include "shared/analysis/stats/ablation.hpp"
#include "shared/analysis/stats/ablation_json.hpp"
#include "shared/core/error.hpp"

namespace s2d::stats {
namespace {

const std::string kHeader = "rate_hz,speed_mps,cadence,overshoot,n\n";

std::string error_of(const std::string& text) {
  try {
    parse_ablation_csv(text, "cells.csv");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(AblationCsv, ParsesCellsInAnyColumnOrder) {
  auto cells = parse_ablation_csv(kHeader + "30,0.30,continuous,6,15\n30,0.30,settle,1,15\n", "x.csv");
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0].rate_hz, 30.0);
  EXPECT_EQ(cells[0].speed_mps, 0.30);
  EXPECT_EQ(cells[0].cadence, Cadence::kContinuous);
  EXPECT_EQ(cells[0].overshoot, 6);
  EXPECT_EQ(cells[0].n, 15);
  EXPECT_EQ(cells[1].cadence, Cadence::kSettle);
  EXPECT_EQ(cells[1].line, 3);
  EXPECT_NEAR(cells[0].dose_m(), 0.01, 1e-15);
  // Reordered columns, spaces, CRLF, a comment and blank lines.
  cells = parse_ablation_csv(
      "# Table 8\r\n n , cadence , overshoot , speed_mps , rate_hz \r\n\r\n15, settle, 0, 0.3, 20\r\n",
      "y.csv");
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].rate_hz, 20.0);
  EXPECT_EQ(cells[0].cadence, Cadence::kSettle);
  EXPECT_EQ(cells[0].n, 15);
  EXPECT_EQ(cells[0].line, 4);
}

TEST(AblationCsv, HeaderErrors) {
  EXPECT_EQ(error_of(""),
            "cells.csv: empty file (expected the header rate_hz,speed_mps,cadence,overshoot,n)");
  EXPECT_EQ(error_of(kHeader), "cells.csv: no cells after the header");
  EXPECT_EQ(
      error_of("rate_hz,speed_mps,cadence,overshoots,n\n"),
      "cells.csv:1: column 4: unknown header 'overshoots' (expected rate_hz,speed_mps,cadence,overshoot,n)");
  EXPECT_EQ(error_of("rate_hz,speed_mps,cadence,overshoot\n"),
            "cells.csv:1: header lacks column 'n' (expected rate_hz,speed_mps,cadence,overshoot,n)");
  EXPECT_EQ(error_of("rate_hz,speed_mps,cadence,overshoot,n,n\n"),
            "cells.csv:1: column 6: header 'n' appears twice");
}

TEST(AblationCsv, ValueErrorsNameLineAndColumn) {
  EXPECT_EQ(error_of(kHeader + "30,0.30,continuous,16,15\n"),
            "cells.csv:2: column 4 (overshoot): 16 exceeds n = 15");
  EXPECT_EQ(error_of(kHeader + "30,0.30,continuous,6\n"), "cells.csv:2: expected 5 fields, got 4");
  EXPECT_EQ(error_of(kHeader + "30,0.30,climb,6,15\n"),
            "cells.csv:2: column 3 (cadence): expected 'continuous' or 'settle', got 'climb'");
  EXPECT_EQ(error_of(kHeader + "abc,0.30,settle,6,15\n"),
            "cells.csv:2: column 1 (rate_hz): expected a number, got 'abc'");
  EXPECT_EQ(error_of(kHeader + "30,-0.3,settle,6,15\n"),
            "cells.csv:2: column 2 (speed_mps): must be positive and finite, got '-0.3'");
  EXPECT_EQ(error_of(kHeader + "30,inf,settle,6,15\n"),
            "cells.csv:2: column 2 (speed_mps): must be positive and finite, got 'inf'");
  EXPECT_EQ(error_of(kHeader + "30,0.3,settle,6,0\n"),
            "cells.csv:2: column 5 (n): must be positive, got '0'");
  EXPECT_EQ(error_of(kHeader + "30,0.3,settle,-1,15\n"),
            "cells.csv:2: column 4 (overshoot): must be non-negative, got '-1'");
  EXPECT_EQ(error_of(kHeader + "30,0.3,settle,1.5,15\n"),
            "cells.csv:2: column 4 (overshoot): expected a non-negative integer, got '1.5'");
  EXPECT_EQ(error_of(kHeader + "30,0.3,settle,1,\n"),
            "cells.csv:2: column 5 (n): expected a positive integer, got ''");
  EXPECT_EQ(error_of(kHeader + "30,0.30,settle,1,15\n20,0.3,settle,0,15\n30,0.3,settle,2,15\n"),
            "cells.csv:4: duplicate cell: 30 Hz, 0.3 m/s, settle already on line 2");
  // Reordered columns: the column number is the file's.
  EXPECT_EQ(error_of("n,overshoot,cadence,speed_mps,rate_hz\n5,6,settle,0.3,30\n"),
            "cells.csv:2: column 2 (overshoot): 6 exceeds n = 5");
}

TEST(AblationCsv, MissingFileIsAConfigError) {
  try {
    read_ablation_csv("/nonexistent/cells.csv");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/cells.csv: cannot open"), std::string::npos)
        << e.what();
  }
}

TEST(Ablation, MostCommonSpeedAndMissingPairs) {
  // Only the 0.35 m/s rate has both arms, but 0.30 m/s is the most common speed: no pooled tests.
  const auto cells = parse_ablation_csv(kHeader +
                                            "40,0.30,continuous,5,15\n30,0.30,continuous,6,15\n"
                                            "10,0.35,continuous,4,5\n10,0.35,settle,0,5\n",
                                        "z.csv");
  const AblationResult r = analyze_ablation(cells);
  EXPECT_EQ(r.most_common_speed_mps, 0.30);
  ASSERT_EQ(r.fisher_per_rate.size(), 1u);
  EXPECT_EQ(r.fisher_per_rate[0].speed_mps, 0.35);
  EXPECT_FALSE(r.pooled.has_value());
  const auto j = ablation_to_json(r);
  EXPECT_TRUE(j["pooled"].is_null());
  EXPECT_TRUE(j["cmh"].is_null());
  EXPECT_NE(format_ablation_text(r).find("no rate at the most common speed"), std::string::npos);
  ASSERT_TRUE(r.logistic.fit.has_value());
  EXPECT_EQ(r.logistic.n, 35);
}

TEST(Ablation, SeparatedContinuousCellsAreFlaggedNotFitted) {
  const auto cells = parse_ablation_csv(kHeader +
                                            "30,0.30,continuous,0,15\n20,0.30,continuous,0,15\n"
                                            "30,0.30,settle,0,15\n20,0.30,settle,0,15\n",
                                        "s.csv");
  const AblationResult r = analyze_ablation(cells);
  EXPECT_FALSE(r.logistic.fit.has_value());
  EXPECT_NE(r.logistic.error.find("all 0"), std::string::npos) << r.logistic.error;
  const auto j = ablation_to_json(r);
  EXPECT_TRUE(j["logistic"]["alpha"].is_null());
  EXPECT_TRUE(j["logistic"]["x_star"].is_null());
  EXPECT_EQ(j["logistic"]["n"], 30);
  EXPECT_NE(j["logistic"]["error"].get<std::string>().find("separat"), std::string::npos);
  // Zero events in both arms: Fisher p = 1, CMH undefined (variance 0) -> null in JSON.
  ASSERT_TRUE(r.pooled.has_value());
  EXPECT_NEAR(r.pooled->fisher_p, 1.0, 1e-15);
  EXPECT_TRUE(j["cmh"]["chi2_cc"].is_null());
  EXPECT_TRUE(j["cmh"]["mh_or"].is_null());
  EXPECT_NE(format_ablation_text(r).find("no fit:"), std::string::npos);
}

TEST(Ablation, NoContinuousCells) {
  const auto r = analyze_ablation(parse_ablation_csv(kHeader + "30,0.30,settle,1,15\n", "t.csv"));
  EXPECT_FALSE(r.logistic.fit.has_value());
  EXPECT_EQ(r.logistic.error, "no continuous cells to fit");
  EXPECT_TRUE(r.fisher_per_rate.empty());
}

TEST(Ablation, ValidatesCellsGivenDirectly) {
  AblationCell c;
  c.rate_hz = 30;
  c.speed_mps = 0.3;
  c.overshoot = 6;
  c.n = 5;
  EXPECT_THROW(analyze_ablation({c}), std::invalid_argument);
  c.n = 15;
  EXPECT_THROW(analyze_ablation({c, c}), std::invalid_argument);
  EXPECT_THROW(analyze_ablation({}), std::invalid_argument);
}

}  // namespace
}  // namespace s2d::stats
