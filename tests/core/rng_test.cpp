#include <gtest/gtest.h>

#include "gliders/core/rng.h"

namespace gliders {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.drand(-1, 1), b.drand(-1, 1));
}

TEST(Rng, PurposesAreIndependentStreams) {
  Rng a = Rng::derive(7, "physics"), b = Rng::derive(7, "see");
  int same = 0;
  for (int i = 0; i < 100; ++i) same += a.irand(1000) == b.irand(1000);
  EXPECT_LT(same, 5);
  Rng c = Rng::derive(7, "physics");
  Rng d = Rng::derive(7, "physics");
  EXPECT_EQ(c.irand(1 << 30), d.irand(1 << 30));
}

TEST(Rng, EmptyRangeDoesNotDraw) {
  Rng a(1), b(1);
  EXPECT_EQ(a.drand(0.5, 0.5), 0.5);
  EXPECT_EQ(a.irand(1), 0);
  EXPECT_EQ(a.drand(0, 1), b.drand(0, 1));  // a's engine was not advanced by the shortcuts
}

TEST(Rng, ReversedBoundsAreSwapped) {
  Rng a(3);
  for (int i = 0; i < 100; ++i) {
    const double v = a.drand(2.0, -2.0);
    EXPECT_GE(v, -2.0);
    EXPECT_LT(v, 2.0);
  }
}

}  // namespace
}  // namespace gliders
