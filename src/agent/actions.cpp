// The ball holder's candidate actions with predicted results (see actions.h).
#include "gliders/agent/actions.h"

#include <algorithm>
#include <cmath>

#include "gliders/agent/intercept.h"
#include "gliders/agent/kick.h"
#include "gliders/core/angle.h"

namespace gliders::agent {

namespace {

const Vec2 kGoal{kPitchHalfLength, 0.0};

bool on_pitch(Vec2 p, double margin) {
  return std::fabs(p.x) <= kPitchHalfLength - margin && std::fabs(p.y) <= kPitchHalfWidth - margin;
}

bool in_penalty_area(Vec2 p) { return p.x > kPenaltyAreaX && std::fabs(p.y) < kPenaltyAreaHalfWidth; }

PlayerObject self_as_teammate(const Scene& s) {
  PlayerObject p;
  p.team = Team::Ours;
  p.unum = s.self.unum;
  p.goalie = s.self.goalie;
  p.pos = s.self.pos;
  p.vel = s.self.vel;
  p.body = s.self.body;
  p.pos_count = p.vel_count = p.body_count = 0;
  return p;
}

/// Their goalie in the middle of his goal when he is not seen: shots and passes near the goal
/// are rated against him anyway (as best_shoot does).
void add_assumed_goalie(Scene& s) {
  for (const auto& o : s.opponents)
    if (o.goalie && o.pos_count <= 30) return;
  PlayerObject g;
  g.team = Team::Theirs;
  g.goalie = true;
  g.pos = {kPitchHalfLength - 1.5, std::clamp(s.ball.pos.y * 0.1, -2.0, 2.0)};
  g.body = 180.0;
  g.pos_count = g.vel_count = g.body_count = 0;
  s.opponents.push_back(g);
}

const PlayerObject* find_unum(const std::vector<PlayerObject>& list, int unum) {
  for (const auto& p : list)
    if (p.unum == unum) return &p;
  return nullptr;
}

double dist_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = ab.r2();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return p.dist(a + ab * t);
}

}  // namespace

bool ball_under_pressure(const Scene& s, double dist) {
  for (const auto& o : s.opponents)
    if (o.pos_count <= 3 && o.pos.dist(s.ball.pos) < dist) return true;
  return false;
}

int path_margin(const Scene& s, Vec2 from, Vec2 vel, int max_steps, bool goalie_catch, int need, int cap) {
  // the ball's positions, incrementally (no pow per step), up to leaving the pitch
  constexpr int kMaxPath = 64;
  Vec2 path[kMaxPath + 1];
  int steps = 0;
  {
    Vec2 p = from, v = vel;
    const int n_max = std::min(max_steps, kMaxPath);
    for (int n = 1; n <= n_max; ++n) {
      p += v;
      v *= s.sp.ball_decay;
      if (std::fabs(p.x) > kPitchHalfLength + 1.0 || std::fabs(p.y) > kPitchHalfWidth + 1.0) break;
      path[n] = p;
      steps = n;
    }
  }
  if (steps == 0) return cap;
  int worst = cap;
  for (const auto& o : s.opponents) {
    if (o.pos_count > 30) continue;
    const PlayerType& t = s.type_of(o);
    const int bonus = std::min(o.pos_count, 3);  // it may have come closer unseen
    const double kick = t.kickable_area(s.sp);
    const double reach_max = goalie_catch && o.goalie ? std::max(kick, t.max_catchable_length(s.sp)) : kick;
    const double drift = o.vel.r() / (1.0 - t.player_decay);
    // one bound for the whole path: far from the ball's line, the opponent cannot lower `worst`
    const double near = dist_to_segment(o.pos, from, path[steps]) - reach_max - drift;
    if (near > 0.0 && std::ceil(near / t.player_speed_max - 1e-6) - bonus - steps >= worst) continue;
    for (int n = 1; n <= steps; ++n) {
      const Vec2 bp = path[n];
      const bool in_area = bp.x > kPenaltyAreaX && std::fabs(bp.y) < kPenaltyAreaHalfWidth;
      const double c = (goalie_catch && o.goalie && in_area) ? t.max_catchable_length(s.sp) : kick;
      if (reach_steps_lower_bound(t, o.pos, o.vel, bp, c) - bonus - n >= worst) continue;
      const int reach =
          player_reach_steps(t, s.sp, o.pos, o.vel, o.body, bp, c, o.body_count < 2, n + worst + bonus - 1) - bonus;
      worst = std::min(worst, reach - n);
      if (worst < need) return worst;  // the caller rejects it anyway
    }
  }
  return worst;
}

