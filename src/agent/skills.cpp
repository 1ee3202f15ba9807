// Skills: movement, stamina, tackle, shoot/pass/dribble evaluation (see skills.h).
#include "gliders/agent/skills.h"

#include <algorithm>
#include <cmath>

#include "gliders/agent/actions.h"
#include "gliders/agent/intercept.h"
#include "gliders/agent/kick.h"
#include "gliders/core/angle.h"

namespace gliders::agent {

Team set_play_kicker(const GameMode& m) {
  using P = PlayModeType;
  const auto other = [&](Team t) {
    return t == Team::Ours ? Team::Theirs : t == Team::Theirs ? Team::Ours : Team::Neutral;
  };
  switch (m.type) {
    case P::KickOff: case P::KickIn: case P::FreeKick: case P::CornerKick: case P::GoalKick:
    case P::IndirectFreeKick: case P::GoalieCatchBall: case P::PenaltyKick: case P::PenaltySetup:
    case P::PenaltyReady: case P::PenaltyTaken:
      return m.side;
    case P::Offside: case P::FoulCharge: case P::FoulPush: case P::BackPass:
    case P::FreeKickFault: case P::CatchFault: case P::IllegalDefense:
      return other(m.side);
    case P::AfterGoal:
      return other(m.side);  // the scored-on team kicks off next
    default:
      return Team::Neutral;
  }
}

// ------------------------------------------------------------------------------------------
Vec2 ball_pos_after(Vec2 pos, Vec2 vel, int n, double d) {
  if (n <= 0) return pos;
  return pos + vel * ((1.0 - std::pow(d, n)) / (1.0 - d));
}

double ball_travel(double v0, int n, double d) { return v0 * (1.0 - std::pow(d, n)) / (1.0 - d); }

std::optional<int> ball_steps_to_travel(double v0, double dist, double d) {
  if (dist <= 0.0) return 0;
  const double r = 1.0 - dist * (1.0 - d) / std::max(v0, 1e-9);
  if (r <= 0.0) return std::nullopt;
  return static_cast<int>(std::ceil(std::log(r) / std::log(d) - 1e-9));
}

double first_speed_for(double dist, double end_speed, double d) {
  return dist * (1.0 - d) + end_speed;
}

double kick_rate(const PlayerType& t, const ServerParams& sp, Vec2 self, double body, Vec2 ball) {
  const Vec2 rel = ball - self;
  const double dir_diff = AngleDeg(rel.th() - body).abs();
  const double dist_ball = std::max(0.0, rel.r() - t.player_size - sp.ball_size);
  const double f = 1.0 - 0.25 * dir_diff / 180.0 - 0.25 * dist_ball / t.kickable_margin;
  return t.kick_power_rate * std::max(0.0, f);
}

double dash_dir_rate(const ServerParams& sp, double dir) {
  const double a = std::fabs(normalize_deg(dir));
  double r;
  if (a > 90.0)
    r = sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0);
  else
    r = sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
  return std::clamp(r, 0.0, 1.0);
}

double turn_moment_for(const PlayerType& t, double angle, double speed) {
  return angle * (1.0 + t.inertia_moment * speed);
}

double stamina_safe_power(const Scene& s, double power) {
  // Keep the stamina above the recovery/effort decrease threshold (plus one full dash of
  // margin): below it, recovery is lost for the rest of the half.
  const double thr = std::max(s.sp.recover_dec_thr, s.sp.effort_dec_thr) * s.sp.stamina_max +
                     s.sp.max_dash_power + 50.0;
  const double avail = s.self.stamina + s.self_type.extra_stamina - thr;
  if (avail >= power) return power;
  const double recover = s.self_type.stamina_inc_max * s.self.recovery;
  return std::clamp(std::max(avail, recover * 0.9), 0.0, power);
}

// ------------------------------------------------------------------------------------------
std::optional<Act> turn_to_point(const Scene& s, Vec2 point, double tol) {
  const Vec2 me = s.self.pos + s.self.vel;
  const double angle = normalize_deg((point - me).th() - s.self.body);
  if (std::fabs(angle) <= tol) return std::nullopt;
  const double m = turn_moment_for(s.self_type, angle, s.self.vel.r());
  return Act::turn(std::clamp(m, s.sp.minmoment, s.sp.maxmoment)).named("turn_to");
}

