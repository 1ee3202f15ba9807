// The statistics of the several-game kick measurement (paired_ratio.h).
#include "paired_ratio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using netem_stats::paired_ratio;

TEST(PairedRatio, AnExactRatioHasAnIntervalOfNoWidth) {
  const std::vector<double> a = {40, 20, 60, 30};
  const std::vector<double> b = {20, 10, 30, 15};
  const auto r = paired_ratio(a, b);
  EXPECT_EQ(r.rounds, 4);
  EXPECT_DOUBLE_EQ(r.pooled, 0.5);
  EXPECT_NEAR(r.pooled_lo, 0.5, 1e-12);
  EXPECT_NEAR(r.pooled_hi, 0.5, 1e-12);
  EXPECT_NEAR(r.delta_lo, 0.5, 1e-12);
  EXPECT_NEAR(r.delta_hi, 0.5, 1e-12);
  EXPECT_NEAR(r.mean_ratio, 0.5, 1e-12);
  EXPECT_NEAR(r.sd_ratio, 0.0, 1e-12);
}

TEST(PairedRatio, PooledIsTheRatioOfTheTotalsAndTheMeanOfRatiosDiffers) {
  // One round with few kicks at p = 0 and a large ratio pulls the mean of the ratios up, not
  // the pooled ratio.
  const std::vector<double> a = {10, 50, 40};
  const std::vector<double> b = {20, 25, 20};
  const auto r = paired_ratio(a, b);
  EXPECT_DOUBLE_EQ(r.pooled, 65.0 / 100.0);
  EXPECT_DOUBLE_EQ(r.mean_ratio, (2.0 + 0.5 + 0.5) / 3.0);
  EXPECT_DOUBLE_EQ(r.min_ratio, 0.5);
  EXPECT_DOUBLE_EQ(r.max_ratio, 2.0);
  EXPECT_NEAR(r.sd_ratio, std::sqrt(((2.0 - 1.0) * (2.0 - 1.0) + 2 * 0.25) / 2.0), 1e-12);
  // Delta method by hand: means 100/3 and 65/3; sample (co)variances of a and b.
  const double ma = 100.0 / 3, mb = 65.0 / 3, R = 0.65;
  double vaa = 0, vbb = 0, vab = 0;
  for (int i = 0; i < 3; ++i) {
    vaa += (a[i] - ma) * (a[i] - ma) / 2;
    vbb += (b[i] - mb) * (b[i] - mb) / 2;
    vab += (a[i] - ma) * (b[i] - mb) / 2;
  }
  const double se = std::sqrt((vbb - 2 * R * vab + R * R * vaa) / (3 * ma * ma));
  EXPECT_NEAR(r.delta_lo, R - 1.96 * se, 1e-12);
  EXPECT_NEAR(r.delta_hi, R + 1.96 * se, 1e-12);
  // The bootstrap interval lies within what resampling can give (all rounds like the lowest
  // or like the highest ratio) and around the estimate.
  EXPECT_GE(r.pooled_lo, 0.5);
  EXPECT_LE(r.pooled_hi, 2.0);
  EXPECT_LT(r.pooled_lo, r.pooled);
  EXPECT_GT(r.pooled_hi, r.pooled);
  EXPECT_LT(r.mean_ratio_lo, r.mean_ratio);
  EXPECT_GT(r.mean_ratio_hi, r.mean_ratio);
}

TEST(PairedRatio, TheSameSeedGivesTheSameIntervalsAndMoreRoundsANarrowerOne) {
  std::vector<double> a, b;
  for (int i = 0; i < 8; ++i) {
    a.push_back(30 + 5 * (i % 4));
    b.push_back(20 + 7 * ((i * 3) % 5));
  }
  const auto r1 = paired_ratio(a, b, 5);
  const auto r2 = paired_ratio(a, b, 5);
  EXPECT_EQ(r1.pooled_lo, r2.pooled_lo);
  EXPECT_EQ(r1.pooled_hi, r2.pooled_hi);
  std::vector<double> a4 = a, b4 = b;
  for (int k = 0; k < 3; ++k) {
    a4.insert(a4.end(), a.begin(), a.end());
    b4.insert(b4.end(), b.begin(), b.end());
  }
  const auto r4 = paired_ratio(a4, b4, 5);
  EXPECT_DOUBLE_EQ(r4.pooled, r1.pooled);
  EXPECT_LT(r4.pooled_hi - r4.pooled_lo, r1.pooled_hi - r1.pooled_lo);
  EXPECT_LT(r4.delta_hi - r4.delta_lo, r1.delta_hi - r1.delta_lo);
}

TEST(PairedRatio, RoundsWithoutKicksAtPZeroHaveNoRatioOfTheirOwn) {
  const auto r = paired_ratio({0, 40}, {5, 20});
  EXPECT_DOUBLE_EQ(r.pooled, 25.0 / 40.0);
  EXPECT_DOUBLE_EQ(r.mean_ratio, 0.5);
  const auto none = paired_ratio({0, 0}, {1, 2});
  EXPECT_EQ(none.pooled, 0.0);
}
