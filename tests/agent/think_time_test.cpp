// The think-time histogram: buckets tile the range, quantiles within a bucket's width.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "gliders/agent/think_time.h"

namespace gliders::agent {
namespace {

TEST(DurationHistogram, BucketsTileTheRange) {
  for (int b = 0; b + 1 < DurationHistogram::kBuckets; ++b) {
    EXPECT_EQ(DurationHistogram::bucket_upper(b), DurationHistogram::bucket_lower(b + 1)) << b;
    EXPECT_EQ(DurationHistogram::bucket_of(DurationHistogram::bucket_lower(b)), b) << b;
    EXPECT_EQ(DurationHistogram::bucket_of(DurationHistogram::bucket_upper(b) - 1), b) << b;
  }
  EXPECT_EQ(DurationHistogram::bucket_of(-5), 0);
  EXPECT_EQ(DurationHistogram::bucket_of(INT64_MAX), DurationHistogram::kBuckets - 1);
}

TEST(DurationHistogram, QuantilesWithinSixPercent) {
  DurationHistogram h;
  std::vector<std::int64_t> v;
  std::uint64_t x = 12345;
  for (int i = 0; i < 20000; ++i) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    const auto ns = static_cast<std::int64_t>(20000 + (x >> 40) % 3000000);  // 20 us .. 3 ms
    v.push_back(ns);
    h.add(ns);
  }
  std::sort(v.begin(), v.end());
  EXPECT_EQ(h.count(), 20000);
  EXPECT_EQ(h.max_ns(), v.back());
  EXPECT_EQ(h.quantile_ns(1.0), v.back());
  for (double q : {0.01, 0.5, 0.9, 0.99}) {
    const double exact = static_cast<double>(v[static_cast<std::size_t>(q * 20000) - 1]);
    EXPECT_NEAR(static_cast<double>(h.quantile_ns(q)), exact, exact * 0.0625) << q;
  }
  DurationHistogram a, b;
  a.add(100);
  b.add(1000000);
  a.merge(b);
  EXPECT_EQ(a.count(), 2);
  EXPECT_EQ(a.max_ns(), 1000000);
  EXPECT_EQ(DurationHistogram{}.quantile_ns(0.5), 0);
}

}  // namespace
}  // namespace gliders::agent