std::optional<Act> go_to_point(const Scene& s, Vec2 target, const GoToOptions& opt) {
  const PlayerType& t = s.self_type;
  const Vec2 next = s.self.pos + s.self.vel;  // where inertia alone takes us
  const Vec2 rel = target - next;
  const double dist = rel.r();
  if (dist <= opt.dist_thr) return std::nullopt;
  const double angle = normalize_deg(rel.th() - s.self.body);
  const double speed = s.self.vel.r();
  const double accel_per_power = t.dash_power_rate * s.self.effort;
  double power_cap = opt.save_stamina ? stamina_safe_power(s, opt.max_power) : opt.max_power;

  // Short corrections: dash in the needed direction without turning.
  if (opt.allow_omni && dist < 2.0) {
    const double dir = std::round(angle / s.sp.dash_angle_step) * s.sp.dash_angle_step;
    const double rate = dash_dir_rate(s.sp, dir);
    if (rate > 0.3) {
      const double need = dist / (accel_per_power * rate);
      const double p = std::min(need, power_cap);
      if (p > 1.0) return Act::dash(p, std::clamp(dir, s.sp.min_dash_angle, s.sp.max_dash_angle)).named("go_to_omni");
    }
  }
  // Turn if the body points off by more than the target's angular size allows.
  const double tol = std::max(12.0, std::atan2(opt.dist_thr, dist) * kRad2Deg);
  if (std::fabs(angle) > tol) {
    const double m = turn_moment_for(t, angle, speed);
    return Act::turn(std::clamp(m, s.sp.minmoment, s.sp.maxmoment)).named("go_to_turn");
  }
  // Dash: do not overshoot (the velocity after this dash already covers part of the way).
  const double forward_speed = s.self.vel.dot(AngleDeg(s.self.body).unit());
  const double need_accel = std::max(0.0, std::min(dist, t.player_speed_max) - forward_speed * t.player_decay);
  double power = std::min(need_accel / std::max(accel_per_power, 1e-9), power_cap);
  power = std::clamp(power, 0.0, s.sp.max_dash_power);
  if (power < 1.0) return std::nullopt;
  return Act::dash(power, 0.0).named("go_to_dash");
}

// ------------------------------------------------------------------------------------------
double tackle_probability(const Scene& s) {
  const Vec2 rel = (s.ball.pos - s.self.pos).rotated(-s.self.body);
  const double reach = rel.x > 0.0 ? s.sp.tackle_dist : s.sp.tackle_back_dist;
  if (reach <= 1e-5) return 0.0;
  const double fail = std::pow(std::fabs(rel.x) / reach, s.sp.tackle_exponent) +
                      std::pow(std::fabs(rel.y) / s.sp.tackle_width, s.sp.tackle_exponent);
  return fail >= 1.0 ? 0.0 : 1.0 - fail;
}

// ------------------------------------------------------------------------------------------
namespace {

bool on_pitch(Vec2 p, double margin = 0.0) {
  return std::fabs(p.x) <= kPitchHalfLength - margin && std::fabs(p.y) <= kPitchHalfWidth - margin;
}

double max_kick_speed_estimate(const Scene& s) {
  // What a (multi-step) kick usually achieves; the kick layer then does its best.
  return std::min(s.sp.ball_speed_max, 2.7);
}

}  // namespace

int opponent_margin(const Scene& s, Vec2 from, Vec2 vel, int max_steps, bool goalie_catch) {
  int worst = 1000;
  const double d = s.sp.ball_decay;
  for (const auto& o : s.opponents) {
    if (o.pos_count > 30) continue;
    const PlayerType& t = s.type_of(o);
    const int bonus = std::min(o.pos_count, 3);  // it may have come closer unseen
    for (int n = 1; n <= max_steps; ++n) {
      const Vec2 bp = ball_pos_after(from, vel, n, d);
      if (!on_pitch(bp, -1.0)) break;
      const bool in_area = bp.x > kPenaltyAreaX && std::fabs(bp.y) < kPenaltyAreaHalfWidth;
      const double c = (goalie_catch && o.goalie && in_area) ? t.max_catchable_length(s.sp)
                                                             : t.kickable_area(s.sp);
      // Past n + worst + bonus - 1 steps an opponent cannot lower `worst`: skip or stop there.
      if (reach_steps_lower_bound(t, o.pos, o.vel, bp, c) - bonus - n >= worst) continue;
      const int reach =
          player_reach_steps(t, s.sp, o.pos, o.vel, o.body, bp, c, o.body_count < 2, n + worst + bonus - 1) -
          bonus;
      worst = std::min(worst, reach - n);
      if (worst < -2) return worst;
    }
  }
  return worst;
}