ActionContext::ActionContext(const Scene& root, ActionGenConfig cfg) : cfg_(cfg), root_(root) {
  root_.teammates.push_back(self_as_teammate(root));
  add_assumed_goalie(root_);
  work_ = root_;
  pressure_ = ball_under_pressure(root, cfg_.pressure_dist);
}

double ActionContext::first_speed_cap(const ChainState& from, Vec2 target, double speed) const {
  if (from.time != 0 || !pressure_) return speed;
  return std::min(speed, max_one_step_speed(root_, (target - from.ball).th()));
}

ChainState ActionContext::root_state() const {
  ChainState st;
  st.ball = root_.ball.pos;
  st.holder = root_.self.unum;
  return st;
}

void ActionContext::prepare(const ChainState& from) {
  // copy assignment reuses the vectors' capacity: no allocation per expansion
  work_.teammates = root_.teammates;
  work_.opponents = root_.opponents;
  work_.ball.pos = from.ball;
  work_.ball.vel = {};
  if (from.time == 0) return;
  for (auto& m : work_.teammates)
    if (m.unum == from.holder) {
      m.pos = from.ball;
      m.vel = {};
    }
  const double close_in = cfg_.opponent_close_in * from.time;
  for (auto& o : work_.opponents) {
    const double d = o.pos.dist(from.ball);
    const double step = std::min(close_in, std::max(0.0, d - 1.0));
    if (step > 0.0) o.pos += (from.ball - o.pos).with_length(step);
    o.vel = {};
  }
}

std::vector<ActionCandidate> ActionContext::generate(const ChainState& from) {
  std::vector<ActionCandidate> out;
  if (from.scored) return out;
  prepare(from);
  add_shots(from, out);
  add_passes(from, out);
  add_dribbles(from, out);
  if (from.time == 0) {
    // hold: keep the ball where it is; safe while the nearest opponent needs a few steps
    int reach = 1000;
    for (const auto& o : work_.opponents) {
      if (o.pos_count > 30) continue;
      const PlayerType& t = work_.type_of(o);
      reach = std::min(reach, reach_steps_lower_bound(t, o.pos, o.vel, from.ball, t.kickable_area(work_.sp)) -
                                  std::min(o.pos_count, 3));
    }
    ActionCandidate h;
    h.kind = ActionKind::Hold;
    h.plan.kind = "hold";
    h.plan.target = from.ball;
    h.margin = reach - 1;
    h.result = from;
    h.result.time = from.time + 2;
    h.result.margin = std::min(from.margin, h.margin);
    if (h.margin >= 2) out.push_back(h);
  }
  return out;
}

