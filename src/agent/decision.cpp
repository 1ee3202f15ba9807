// The base decision policy (see decision.h), and the Scene/CommandSet adapters.
#include "gliders/agent/decision.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gliders/agent/action_trace.h"
#include "gliders/agent/defense.h"
#include "gliders/agent/goalie.h"
#include "gliders/agent/intercept.h"
#include "gliders/agent/kick.h"
#include "gliders/agent/neck.h"
#include "gliders/agent/positioning.h"
#include "gliders/agent/setplay.h"
#include "gliders/agent/stamina.h"
#include "gliders/core/angle.h"

namespace gliders::agent {

Scene scene_from_world(const WorldModel& w) {
  Scene s;
  s.sp = w.sp();
  const auto& types = w.player_types();
  s.default_type = types.empty() ? PlayerType::default_type(s.sp) : types.front();
  s.self_type = s.default_type;
  for (const auto& t : types)
    if (t.id == w.self().type_id) s.self_type = t;
  // per-player types for Scene::type_of: teammates' from the server, opponents' from our coach
  s.types = &types;
  s.self = w.self();
  s.ball = w.ball();
  s.teammates = w.teammates();
  s.opponents = w.opponents();
  s.mode = w.game_mode();
  s.cycle = w.cycle();
  s.our_score = w.our_score();
  s.their_score = w.their_score();
  s.offside_line_x = w.offside_line_x();
  return s;
}

void apply(const Act& a, CommandSet& out) {
  switch (a.body) {
    case BodyCommand::Dash: out.dash(a.a1, a.a2); break;
    case BodyCommand::Turn: out.turn(a.a1); break;
    case BodyCommand::Kick: out.kick(a.a1, a.a2); break;
    case BodyCommand::Tackle: out.tackle(a.a1, false); break;
    case BodyCommand::Catch: out.catch_ball(a.a1); break;
    case BodyCommand::Move: out.move({a.a1, a.a2}); break;
    case BodyCommand::None: break;
  }
  if (a.neck) out.turn_neck(*a.neck);
  if (a.view) out.change_view(*a.view);
}

std::optional<Act> execute_plan(const Scene& s, const KickPlan& plan) {
  // the search planned single kicks under pressure (ActionContext): execute them as such
  SmartKickOptions opt;
  if (ball_under_pressure(s, ActionGenConfig{}.pressure_dist)) opt.max_steps = 1;
  auto r = smart_kick(s, plan.target, plan.first_speed, opt);
  if (!r) return std::nullopt;
  Act a = r->first;
  a.label = plan.kind.empty() ? "kick" : plan.kind;
  return a;
}

std::unique_ptr<Brain> make_base_brain(BaseConfig cfg) { return std::make_unique<BaseBrain>(std::move(cfg)); }

void BaseBrain::think(const WorldModel& world, CommandSet& out) {
  const Scene s = scene_from_world(world);
  apply(decide(s), out);
}

namespace {

bool is_penalty_mode(const GameMode& m) {
  using P = PlayModeType;
  return m.type == P::PenaltySetup || m.type == P::PenaltyReady || m.type == P::PenaltyTaken ||
         m.type == P::PenaltyKick || m.type == P::PenaltyMiss || m.type == P::PenaltyScore;
}

/// The scene seen from the other end (180 degree rotation). Body-relative commands (dash,
/// turn, kick, catch, tackle directions) mean the same in both frames.
Scene rotated_180(const Scene& s) {
  Scene r = s;
  const auto flip = [](Vec2 v) { return Vec2{-v.x, -v.y}; };
  r.self.pos = flip(s.self.pos);
  r.self.vel = flip(s.self.vel);
  r.self.body = normalize_deg(s.self.body + 180.0);
  r.ball.pos = flip(s.ball.pos);
  r.ball.vel = flip(s.ball.vel);
  r.ball.rpos = flip(s.ball.rpos);
  r.ball.angle_from_self = normalize_deg(s.ball.angle_from_self + 180.0);
  for (auto* list : {&r.teammates, &r.opponents})
    for (auto& p : *list) {
      p.pos = flip(p.pos);
      p.vel = flip(p.vel);
      p.body = normalize_deg(p.body + 180.0);
      p.face = normalize_deg(p.face + 180.0);
    }
  return r;
}

// The holder's safety rule near our own goal (BaseBrain::with_ball).
constexpr double kClearZoneX = -17.5;       ///< ball in our third
constexpr double kClearPressureDist = 5.0;  ///< m: an opponent this close to the ball
constexpr int kClearMargin = 3;             ///< a keep with less margin (steps) is cleared instead
constexpr double kKickerSearchDist = 2.5;  ///< m: who kicked is looked for this close to the ball
constexpr int kClearPassMargin = 3;         ///< a pass with less margin (steps) is cleared instead
constexpr double kDribbleContestX = -10.0;  ///< contests_dribble: the ball this deep in our half
constexpr int kDribbleContestSteps = 4;     ///< ... and we reach it at most this many steps after him

bool is_before_kick_off(const GameMode& m) {
  return m.type == PlayModeType::BeforeKickOff || m.type == PlayModeType::AfterGoal;
}

/// The debug stream's role of a decision that neither the holder search nor the positioning
/// traced, by the branch of BaseBrain::decide that took it.
std::string_view untraced_role(const Scene& s) {
  if (is_before_kick_off(s.mode)) return "kickoff";
  if (is_penalty_mode(s.mode)) return "penalty";
  if (s.self.goalie) return "goalie";
  if (s.mode.is_play_on() || set_play_kicker(s.mode) == Team::Neutral) return "chase";  // intercept, tackle
  return "setplay";
}

/// Someone else is at the ball (by our estimate).
bool other_player_at_ball(const Scene& s, double margin) {
  for (const auto* list : {&s.teammates, &s.opponents})
    for (const auto& p : *list)
      if (p.pos_count <= 2 && p.pos.dist(s.ball.pos) <= s.default_type.kickable_area(s.sp) + margin) return true;
  return false;
}

SetPlayState set_play_state(const BaseMemory& m, const FormationSet& f) {
  return {m.mode_cycles, m.setplay_kicked, m.setplay_kicked && m.dashed_since_kick, &f};
}

}  // namespace

void BaseBrain::remember(const Scene& s) {
  if (s.mode.raw != mem_.mode_raw) {
    const bool to_play_on = s.mode.is_play_on();
    mem_.mode_raw = s.mode.raw;
    mem_.mode_cycles = 0;
    if (!to_play_on) {
      mem_.setplay_kicked = false;
      mem_.dashed_since_kick = false;
      mem_.last_toucher = Team::Neutral;
      mem_.goalie_moves = 0;
    }
  } else {
    ++mem_.mode_cycles;
  }
  if (mem_.setplay_kicked) {
    ++mem_.lock_cycles;
    if (mem_.last_body == BodyCommand::Dash) mem_.dashed_since_kick = true;
    // the set-play kick stops counting once another player has touched the ball: the ball's
    // velocity changed beyond decay while somebody else was at it
    bool touched = false;
    if (mem_.prev_ball_vel && s.ball.vel_count == 0 && mem_.last_body != BodyCommand::Kick) {
      const Vec2 expected = *mem_.prev_ball_vel * s.sp.ball_decay;
      touched = (s.ball.vel - expected).r() > 0.3 + 0.1 * s.ball.vel.r() && other_player_at_ball(s, 0.8);
    }
    // our restart other than a goal kick still on two cycles after our kick: the kick missed
    // the ball (any kick of the restart makes it play_on), so there is no second touch yet
    const bool kick_missed = !s.mode.is_play_on() && s.mode.type != PlayModeType::GoalKick &&
                             set_play_kicker(s.mode) == Team::Ours && mem_.lock_cycles >= 2;
    if (touched || kick_missed || mem_.lock_cycles > 300) {
      mem_.setplay_kicked = false;
      mem_.dashed_since_kick = false;
    }
  }
  // last touch for the back-pass rule (a rough estimate: who was at the ball)
  for (const auto& m : s.teammates)
    if (m.pos_count <= 1 && m.pos.dist(s.ball.pos) <= s.default_type.kickable_area(s.sp)) mem_.last_toucher = Team::Ours;
  for (const auto& o : s.opponents)
    if (o.pos_count <= 1 && o.pos.dist(s.ball.pos) <= s.default_type.kickable_area(s.sp)) mem_.last_toucher = Team::Theirs;
  // a kick seen as a jump in the ball's velocity was made by the player nearest to where the
  // ball was (the goalie's back-pass rule needs this for passes from far away, whose kicker
  // he did not see at the ball)
  if (mem_.prev_ball_vel && s.ball.vel_count == 0) {
    const Vec2 expected = *mem_.prev_ball_vel * s.sp.ball_decay;
    if ((s.ball.vel - expected).r() > 0.4 + 0.1 * s.ball.vel.r()) {
      double best = kKickerSearchDist;
      for (const auto* list : {&s.teammates, &s.opponents})
        for (const auto& p : *list) {
          const double d = p.pos.dist(mem_.prev_ball_pos);
          if (p.pos_count <= 5 && d < best) {
            best = d;
            mem_.last_toucher = list == &s.teammates ? Team::Ours : Team::Theirs;
          }
        }
    }
  }
  if (mem_.last_body == BodyCommand::Kick) mem_.last_toucher = Team::Ours;
  mem_.prev_ball_pos = s.ball.pos;
  mem_.prev_ball_vel.reset();
  if (s.ball.vel_count == 0) mem_.prev_ball_vel = s.ball.vel;
}

Act BaseBrain::decide(const Scene& s) {
  trace_.clear();
  remember(s);
  Act a;
  const Team kicker = set_play_kicker(s.mode);
  if (is_before_kick_off(s.mode)) {
    const Vec2 p = kick_off_position(s, cfg_.formations, s.self.unum);
    if (s.self.pos.dist(p) > 1.0 && s.self.move_count < 1000) a = Act::move(p).named("kick_off_move");
    else if (auto t = turn_to_point(s, s.ball.pos, 10.0)) a = t->named("kick_off_face");
  } else if (is_penalty_mode(s.mode)) {
    // penalty shoot-out: the server places the players; our taker plays the ball like in
    // play on (shoot / dribble, multiple kicks allowed), our goalie defends like in play on
    const bool ours = kicker == Team::Ours;
    const bool taking = ours && !s.self.goalie && set_play_taker(s) == s.self.unum;
    if (taking && s.mode.type != PlayModeType::PenaltySetup) {
      const bool flip = s.ball.pos.x < 0.0;  // attack the goal at the ball
      a = flip ? play_on(rotated_180(s)) : play_on(s);
      if (flip) rotate_180(trace_);  // back to our team frame
    }
    else if (!ours && s.self.goalie) a = s.ball.pos.x > 0.0 ? goalie(rotated_180(s)) : goalie(s);
    else if (auto t = turn_to_point(s, s.ball.pos, 10.0)) a = t->named("penalty_wait");
    else a.label = "penalty_wait";
  } else if (s.self.goalie) {
    a = goalie(s);
  } else if (s.mode.is_play_on() || kicker == Team::Neutral) {
    a = play_on(s);
  } else if (kicker == Team::Ours) {
    if (set_play_takes(s, set_play_state(mem_, cfg_.formations))) {
      a = set_play_taker_action(s, set_play_state(mem_, cfg_.formations));
    } else if (s.mode.type == PlayModeType::KickOff) {
      if (auto t = turn_to_point(s, s.ball.pos, 10.0)) a = t->named("kick_off_wait");
    } else {
      GoToOptions opt;
      opt.dist_thr = 1.0;
      if (auto g = go_to_point(s, set_play_position(s, cfg_.formations, s.self.unum), opt)) a = g->named("setplay_position");
      else if (auto t = turn_to_point(s, s.ball.pos, 10.0)) a = t->named("setplay_face");
    }
  } else {
    GoToOptions opt;
    opt.dist_thr = 1.0;
    if (s.mode.type == PlayModeType::KickOff) {
      if (auto t = turn_to_point(s, s.ball.pos, 10.0)) a = t->named("kick_off_wait");
    } else if (auto g = go_to_point(s, set_play_position(s, cfg_.formations, s.self.unum), opt)) {
      a = g->named("setplay_defend");
    } else if (auto t = turn_to_point(s, s.ball.pos, 10.0)) {
      a = t->named("setplay_face");
    }
  }
  if (a.label.empty()) a.label = "idle";
  after_decision(s, a);
  if (trace_.cycle < 0) trace_ = action_trace(s, a, untraced_role(s), cfg_.formations);
  return a;
}

void BaseBrain::after_decision(const Scene& s, Act& a) {
  // a second touch after the set-play kick and a dash would be a free-kick fault
  if (a.body == BodyCommand::Kick && mem_.setplay_kicked && mem_.dashed_since_kick) {
    a = Act{}.named("no_double_touch");
    if (auto t = turn_to_point(s, s.ball.pos, 10.0)) a = t->named("no_double_touch");
  }
  if (mem_.setplay_kicked && mem_.dashed_since_kick) a = keep_clear_of_ball(s, a);  // a contact is a touch
  if (a.body == BodyCommand::Kick && !s.mode.is_play_on() && set_play_kicker(s.mode) == Team::Ours) {
    mem_.setplay_kicked = true;
    mem_.dashed_since_kick = false;
    mem_.lock_cycles = 0;
  }
  if (a.body != BodyCommand::Move) {
    if (!a.neck) a.neck = neck_action(s, a);
    if (cfg_.view_control && !a.view) a.view = view_action(s);
  }
  if (a.body == BodyCommand::Move) ++mem_.goalie_moves;
  mem_.last_body = a.body;
}

Act BaseBrain::play_on(const Scene& s) {
  if (s.kickable() && !(mem_.setplay_kicked && mem_.dashed_since_kick)) return with_ball(s);
  return without_ball(s);
}

namespace {

TraceCandidate trace_candidate(const std::vector<ChainStep>& chain) {
  TraceCandidate c;
  const ActionCandidate& first = chain.front().action;
  c.kind = std::string(action_kind_name(first.kind));
  c.target = first.plan.target;
  c.receiver = first.plan.receiver;
  c.state = chain.back().state;  // the chain is rated against its last action's state
  c.rating = chain.back().rating;
  c.depth = static_cast<int>(chain.size());
  return c;
}

/// The kick (or hold) that starts a chain.
std::optional<Act> execute_first(const Scene& s, const ActionCandidate& a) {
  if (a.kind == ActionKind::Hold) {
    if (auto h = hold_ball(s)) return h->named("hold");
    return std::nullopt;
  }
  return execute_plan(s, a.plan);
}

}  // namespace

namespace {

/// The ball runs at our goal through our feet (a shot, a deflection): one kick that turns it
/// away now. A plan of several kicks would let it run on, and an unchecked one may even
/// speed it into the goal.
std::optional<Act> turn_away_from_goal(const Scene& s) {
  if (s.ball.pos.x > -kPenaltyAreaX + 6.0 || !heads_into_our_goal(s.sp, s.ball.pos, s.ball.vel)) return std::nullopt;
  SmartKickOptions one;
  one.max_steps = 1;
  const KickPlan clear = clear_plan(s);
  if (auto r = smart_kick(s, clear.target, clear.first_speed, one))
    if (r->steps == 1 && r->final_vel.r() > 1.0 && !heads_into_our_goal(s.sp, s.ball.pos, r->final_vel))
      return r->first.named("clear_off_the_line");
  return deflect_kick(s);
}

}  // namespace

Act BaseBrain::with_ball(const Scene& s) {
  if (auto a = turn_away_from_goal(s)) {
    trace_.cycle = s.cycle;
    trace_.unum = s.self.unum;
    trace_.role = "holder";
    trace_.chosen = fallback_candidate(s, *a);
    return *a;
  }
  const auto start = std::chrono::steady_clock::now();
  TropismEvaluator tropism(cfg_.search.eval);
  TacticsEvaluator tactics(cfg_.search.eval);
  Evaluator& eval = cfg_.holder == HolderEvaluation::Tactics ? static_cast<Evaluator&>(tactics) : tropism;
  // In synch mode (fast mode included) the server waits for (done): the wall-clock cap would
  // only make decisions depend on the machine's load, so the node budget alone limits the search.
  ChainSearchConfig search = cfg_.search;
  if (s.sp.synch_mode) search.time_budget_ms = 0.0;
  const ChainResult r = search_chain(s, eval, search);
  trace_.cycle = s.cycle;
  trace_.unum = s.self.unum;
  trace_.role = "holder";
  trace_.nodes = r.nodes;
  trace_.states.assign(eval.states().begin(), eval.states().end());
  for (const auto& alt : r.alternatives) trace_.top.push_back(trace_candidate(alt));
  std::optional<Act> act;
  if (!r.chain.empty()) {
    trace_.chosen = trace_candidate(r.chain);
    const ActionCandidate& first = r.chain.front().action;
    // near our goal a hold or dribble that an opponent may still reach risks a shot on our
    // goal when it fails: the ball goes far away instead. So does a pass that an opponent
    // nearly reaches: against a pressing team most of them are intercepted there.
    const bool keep = first.kind == ActionKind::Hold || first.kind == ActionKind::Dribble ||
                      first.kind == ActionKind::SelfPass;
    const bool risky = first.margin < (keep ? kClearMargin : kClearPassMargin) && first.kind != ActionKind::Shoot;
    if (s.ball.pos.x < kClearZoneX && risky && ball_under_pressure(s, kClearPressureDist)) {
      act = execute_plan(s, clear_plan(s));
      if (act) act->named("clear_under_pressure");
    }
    if (!act) act = execute_first(s, first);
  }
  trace_.think_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  if (act) return *act;
  Act fallback = with_ball_fallback(s);
  trace_.chosen = fallback_candidate(s, fallback);
  return fallback;
}

Act BaseBrain::with_ball_fallback(const Scene& s) {
  if (auto sh = best_shoot(s))
    if (auto k = execute_plan(s, *sh)) return *k;
  std::optional<KickPlan> pass = best_pass(s);
  std::optional<KickPlan> drib = best_dribble(s);
  // pass when it gains more than dribbling, or when dribbling is not safe
  if (pass && (!drib || pass->score >= drib->score - 2.0 || pass->target.x > s.ball.pos.x + 8.0))
    if (auto k = execute_plan(s, *pass)) return *k;
  if (drib)
    if (auto k = execute_plan(s, *drib)) return *k;
  if (pass)
    if (auto k = execute_plan(s, *pass)) return *k;
  // under pressure or nothing else: clear
  double nearest = 100.0;
  for (const auto& o : s.opponents)
    if (o.pos_count < 10) nearest = std::min(nearest, o.pos.dist(s.ball.pos));
  if (nearest > 6.0 && s.ball.pos.x > -20.0)
    if (auto h = hold_ball(s)) return h->named("hold");
  if (auto k = execute_plan(s, clear_plan(s))) return *k;
  if (auto k = deflect_kick(s)) return *k;
  return Act::kick(s.sp.maxpower, 0.0).named("kick_forward");
}

Act BaseBrain::without_ball(const Scene& s) {
  const bool locked = mem_.setplay_kicked && mem_.dashed_since_kick;
  // tackle a ball that an opponent controls
  bool opp_has_ball = false;
  for (const auto& o : s.opponents)
    if (o.pos_count <= 1 && o.pos.dist(s.ball.pos) <= s.default_type.kickable_area(s.sp)) opp_has_ball = true;
  // near our goal a likely tackle beats waiting for a certain one: his next kick may be a shot
  const double tackle_min = s.ball.pos.x < -kPenaltyAreaX + 5.0 ? 0.6 : 0.8;
  if (!locked && opp_has_ball && tackle_probability(s) >= tackle_min && !tackle_may_be_foul(s))
    return tackle_clear(s);

  const InterceptTable table = intercept_table(s);
  const int self_min = table.self.steps, mate_min = table.teammate.steps, opp_min = table.opponent.steps;
  // chase the ball when we get there first or nearly so; a ball the opponent controls well
  // before us is pressed (goal side) instead of chased from behind
  const bool chase = self_min <= 3 || (self_min <= mate_min && self_min < opp_min + 3) ||
                     contests_dribble(s, table);
  if (!locked && s.ball.known() && self_min < kUnknownCount && mate_min > 0 && chase)
    if (auto a = body_intercept(s, table)) return *a;
  if (!locked && s.ball.known())
    if (auto a = block(s, table)) return *a;
  return position_by_formation(s);
}

bool contests_dribble(const Scene& s, const InterceptTable& table) {
  // A dribbler in our half kicks the ball a few metres ahead and runs after it: between his
  // kicks the ball is free. The first of us to its path, from goal side or level with it,
  // contests it even when he gets there a few steps after the dribbler: waiting beside him
  // (the block point is never reached in time by a defender as fast as he is) lets him run on
  // to our corner flag.
  if (s.ball.pos.x > kDribbleContestX || s.ball.vel.r() < 0.3 || s.ball.vel_count > 2) return false;
  if (table.opponent.steps > 3 || table.self.steps > table.teammate.steps) return false;
  if (table.self.steps > table.opponent.steps + kDribbleContestSteps) return false;
  return s.self.pos.x <= s.ball.pos.x + 1.0;  // not from behind: he never catches up
}

std::optional<Act> BaseBrain::block(const Scene& s, const InterceptTable& table) {
  const auto plan = block_plan(s, table);
  if (!plan || plan->blocker != s.self.unum) return std::nullopt;
  GoToOptions opt;
  opt.dist_thr = 0.5;
  if (auto g = go_to_point(s, plan->point, opt)) return g->named("block");
  if (auto t = turn_to_point(s, s.ball.pos, 15.0)) return t->named("block_face");
  return std::nullopt;
}

Act BaseBrain::position_by_formation(const Scene& s) {
  const InterceptTable table = intercept_table(s, 30);
  const bool ours = table.our_ball();
  const Formation& f = ours ? cfg_.formations.offense : cfg_.formations.defense;
  if (cfg_.positioning == OffBallPositioning::DesirableStates) {
    const PositionChoice c = choose_position(s, f, table);
    if (trace_.cycle < 0) trace_ = position_trace(s, c);  // the holder search did not trace
    return go_to_position(s, c, positioning_dash_power(s, table, mem_.recovering));
  }
  Vec2 p = f.position(s.self.unum, s.ball.pos);
  if (s.offside_line_x > 0.0) p.x = std::min(p.x, s.offside_line_x - 1.0);
  if (trace_.cycle < 0) trace_ = formation_trace(s, p);
  GoToOptions opt;
  opt.dist_thr = std::max(1.0, s.ball.pos.dist(p) * 0.08);
  opt.max_power = positioning_dash_power(s, table, mem_.recovering);
  if (auto g = go_to_point(s, p, opt)) return g->named("formation");
  if (auto t = turn_to_point(s, s.ball.pos, 15.0)) return t->named("formation_face");
  return Act{}.named("formation_wait");
}

Act BaseBrain::goalie(const Scene& s) {
  const Team kicker = set_play_kicker(s.mode);
  if (!s.mode.is_play_on() && kicker == Team::Ours) {
    const bool holding = s.kickable() && s.ball.pos.x < -kPenaltyAreaX &&
                         (s.mode.type == PlayModeType::FreeKick || s.mode.type == PlayModeType::GoalieCatchBall);
    if (holding) {
      GoalieFreeKickState st{mem_.mode_cycles, mem_.goalie_moves};
      return goalie_free_kick(s, st);
    }
    const SetPlayState st = set_play_state(mem_, cfg_.formations);
    if (set_play_takes(s, st)) return set_play_taker_action(s, st);
  }
  if (s.mode.is_play_on() || kicker == Team::Neutral || is_penalty_mode(s.mode)) {
    if (auto c = goalie_catch(s, mem_.last_toucher == Team::Ours && !is_penalty_mode(s.mode))) return *c;
    if (s.kickable() && !(mem_.setplay_kicked && mem_.dashed_since_kick)) {
      if (auto k = turn_away_from_goal(s)) return *k;
      if (auto p = best_pass(s))
        if (p->target.x > s.ball.pos.x + 5.0)
          if (auto k = execute_plan(s, *p)) return k->named("goalie_pass");
      if (auto k = execute_plan(s, clear_plan(s))) return k->named("goalie_clear");
    }
    // a shot on our goal: run to where he can catch it (the catch above happens on arrival)
    if (mem_.last_toucher != Team::Ours && !(mem_.setplay_kicked && mem_.dashed_since_kick))
      if (auto a = goalie_save(s)) return *a;
    const InterceptTable table = intercept_table(s);
    const bool in_area = table.self.point.x < -kPenaltyAreaX + 1.0 && std::fabs(table.self.point.y) < kPenaltyAreaHalfWidth;
    if (in_area && table.self.steps <= table.teammate.steps && table.self.steps < table.opponent.steps + 3 &&
        !(mem_.setplay_kicked && mem_.dashed_since_kick))
      if (auto a = body_intercept(s, table)) return a->named("goalie_intercept");
    // an opponent dribbling in our area close by: step onto the ball, to catch it the moment
    // it comes within reach (waiting on the line only lets him choose the corner)
    const bool ball_in_area = s.ball.pos.x < -kPenaltyAreaX && std::fabs(s.ball.pos.y) < kPenaltyAreaHalfWidth;
    if (ball_in_area && table.opponent.steps <= 1 && s.ball.pos.dist(s.self.pos) < 5.0 &&
        !(mem_.setplay_kicked && mem_.dashed_since_kick)) {
      GoToOptions opt;
      opt.dist_thr = 0.3;
      opt.save_stamina = false;
      if (auto g = go_to_point(s, s.ball.pos, opt)) return g->named("goalie_charge");
    }
  }
  GoToOptions opt;
  opt.dist_thr = 0.5;
  // with the ball in our half a late step to the new angle is a goal: his stamina is rarely short
  opt.save_stamina = s.ball.pos.x > 0.0;
  if (auto g = go_to_point(s, goalie_position(s), opt)) return g->named("goalie_position");
  if (auto t = goalie_stance(s)) return t->named("goalie_face");
  return Act{}.named("goalie_wait");
}

}  // namespace gliders::agent