std::vector<KickPlan> shoot_candidates(const Scene& s) {
  std::vector<KickPlan> out;
  const Vec2 ball = s.ball.pos;
  if (ball.dist({kPitchHalfLength, 0.0}) > 25.0) return out;
  const double half_goal = s.sp.goal_width / 2.0 - 0.6;
  const double speed = max_kick_speed_estimate(s);
  for (double y = -half_goal; y <= half_goal + 1e-9; y += half_goal / 6.0) {
    KickPlan p;
    p.kind = "shoot";
    p.target = {kPitchHalfLength + 0.5, y};
    p.first_speed = speed;
    const auto steps = ball_steps_to_travel(speed, ball.dist(p.target), s.sp.ball_decay);
    if (!steps) continue;
    p.ball_steps = *steps;
    out.push_back(p);
  }
  return out;
}

std::optional<KickPlan> best_shoot(const Scene& s_in) {
  // An unseen goalie is assumed in the middle of his goal: shots are rated against him anyway.
  bool goalie_known = false;
  for (const auto& o : s_in.opponents)
    if (o.goalie && o.pos_count <= 30) goalie_known = true;
  Scene with_goalie;
  if (!goalie_known) {
    with_goalie = s_in;
    PlayerObject g;
    g.team = Team::Theirs;
    g.goalie = true;
    g.pos = {kPitchHalfLength - 1.5, std::clamp(s_in.ball.pos.y * 0.1, -2.0, 2.0)};
    g.body = 180.0;
    g.pos_count = g.vel_count = g.body_count = 0;
    with_goalie.opponents.push_back(g);
  }
  const Scene& s = goalie_known ? s_in : with_goalie;
  std::optional<KickPlan> best;
  for (auto p : shoot_candidates(s)) {
    const Vec2 vel = (p.target - s.ball.pos).with_length(p.first_speed);
    const int margin = opponent_margin(s, s.ball.pos, vel, p.ball_steps, true);
    if (margin <= 0) continue;
    // prefer margins and targets far from the goalie
    double gdist = 10.0;
    for (const auto& o : s.opponents)
      if (o.goalie) gdist = std::fabs(o.pos.y - p.target.y);
    p.score = std::min(margin, 10) + 0.3 * gdist;
    if (!best || p.score > best->score) best = p;
  }
  return best;
}

std::vector<KickPlan> pass_candidates(const Scene& s) {
  std::vector<KickPlan> out;
  const double vmax = max_kick_speed_estimate(s);
  for (const auto& m : s.teammates) {
    if (m.unum == 0 || m.pos_count > 5) continue;
    if (m.pos.x > s.offside_line_x + 0.3 && s.offside_line_x > 0.0) continue;  // offside
    const double dist = m.pos.dist(s.ball.pos);
    if (dist < 3.0 || dist > 35.0) continue;
    // direct pass and two leading passes (ahead of the receiver)
    for (Vec2 lead : {Vec2{0.0, 0.0}, Vec2{3.0, 0.0}, Vec2{2.0, m.pos.y > 0 ? -2.0 : 2.0}}) {
      KickPlan p;
      p.kind = "pass";
      p.receiver = m.unum;
      p.target = m.pos + lead;
      if (!on_pitch(p.target, 1.0)) continue;
      if (p.target.x > s.offside_line_x && s.offside_line_x > 0.0 && lead.x > 0) continue;
      const double d = p.target.dist(s.ball.pos);
      p.first_speed = std::min(vmax, first_speed_for(d, lead.x > 0 ? 0.7 : 1.2, s.sp.ball_decay));
      const auto steps = ball_steps_to_travel(p.first_speed, d, s.sp.ball_decay);
      if (!steps) continue;
      p.ball_steps = *steps;
      // the receiver must get to a leading target in time
      if (lead.x != 0.0 || lead.y != 0.0) {
        const int r = player_reach_steps(s.type_of(m), s.sp, m.pos, m.vel, m.body, p.target,
                                         s.default_type.kickable_area(s.sp), m.body_count < 2);
        if (r > p.ball_steps) continue;
      }
      out.push_back(p);
    }
  }
  return out;
}