bool ActionContext::try_pass(const ChainState& from, const PlayerObject& m, Vec2 target, double end_speed,
                             ActionKind kind, std::vector<ActionCandidate>& out) {
  const Scene& s = work_;
  if (!on_pitch(target, 1.5)) return false;
  const double d = target.dist(from.ball);
  if (d < cfg_.min_pass_dist || d > cfg_.max_pass_dist) return false;
  const double speed =
      first_speed_cap(from, target, std::min(cfg_.max_kick_speed, first_speed_for(d, end_speed, s.sp.ball_decay)));
  const auto steps = ball_steps_to_travel(speed, d, s.sp.ball_decay);
  if (!steps) return false;
  int receive = *steps;
  if (target.dist(m.pos) > 0.5) {
    const double control = s.default_type.kickable_area(s.sp);
    const int slack = kind == ActionKind::ThroughPass ? 1 : 0;
    if (reach_steps_lower_bound(s.type_of(m), m.pos, m.vel, target, control) > *steps + slack) return false;
    const int r = player_reach_steps(s.type_of(m), s.sp, m.pos, m.vel, m.body, target,
                                     s.default_type.kickable_area(s.sp), m.body_count < 2, *steps + 1);
    if (r > *steps + (kind == ActionKind::ThroughPass ? 1 : 0)) return false;
    receive = std::max(receive, r);
  }
  ++checks_;
  const Vec2 vel = (target - from.ball).with_length(speed);
  const int need = cfg_.min_pass_margin - (target.x > cfg_.contested_from_x ? 1 : 0);
  const int margin = path_margin(s, from.ball, vel, receive + 2, true, need, kMarginCap);
  if (margin < need) return false;
  if (kind != ActionKind::ThroughPass && from.ball.x > 30.0 && std::fabs(from.ball.y) > 14.0 && in_penalty_area(target))
    kind = ActionKind::Cross;
  ActionCandidate c;
  c.kind = kind;
  c.plan.kind = std::string(action_family(kind));
  c.plan.target = target;
  c.plan.first_speed = speed;
  c.plan.ball_steps = *steps;
  c.plan.receiver = m.unum;
  c.margin = margin;
  c.result.ball = target;
  c.result.holder = m.unum;
  c.result.time = from.time + receive + 1;
  c.result.margin = std::min(from.margin, margin);
  out.push_back(std::move(c));
  return true;
}

void ActionContext::add_passes(const ChainState& from, std::vector<ActionCandidate>& out) {
  const Scene& s = work_;
  const double offside = s.offside_line_x;
  for (const auto& m : s.teammates) {
    if (m.unum == 0 || m.unum == from.holder || m.goalie || m.pos_count > 5) continue;
    if (offside > 0.0 && m.pos.x > offside + 0.3) continue;  // offside when the pass is kicked
    const double dist = m.pos.dist(from.ball);
    if (dist > cfg_.max_pass_dist + 6.0) continue;
    try_pass(from, m, m.pos, 1.4, ActionKind::Pass, out);
    if (cfg_.lead_passes) {
      for (double dir : {0.0, -45.0, 45.0, -90.0, 90.0}) try_pass(from, m, m.pos + Vec2::polar(4.0, dir), 0.8, ActionKind::LeadPass, out);
      for (double dir : {0.0, -40.0, 40.0}) try_pass(from, m, m.pos + Vec2::polar(8.0, dir), 0.7, ActionKind::LeadPass, out);
    }
    // through passes: receivers near the last line, into the space behind it
    if (cfg_.through_passes && m.pos.x > from.ball.x - 5.0 && (offside <= 0.0 || m.pos.x > offside - 12.0))
      for (double dir : {0.0, -30.0, 30.0}) {
        Vec2 t = m.pos + Vec2::polar(13.0, dir);
        t.x = std::min(t.x, kPitchHalfLength - 3.0);
        try_pass(from, m, t, 0.6, ActionKind::ThroughPass, out);
      }
  }
}

