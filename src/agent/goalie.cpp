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
  Vec2 ball = s.ball.pos;
  const double dist = ball.dist(goal);
  // nearer the goal line when the ball is close (angle coverage), further out when far
  const double r = std::clamp(dist * 0.12, 1.5, 5.0);
  Vec2 p = goal + (ball - goal).with_length(r);
  p.x = std::max(p.x, -kPitchHalfLength + 0.8);
  p.y = std::clamp(p.y, -s.sp.goal_width / 2.0 + 0.5, s.sp.goal_width / 2.0 - 0.5);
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
  if (dist > s.self_type.reliable_catchable_length(s.sp) + 0.05) return std::nullopt;
  const double dir = normalize_deg((b - s.self.pos).th() - s.self.body);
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
