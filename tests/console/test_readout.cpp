// The cursor readout is a zero-order hold: the value the channel last took at or before t.
#include <gtest/gtest.h>

#include "console/plot/readout.hpp"

namespace s2d::plot {
namespace {

const std::vector<double> kT{1.0, 2.0, 3.0};
const std::vector<float> kV{10, 20, 30};

TEST(Readout, BetweenSamplesHoldsThePreviousOneNotTheNearest) {
  EXPECT_EQ(*hold_value<float>(kT, kV, 2.9), 20);  // nearest would be 30
  EXPECT_EQ(*hold_value<float>(kT, kV, 1.01), 10);
}

TEST(Readout, AtASampleIsThatSample) {
  EXPECT_EQ(*hold_value<float>(kT, kV, 2.0), 20);
  EXPECT_EQ(*hold_value<float>(kT, kV, 3.0), 30);
}

TEST(Readout, BeforeTheFirstSampleThereIsNoValueAfterTheLastItHolds) {
  EXPECT_FALSE(hold_value<float>(kT, kV, 0.99).has_value());
  EXPECT_EQ(*hold_value<float>(kT, kV, 100.0), 30);
  EXPECT_FALSE(hold_index(std::span<const double>{}, 1.0).has_value());
}

TEST(Readout, UsesOnlyRowsBothArraysHave) {
  const std::vector<float> shorter{10, 20};  // a stream still loading: time may run ahead of values
  EXPECT_EQ(*hold_value<float>(kT, shorter, 5.0), 20);
}

}  // namespace
}  // namespace s2d::plot
