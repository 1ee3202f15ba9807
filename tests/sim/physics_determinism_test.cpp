// Same seed + same commands -> identical World after N steps; another seed differs.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "physics_support.h"

using namespace gliders;
using namespace gliders::sim;
using namespace gliders::sim::test;

namespace {

std::uint64_t run(std::uint64_t seed, int steps) {
  World w = make_world(false, seed);
  for (int i = 0; i < kNumPlayers; ++i) w.player(i).pos = {-20.0 + 2.0 * (i % 11), i < 11 ? -3.0 : 3.0};
  w.ball.pos = {0.0, 0.0};
  Outbox out;
  for (int t = 0; t < steps; ++t) {
    for (int i = 0; i < kNumPlayers; ++i) {
      const int k = (t + i) % 5;
      char cmd[64];
      if (k == 0) std::snprintf(cmd, sizeof cmd, "(turn 40)");
      else if (k == 1) std::snprintf(cmd, sizeof cmd, "(dash 100 %d)", (i * 37) % 360 - 180);
      else if (k == 2) std::snprintf(cmd, sizeof cmd, "(kick 60 %d)", i * 10);
      else if (k == 3) std::snprintf(cmd, sizeof cmd, "(tackle 20)");
      else std::snprintf(cmd, sizeof cmd, "(dash 60)(turn_neck 30)");
      apply_player_datagram(w, i, cmd, out);
    }
    step(w, out);
  }
  return world_hash(w);
}

TEST(PhysicsDeterminism, SameSeedSameWorld) {
  const auto a = run(11, 200), b = run(11, 200);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, run(12, 200));
}

TEST(PhysicsDeterminism, HashSeesStateChanges) {
  World w = make_world();
  const auto h = world_hash(w);
  w.player(3).stamina -= 1.0;
  EXPECT_NE(h, world_hash(w));
}

}  // namespace