std::optional<KickPlan> best_pass(const Scene& s) {
  std::optional<KickPlan> best;
  for (auto p : pass_candidates(s)) {
    const Vec2 vel = (p.target - s.ball.pos).with_length(p.first_speed);
    const int margin = opponent_margin(s, s.ball.pos, vel, p.ball_steps + 2, true);
    if (margin <= 1) continue;
    // rating: forward progress, safety, open space around the receiver
    double open = 20.0;
    for (const auto& o : s.opponents)
      if (o.pos_count < 30) open = std::min(open, o.pos.dist(p.target));
    p.score = (p.target.x - s.ball.pos.x) + 0.5 * std::min(margin, 6) + 0.3 * std::min(open, 10.0) -
              0.05 * std::fabs(p.target.y) + (p.target.x > 36.0 ? 5.0 : 0.0);
    if (!best || p.score > best->score) best = p;
  }
  return best;
}

std::vector<KickPlan> dribble_candidates(const Scene& s) {
  std::vector<KickPlan> out;
  const double to_goal = (Vec2{kPitchHalfLength, 0.0} - s.self.pos).th();
  for (double off : {0.0, -30.0, 30.0, -60.0, 60.0, -90.0, 90.0}) {
    const double dir = normalize_deg(to_goal + off);
    for (double len : {4.0, 6.0}) {
      KickPlan p;
      p.kind = "dribble";
      p.target = s.ball.pos + Vec2::polar(len, dir);
      if (!on_pitch(p.target, 1.5)) continue;
      // ball speed such that it is still moving slowly when we catch up
      const int n = static_cast<int>(std::ceil(len / (s.self_type.real_speed_max(s.sp) * 0.85))) + 1;
      p.ball_steps = n;
      p.first_speed = len * (1.0 - s.sp.ball_decay) / (1.0 - std::pow(s.sp.ball_decay, n));
      out.push_back(p);
    }
  }
  return out;
}

std::optional<KickPlan> best_dribble(const Scene& s) {
  std::optional<KickPlan> best;
  for (auto p : dribble_candidates(s)) {
    const Vec2 vel = (p.target - s.ball.pos).with_length(p.first_speed);
    const int margin = opponent_margin(s, s.ball.pos, vel, p.ball_steps + 2, false);
    if (margin <= 1) continue;
    p.score = (p.target.x - s.ball.pos.x) + std::min(margin, 5) - 0.05 * std::fabs(p.target.y);
    if (!best || p.score > best->score) best = p;
  }
  return best;
}

namespace {
constexpr double kFoulSafety = 0.2;     ///< m of error allowed in the foul geometry
constexpr double kFoulSafetyDeg = 10.0; ///< degrees of error in his body direction
constexpr int kClearSteps = 30;      ///< steps of a clear's path that are checked
constexpr int kClearMarginCap = 8;   ///< steps of margin beyond which a clear is as safe as it gets

/// How good a clear with the ball's velocity `vel` is (higher is better), and where the ball
/// stops or leaves the pitch: the steps of margin before an opponent reaches its path, then the
/// ground gained; one that leaves the pitch in our half gives them a throw-in near our goal.
double clear_score(const Scene& s, Vec2 vel, Vec2& end) {
  const int margin = std::min(opponent_margin(s, s.ball.pos, vel, kClearSteps, false), kClearMarginCap);
  end = s.ball.pos;
  bool over_our_line = false;
  for (int n = 1; n <= kClearSteps; ++n) {
    const Vec2 p = ball_pos_after(s.ball.pos, vel, n, s.sp.ball_decay);
    if (!on_pitch(p)) {
      if (p.x < -kPitchHalfLength) {
        // into our goal, or a corner for them
        const double y = end.y + (p.y - end.y) * (-kPitchHalfLength - end.x) / (p.x - end.x);
        if (std::fabs(y) < s.sp.goal_width / 2.0 + 1.0) return -1e6;
        over_our_line = true;
      }
      break;
    }
    end = p;
  }
  const bool out_in_our_half = end.x < 0.0 && std::fabs(end.y) > kPitchHalfWidth - 3.0;
  const double gain = end.x - s.ball.pos.x;
  return 1.5 * margin + (gain > 0.0 ? 0.15 : 0.4) * gain - (out_in_our_half ? 6.0 : 0.0) - (over_our_line ? 10.0 : 0.0);
}

}  // namespace

