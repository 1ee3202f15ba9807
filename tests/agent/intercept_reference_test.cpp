// The intercept table's per-player reach model (precomputed drift term, atan2 skipped for
// targets surely within the turn tolerance) must give exactly what the one-target model gives:
// a reference copy of the original one-target code, run on many random players and balls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gliders/agent/intercept.h"
#include "gliders/core/angle.h"
#include "gliders/core/rng.h"
#include "skills_test_support.h"

namespace gliders::agent {
namespace {

// The reach model as it was before the intercept table precomputed anything (the reference).
int reference_reach_steps(const PlayerType& t, const ServerParams& sp, Vec2 pos, Vec2 vel, double body,
                          Vec2 target, double control, bool body_known, int cap) {
  constexpr double kTan12 = 0.21255656167002213;
  const double decay = t.player_decay;
  const Vec2 rel0 = target - pos;
  double dist = rel0.r();
  if (dist <= control) return 0;
  const double tol = control > kTan12 * dist ? std::atan2(control, dist) * kRad2Deg : 12.0;
  double angle = body_known ? AngleDeg(rel0.th() - body).abs() : 180.0;
  double speed = vel.r();
  int turns = body_known ? 0 : 1;
  while (angle > tol && turns < 6) {
    angle -= sp.maxmoment / (1.0 + t.inertia_moment * speed);
    speed *= decay;
    ++turns;
  }
  double decay_turns = 1.0;
  for (int i = 0; i < turns; ++i) decay_turns *= decay;
  const Vec2 drift = turns > 0 ? vel * ((1.0 - decay_turns) / (1.0 - decay)) : Vec2{};
  const Vec2 rel = target - (pos + drift);
  dist = rel.r() - control;
  if (dist <= 0.0) return turns;
  const Vec2 u = rel.with_length(1.0);
  double v = std::max(0.0, vel.dot(u) * decay_turns);
  const double accel = std::min(sp.max_dash_power * t.dash_power_rate * t.effort_max, sp.player_accel_max);
  const double vmax = t.player_speed_max;
  const bool holds_max = vmax * decay + accel >= vmax;
  double covered = 0.0;
  int k = 0;
  while (covered + 1e-9 < dist && k < 300 && turns + k <= cap) {
    const bool capped = v + accel >= vmax;
    v = std::min(v + accel, vmax);
    covered += v;
    v *= decay;
    ++k;
    if (capped && holds_max && covered + 1e-9 < dist) {
      k += static_cast<int>(std::ceil((dist - covered - 1e-9) / vmax));
      break;
    }
  }
  return turns + std::min(k, 300);
}

// The original table loop over the ball path with the reference model.
InterceptEntry reference_first_reach(const Scene& s, const PlayerType& t, Vec2 pos, Vec2 vel, double body,
                                     bool body_known, double control, int bonus, int max_steps) {
  const Vec2 bvel = s.ball.vel_count < 30 ? s.ball.vel : Vec2{};
  InterceptEntry e;
  for (int n = 0; n <= max_steps; ++n) {
    const Vec2 bp = ball_pos_after(s.ball.pos, bvel, n, s.sp.ball_decay);
    if (reach_steps_lower_bound(t, pos, vel, bp, control) - bonus > n) continue;
    const int r = reference_reach_steps(t, s.sp, pos, vel, body, bp, control, body_known, n + bonus + 1) - bonus;
    if (r <= n) {
      e.steps = n;
      e.point = bp;
      return e;
    }
  }
  e.steps = kUnknownCount;
  e.point = ball_pos_after(s.ball.pos, bvel, max_steps, s.sp.ball_decay);
  return e;
}

bool same(const InterceptEntry& a, const InterceptEntry& b) {
  return a.steps == b.steps && a.point.x == b.point.x && a.point.y == b.point.y;
}

TEST(InterceptReference, OneTargetModelUnchanged) {
  Rng rng(2026);
  const Scene s = testing::make_scene({0, 0}, 0.0, {0, 0});
  for (int i = 0; i < 20000; ++i) {
    const Vec2 pos = Vec2::polar(rng.drand(0.0, 30.0), rng.drand(-180.0, 180.0));
    const Vec2 vel = Vec2::polar(rng.drand(0.0, 1.0), rng.drand(-180.0, 180.0));
    // Bodies exactly at the 12-degree border too, where a shortcut would show.
    const Vec2 target = Vec2::polar(rng.drand(0.0, 40.0), rng.drand(-180.0, 180.0));
    double body = rng.drand(-400.0, 400.0);
    if (i % 4 == 0) body = (target - pos).th() + (i % 8 == 0 ? 12.0 : -12.0);
    const double control = rng.drand(0.0, 2.0);
    const bool known = i % 7 != 0;
    const int cap = i % 3 == 0 ? 1 << 20 : static_cast<int>(rng.drand(0.0, 40.0));
    ASSERT_EQ(player_reach_steps(s.self_type, s.sp, pos, vel, body, target, control, known, cap),
              reference_reach_steps(s.self_type, s.sp, pos, vel, body, target, control, known, cap))
        << "case " << i;
  }
}

TEST(InterceptReference, TableUnchanged) {
  Rng rng(77);
  for (int i = 0; i < 400; ++i) {
    Scene s = testing::make_scene({rng.drand(-50, 50), rng.drand(-30, 30)}, rng.drand(-180, 180),
                                  {rng.drand(-50, 50), rng.drand(-30, 30)},
                                  Vec2::polar(rng.drand(0.0, 3.0), rng.drand(-180, 180)));
    s.self.vel = Vec2::polar(rng.drand(0.0, 0.6), rng.drand(-180, 180));
    for (int u = 1; u <= 11; ++u) {
      PlayerObject m = testing::player(Team::Ours, u, {rng.drand(-50, 50), rng.drand(-30, 30)}, rng.drand(-180, 180));
      m.vel = Vec2::polar(rng.drand(0.0, 0.6), rng.drand(-180, 180));
      m.body_count = u % 3;
      // Some aimed straight at the ball's path, where the atan2 shortcut applies.
      if (u % 2 == 0) m.body = (s.ball.pos - m.pos).th() + rng.drand(-13.0, 13.0);
      if (u != s.self.unum) s.teammates.push_back(m);
      PlayerObject o = testing::player(Team::Theirs, u, {rng.drand(-50, 50), rng.drand(-30, 30)}, rng.drand(-180, 180));
      o.vel = Vec2::polar(rng.drand(0.0, 0.6), rng.drand(-180, 180));
      o.pos_count = u % 5;
      o.body_count = u % 3;
      s.opponents.push_back(o);
    }
    for (int max_steps : {30, 60}) {
      const InterceptTable table = intercept_table(s, max_steps);
      const double self_control = std::max(0.3, s.kickable_area() - 0.15);
      EXPECT_TRUE(same(table.self, reference_first_reach(s, s.self_type, s.self.pos, s.self.vel, s.self.body, true,
                                                         self_control, 0, max_steps)))
          << "scene " << i;
      ASSERT_EQ(table.teammates.size(), s.teammates.size());
      for (std::size_t k = 0; k < s.teammates.size(); ++k) {
        const PlayerObject& m = s.teammates[k];
        const PlayerType& t = s.type_of(m);
        EXPECT_TRUE(same(table.teammates[k], reference_first_reach(s, t, m.pos, m.vel, m.body, m.body_count < 2,
                                                                   t.kickable_area(s.sp) - 0.15, 0, max_steps)))
            << "scene " << i << " teammate " << m.unum;
      }
      ASSERT_EQ(table.opponents.size(), s.opponents.size());
      for (std::size_t k = 0; k < s.opponents.size(); ++k) {
        const PlayerObject& o = s.opponents[k];
        const PlayerType& t = s.type_of(o);
        EXPECT_TRUE(same(table.opponents[k], reference_first_reach(s, t, o.pos, o.vel, o.body, o.body_count < 2,
                                                                   t.kickable_area(s.sp), std::min(o.pos_count, 3),
                                                                   max_steps)))
            << "scene " << i << " opponent " << o.unum;
      }
    }
  }
}

}  // namespace
}  // namespace gliders::agent
