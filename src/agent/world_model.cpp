// The world model: self-localisation, ball and player tracking, play mode (see world_model.h).
#include "gliders/agent/world_model.h"
#include "gliders/agent/type_estimator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "gliders/agent/brain.h"
#include "gliders/agent/skills.h"
#include "gliders/core/angle.h"

namespace gliders::agent {
namespace {

// Landmark positions in the left team's frame (spec 2.2).
const std::map<std::string, Vec2, std::less<>>& landmark_table() {
  static const std::map<std::string, Vec2, std::less<>> table = [] {
    std::map<std::string, Vec2, std::less<>> t;
    const double gw = 7.01;
    t["f c"] = {0, 0};
    t["f c t"] = {0, -34};
    t["f c b"] = {0, 34};
    t["f r t"] = {52.5, -34};
    t["f r b"] = {52.5, 34};
    t["f l t"] = {-52.5, -34};
    t["f l b"] = {-52.5, 34};
    t["f g r b"] = {52.5, gw};
    t["g r"] = {52.5, 0};
    t["f g r t"] = {52.5, -gw};
    t["f g l b"] = {-52.5, gw};
    t["g l"] = {-52.5, 0};
    t["f g l t"] = {-52.5, -gw};
    t["f p r b"] = {36, 20.16};
    t["f p r c"] = {36, 0};
    t["f p r t"] = {36, -20.16};
    t["f p l b"] = {-36, 20.16};
    t["f p l c"] = {-36, 0};
    t["f p l t"] = {-36, -20.16};
    t["f t 0"] = {0, -39};
    t["f b 0"] = {0, 39};
    for (int k = 10; k <= 50; k += 10) {
      const std::string n = std::to_string(k);
      t["f t r " + n] = {double(k), -39};
      t["f t l " + n] = {double(-k), -39};
      t["f b r " + n] = {double(k), 39};
      t["f b l " + n] = {double(-k), 39};
    }
    t["f r 0"] = {57.5, 0};
    t["f l 0"] = {-57.5, 0};
    for (int k = 10; k <= 30; k += 10) {
      const std::string n = std::to_string(k);
      t["f r t " + n] = {57.5, double(-k)};
      t["f r b " + n] = {57.5, double(k)};
      t["f l t " + n] = {-57.5, double(-k)};
      t["f l b " + n] = {-57.5, double(k)};
    }
    return t;
  }();
  return table;
}

double sign_of(Side s) { return s == Side::Right ? -1.0 : 1.0; }

// Where the referee puts the ball for a goal kick (spec, restart placements: 5.5 m from the
// goal line, half the goal area width to the side).
constexpr double kGoalKickSpotX = 52.5 - 5.5;
constexpr double kGoalKickSpotY = 9.16;

// Relative velocity of a seen object from its distance/direction change (spec 8.3.6), in the
// observer's head frame.
Vec2 relative_velocity(double dist, double dir, double dchg, double dirchg) {
  const Vec2 e = Vec2::polar(1.0, dir);
  const Vec2 t{-e.y, e.x};  // +90 degrees
  return e * dchg + t * (dirchg * kDeg2Rad * dist);
}

// Standard deviation of a quantised distance: the log step (q/2 relative) plus the 0.1 rounding.
double dist_sigma(double d, double q) { return d * q * 0.5 / std::sqrt(3.0) + 0.03; }

}  // namespace

// ------------------------------------------------------------------------------------------
Team GameMode::kicker() const {
  switch (type) {
    case PlayModeType::KickOff: case PlayModeType::KickIn: case PlayModeType::FreeKick:
    case PlayModeType::CornerKick: case PlayModeType::GoalKick:
    case PlayModeType::IndirectFreeKick: case PlayModeType::GoalieCatchBall:
    case PlayModeType::PenaltySetup: case PlayModeType::PenaltyReady:
    case PlayModeType::PenaltyTaken: case PlayModeType::PenaltyKick:
      return side;
    case PlayModeType::Offside: case PlayModeType::FoulCharge: case PlayModeType::FoulPush:
    case PlayModeType::BackPass: case PlayModeType::FreeKickFault: case PlayModeType::CatchFault:
    case PlayModeType::IllegalDefense:
      return side == Team::Ours ? Team::Theirs : side == Team::Theirs ? Team::Ours : Team::Neutral;
    case PlayModeType::AfterGoal:  // the conceding team kicks off
      return side == Team::Ours ? Team::Theirs : side == Team::Theirs ? Team::Ours : Team::Neutral;
    default:
      return Team::Neutral;
  }
}
bool GameMode::is_penalty() const {
  switch (type) {
    case PlayModeType::PenaltySetup: case PlayModeType::PenaltyReady:
    case PlayModeType::PenaltyTaken: case PlayModeType::PenaltyMiss:
    case PlayModeType::PenaltyScore: case PlayModeType::PenaltyKick:
      return true;
    default:
      return false;
  }
}

GameMode parse_game_mode(std::string_view name, Side our_side) {
  GameMode m;
  m.raw = std::string(name);
  static const std::pair<std::string_view, PlayModeType> prefixed[] = {
      {"kick_off", PlayModeType::KickOff}, {"kick_in", PlayModeType::KickIn},
      {"free_kick_fault", PlayModeType::FreeKickFault}, {"free_kick", PlayModeType::FreeKick},
      {"corner_kick", PlayModeType::CornerKick}, {"goal_kick", PlayModeType::GoalKick},
      {"goal", PlayModeType::AfterGoal}, {"offside", PlayModeType::Offside},
      {"foul_charge", PlayModeType::FoulCharge}, {"foul_push", PlayModeType::FoulPush},
      {"back_pass", PlayModeType::BackPass}, {"catch_fault", PlayModeType::CatchFault},
      {"indirect_free_kick", PlayModeType::IndirectFreeKick},
      {"illegal_defense", PlayModeType::IllegalDefense},
      {"goalie_catch_ball", PlayModeType::GoalieCatchBall},
      {"penalty_setup", PlayModeType::PenaltySetup}, {"penalty_ready", PlayModeType::PenaltyReady},
      {"penalty_taken", PlayModeType::PenaltyTaken}, {"penalty_miss", PlayModeType::PenaltyMiss},
      {"penalty_score", PlayModeType::PenaltyScore}, {"penalty_kick", PlayModeType::PenaltyKick},
  };
  static const std::pair<std::string_view, PlayModeType> plain[] = {
      {"before_kick_off", PlayModeType::BeforeKickOff}, {"time_over", PlayModeType::TimeOver},
      {"play_on", PlayModeType::PlayOn}, {"drop_ball", PlayModeType::DropBall},
      {"first_half_over", PlayModeType::FirstHalfOver}, {"half_time", PlayModeType::HalfTime},
      {"time_up", PlayModeType::TimeUp}, {"time_up_without_a_team", PlayModeType::TimeUp},
      {"time_extended", PlayModeType::TimeExtended}, {"pause", PlayModeType::Pause},
      {"human_judge", PlayModeType::HumanJudge},
  };
  for (const auto& [n, t] : plain)
    if (name == n) {
      m.type = t;
      return m;
    }
  for (const auto& [p, t] : prefixed) {
    if (name.size() < p.size() + 2 || name.substr(0, p.size()) != p || name[p.size()] != '_')
      continue;
    const char c = name[p.size() + 1];
    if (c != 'l' && c != 'r') continue;
    // "goal_l" or "goal_l_3"; reject "goal_kick_l" matched by "goal" (handled by order above
    // only if the next char is a side letter followed by end or '_').
    if (name.size() > p.size() + 2 && name[p.size() + 2] != '_') continue;
    m.type = t;
    const Side s = c == 'l' ? Side::Left : Side::Right;
    m.side = s == our_side ? Team::Ours : Team::Theirs;
    return m;
  }
  m.type = PlayModeType::Other;
  return m;
}

// ------------------------------------------------------------------------------------------
double SelfState::face() const { return normalize_deg(body + neck); }

WorldModel::WorldModel() : sp_(ServerParams::defaults()), pp_(PlayerParams::defaults()) {
  teammate_types_.fill(-1);
  opponent_type_changed_.fill(false);
  opponent_types_.fill(-1);
  types_.push_back(PlayerType::default_type(sp_));
}

const PlayerObject* WorldModel::teammate(int unum) const {
  for (const auto& p : teammates_)
    if (p.unum == unum && unum > 0) return &p;
  return nullptr;
}
const PlayerObject* WorldModel::opponent(int unum) const {
  for (const auto& p : opponents_)
    if (p.unum == unum && unum > 0) return &p;
  return nullptr;
}
const PlayerObject* WorldModel::their_goalie() const {
  for (const auto& p : opponents_)
    if (p.goalie) return &p;
  return nullptr;
}
const PlayerType& WorldModel::player_type(int id) const {
  for (const auto& t : types_)
    if (t.id == id) return t;
  return types_.front();
}

void WorldModel::set_identity(Side side, int unum, bool goalie, std::string team_name) {
  side_ = side;
  self_.unum = unum;
  self_.goalie = goalie;
  team_name_ = std::move(team_name);
  mode_ = parse_game_mode(mode_.raw, side_);
}
void WorldModel::set_play_mode(std::string_view mode_name) {
  GameMode m = parse_game_mode(mode_name, side_);
  if (m.type == PlayModeType::Other) return;  // cards and other announcements
  mode_cycle_ = time_.cycle;
  if (m.type == PlayModeType::AfterGoal) {
    // "goal_l_N": N is the scoring team's new score.
    const auto us = mode_name.rfind('_');
    int n = -1;
    if (us != std::string_view::npos && us + 1 < mode_name.size() &&
        std::isdigit(static_cast<unsigned char>(mode_name[us + 1])))
      n = std::atoi(std::string(mode_name.substr(us + 1)).c_str());
    if (m.side == Team::Ours) our_score_ = n >= 0 ? n : our_score_ + 1;
    else their_score_ = n >= 0 ? n : their_score_ + 1;
  }
  if (m.type == PlayModeType::KickOff || m.type == PlayModeType::BeforeKickOff) {
    // the referee puts the ball on the centre spot; after a goal the estimate is still in the
    // goal, behind the players, who would turn to it and not see the kick-off ball
    ball_.pos = {};
    ball_.vel = {};
    ball_.pos_count = ball_.vel_count = 0;
    ball_.pos_error = 0.0;
  }
  if (m.type == PlayModeType::GoalKick) {
    // the referee puts the ball still on the goal-kick spot of the side it went out on; the
    // ball is not frozen in goal_kick (it rolls after the kick), so the estimate must not keep
    // the speed it went out with
    const double x = m.side == Team::Ours ? -(kGoalKickSpotX) : kGoalKickSpotX;
    ball_.pos = {x, ball_.pos.y > 0.0 ? kGoalKickSpotY : -kGoalKickSpotY};
    ball_.vel = {};
    ball_.pos_count = ball_.vel_count = 0;
    ball_.pos_error = 0.5;
  }
  mode_ = std::move(m);
}
void WorldModel::set_server_params(const ServerParams& sp) {
  sp_ = sp;
  if (types_.size() == 1 && types_[0].id == 0) types_[0] = PlayerType::default_type(sp_);
}
void WorldModel::set_player_params(const PlayerParams& pp) { pp_ = pp; }
void WorldModel::add_player_type(const PlayerType& t) {
  for (auto& e : types_)
    if (e.id == t.id) {
      e = t;
      return;
    }
  types_.push_back(t);
}
void WorldModel::on_change_player_type(const ChangePlayerType& c) {
  if (c.unum < 1 || c.unum > 11) return;
  if (c.type) {
    teammate_types_[static_cast<std::size_t>(c.unum)] = *c.type;
    if (c.unum == self_.unum) self_.type_id = *c.type;
    for (auto& p : teammates_)
      if (p.unum == c.unum) p.type_id = *c.type;
  } else if (!c.goalie) {
    opponent_type_changed_[static_cast<std::size_t>(c.unum)] = true;
    opponent_types_[static_cast<std::size_t>(c.unum)] = -1;  // until the coach tells again
    for (auto& p : opponents_)
      if (p.unum == c.unum) p.type_id = -1;
  }
}

// ------------------------------------------------------------------------------------------
void WorldModel::new_cycle(int cycle) {
  if (cycle == time_.cycle && sense_time_ >= 0) ++time_.stopped;
  else time_.stopped = 0;
  time_.cycle = cycle;
  heard_.clear();
  predict_objects();
}

void WorldModel::predict_objects() {
  // Ball: one step of free motion unless it is held or play is stopped. A goal kick stays on
  // while the kicked ball rolls through the penalty area: the ball is not frozen then.
  const bool frozen = !mode_.is_play_on() && mode_.type != PlayModeType::Unknown &&
                      mode_.type != PlayModeType::GoalKick;
  if (ball_.pos_count < kUnknownCount) {
    if (!frozen || ball_.vel.r() > 0.0) {
      ball_.pos += ball_.vel;
      ball_.vel *= sp_.ball_decay;
    }
    if (frozen) ball_.vel = {};
    ball_.pos_error += 0.05 + 0.1 * ball_.vel.r();
    ++ball_.pos_count;
    ball_.seen_pos_count = std::min(ball_.seen_pos_count + 1, kUnknownCount);
    if (ball_.vel_count < kUnknownCount) ++ball_.vel_count;
  }
  auto step = [&](std::vector<PlayerObject>& list) {
    for (auto& p : list) {
      const double decay = player_type(p.type_id < 0 ? 0 : p.type_id).player_decay;
      p.pos += p.vel;
      p.vel *= decay;
      p.pos_count = std::min(p.pos_count + 1, kUnknownCount);
      p.vel_count = std::min(p.vel_count + 1, kUnknownCount);
      p.body_count = std::min(p.body_count + 1, kUnknownCount);
      p.heard_pos_count = std::min(p.heard_pos_count + 1, kUnknownCount);
      p.tackling = p.kicking = false;
    }
    // forget players not seen for a long time
    std::erase_if(list, [](const PlayerObject& p) { return p.pos_count > 30; });
  };
  step(teammates_);
  step(opponents_);
}

void WorldModel::update_sense_body(const SenseBody& sb) {
  // The sense_body of a predicted cycle: start again from the state before the prediction
  // (the other objects were already carried forward); the turn/move sent in the predicted
  // cycle act on the next one.
  // A sense_body older than the predicted cycle (the server was slower than our clock) also
  // replaces it: the cycle goes back to the server's, the others stay ahead by the extra steps.
  const bool replaces_prediction = predicted_cycle() && sb.time <= time_.cycle && sb.time > sense_time_;
  std::optional<double> turn_after;
  std::optional<Vec2> move_after;
  if (replaces_prediction) {
    turn_after = last_turn_moment_;
    move_after = last_move_;
    self_ = self_before_prediction_;
    last_turn_moment_ = turn_before_prediction_;
    last_move_ = move_before_prediction_;
  }
  predicted_time_ = -1;
  const Vec2 old_vel = self_.vel;
  const double old_speed = old_vel.r();
  if (replaces_prediction) time_.cycle = sb.time;
  if (!replaces_prediction) {
    // Cycles whose sense_body never came (and were not predicted): carry everything forward.
    const PlayerType& ty = self_type();
    for (int k = time_.cycle + 1; mode_.is_play_on() && sense_time_ >= 0 && k < sb.time && k < time_.cycle + 10; ++k) {
      predict_objects();
      if (self_.pos_count < kUnknownCount) self_.pos += self_.vel * ty.player_decay;
    }
    new_cycle(sb.time);
  }
  sense_time_ = sb.time;
  check_lost_commands(sb);
  infer_mode_from_sense_body(sb);
  const PlayerType& t = self_type();

  // Body: previous body plus the expected effect of the turn we sent (spec 4.4).
  if (last_turn_moment_ && sb.turn > self_.turn_count)
    self_.body = normalize_deg(self_.body + *last_turn_moment_ / (1.0 + t.inertia_moment * old_speed));
  self_.neck = sb.head_angle;
  if (self_.body_count < kUnknownCount) ++self_.body_count;

  self_.vel = Vec2::polar(sb.speed, self_.face() + sb.speed_dir);
  self_.vel_count = self_.body_count;

  // Position: x(t) = x(t-1) + v(t) / decay (the reported velocity is after the decay).
  if (last_move_ && sb.move > self_.move_count) {
    self_.pos = *last_move_;
    self_.pos_error = 0.1;
    self_.pos_count = 0;
  } else if (self_.pos_count < kUnknownCount) {
    if (t.player_decay > 0.0) self_.pos += self_.vel / t.player_decay;
    self_.pos_error += 0.02 + 0.05 * sb.speed;
    ++self_.pos_count;
  }
  last_move_ = move_after;
  last_turn_moment_ = turn_after;

  self_.view_quality = sb.view_quality;
  self_.view_width = sb.view_width;
  // Recovery is not reported: follow the server's rule (spec 5).
  if (sb.stamina <= sp_.recover_dec_thr * sp_.stamina_max && self_.recovery > sp_.recover_min)
    self_.recovery = std::max(sp_.recover_min, self_.recovery - sp_.recover_dec);
  self_.stamina = sb.stamina;
  self_.effort = sb.effort;
  self_.capacity = sb.capacity;
  self_.tackle_expires = sb.tackle_expires;
  self_.foul_charged = sb.foul_charged;
  self_.card = sb.card;
  self_.arm_movable = sb.arm_movable;
  self_.arm_expires = sb.arm_expires;
  self_.focus_point_dist = sb.focus_point_dist;
  self_.focus_point_dir = sb.focus_point_dir;
  self_.attention_side = sb.focus_side;
  self_.attention_unum = sb.focus_unum;
  self_.collision_ball = sb.collision_ball;
  self_.collision_player = sb.collision_player;
  self_.collision_post = sb.collision_post;
  if (self_.catch_ban > 0) --self_.catch_ban;
  if (sb.catch_ > self_.catch_count) self_.catch_ban = sp_.catch_ban_cycle;
  self_.kick_count = sb.kick;
  self_.dash_count = sb.dash;
  self_.turn_count = sb.turn;
  self_.say_count = sb.say;
  self_.turn_neck_count = sb.turn_neck;
  self_.catch_count = sb.catch_;
  self_.move_count = sb.move;
  self_.change_view_count = sb.change_view;
  self_.change_focus_count = sb.change_focus;
  self_.tackle_count = sb.tackle_count;
  self_.arm_count = sb.arm_count;
  self_.attentionto_count = sb.focus_count;
  if (sb.collision_ball && ball_.pos_count > 0) ball_.vel *= 0.1;
  update_derived();
}

void WorldModel::localize(const See& see) {
  const double sgn = sign_of(side_);
  // 1. Face direction from a line (spec 8.3.8): alpha = n - face, DIR = alpha -/+ 90.
  const double face_pred = self_.face();
  std::optional<double> face;
  const Vec2 p0 = self_.pos_count < kUnknownCount ? self_.pos : Vec2{};
  for (const auto& ln : see.lines) {
    // outward normal in the global (left) frame, from the predicted global position
    const Vec2 gp = p0 * sgn;
    double n = 0.0;
    switch (ln.id) {
      case LineId::Left: n = gp.x >= -52.5 ? 180.0 : 0.0; break;
      case LineId::Right: n = gp.x <= 52.5 ? 0.0 : 180.0; break;
      case LineId::Top: n = gp.y >= -34.0 ? -90.0 : 90.0; break;
      case LineId::Bottom: n = gp.y <= 34.0 ? 90.0 : -90.0; break;
    }
    const double alpha = ln.dir < 0 ? ln.dir + 90.0 : ln.dir - 90.0;
    // global -> team frame
    auto team_face = [&](double a) {
      const double g = normalize_deg(n - a);
      return sgn < 0 ? normalize_deg(g + 180.0) : g;
    };
    double f = team_face(alpha);
    if (ln.dir == 0.0 && self_.body_count < kUnknownCount) {  // alpha = +-90: take the closer
      const double f2 = team_face(-alpha);
      if (std::fabs(normalize_deg(f2 - face_pred)) < std::fabs(normalize_deg(f - face_pred))) f = f2;
    }
    face = f;
    break;
  }
  if (!face && self_.body_count >= kUnknownCount) return;
  double f0 = face ? *face : face_pred;

  // 2. Position from the named landmarks, weighted by their quantisation error; search a
  //    small band of face offsets (the line direction is rounded to whole degrees).
  struct Obs {
    Vec2 g;
    double d, dir, w;
  };
  std::vector<Obs> obs;
  const auto& table = landmark_table();
  for (const auto& lm : see.landmarks) {
    if (lm.close_only) continue;
    auto it = table.find(lm.name);
    if (it == table.end()) continue;
    const double s = dist_sigma(lm.dist, sp_.quantize_step_l);
    const double st = lm.dist * 0.5 * kDeg2Rad / std::sqrt(3.0) + 0.01;
    obs.push_back({it->second * sgn, lm.dist, lm.dir, 1.0 / (s * s + st * st)});
  }
  if (obs.empty()) {
    if (face) {
      self_.body = normalize_deg(*face - self_.neck);
      self_.body_count = 0;
    }
    return;
  }
  auto solve = [&](double f, double& cost) {
    Vec2 sum;
    double wsum = 0.0;
    for (const auto& o : obs) {
      sum += (o.g - Vec2::polar(o.d, f + o.dir)) * o.w;
      wsum += o.w;
    }
    const Vec2 p = sum / wsum;
    cost = 0.0;
    for (const auto& o : obs) {
      const Vec2 r = o.g - p;
      const double dd = (r.r() - o.d);
      const double da = normalize_deg(r.th() - f - o.dir) * kDeg2Rad * o.d;
      cost += o.w * (dd * dd + da * da);
    }
    return p;
  };
  double best_cost = 0.0;
  Vec2 best = solve(f0, best_cost);
  double best_f = f0;
  if (obs.size() >= 3) {
    const double span = face ? 0.6 : 3.0;
    const double stepd = face ? 0.1 : 0.25;
    for (double df = -span; df <= span + 1e-9; df += stepd) {
      double c = 0.0;
      const Vec2 p = solve(f0 + df, c);
      if (c < best_cost) {
        best_cost = c;
        best = p;
        best_f = f0 + df;
      }
    }
  }
  double wsum = 0.0;
  for (const auto& o : obs) wsum += o.w;
  self_.pos = best;
  self_.pos_error = std::sqrt(1.0 / wsum) * 1.5;
  self_.pos_count = 0;
  self_.body = normalize_deg(best_f - self_.neck);
  self_.body_count = 0;
  last_see_pos_ = best;
}

void WorldModel::update_ball_from_see(const See& see) {
  if (!see.ball) return;
  const SeenBall& b = *see.ball;
  const double face = self_.face();
  const Vec2 obs = self_.pos + Vec2::polar(b.dist, face + b.dir);
  const double so = dist_sigma(b.dist, sp_.quantize_step) + b.dist * 0.5 * kDeg2Rad / std::sqrt(3.0) +
                    self_.pos_error * 0.5;
  // Blend with the prediction when it is recent and consistent.
  const Vec2 prev_pos = ball_.pos;
  const int prev_count = ball_.pos_count;
  if (ball_.pos_count < 5 && ball_.pos.dist(obs) < 3.0 * (so + ball_.pos_error) + 0.5) {
    const double sp2 = ball_.pos_error * ball_.pos_error, so2 = so * so;
    const double k = sp2 / (sp2 + so2);
    ball_.pos = ball_.pos + (obs - ball_.pos) * k;
    ball_.pos_error = std::sqrt(sp2 * so2 / (sp2 + so2));
  } else {
    ball_.pos = obs;
    ball_.pos_error = so;
  }
  ball_.pos_count = 0;
  ball_.seen_pos_count = 0;
  if (b.dist_chg && b.dir_chg) {
    const Vec2 rv = relative_velocity(b.dist, b.dir, *b.dist_chg, *b.dir_chg);
    const Vec2 v = rv.rotated(face) + self_.vel;
    if (ball_.vel_count <= 2 && ball_.vel.dist(v) < 0.2 + b.dist * 0.02) ball_.vel = ball_.vel * 0.3 + v * 0.7;
    else ball_.vel = v;
    ball_.vel_count = 0;
  } else if (prev_count >= 1 && prev_count <= 3 && ball_.vel_count > 0) {
    // velocity from two positions: p_now = p_prev + v (1 + d + ... + d^{n-1}), v_now = v d^n
    const double d = sp_.ball_decay;
    double sum = 0.0, pw = 1.0;
    for (int i = 0; i < prev_count; ++i) {
      sum += pw;
      pw *= d;
    }
    const Vec2 v0 = (obs - prev_pos) / sum;
    ball_.vel = v0 * pw;
    ball_.vel_count = 1;
  }
  if (!mode_.is_play_on() && mode_.type != PlayModeType::Unknown && mode_.type != PlayModeType::BeforeKickOff)
    ball_.vel = ball_.vel.r() < 0.05 ? Vec2{} : ball_.vel;
}

PlayerObject* WorldModel::find_or_add(std::vector<PlayerObject>& list, Team team, int unum) {
  for (auto& p : list)
    if (p.unum == unum) return &p;
  list.push_back(PlayerObject{});
  list.back().team = team;
  list.back().unum = unum;
  if (team == Team::Ours && unum >= 1 && unum <= 11)
    list.back().type_id = teammate_types_[static_cast<std::size_t>(unum)];
  if (team == Team::Theirs && unum >= 1 && unum <= 11)
    list.back().type_id = opponent_types_[static_cast<std::size_t>(unum)];
  return &list.back();
}

void WorldModel::update_players_from_see(const See& see) {
  const double face = self_.face();
  std::vector<const PlayerObject*> matched;
  for (const auto& sp : see.players) {
    const Vec2 pos = self_.pos + Vec2::polar(sp.dist, face + sp.dir);
    Team team = Team::Neutral;
    if (!sp.team.empty()) team = sp.team == team_name_ ? Team::Ours : Team::Theirs;
    if (team == Team::Theirs && their_team_name_.empty()) their_team_name_ = sp.team;
    if (team == Team::Ours && sp.unum == self_.unum) continue;
    PlayerObject* obj = nullptr;
    auto nearest = [&](std::vector<PlayerObject>& list, double limit) -> PlayerObject* {
      PlayerObject* best = nullptr;
      double bd = limit;
      for (auto& p : list) {
        if (std::find(matched.begin(), matched.end(), &p) != matched.end()) continue;
        const double d = p.pos.dist(pos) / (1.0 + 0.3 * std::min(p.pos_count, 10));
        if (d < bd) {
          bd = d;
          best = &p;
        }
      }
      return best;
    };
    if (team != Team::Neutral && sp.unum > 0) {
      obj = find_or_add(team == Team::Ours ? teammates_ : opponents_, team, sp.unum);
    } else if (team != Team::Neutral) {
      auto& list = team == Team::Ours ? teammates_ : opponents_;
      obj = nearest(list, 5.0);
      if (!obj) {
        list.push_back(PlayerObject{});
        obj = &list.back();
        obj->team = team;
      }
    } else {
      PlayerObject* a = nearest(teammates_, 3.0);
      PlayerObject* b = nearest(opponents_, 3.0);
      obj = a && b ? (a->pos.dist(pos) < b->pos.dist(pos) ? a : b) : a ? a : b;
      if (!obj) continue;  // an unidentified player we cannot attribute
    }
    obj->pos = pos;
    obj->pos_count = 0;
    if (sp.goalie) obj->goalie = true;
    obj->tackling = sp.tackling;
    obj->kicking = sp.kicking;
    if (sp.dist_chg && sp.dir_chg) {
      obj->vel = relative_velocity(sp.dist, sp.dir, *sp.dist_chg, *sp.dir_chg).rotated(face) + self_.vel;
      obj->vel_count = 0;
    }
    if (sp.body_dir) {
      obj->body = normalize_deg(*sp.body_dir + face);
      obj->body_count = 0;
    }
    if (sp.head_dir) obj->face = normalize_deg(*sp.head_dir + face);
    if (sp.pointto_dir) obj->pointto_dir = normalize_deg(*sp.pointto_dir + face);
    else obj->pointto_dir.reset();
    matched.push_back(obj);
  }
  // Players predicted well inside the view cone but not seen have moved away: forget them.
  const double half = view_angle_deg(self_.view_width, sp_.visible_angle) * 0.5;
  auto ghost = [&](const PlayerObject& p) {
    if (p.pos_count == 0) return false;
    const Vec2 r = p.pos - self_.pos;
    const double d = r.r();
    if (d > 30.0 || d < 1.0) return false;
    return std::fabs(normalize_deg(r.th() - face)) < half - 8.0;
  };
  std::erase_if(teammates_, ghost);
  std::erase_if(opponents_, ghost);
}

void WorldModel::update_see(const See& see) {
  if (see.low_quality) return;
  see_time_ = see.time;
  localize(see);
  update_ball_from_see(see);
  update_players_from_see(see);
  update_derived();
  infer_mode_from_see();
}

void WorldModel::update_derived() {
  const PlayerType& t = self_type();
  self_.kickable_area = t.kickable_area(sp_);
  ball_.rpos = ball_.pos - self_.pos;
  ball_.dist_from_self = ball_.rpos.r();
  ball_.angle_from_self = ball_.rpos.th();
  self_.kickable = ball_.pos_count < 3 && ball_.dist_from_self <= self_.kickable_area;
  self_.catchable = self_.goalie && ball_.pos_count < 3 && self_.catch_ban == 0 &&
                    ball_.dist_from_self <= t.reliable_catchable_length(sp_) &&
                    ball_.pos.x < -52.5 + 16.5 + 0.5 &&
                    std::fabs(ball_.pos.y) < 20.16 + 0.5;
  auto rel = [&](std::vector<PlayerObject>& list) {
    for (auto& p : list) {
      const Vec2 r = p.pos - self_.pos;
      p.dist_from_self = r.r();
      p.angle_from_self = r.th();
    }
    std::sort(list.begin(), list.end(), [](const PlayerObject& a, const PlayerObject& b) {
      return a.dist_from_self < b.dist_from_self;
    });
  };
  rel(teammates_);
  rel(opponents_);
  // Offside line: second-last opponent (the goalie usually being last), at least the ball's x
  // and never in our half.
  std::vector<double> xs;
  for (const auto& p : opponents_)
    if (p.pos_count < 20) xs.push_back(p.pos.x);
  std::sort(xs.rbegin(), xs.rend());
  double line = xs.size() >= 2 ? xs[1] : (xs.size() == 1 ? std::min(xs[0], 36.0) : 0.0);
  if (ball_.pos_count < 20) line = std::max(line, ball_.pos.x);
  offside_line_x_ = std::max(0.0, line);
  std::vector<double> ds{self_.pos.x};
  for (const auto& p : teammates_)
    if (p.pos_count < 20) ds.push_back(p.pos.x);
  std::sort(ds.begin(), ds.end());
  double dl = ds.size() >= 2 ? ds[1] : ds[0];
  if (ball_.pos_count < 20) dl = std::min(dl, ball_.pos.x);
  defense_line_x_ = std::min(0.0, dl);
}

void WorldModel::update_hear(const Hear& h) {
  HeardMessage m;
  m.time = h.time;
  m.sender = h.sender;
  m.unum = h.unum;
  m.dir = h.dir;
  m.text = h.message;
  if (h.sender == HearSender::Referee) {
    set_play_mode(h.message);
    mode_cycle_ = std::max(mode_cycle_, h.time);  // it may come before the sense_body of its cycle
  } else if (h.sender == HearSender::Teammate && !h.partial) {
    decode_say(m);
  } else if (h.sender == HearSender::OnlineCoach && h.coach_side == side_) {
    if (auto types = decode_opponent_types(h.message)) {
      opponent_types_ = *types;
      for (auto& p : opponents_)
        if (p.unum >= 1 && p.unum <= 11) p.type_id = opponent_types_[static_cast<std::size_t>(p.unum)];
    }
  }
  heard_.push_back(std::move(m));
}

void WorldModel::decode_say(const HeardMessage& m) {
  for (const auto& d : say::decode(m.text)) {
    switch (d.kind) {
      case say::Decoded::Kind::Ball:
        // said one cycle ago: advance one step
        if (ball_.pos_count > 1) {
          ball_.pos = d.pos + d.vel;
          ball_.vel = d.vel * sp_.ball_decay;
          ball_.pos_count = 1;
          ball_.vel_count = 1;
          ball_.pos_error = 0.5;
          update_derived();
        }
        break;
      case say::Decoded::Kind::Self:
        if (m.unum > 0 && m.unum != self_.unum) {
          PlayerObject* p = find_or_add(teammates_, Team::Ours, m.unum);
          if (p->pos_count > 1) {
            p->pos = d.pos;
            p->pos_count = 1;
          }
          p->heard_pos_count = 0;
        }
        break;
      case say::Decoded::Kind::Player: {
        if (d.teammate && d.unum == self_.unum) break;
        PlayerObject* p = find_or_add(d.teammate ? teammates_ : opponents_,
                                      d.teammate ? Team::Ours : Team::Theirs, d.unum);
        if (p->pos_count > 1) {
          p->pos = d.pos;
          p->pos_count = 1;
        }
        p->heard_pos_count = 0;
        break;
      }
    }
  }
}

bool WorldModel::update(const Percept& p, std::string_view text) {
  switch (p.kind) {
    case PerceptKind::Init:
      if (!p.init.coach) {
        if (!p.init.reconnect) self_.unum = p.init.unum;
        side_ = p.init.side;
        set_play_mode(p.init.play_mode);
        mode_ = parse_game_mode(p.init.play_mode, side_);
      }
      return true;
    case PerceptKind::ServerParam: {
      ServerParams sp = sp_;
      if (!apply_server_param_message(text, sp)) return false;
      set_server_params(sp);
      return true;
    }
    case PerceptKind::PlayerParam: {
      PlayerParams pp = pp_;
      if (!apply_player_param_message(text, pp)) return false;
      set_player_params(pp);
      return true;
    }
    case PerceptKind::PlayerType: add_player_type(p.player_type); return true;
    case PerceptKind::ChangePlayerType: on_change_player_type(p.change_type); return true;
    case PerceptKind::SenseBody: update_sense_body(p.sense_body); return true;
    case PerceptKind::See: update_see(p.see); return true;
    case PerceptKind::Hear: update_hear(p.hear); return true;
    case PerceptKind::Score:
      our_score_ = p.score_our;
      their_score_ = p.score_their;
      return true;
    default: return false;
  }
}

void WorldModel::update_after_commands(const CommandSet& c) {
  note_sent(c);
  last_turn_moment_.reset();
  last_move_.reset();
  last_dash_power_.reset();
  last_dash_dir_.reset();
  last_neck_moment_ = c.turn_neck_moment();
  switch (c.body()) {
    case BodyCommand::Turn: last_turn_moment_ = c.arg1(); break;
    case BodyCommand::Dash:
      last_dash_power_ = c.arg1();
      last_dash_dir_ = c.arg2();
      break;
    case BodyCommand::Move: last_move_ = Vec2{c.arg1(), c.arg2()}; break;
    case BodyCommand::Kick:
      if (self_.kickable) {
        sent_.ball_vel_count = ball_.vel_count;
        sent_.ball_pos = ball_.pos;
        sent_.ball_vel = ball_.vel;
        if (!sp_.synch_mode && ball_.vel_count < kUnknownCount) {
          // Real time: the see that would re-estimate the ball may be lost, and acting on a
          // ball believed to lie still after our own kick chases a ghost. Carry the kick's
          // expected effect (spec 4.6, without the noise); the next see corrects it.
          const PlayerType& t = self_type();
          const double power = std::clamp(c.arg1(), sp_.minpower, sp_.maxpower);
          const double dir = std::clamp(c.arg2(), sp_.minmoment, sp_.maxmoment);
          Vec2 accel = Vec2::polar(power * kick_rate(t, sp_, self_.pos, self_.body, ball_.pos), self_.body + dir);
          if (accel.r() > sp_.ball_accel_max) accel = accel * (sp_.ball_accel_max / accel.r());
          ball_.vel += accel;
          if (ball_.vel.r() > sp_.ball_speed_max) ball_.vel = ball_.vel * (sp_.ball_speed_max / ball_.vel.r());
          ball_.vel_count = 1;
          sent_.ball_vel_estimated = true;
        } else {
          // The ball leaves with an unknown velocity: let the next see re-estimate it.
          ball_.vel_count = kUnknownCount;
        }
      }
      break;
    default: break;
  }
}

std::optional<InitialPlace> initial_place_from_see(const See& see) {
  const auto& table = landmark_table();
  // The facing of a new player: the spec says 0 (left) or 180 degrees (right); rcssserver 19
  // faces a new right-team player towards +x as well (recorded). Try both.
  for (const double face : {0.0, 180.0}) {
    std::vector<std::pair<Vec2, double>> from;  // position, distance to the flag
    for (const auto& lm : see.landmarks) {
      if (lm.close_only) continue;
      const auto it = table.find(lm.name);
      if (it == table.end()) continue;
      from.emplace_back(it->second - Vec2::polar(lm.dist, face + lm.dir), lm.dist);
    }
    if (from.size() < 3) continue;
    Vec2 sum;
    double wsum = 0.0;
    for (const auto& [p, d] : from) {
      const double w = 1.0 / (1.0 + d * d);  // the distance's quantisation grows with it
      sum += p * w;
      wsum += w;
    }
    const Vec2 mean = sum / wsum;
    // A wrong facing scatters the flags' positions far beyond their quantisation.
    const bool consistent = std::all_of(from.begin(), from.end(), [&](const auto& f) {
      return (f.first - mean).r() <= 1.0 + 0.1 * f.second;
    });
    if (!consistent) continue;
    const Side side = mean.x < 0.0 ? Side::Left : Side::Right;
    const int unum = static_cast<int>(std::lround(std::fabs(mean.x) / 3.0));
    if (unum < 1 || unum > 11) continue;
    if (std::fabs(std::fabs(mean.x) - 3.0 * unum) > 1.2 || std::fabs(mean.y + 37.0) > 1.2) continue;
    return InitialPlace{side, unum, mean};
  }
  return std::nullopt;
}

}  // namespace gliders::agent
