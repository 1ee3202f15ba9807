// Goalie skills (see goalie.h).
#include "gliders/agent/goalie.h"

#include <algorithm>
#include <cmath>

#include "gliders/agent/decision.h"
#include "gliders/agent/intercept.h"
#include "gliders/agent/kick.h"
#include "gliders/core/angle.h"

namespace gliders::agent {

Vec2 goalie_position(const Scene& s) {
  const Vec2 goal{-kPitchHalfLength, 0.0};
  const double post_y = s.sp.goal_width / 2.0;
  const Vec2 ball = s.ball.pos;
  // further out when the ball is far (he has time to come back), nearer the line when it is
  // close; a step out narrows the angle a close shot can beat him at
  const double depth = std::clamp(ball.dist(goal) * 0.18, 1.5, 5.0);
  const double line_x = -kPitchHalfLength + depth;
  if (ball.x <= line_x + 0.5) {
    // the ball level with him or behind: guard the near post
    const double y = std::copysign(post_y - 0.6, ball.y);
    return {-kPitchHalfLength + 0.6, y};
  }
  // on the bisector of the angle the goal mouth spans at the ball: equally far from both
  // shooting lanes along the posts
  const Vec2 to_near = (Vec2{-kPitchHalfLength, -post_y} - ball).with_length(1.0);
  const Vec2 to_far = (Vec2{-kPitchHalfLength, post_y} - ball).with_length(1.0);
  const Vec2 dir = to_near + to_far;
  Vec2 p{line_x, 0.0};
  if (dir.x < -1e-6) {
    const double t = (line_x - ball.x) / dir.x;
    p.y = ball.y + dir.y * t;
  }
  p.y = std::clamp(p.y, -post_y + 0.6, post_y - 0.6);
  return p;
}

std::optional<Act> goalie_catch(const Scene& s, bool back_pass_risk) {
  using P = PlayModeType;
  const bool penalty = s.mode.type == P::PenaltyReady || s.mode.type == P::PenaltyTaken;
  if (!s.self.goalie || !(s.mode.is_play_on() || penalty) || back_pass_risk) return std::nullopt;
  if (s.self.catch_ban > 0) return std::nullopt;
  const Vec2 b = s.ball.pos;
  if (!(b.x < -kPenaltyAreaX && std::fabs(b.y) < kPenaltyAreaHalfWidth)) return std::nullopt;
  const double dist = b.dist(s.self.pos);
  // the catch area is a rectangle (reliable length along the catch direction, catch_area_w
  // across): a ball beyond its length is still inside near a corner, caught by aiming aside
  const double len = s.self_type.reliable_catchable_length(s.sp);
  const double half_w = s.sp.catchable_area_w / 2.0 - 0.05;
  if (dist > std::hypot(len, half_w) - 0.02) return std::nullopt;
  double aside = 0.0;
  if (dist > len - 0.02) aside = std::asin(std::min(1.0, half_w / dist)) * kRad2Deg;
  double dir = normalize_deg((b - s.self.pos).th() - s.self.body);
  dir = dir + (dir > 0.0 ? -aside : aside);
  if (dir < s.sp.min_catch_angle || dir > s.sp.max_catch_angle) return std::nullopt;
  return Act::catch_ball(dir).named("catch");
}

std::optional<ShotSave> shot_save_point(const Scene& s) {
  if (!s.self.goalie || s.ball.vel_count > 2 || s.ball.vel.r() < 0.5) return std::nullopt;
  const double mouth = s.sp.goal_width / 2.0 + 1.0;  // a shot at the post may still go in
  constexpr int kMaxSteps = 40;
  Vec2 path[kMaxSteps + 1];
  Vec2 p = s.ball.pos, v = s.ball.vel;
  int line_step = 0;
  for (int n = 1; n <= kMaxSteps; ++n) {
    p += v;
    v *= s.sp.ball_decay;
    path[n] = p;
    if (p.x < -kPitchHalfLength) {
      line_step = n;
      break;
    }
    if (std::fabs(p.y) > kPitchHalfWidth || v.r() < 0.05) return std::nullopt;
  }
  if (line_step == 0) return std::nullopt;
  // where the path crosses the goal line
  const Vec2 a = line_step > 1 ? path[line_step - 1] : s.ball.pos, b = path[line_step];
  const double t = (-kPitchHalfLength - a.x) / (b.x - a.x);
  if (std::fabs(a.y + (b.y - a.y) * t) > mouth) return std::nullopt;
  // the catch reaches a ball a little beyond the reliable length near the rectangle's corner,
  // but the reliable length is what succeeds every time
  const double reach = s.self_type.reliable_catchable_length(s.sp) - 0.1;
  std::optional<ShotSave> best;
  for (int n = 1; n < line_step; ++n) {
    const Vec2 q = path[n];
    if (!(q.x < -kPenaltyAreaX && std::fabs(q.y) < kPenaltyAreaHalfWidth)) continue;
    const int r = player_reach_steps(s.self_type, s.sp, s.self.pos, s.self.vel, s.self.body, q, reach, true, n + 10);
    if (r <= n) return ShotSave{q, n, r, true};
    // no catch in time: the path point nearest to him, where the less reliable part of the
    // catch area or his body may still stop it
    if (!best || q.dist(s.self.pos) < best->point.dist(s.self.pos)) best = ShotSave{q, n, r, false};
  }
  if (!best) {
    // no path point in our area before the line (it crosses next step, or from outside the
    // area): where the ball is now
    const Vec2 q = line_step > 1 ? path[line_step - 1] : s.ball.pos;
    best = ShotSave{q, line_step - 1, 0, false};
  }
  return best;
}

std::optional<Act> goalie_save(const Scene& s) {
  const auto save = shot_save_point(s);
  if (!save) return std::nullopt;
  GoToOptions opt;
  opt.dist_thr = 0.3;
  opt.save_stamina = false;
  opt.max_power = s.sp.max_dash_power;
  if (auto g = go_to_point(s, save->point, opt)) return g->named(save->reachable ? "goalie_save" : "goalie_dive");
  if (auto t = turn_to_point(s, s.ball.pos, 30.0)) return t->named("goalie_save_face");
  return Act{}.named("goalie_save_wait");
}

std::optional<Act> goalie_stance(const Scene& s) {
  // a shot goes past him to one side: dashing along his body is the fastest way there, so the
  // body stands across the ball's line (the nearer of the two ways round); the neck keeps the
  // ball in view
  const double to_ball = (s.ball.pos - s.self.pos).th();
  const double left = normalize_deg(to_ball + 90.0), right = normalize_deg(to_ball - 90.0);
  const double want = std::fabs(normalize_deg(left - s.self.body)) <= std::fabs(normalize_deg(right - s.self.body)) ? left : right;
  const double angle = normalize_deg(want - s.self.body);
  if (std::fabs(angle) <= 15.0) return std::nullopt;
  const double m = turn_moment_for(s.self_type, angle, s.self.vel.r());
  return Act::turn(std::clamp(m, s.sp.minmoment, s.sp.maxmoment));
}

Act goalie_free_kick(const Scene& s, const GoalieFreeKickState& st, int wait) {
  // one move to the side with fewer opponents, to the edge of the penalty area
  if (st.moves_done == 0 && st.mode_cycles >= 2) {
    int top = 0, bottom = 0;
    for (const auto& o : s.opponents)
      if (o.pos.x < -20.0) (o.pos.y < 0 ? top : bottom) += 1;
    const double y = top <= bottom ? -12.0 : 12.0;
    return Act::move({-kPenaltyAreaX - 2.0, y}).named("goalie_move");
  }
  if (st.mode_cycles < wait) {
    if (auto t = turn_to_point(s, {0.0, s.self.pos.y}, 10.0)) return t->named("goalie_wait");
    return Act{}.named("goalie_wait");
  }
  if (s.kickable()) {
    if (auto p = best_pass(s)) {
      if (p->target.x > s.self.pos.x + 10.0)
        if (auto k = execute_plan(s, *p)) return k->named("goalie_pass");
    }
    KickPlan c = clear_plan(s);
    if (auto k = execute_plan(s, c)) return k->named("goalie_punt");
  }
  return Act{}.named("goalie_hold");
}

}  // namespace gliders::agent
