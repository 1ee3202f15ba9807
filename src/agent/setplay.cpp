// Set plays (see setplay.h).
#include "gliders/agent/setplay.h"

#include <algorithm>
#include <cmath>

#include "gliders/agent/decision.h"
#include "gliders/agent/kick.h"
#include "gliders/core/angle.h"

namespace gliders::agent {

int set_play_taker(const Scene& s) {
  const bool goalie_kicks = s.mode.type == PlayModeType::GoalKick ||
                            s.mode.type == PlayModeType::GoalieCatchBall ||
                            (s.mode.type == PlayModeType::FreeKick && s.ball.pos.x < -kPenaltyAreaX &&
                             std::fabs(s.ball.pos.y) < kPenaltyAreaHalfWidth);
  // A goal kick whose ball has left its spot but not the penalty area was kicked short; the
  // goalie may not kick again after a dash (free-kick fault), so a field player finishes it.
  const Vec2 goal_kick_spot{-(kPitchHalfLength - 5.5), s.ball.pos.y > 0.0 ? 9.16 : -9.16};
  const bool short_goal_kick = s.mode.type == PlayModeType::GoalKick && s.ball.pos.dist(goal_kick_spot) > 1.5 &&
                               s.ball.vel.r() < 0.5;
  if (goalie_kicks && !short_goal_kick) {
    if (s.self.goalie) return s.self.unum;
    for (const auto& m : s.teammates)
      if (m.goalie) return m.unum;
    return 1;
  }
  // The nearest teammate by our estimate (a tolerance that sends two takers was tried: the
  // second one hovering at the ball confused the set-play lock and caused free-kick faults).
  int best = 0;
  double best_d = 1e9;
  for (const auto& m : s.teammates) {
    if (m.goalie || m.unum == 0 || m.pos_count > 20) continue;
    const double d = m.pos.dist(s.ball.pos);
    if (d < best_d - 1e-6 || (std::fabs(d - best_d) <= 1e-6 && m.unum < best)) {
      best = m.unum;
      best_d = d;
    }
  }
  if (!s.self.goalie && s.self.pos.dist(s.ball.pos) <= best_d) return s.self.unum;
  return best;
}

int set_play_wait(const Scene& s) {
  switch (s.mode.type) {
    case PlayModeType::KickOff: return 5;
    case PlayModeType::GoalKick: return 15;
    default: return std::min(20, s.sp.drop_ball_time / 3);
  }
}

Vec2 set_play_position(const Scene& s, const FormationSet& f, int unum) {
  const bool ours = set_play_kicker(s.mode) == Team::Ours;
  Vec2 p = (ours ? f.setplay_ours : f.setplay_theirs).position(unum, s.ball.pos);
  if (!ours) {
    const double keep = kCenterCircleRadius + 1.0;
    if (p.dist(s.ball.pos) < keep) {
      Vec2 away = p - s.ball.pos;
      if (away.r() < 0.1) away = {-1.0, 0.0};  // towards our goal
      p = s.ball.pos + away.with_length(keep);
    }
    if (s.mode.type == PlayModeType::GoalKick) p.x = std::min(p.x, kPenaltyAreaX - 1.5);
  }
  if (s.offside_line_x > 0.0) p.x = std::min(p.x, s.offside_line_x - 0.5);
  p.x = std::clamp(p.x, -kPitchHalfLength + 1.0, kPitchHalfLength - 1.0);
  p.y = std::clamp(p.y, -kPitchHalfWidth + 1.0, kPitchHalfWidth - 1.0);
  return p;
}

namespace {

bool in_own_penalty_area(Vec2 p, double margin) {
  return p.x < -kPenaltyAreaX + margin && std::fabs(p.y) < kPenaltyAreaHalfWidth + margin;
}

}  // namespace

bool leaves_own_area(const Scene& s, const KickPlan& p) {
  const Vec2 dir = (p.target - s.ball.pos).with_length(1.0);
  const Vec2 rest = s.ball.pos + dir * (p.first_speed / (1.0 - s.sp.ball_decay));
  return !in_own_penalty_area(rest, 3.0);
}

Act set_play_taker_action(const Scene& s, int mode_cycles) {
  if (!s.kickable()) {
    GoToOptions opt;
    opt.dist_thr = std::max(0.3, s.kickable_area() - 0.4);
    opt.save_stamina = false;
    if (auto a = go_to_point(s, s.ball.pos, opt)) return a->named("taker_go");
    if (auto t = turn_to_point(s, s.ball.pos, 5.0)) return t->named("taker_face");
    return Act::dash(20.0).named("taker_go");
  }
  if (mode_cycles < set_play_wait(s)) {
    // face the opponents' goal while waiting (turning is free; no dash at the ball)
    if (auto t = turn_to_point(s, {kPitchHalfLength, 0.0}, 20.0)) return t->named("taker_wait");
    return Act{}.named("taker_wait");
  }
  if (s.mode.type != PlayModeType::KickOff) {
    if (auto sh = best_shoot(s))
      if (auto k = execute_plan(s, *sh)) return k->named("taker_shoot");
  }
  if (auto p = best_pass(s)) {
    // a goal kick is in play only once the ball has left our penalty area, and nobody but the
    // taker plays the ball before that: the ball must leave the area before it stops
    if (!(s.mode.type == PlayModeType::GoalKick && !leaves_own_area(s, *p)))
      if (auto k = execute_plan(s, *p)) return k->named("taker_pass");
  }
  if (s.mode.type == PlayModeType::KickOff) {
    // nobody open: play it back to the nearest teammate anyway
    const PlayerObject* near = nullptr;
    for (const auto& m : s.teammates)
      if (!m.goalie && (!near || m.pos.dist(s.ball.pos) < near->pos.dist(s.ball.pos))) near = &m;
    if (near) {
      KickPlan p;
      p.target = near->pos;
      p.first_speed = std::min(2.5, first_speed_for(near->pos.dist(s.ball.pos), 1.0, s.sp.ball_decay));
      if (auto k = execute_plan(s, p)) return k->named("taker_kickoff_pass");
    }
  }
  KickPlan c = clear_plan(s);
  if (s.mode.type == PlayModeType::CornerKick) {
    c.target = {kPitchHalfLength - 8.0, 0.0};
    c.first_speed = std::min(2.7, first_speed_for(c.target.dist(s.ball.pos), 1.0, s.sp.ball_decay));
  }
  if (auto k = execute_plan(s, c)) return k->named("taker_clear");
  return Act::kick(s.sp.maxpower, normalize_deg(-s.self.body)).named("taker_kick");
}

Vec2 kick_off_position(const Scene& s, const FormationSet& f, int unum) {
  (void)s;
  Vec2 p = f.before_kick_off.position(unum, {0.0, 0.0});
  p.x = std::min(p.x, -0.5);
  return p;
}

}  // namespace gliders::agent