void ActionContext::add_dribbles(const ChainState& from, std::vector<ActionCandidate>& out) {
  const Scene& s = work_;
  const PlayerObject* holder = find_unum(s.teammates, from.holder);
  if (!holder) return;
  const PlayerType& t = from.holder == s.self.unum ? s.self_type : s.default_type;
  const double run = t.real_speed_max(s.sp) * 0.85;
  const double to_goal = (kGoal - from.ball).th();
  const auto add = [&](double dir, double len, ActionKind kind) {
    const Vec2 target = from.ball + Vec2::polar(len, dir);
    if (!on_pitch(target, 1.5)) return;
    int n;
    double speed;
    if (kind == ActionKind::Dribble) {
      // ball speed such that it is still moving slowly when we catch up
      n = static_cast<int>(std::ceil(len / run)) + 1;
      speed = len * (1.0 - s.sp.ball_decay) / (1.0 - std::pow(s.sp.ball_decay, n));
      if (first_speed_cap(from, target, speed) < speed - 0.05) return;  // needs two kicks
    } else {
      speed = first_speed_cap(from, target, std::min(cfg_.max_kick_speed, first_speed_for(len, 0.5, s.sp.ball_decay)));
      const auto steps = ball_steps_to_travel(speed, len, s.sp.ball_decay);
      if (!steps) return;
      const int r = player_reach_steps(t, s.sp, holder->pos, holder->vel, holder->body, target,
                                       t.kickable_area(s.sp), true, *steps + 3);
      if (r > *steps + 2) return;
      n = std::max(*steps, r);
    }
    ++checks_;
    const Vec2 vel = (target - from.ball).with_length(speed);
    const int need = cfg_.min_dribble_margin + (kind == ActionKind::SelfPass ? 1 : 0) -
                     (target.x > cfg_.contested_from_x ? 1 : 0);
    const int margin = path_margin(s, from.ball, vel, n + 2, false, need, kMarginCap);
    if (margin < need) return;
    ActionCandidate c;
    c.kind = kind;
    c.plan.kind = std::string(action_family(kind));
    c.plan.target = target;
    c.plan.first_speed = speed;
    c.plan.ball_steps = n;
    c.margin = margin;
    c.result.ball = target;
    c.result.holder = from.holder;
    c.result.time = from.time + n;
    c.result.margin = std::min(from.margin, margin);
    out.push_back(std::move(c));
  };
  for (double dir : {0.0, -30.0, 30.0, -60.0, 60.0, -90.0, 90.0})
    for (double len : {3.0, 5.0, 8.0}) add(dir, len, ActionKind::Dribble);
  for (double off : {0.0, -30.0, 30.0}) add(normalize_deg(to_goal + off), 5.0, ActionKind::Dribble);
  if (cfg_.self_passes)
    for (double dir : {0.0, -25.0, 25.0})
      for (double len : {10.0, 16.0}) add(dir, len, ActionKind::SelfPass);
}

void ActionContext::add_shots(const ChainState& from, std::vector<ActionCandidate>& out) {
  const Scene& s = work_;
  if (from.ball.dist(kGoal) > cfg_.shoot_range) return;
  const double half_goal = s.sp.goal_width / 2.0 - 0.6;
  const double max_speed = std::min(s.sp.ball_speed_max, cfg_.max_kick_speed);
  double goalie_y = 0.0;
  for (const auto& o : s.opponents)
    if (o.goalie) goalie_y = o.pos.y;
  std::optional<ActionCandidate> best;
  double best_score = -1e9;
  for (double y = -half_goal; y <= half_goal + 1e-9; y += half_goal / 6.0) {
    const Vec2 target{kPitchHalfLength + 0.5, y};
    const double speed = first_speed_cap(from, target, max_speed);
    const auto steps = ball_steps_to_travel(speed, from.ball.dist(target), s.sp.ball_decay);
    if (!steps) continue;
    ++checks_;
    const Vec2 vel = (target - from.ball).with_length(speed);
    const int need = cfg_.min_shot_margin - (target.x > cfg_.contested_from_x ? 1 : 0);
    const int margin = path_margin(s, from.ball, vel, *steps, true, need, kMarginCap);
    if (margin < need) continue;
    const double score = std::min(margin, 10) + 0.3 * std::fabs(goalie_y - y);
    if (best && score <= best_score) continue;
    best_score = score;
    ActionCandidate c;
    c.kind = ActionKind::Shoot;
    c.plan.kind = "shoot";
    c.plan.target = target;
    c.plan.first_speed = speed;
    c.plan.ball_steps = *steps;
    c.margin = margin;
    c.result.ball = target;
    c.result.holder = 0;
    c.result.time = from.time + *steps;
    c.result.margin = std::min(from.margin, margin);
    c.result.scored = true;
    best = std::move(c);
  }
  if (best) out.push_back(std::move(*best));
}

std::vector<ActionCandidate> generate_actions(const Scene& s, const ActionGenConfig& cfg) {
  ActionContext ctx(s, cfg);
  return ctx.generate(ctx.root_state());
}

}  // namespace gliders::agent
