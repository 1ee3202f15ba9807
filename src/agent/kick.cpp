// One-step and multi-step kicks (see kick.h).
#include "gliders/agent/kick.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gliders/core/angle.h"

namespace gliders::agent {

double max_kick_accel(const Scene& s, Vec2 self, double body, Vec2 ball) {
  return std::min(kick_rate(s.self_type, s.sp, self, body, ball) * s.sp.maxpower, s.sp.ball_accel_max);
}

std::optional<Act> one_step_kick(const Scene& s, Vec2 self_pos, Vec2 ball_pos, Vec2 ball_vel,
                                 Vec2 target_vel) {
  if (target_vel.r() > s.sp.ball_speed_max + 1e-6) return std::nullopt;
  const Vec2 accel = target_vel - ball_vel;
  const double rate = kick_rate(s.self_type, s.sp, self_pos, s.self.body, ball_pos);
  if (rate <= 0.0) return std::nullopt;
  if (accel.r() > s.sp.ball_accel_max + 1e-6) return std::nullopt;
  const double power = accel.r() / rate;
  if (power > s.sp.maxpower + 1e-6) return std::nullopt;
  return Act::kick(std::min(power, s.sp.maxpower), normalize_deg(accel.th() - s.self.body));
}

namespace {

/// Largest speed x along unit `u` with |x u - bvel| <= amax, capped at vmax; -1 if none.
double max_speed_along(Vec2 u, Vec2 bvel, double amax, double vmax) {
  const double b = u.dot(bvel);
  const double disc = amax * amax - bvel.r2() + b * b;
  if (disc < 0.0) return -1.0;
  const double x = b + std::sqrt(disc);
  if (x < 0.0) return -1.0;
  return std::min(x, vmax);
}

std::vector<Vec2> ring_points(const Scene& s, Vec2 center) {
  std::vector<Vec2> pts;
  const double inner = s.self_type.player_size + s.sp.ball_size + 0.15;
  const double outer = s.kickable_area() - 0.15;
  for (int r = 0; r < 3; ++r) {
    const double rad = inner + (outer - inner) * (r + 0.5) / 3.0;
    for (int a = 0; a < 24; ++a) pts.push_back(center + Vec2::polar(rad, s.self.body + a * 15.0));
  }
  return pts;
}

bool safe_from_opponents(const Scene& s, Vec2 q, int steps_ahead, double margin) {
  for (const auto& o : s.opponents) {
    if (o.pos_count > 5) continue;
    const Vec2 op = o.pos + o.vel * static_cast<double>(steps_ahead);
    const double reach = s.default_type.kickable_area(s.sp) + margin +
                         s.default_type.real_speed_max(s.sp) * (steps_ahead - 1);
    if (op.dist(q) < reach) return false;
  }
  return true;
}

}  // namespace

double max_one_step_speed(const Scene& s, double dir) {
  const double amax = max_kick_accel(s, s.self.pos, s.self.body, s.ball.pos);
  return std::max(0.0, max_speed_along(AngleDeg(dir).unit(), s.ball.vel, amax, s.sp.ball_speed_max));
}

std::optional<KickResult> smart_kick(const Scene& s, Vec2 target, double speed,
                                     const SmartKickOptions& opt) {
  if (!s.kickable()) return std::nullopt;
  speed = std::min(speed, s.sp.ball_speed_max);
  const double dir = (target - s.ball.pos).th();
  const Vec2 u = AngleDeg(dir).unit();
  const double pd = s.self_type.player_decay, bd = s.sp.ball_decay;

  std::optional<KickResult> best;
  // Multi-step plans must be exact with a margin: the direction to the target shifts a
  // little as the ball moves round the player, and the plan is recomputed every cycle.
  const auto ok = [&](const KickResult& r) {
    return r.speed_error <= opt.speed_tolerance * (r.steps == 1 ? 1.0 : 0.4);
  };
  const auto consider = [&](const Act& first, int steps, double achieved) {
    KickResult r{first, steps, u * achieved, std::fabs(achieved - speed)};
    if (!best) { best = r; return; }
    const bool r_ok = ok(r), b_ok = ok(*best);
    if (r_ok != b_ok) { if (r_ok) best = r; return; }
    if (r_ok && r.steps != best->steps) { if (r.steps < best->steps) best = r; return; }
    if (r.speed_error < best->speed_error - 1e-9) best = r;
  };

  // 1 step
  const double amax0 = max_kick_accel(s, s.self.pos, s.self.body, s.ball.pos);
  {
    const double x = max_speed_along(u, s.ball.vel, amax0, speed);
    if (x >= 0.0)
      if (auto k = one_step_kick(s, s.self.pos, s.ball.pos, s.ball.vel, u * x)) consider(*k, 1, x);
  }
  if (best && ok(*best)) return best;
  if (opt.max_steps < 2) return best;

  // 2 and 3 steps through intermediate points
  const Vec2 self1 = s.self.pos + s.self.vel;
  const Vec2 self2 = self1 + s.self.vel * pd;
  const auto pts1 = ring_points(s, self1);
  for (const Vec2 q1 : pts1) {
    const Vec2 v1 = q1 - s.ball.pos;
    const auto k1 = one_step_kick(s, s.self.pos, s.ball.pos, s.ball.vel, v1);
    if (!k1 || !safe_from_opponents(s, q1, 1, opt.opponent_margin)) continue;
    const Vec2 bv1 = v1 * bd;
    const double a1 = max_kick_accel(s, self1, s.self.body, q1);
    const double x2 = max_speed_along(u, bv1, a1, speed);
    if (x2 >= 0.0) consider(*k1, 2, x2);
    if (opt.max_steps < 3 || (best && ok(*best) && best->steps <= 2)) continue;
    for (const Vec2 q2 : ring_points(s, self2)) {
      const Vec2 v2 = q2 - q1;
      if (v2.r() > s.sp.ball_speed_max || (v2 - bv1).r() > a1 + 1e-9) continue;
      if (!safe_from_opponents(s, q2, 2, opt.opponent_margin)) continue;
      const double a2 = max_kick_accel(s, self2, s.self.body, q2);
      const double x3 = max_speed_along(u, v2 * bd, a2, speed);
      if (x3 >= 0.0) consider(*k1, 3, x3);
    }
  }
  return best;
}

bool heads_into_our_goal(const ServerParams& sp, Vec2 pos, Vec2 vel, double margin) {
  constexpr double kLineX = -52.5;
  for (int n = 0; n < 80 && vel.r() > 0.05; ++n) {
    const Vec2 next = pos + vel;
    if (next.x < kLineX) {
      const double t = (kLineX - pos.x) / (next.x - pos.x);
      return std::fabs(pos.y + (next.y - pos.y) * t) < sp.goal_width / 2.0 + margin;
    }
    pos = next;
    vel *= sp.ball_decay;
  }
  return false;
}

std::optional<Act> deflect_kick(const Scene& s) {
  if (!s.kickable()) return std::nullopt;
  const double rate = kick_rate(s.self_type, s.sp, s.self.pos, s.self.body, s.ball.pos);
  if (rate <= 0.0) return std::nullopt;
  const double accel = std::min(rate * s.sp.maxpower, s.sp.ball_accel_max);
  double best_dir = 0.0, best_score = -1e9;
  for (int i = -18; i < 18; ++i) {
    const double dir = i * 10.0;
    Vec2 v = s.ball.vel + Vec2::polar(accel, s.self.body + dir);
    if (v.r() > s.sp.ball_speed_max) v = v.with_length(s.sp.ball_speed_max);
    const double score = v.x - (heads_into_our_goal(s.sp, s.ball.pos, v) ? 1000.0 : 0.0);
    if (score > best_score) {
      best_score = score;
      best_dir = dir;
    }
  }
  return Act::kick(s.sp.maxpower, best_dir).named("deflect");
}

std::optional<Act> stop_ball(const Scene& s) {
  if (!s.kickable()) return std::nullopt;
  if (auto k = one_step_kick(s, s.self.pos, s.ball.pos, s.ball.vel, {0.0, 0.0})) return k->named("stop_ball");
  const double rate = kick_rate(s.self_type, s.sp, s.self.pos, s.self.body, s.ball.pos);
  if (rate <= 0.0) return std::nullopt;
  return Act::kick(s.sp.maxpower, normalize_deg((-s.ball.vel).th() - s.self.body)).named("stop_ball");
}

std::optional<Act> hold_ball(const Scene& s) {
  if (!s.kickable()) return std::nullopt;
  const Vec2 self1 = s.self.pos + s.self.vel;
  std::optional<Act> best;
  double best_score = -1e9;
  const double rad = (s.self_type.player_size + s.sp.ball_size + s.kickable_area()) / 2.0;
  for (int a = 0; a < 24; ++a) {
    const Vec2 q = self1 + Vec2::polar(rad, s.self.body + a * 15.0);
    // the ball should rest at q: kick so that it arrives with (almost) no speed left
    const Vec2 v = (q - s.ball.pos);
    auto k = one_step_kick(s, s.self.pos, s.ball.pos, s.ball.vel, v);
    if (!k) continue;
    double score = 0.0;
    double nearest = 50.0;
    for (const auto& o : s.opponents)
      if (o.pos_count < 10) nearest = std::min(nearest, o.pos.dist(q));
    score = nearest - 0.5 * v.r();
    if (score > best_score) { best_score = score; best = k->named("hold_ball"); }
  }
  if (!best) return stop_ball(s);
  return best;
}

}  // namespace gliders::agent
