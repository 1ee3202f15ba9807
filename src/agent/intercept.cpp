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
// cos(12 deg) plus a margin far above the rounding of the atan2 path: a target whose direction
// passes this test is within the 12-degree tolerance for certain, so no turn and no atan2.
constexpr double kCos12Sure = 0.97814760073380569 + 1e-9;

// Everything of player_reach_steps that depends on the player only, computed once for the many
// targets of an intercept table. steps() does the same arithmetic in the same order as the
// one-shot model always did (results bit for bit the same), except that a target surely within
// the turn tolerance skips the atan2.
class Reacher {
 public:
  Reacher(const PlayerType& t, const ServerParams& sp, Vec2 pos, Vec2 vel, double body, double control,
          bool body_known, bool with_body_unit)
      : t_(t), sp_(sp), pos_(pos), vel_(vel), body_(body), control_(control), body_known_(body_known),
        speed_(vel.r()),
        vel_term_(speed_ / (1.0 - t.player_decay)),
        accel_(std::min(sp.max_dash_power * t.dash_power_rate * t.effort_max, sp.player_accel_max)) {
    if (with_body_unit && body_known) {
      body_unit_ = {std::cos(body * kDeg2Rad), std::sin(body * kDeg2Rad)};
      has_body_unit_ = true;
    }
  }

  /// reach_steps_lower_bound(t, pos, vel, target, control) > n; ceil(x) > n is x > n for an
  /// integer n (and the ceil is a dozen instructions without SSE4.1).
  bool lower_bound_exceeds(Vec2 target, int n) const {
    const double reach = pos_.dist(target) - control_ - vel_term_;
    if (!(reach > 0.0)) return false;  // the bound is 0 (also for NaN)
    return reach / t_.player_speed_max - 1e-6 > static_cast<double>(n);
  }

  int steps(Vec2 target, int cap) const {
    const double decay = t_.player_decay;
    const Vec2 rel0 = target - pos_;
    double dist = rel0.r();
    if (dist <= control_) return 0;
    // turns needed to point the body at the target
    int turns = body_known_ ? 0 : 1;
    const bool wide_tolerance = control_ > kTan12 * dist;
    const bool surely_facing = has_body_unit_ && !wide_tolerance && rel0.dot(body_unit_) > dist * kCos12Sure;
    if (!surely_facing) {
      const double tol = wide_tolerance ? std::atan2(control_, dist) * kRad2Deg : 12.0;
      double angle = body_known_ ? AngleDeg(rel0.th() - body_).abs() : 180.0;
      double speed = speed_;
      while (angle > tol && turns < 6) {
        angle -= sp_.maxmoment / (1.0 + t_.inertia_moment * speed);
        speed *= decay;
        ++turns;
      }
    }
    // drift while turning
    const double decay_turns = int_pow(decay, turns);
    const Vec2 drift = turns > 0 ? vel_ * ((1.0 - decay_turns) / (1.0 - decay)) : Vec2{};
    const Vec2 start = pos_ + drift;
    const Vec2 rel = target - start;
    dist = rel.r() - control_;
    if (dist <= 0.0) return turns;
    const Vec2 u = rel.with_length(1.0);
    double v = std::max(0.0, vel_.dot(u) * decay_turns);
    const double vmax = t_.player_speed_max;
    // Once a dash is capped at vmax and the decayed speed plus one dash reaches vmax again, every
    // further step covers exactly vmax: finish in closed form instead of stepping.
    const bool holds_max = vmax * decay + accel_ >= vmax;
    double covered = 0.0;
    int k = 0;
    while (covered + 1e-9 < dist && k < 300 && turns + k <= cap) {
      const bool capped = v + accel_ >= vmax;
      v = std::min(v + accel_, vmax);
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

 private:
  const PlayerType& t_;
  const ServerParams& sp_;
  Vec2 pos_, vel_;
  double body_, control_;
  bool body_known_;
  double speed_;     // |vel|
  double vel_term_;  // the lower bound's drift: |vel| / (1 - decay)
  double accel_;     // one full-power dash
  bool has_body_unit_ = false;
  Vec2 body_unit_;
};
}  // namespace

int player_reach_steps(const PlayerType& t, const ServerParams& sp, Vec2 pos, Vec2 vel,
                       double body, Vec2 target, double control, bool body_known, int cap) {
  // One target: the body's unit vector would cost as much as the atan2 it saves.
  return Reacher(t, sp, pos, vel, body, control, body_known, false).steps(target, cap);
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
    const Reacher reacher(t, s.sp, pos, vel, body, control, body_known, true);
    for (int n = 0; n <= max_steps; ++n) {
      const Vec2 bp = path[static_cast<std::size_t>(n)];
      if (reacher.lower_bound_exceeds(bp, n + bonus)) continue;
      const int r = reacher.steps(bp, n + bonus + 1) - bonus;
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