KickPlan clear_plan(const Scene& s) {
  // A clear is a long kick away from our goal, in the direction whose path the opponents reach
  // latest (a pressing team intercepts most clears aimed at open space by angle only).
  KickPlan best;
  best.kind = "clear";
  best.first_speed = s.sp.ball_speed_max;
  const bool pressed = ball_under_pressure(s, ActionGenConfig{}.pressure_dist);
  double best_score = -1e9;
  for (double dir = -80.0; dir <= 80.0; dir += 10.0) {
    const double speed = pressed ? std::clamp(max_one_step_speed(s, dir), 1.5, s.sp.ball_speed_max)
                                 : s.sp.ball_speed_max;
    Vec2 end;
    const double score = clear_score(s, Vec2::polar(speed, dir), end);
    if (end.dist(s.ball.pos) < 5.0) end = s.ball.pos + Vec2::polar(5.0, dir);  // the kick's direction still
    if (score > best_score) {
      best_score = score;
      best.target = Vec2{std::clamp(end.x, -50.0, 50.0), std::clamp(end.y, -32.0, 32.0)};
      best.score = score;
    }
  }
  best.ball_steps = ball_steps_to_travel(best.first_speed, best.target.dist(s.ball.pos), s.sp.ball_decay).value_or(50);
  return best;
}

bool tackle_may_be_foul(const Scene& s) {
  // the referee's charge: an opponent at the ball who stands no farther from us than the ball,
  // ahead of us on the line to it, within both bodies' width of that line, and faces within 90
  // degrees of it (whether he dashed we cannot see: assume he did)
  const Vec2 to_ball = s.ball.pos - s.self.pos;
  const double ball_dist = to_ball.r();
  if (ball_dist < 1e-6) return false;
  const double ball_angle = to_ball.th();
  for (const auto& o : s.opponents) {
    if (o.pos_count > 3) continue;
    const PlayerType& t = s.type_of(o);
    if (o.pos.dist(s.ball.pos) > t.kickable_area(s.sp) + kFoulSafety) continue;
    const Vec2 rel = (o.pos - s.self.pos).rotated(-ball_angle);
    if (rel.r() > ball_dist + kFoulSafety || rel.x < -kFoulSafety) continue;
    if (std::fabs(rel.y) > t.player_size + s.self_type.player_size + kFoulSafety) continue;
    if (o.body_count <= 3 && std::fabs(normalize_deg(o.body - ball_angle)) > 90.0 + kFoulSafetyDeg) continue;
    return true;
  }
  return false;
}

Vec2 tackle_push(const Scene& s, double dir) {
  const double ball_dir = std::fabs(normalize_deg((s.ball.pos - s.self.pos).th() - s.self.body));
  const double a = std::fabs(std::clamp(normalize_deg(dir), s.sp.minmoment, s.sp.maxmoment));
  const double power = s.sp.max_back_tackle_power + (s.sp.max_tackle_power - s.sp.max_back_tackle_power) * (1.0 - a / 180.0);
  const double eff = power * s.sp.tackle_power_rate * (1.0 - 0.5 * ball_dir / 180.0);
  return Vec2::polar(eff, s.self.body + dir);
}

Act tackle_clear(const Scene& s) {
  // the push is strongest straight ahead and fades to nothing behind the player: rate each
  // direction by the ball's velocity after it, as a clear
  double best_dir = 0.0, best_score = -1e9;
  for (double dir = -170.0; dir <= 180.0; dir += 10.0) {
    Vec2 end;
    const Vec2 vel = s.ball.vel + tackle_push(s, dir);
    const double score = clear_score(s, vel, end) + 2.0 * std::min(vel.r(), 2.0);
    if (score > best_score) {
      best_score = score;
      best_dir = dir;
    }
  }
  return Act::tackle(std::clamp(best_dir, s.sp.minmoment, s.sp.maxmoment)).named("tackle");
}

}  // namespace gliders::agent
