// Set plays (see setplay.h).
#include "gliders/agent/setplay.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "gliders/agent/decision.h"
#include "gliders/agent/kick.h"
#include "gliders/core/angle.h"

namespace gliders::agent {

namespace {

bool in_own_penalty_area(Vec2 p, double margin) {
  return p.x < -kPenaltyAreaX + margin && std::fabs(p.y) < kPenaltyAreaHalfWidth + margin;
}

/// Where the referee puts the ball for our goal kick (the spot on the ball's side).
Vec2 goal_kick_spot(const Scene& s) {
  return {-(kPitchHalfLength - 5.5), s.ball.pos.y > 0.0 ? 9.16 : -9.16};
}

/// Where a free ball comes to rest (no noise).
Vec2 rest_point(const Scene& s, Vec2 pos, Vec2 vel) { return pos + vel / (1.0 - s.sp.ball_decay); }

// A goal kick the goalie has not taken after this many cycles is taken by a field player (the
// goalie walks to the spot and waits set_play_wait: about 30 cycles; drop_ball_time is 100).
constexpr int kGoalKickFallbackCycles = 45;
// A ball this far from the spot has been kicked (more than a teammate's estimation error of
// a ball at rest, more than the first touch of a multi-step kick).
constexpr double kGoalKickPlayedDist = 2.0;

}  // namespace

bool goal_kick_needs_finisher(const Scene& s, int mode_cycles) {
  if (s.mode.type != PlayModeType::GoalKick || set_play_kicker(s.mode) != Team::Ours) return false;
  if (!in_own_penalty_area(s.ball.pos, 0.0)) return false;                          // play on next cycle
  if (!in_own_penalty_area(rest_point(s, s.ball.pos, s.ball.vel), 1.0)) return false;  // rolls out by itself
  return s.ball.pos.dist(goal_kick_spot(s)) > kGoalKickPlayedDist || mode_cycles > kGoalKickFallbackCycles;
}

int set_play_taker(const Scene& s, const SetPlayState& st) {
  const bool goalie_kicks = s.mode.type == PlayModeType::GoalKick ||
                            s.mode.type == PlayModeType::GoalieCatchBall ||
                            (s.mode.type == PlayModeType::FreeKick && s.ball.pos.x < -kPenaltyAreaX &&
                             std::fabs(s.ball.pos.y) < kPenaltyAreaHalfWidth);
  if (goalie_kicks && !goal_kick_needs_finisher(s, st.mode_cycles)) {
    if (s.self.goalie) return s.self.unum;
    for (const auto& m : s.teammates)
      if (m.goalie) return m.unum;
    return 1;
  }
  if (s.mode.type == PlayModeType::KickOff && set_play_kicker(s.mode) == Team::Ours && st.formations) {
    int taker = 0;
    double best_d = 1e9;
    for (int u = 2; u <= 11; ++u) {
      const double d = kick_off_position(s, *st.formations, u).dist(s.ball.pos);
      if (d < best_d - 1e-6) {
        taker = u;
        best_d = d;
      }
    }
    return taker;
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
  // a locked player may not play the ball: he leaves it to the next nearest
  if (!s.self.goalie && !st.locked && s.self.pos.dist(s.ball.pos) <= best_d) return s.self.unum;
  return best;
}

bool set_play_takes(const Scene& s, const SetPlayState& st) {
  if (s.mode.type == PlayModeType::GoalKick && set_play_kicker(s.mode) == Team::Ours && st.kicked) return true;
  return set_play_taker(s, st) == s.self.unum;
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

bool leaves_own_area(const Scene& s, const KickPlan& p) {
  const Vec2 dir = (p.target - s.ball.pos).with_length(1.0);
  const Vec2 rest = s.ball.pos + dir * (p.first_speed / (1.0 - s.sp.ball_decay));
  return !in_own_penalty_area(rest, 3.0);
}

namespace {

/// One kick when one kick comes close to the plan's speed (a clear at 3.0 goes out at 2.7);
/// else the multi-step kick, unless `one_kick_only` (then the best single kick, which may be
/// slower). One kick ends our part: play is on and the taker need not come back to the ball.
std::optional<KickResult> set_play_kick(const Scene& s, const KickPlan& p, bool one_kick_only) {
  SmartKickOptions one;
  one.max_steps = 1;
  auto r = smart_kick(s, p.target, p.first_speed, one);
  if (one_kick_only || (r && r->speed_error <= std::max(one.speed_tolerance, 0.12 * p.first_speed))) return r;
  return smart_kick(s, p.target, p.first_speed);
}

/// A goal kick plan carried out with one kick whose ball leaves our penalty area; a pass may
/// come out at most a little slower than planned.
std::optional<Act> goal_kick_with_one_kick(const Scene& s, KickPlan p, double max_slower) {
  const auto r = set_play_kick(s, p, true);
  if (!r) return std::nullopt;
  const double achieved = r->final_vel.r();
  if (achieved < p.first_speed - max_slower) return std::nullopt;
  p.first_speed = achieved;
  if (!leaves_own_area(s, p)) return std::nullopt;
  return r->first;
}

Act goal_kick_taker_kick(const Scene& s) {
  if (auto p = best_pass(s))
    if (auto k = goal_kick_with_one_kick(s, *p, 0.3)) return k->named("taker_pass");
  if (auto k = goal_kick_with_one_kick(s, clear_plan(s), 10.0)) return k->named("taker_clear");
  // nothing leaves the area with one kick from here (a poor kick rate): the hardest kick
  // straight up the field; a finisher plays the ball if it stays in the area
  KickPlan up;
  up.target = {s.ball.pos.x + 30.0, s.ball.pos.y};
  up.first_speed = s.sp.ball_speed_max;
  if (const auto r = set_play_kick(s, up, true)) return Act(r->first).named("taker_clear");
  return Act::kick(s.sp.maxpower, normalize_deg(-s.self.body)).named("taker_kick");
}

std::optional<Act> execute_set_play_plan(const Scene& s, const KickPlan& p) {
  if (const auto r = set_play_kick(s, p, false)) return r->first;
  return std::nullopt;
}

}  // namespace

Act set_play_taker_action(const Scene& s, const SetPlayState& st) {
  const bool goal_kick = s.mode.type == PlayModeType::GoalKick;
  if (goal_kick && st.kicked && (!s.kickable() || st.locked)) {
    // our goal kick is under way: no dash until the ball is out (we may have to kick again,
    // and a dash before that kick would make it a free-kick fault)
    if (auto t = turn_to_point(s, s.ball.pos, 10.0)) return t->named("taker_stand");
    return Act{}.named("taker_stand");
  }
  if (!s.kickable()) {
    GoToOptions opt;
    opt.dist_thr = std::max(0.3, s.kickable_area() - 0.4);
    opt.save_stamina = false;
    if (auto a = go_to_point(s, s.ball.pos, opt)) return a->named("taker_go");
    if (auto t = turn_to_point(s, s.ball.pos, 5.0)) return t->named("taker_face");
    return Act::dash(20.0).named("taker_go");
  }
  if (!st.kicked) {
    // face the ball before the kick: the kick rate is best for a ball straight ahead, so one
    // kick can give it (almost) full speed (turning is free; no dash at the ball). A taker who
    // arrives late turns too, while there is time.
    const bool time_to_turn = st.mode_cycles < s.sp.drop_ball_time / 2;
    if (st.mode_cycles < set_play_wait(s) || time_to_turn)
      if (auto t = turn_to_point(s, s.ball.pos, 10.0)) return t->named("taker_wait");
    if (st.mode_cycles < set_play_wait(s)) return Act{}.named("taker_wait");
  }
  if (goal_kick) return goal_kick_taker_kick(s);
  if (s.mode.type != PlayModeType::KickOff) {
    if (auto sh = best_shoot(s))
      if (auto k = execute_set_play_plan(s, *sh)) return k->named("taker_shoot");
  }
  if (auto p = best_pass(s))
    if (auto k = execute_set_play_plan(s, *p)) return k->named("taker_pass");
  if (s.mode.type == PlayModeType::KickOff) {
    // nobody open: play it back to the nearest teammate anyway
    const PlayerObject* near = nullptr;
    for (const auto& m : s.teammates)
      if (!m.goalie && (!near || m.pos.dist(s.ball.pos) < near->pos.dist(s.ball.pos))) near = &m;
    if (near) {
      KickPlan p;
      p.target = near->pos;
      p.first_speed = std::min(2.5, first_speed_for(near->pos.dist(s.ball.pos), 1.0, s.sp.ball_decay));
      if (auto k = execute_set_play_plan(s, p)) return k->named("taker_kickoff_pass");
    }
  }
  KickPlan c = clear_plan(s);
  if (s.mode.type == PlayModeType::CornerKick) {
    c.target = {kPitchHalfLength - 8.0, 0.0};
    c.first_speed = std::min(2.7, first_speed_for(c.target.dist(s.ball.pos), 1.0, s.sp.ball_decay));
  }
  if (auto k = execute_set_play_plan(s, c)) return k->named("taker_clear");
  return Act::kick(s.sp.maxpower, normalize_deg(-s.self.body)).named("taker_kick");
}

namespace {

/// Where self is after `a` and one more cycle without a command (no noise, no stamina limit).
std::array<Vec2, 2> self_path(const Scene& s, const Act& a) {
  Vec2 vel = s.self.vel;
  if (a.body == BodyCommand::Dash) {
    const double power = std::clamp(a.a1, s.sp.min_dash_power, s.sp.max_dash_power);
    Vec2 acc = Vec2::polar(s.self.effort * power * dash_dir_rate(s.sp, a.a2) * s.self_type.dash_power_rate,
                           s.self.body + a.a2);
    if (acc.r() > s.sp.player_accel_max) acc = acc.with_length(s.sp.player_accel_max);
    vel += acc;
    if (vel.r() > s.self_type.player_speed_max) vel = vel.with_length(s.self_type.player_speed_max);
  }
  const Vec2 p1 = s.self.pos + vel;
  return {p1, p1 + vel * s.self_type.player_decay};
}

/// The closest the ball comes to self in the next two cycles after `a`.
double closest_approach(const Scene& s, const Act& a) {
  const auto me = self_path(s, a);
  const Vec2 b1 = s.ball.pos + s.ball.vel;
  const Vec2 b2 = b1 + s.ball.vel * s.sp.ball_decay;
  return std::min(me[0].dist(b1), me[1].dist(b2));
}

}  // namespace

Act keep_clear_of_ball(const Scene& s, const Act& a) {
  if (a.body == BodyCommand::Kick || a.body == BodyCommand::Catch || a.body == BodyCommand::Move || !s.ball.known())
    return a;
  // contact is at player_size + ball_size; the margin covers our estimation errors
  const double clear = s.self_type.player_size + s.sp.ball_size + 0.5;
  if (closest_approach(s, a) >= clear) return a;
  Act best = Act{}.named("keep_clear");
  double best_d = closest_approach(s, best);
  for (double dir = -180.0; dir < 180.0; dir += 45.0) {
    const Act d = Act::dash(s.sp.max_dash_power, dir).named("keep_clear");
    const double dist = closest_approach(s, d);
    if (dist > best_d + 1e-6) {
      best = d;
      best_d = dist;
    }
  }
  best.neck = a.neck;
  best.view = a.view;
  return best;
}

Vec2 kick_off_position(const Scene& s, const FormationSet& f, int unum) {
  (void)s;
  Vec2 p = f.before_kick_off.position(unum, {0.0, 0.0});
  p.x = std::min(p.x, -0.5);
  return p;
}

}  // namespace gliders::agent
