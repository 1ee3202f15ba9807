// Goalie skills (see goalie.h).
#include "gliders/agent/goalie.h"

#include <algorithm>
#include <cmath>

#include "gliders/agent/decision.h"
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
