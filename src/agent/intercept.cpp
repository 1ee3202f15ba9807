// Intercept table and player reach model (see intercept.h).
#include "gliders/agent/intercept.h"

#include <algorithm>
#include <cmath>

#include "gliders/core/angle.h"

namespace gliders::agent {

namespace {
double int_pow(double base, int n) {
  double r = 1.0;
  for (int i = 0; i < n; ++i) r *= base;
  return r;
}
// tan(12 deg): below this control/distance ratio the 12-degree turn tolerance wins, and the
// atan2 (a tenth of all agent time when it ran on every call) is not needed.
constexpr double kTan12 = 0.21255656167002213;
}  // namespace

int player_reach_steps(const PlayerType& t, const ServerParams& sp, Vec2 pos, Vec2 vel,
                       double body, Vec2 target, double control, bool body_known, int cap) {
  const double decay = t.player_decay;
  const Vec2 rel0 = target - pos;
  double dist = rel0.r();
  if (dist <= control) return 0;
  // turns needed to point the body at the target
  const double tol = control > kTan12 * dist ? std::atan2(control, dist) * kRad2Deg : 12.0;
  double angle = body_known ? AngleDeg(rel0.th() - body).abs() : 180.0;
  double speed = vel.r();
  int turns = body_known ? 0 : 1;
  while (angle > tol && turns < 6) {
    angle -= sp.maxmoment / (1.0 + t.inertia_moment * speed);
    speed *= decay;
    ++turns;
  }
  // drift while turning
  const double decay_turns = int_pow(decay, turns);
  const Vec2 drift = turns > 0 ? vel * ((1.0 - decay_turns) / (1.0 - decay)) : Vec2{};
  const Vec2 start = pos + drift;
  const Vec2 rel = target - start;
  dist = rel.r() - control;
  if (dist <= 0.0) return turns;
  const Vec2 u = rel.with_length(1.0);
  double v = std::max(0.0, vel.dot(u) * decay_turns);
  const double accel = std::min(sp.max_dash_power * t.dash_power_rate * t.effort_max, sp.player_accel_max);
  const double vmax = t.player_speed_max;
  // Once a dash is capped at vmax and the decayed speed plus one dash reaches vmax again, every
  // further step covers exactly vmax: finish in closed form instead of stepping.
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

InterceptTable intercept_table(const Scene& s, int max_steps) {
  InterceptTable table;
  const Vec2 bpos = s.ball.pos;
  const Vec2 bvel = s.ball.vel_count < 30 ? s.ball.vel : Vec2{};
  const double decay = s.sp.ball_decay;
  std::vector<Vec2> path(static_cast<std::size_t>(max_steps) + 1);
  for (int n = 0; n <= max_steps; ++n) path[static_cast<std::size_t>(n)] = ball_pos_after(bpos, bvel, n, decay);

  const auto first_reach = [&](const PlayerType& t, Vec2 pos, Vec2 vel, double body, bool body_known,
                               double control, int bonus) {
    InterceptEntry e;
    for (int n = 0; n <= max_steps; ++n) {
      const Vec2 bp = path[static_cast<std::size_t>(n)];
      if (reach_steps_lower_bound(t, pos, vel, bp, control) - bonus > n) continue;
      const int r = player_reach_steps(t, s.sp, pos, vel, body, bp, control, body_known, n + bonus + 1) - bonus;
      if (r <= n) {
        e.steps = n;
        e.point = bp;
        return e;
      }
    }
    e.steps = kUnknownCount;
    e.point = path.back();
    return e;
  };

  table.self = first_reach(s.self_type, s.self.pos, s.self.vel, s.self.body, true,
                           std::max(0.3, s.kickable_area() - 0.15), 0);
  table.self.unum = s.self.unum;
  table.teammate.steps = kUnknownCount;
  table.opponent.steps = kUnknownCount;
  for (const auto& m : s.teammates) {
    if (m.pos_count > 30) continue;
    const PlayerType& t = s.type_of(m);
    auto e = first_reach(t, m.pos, m.vel, m.body, m.body_count < 2, t.kickable_area(s.sp) - 0.15, 0);
    e.unum = m.unum;
    table.teammates.push_back(e);
    if (e.steps < table.teammate.steps) table.teammate = e;
  }
  for (const auto& o : s.opponents) {
    if (o.pos_count > 30) continue;
    const PlayerType& t = s.type_of(o);
    auto e = first_reach(t, o.pos, o.vel, o.body, o.body_count < 2, t.kickable_area(s.sp),
                         std::min(o.pos_count, 3));
    e.unum = o.unum;
    table.opponents.push_back(e);
    if (e.steps < table.opponent.steps) table.opponent = e;
  }
  return table;
}

std::optional<Act> body_intercept(const Scene& s, const InterceptTable& table) {
  if (s.kickable()) return std::nullopt;
  Vec2 target = table.self.point;
  // a ball that leaves the pitch: wait for it near the line instead of chasing outside
  target.x = std::clamp(target.x, -kPitchHalfLength - 2.0, kPitchHalfLength + 2.0);
  target.y = std::clamp(target.y, -kPitchHalfWidth - 2.0, kPitchHalfWidth + 2.0);
  GoToOptions opt;
  opt.dist_thr = std::max(0.3, s.kickable_area() - 0.3);
  opt.save_stamina = false;  // winning the ball is worth it
  auto act = go_to_point(s, target, opt);
  if (!act) {
    // at the point early: face the ball and wait
    if (auto t = turn_to_point(s, s.ball.pos, 20.0)) return t->named("intercept_wait");
    return Act::dash(0.0).named("intercept_wait");
  }
  return act->named("intercept");
}

}  // namespace gliders::agent
