// The referees of rcssserver 19.0.0 (spec §7). Written from the spec and from reading the
// server's behaviour; the structure follows the server's ten referees so that the order of
// effects (messages, placements, random draws) is the same.
#include "gliders/sim/referee.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "gliders/core/angle.h"

namespace gliders::sim::referee {
namespace {

// Hard-coded field constants of rcssserver (spec §2.1).
constexpr double kPitchLength = 105.0;
constexpr double kPitchWidth = 68.0;
constexpr double kHalfLength = kPitchLength / 2.0;  // 52.5
constexpr double kHalfWidth = kPitchWidth / 2.0;    // 34
constexpr double kPenaltyAreaLength = 16.5;
constexpr double kPenaltyAreaWidth = 40.32;
constexpr double kGoalAreaLength = 5.5;
constexpr double kGoalAreaWidth = 18.32;
constexpr double kPitchMargin = 5.0;
constexpr double kKickOffClearDistance = 9.15;  // centre circle radius
constexpr double kGoalPostRadius = 0.06;

// Stoppage lengths (§1.6): the mode changes in the step after these many steps.
constexpr int kAfterGoalWait = 50;
constexpr int kAfterOffsideWait = 30;
constexpr int kAfterFoulWait = 30;
constexpr int kAfterBackPassWait = 30;
constexpr int kAfterCatchFaultWait = 30;
constexpr int kAfterFreeKickFaultWait = 30;
constexpr int kAfterIllegalDefenseWait = 30;
constexpr int kClearPlayerTime = 5;  // players are pushed away in the last 5 stoppage steps
constexpr int kKeepawayTurnoverTime = 4;

constexpr int L = 1, R = -1, N = 0;

using PM = PlayMode;

PM mode_of(int side, PM left, PM right) { return side == L ? left : right; }

double player_size(const World& w, int i) { return w.ptype(i).player_size; }
int side_of(const World& w, int i) { return static_cast<int>(w.player(i).side); }
bool enabled(const World& w, int i) { return w.player(i).enabled; }

bool is_goal_kick(PM m) { return m == PM::GoalKick_l || m == PM::GoalKick_r; }
bool is_free_kick_like(PM m) {  // FreeKickRef::freeKick
  switch (m) {
    case PM::KickOff_l: case PM::KickOff_r: case PM::KickIn_l: case PM::KickIn_r:
    case PM::FreeKick_l: case PM::FreeKick_r: case PM::CornerKick_l: case PM::CornerKick_r:
    case PM::IndFreeKick_l: case PM::IndFreeKick_r:
      return true;
    default:
      return false;
  }
}
bool is_indirect_free_kick(PM m) { return m == PM::IndFreeKick_l || m == PM::IndFreeKick_r; }
bool is_goal_mode(PM m) { return m == PM::AfterGoal_l || m == PM::AfterGoal_r; }
/// Referee::isPenaltyShootOut (NEUTRAL): the penalty_setup .. penalty_score modes.
bool penalty_shoot_out(PM m) {
  const int i = static_cast<int>(m);
  return i >= static_cast<int>(PM::PenaltySetup_l) && i <= static_cast<int>(PM::PenaltyScore_r);
}
/// The modes TimeRef and several others skip (before_kick_off, time_over, stoppages).
bool is_frozen_mode(PM m) { return m == PM::BeforeKickOff || m == PM::TimeOver || is_stoppage_mode(m); }

// ---- areas (rcssserver's RArea / CArea semantics) ----
struct Rect {
  double left, right, top, bottom;
  static Rect centred(Vec2 c, Vec2 size) {
    return {c.x - size.x * 0.5, c.x + size.x * 0.5, c.y - size.y * 0.5, c.y + size.y * 0.5};
  }
  bool contains(Vec2 p) const { return p.x >= left && p.x <= right && p.y >= top && p.y <= bottom; }
  Vec2 nearest_h_edge(Vec2 p) const {
    return {std::min(std::max(p.x, left), right), std::fabs(p.y - top) < std::fabs(p.y - bottom) ? top : bottom};
  }
  Vec2 nearest_v_edge(Vec2 p) const {
    return {std::fabs(p.x - left) < std::fabs(p.x - right) ? left : right, std::min(std::max(p.y, top), bottom)};
  }
  Vec2 nearest_edge(Vec2 p) const {
    if (std::min(std::fabs(p.x - left), std::fabs(p.x - right)) <
        std::min(std::fabs(p.y - top), std::fabs(p.y - bottom)))
      return nearest_v_edge(p);
    return nearest_h_edge(p);
  }
  /// RArea::randomize: the y draw happens first (GCC evaluates the constructor's arguments
  /// right to left), drand swaps the reversed (bottom, top) bounds.
  Vec2 randomize(Rng& rng) const {
    const double y = rng.drand(bottom, top);
    const double x = rng.drand(left, right);
    return {x, y};
  }
};

struct Circle {
  Vec2 centre;
  double radius;
  bool contains(Vec2 p) const { return centre.dist(p) <= radius; }
  Vec2 nearest_edge(Vec2 p) const {
    Vec2 d = p - centre;
    if (d.x == 0.0 && d.y == 0.0) d = {kEps, kEps};
    return centre + d.with_length(radius);
  }
};

// MPObject::moveTo for a player: position only (velocity kept).
void move_player_to(World& w, int i, Vec2 pos) { w.player(i).pos = pos; }
// Player::place: position, zero velocity and acceleration.
void place_player(World& w, int i, Vec2 pos) {
  Player& p = w.player(i);
  p.pos = pos;
  p.vel = {};
  p.acc = {};
}

bool ball_kickable(const World& w, int i) {
  const PlayerType& t = w.ptype(i);
  const double r = t.player_size + t.kickable_margin + w.sp.ball_size;
  return w.player(i).pos.dist2(w.ball.pos) <= r * r;
}

void clear_ball_catcher(World& w) { w.ball_catcher = -1; }

void set_player_state(World& w, int i, std::uint32_t bits) {
  if (i >= 0 && enabled(w, i)) w.player(i).state |= bits;
}

std::string side_str(int side) { return side == L ? "l" : side == R ? "r" : "n"; }

bool team_enabled(const World& w, int side) {
  return !w.teams[static_cast<std::size_t>(side == R ? 1 : 0)].name.empty();
}
int& team_score(World& w, int side) { return w.teams[static_cast<std::size_t>(side == R ? 1 : 0)].score; }

// ============================================================================================
// Placement procedures (Referee:: helpers, §7.15)
// ============================================================================================

/// Referee::placePlayersInTheirField ("own half").
void place_players_in_their_field(World& w) {
  const Rect fld_l = Rect::centred({-kPitchLength / 4, 0.0}, {kPitchLength / 2, kPitchWidth});
  const Rect fld_r = Rect::centred({kPitchLength / 4, 0.0}, {kPitchLength / 2, kPitchWidth});
  const bool kick_off_offside =
      w.sp.forbid_kick_off_offside && (w.mode == PM::KickOff_l || w.mode == PM::KickOff_r);
  for (int i = 0; i < kNumPlayers; ++i) {
    const Player& p = w.player(i);
    if (!p.connected || !p.enabled) continue;
    const double size = player_size(w, i);
    if (p.side == kLeft && p.pos.x > 0) {
      move_player_to(w, i, kick_off_offside ? Vec2{-size, p.pos.y} : fld_l.randomize(w.rng_referee));
    } else if (p.side == kRight && p.pos.x < 0) {
      move_player_to(w, i, kick_off_offside ? Vec2{size, p.pos.y} : fld_r.randomize(w.rng_referee));
    }
    if (side_of(w, i) != w.referee.kick_off_side) {
      const Circle c{{0.0, 0.0}, kKickOffClearDistance + size};
      if (c.contains(w.player(i).pos)) move_player_to(w, i, c.nearest_edge(w.player(i).pos));
    }
  }
}

/// Referee::clearPlayersFromBall.
void clear_players_from_ball(World& w, Outbox& out, int side) {
  const PM pm = w.mode;
  const Vec2 ball = w.ball.pos;
  const bool short_dist =
      pm == PM::IllegalDefense_l || pm == PM::IllegalDefense_r || pm == PM::BackPass_l ||
      pm == PM::BackPass_r ||
      ((pm == PM::FoulCharge_l || pm == PM::FoulPush_l) && in_penalty_area(w, L, ball)) ||
      ((pm == PM::FoulCharge_r || pm == PM::FoulPush_r) && in_penalty_area(w, R, ball));
  const double clear_dist = short_dist ? kGoalAreaLength : kKickOffClearDistance;
  const bool indirect = pm == PM::BackPass_l || pm == PM::BackPass_r || pm == PM::FoulCharge_l ||
                        pm == PM::FoulCharge_r || pm == PM::FoulPush_l || pm == PM::FoulPush_r ||
                        pm == PM::IndFreeKick_l || pm == PM::IndFreeKick_r;
  const double max_x = kHalfLength + kPitchMargin;
  const double max_y = kHalfWidth + kPitchMargin;

  const bool ball_at_corner =
      std::fabs(ball.x) > max_x - clear_dist && std::fabs(ball.y) > max_y - clear_dist;
  for (int loop = 0; loop < 10; ++loop) {
    // The collisions below may move the ball (only in play_on): use its current position.
    const Vec2 b = w.ball.pos;
    bool moved = false;
    for (int i = 0; i < kNumPlayers; ++i) {
      if (!enabled(w, i)) continue;
      if (side != N && side_of(w, i) != side) continue;
      const Vec2 pos = w.player(i).pos;
      if (indirect && std::fabs(pos.x) >= kHalfLength) continue;  // may stand on the goal line
      const double r = clear_dist + player_size(w, i);
      if (!Circle{b, r}.contains(pos)) continue;
      Vec2 np = Circle{b, r + 1.0e-5}.nearest_edge(pos);
      if (ball_at_corner && std::fabs(np.x) > kHalfLength && std::fabs(np.y) > kHalfWidth) {
        np = b - (np - b);  // rotated by pi around the ball
      }
      if (indirect && std::fabs(np.x) > kHalfLength) {
        const double tangent = (np.y - b.y) / (np.x - b.x);
        np.x = kHalfLength * (np.x > 0.0 ? 1.0 : -1.0);
        np.y = b.y + tangent * (np.x - b.x);
      }
      if (std::fabs(np.x) > max_x) {
        const double theta = std::acos((max_x - std::fabs(b.x)) / r);
        const double tmp_y = std::fabs(r * std::sin(theta));
        np.x = np.x < 0.0 ? -max_x : max_x;
        np.y = b.y + (np.y < b.y ? -tmp_y - 1.0e-5 : tmp_y + 1.0e-5);
      }
      if (std::fabs(np.y) > max_y) {
        const double theta = std::acos((max_y - std::fabs(b.y)) / r);
        const double tmp_x = std::fabs(r * std::sin(theta));
        np.x = b.x + (np.x < b.x ? -tmp_x - 1.0e-5 : tmp_x + 1.0e-5);
        np.y = np.y < 0.0 ? -max_y : max_y;
      }
      if (std::fabs(np.x) > max_x || std::fabs(np.y) > max_y) np = b - (np - b);
      place_player(w, i, np);
      moved = true;
    }
    if (!moved) break;
    resolve_collisions(w, out);
  }
}

/// FreeKickRef::placePlayersForGoalkick.
void place_players_for_goal_kick(World& w) {
  const Rect p_l = Rect::centred({-kHalfLength + kPenaltyAreaLength / 2.0, 0.0}, {kPenaltyAreaLength, kPenaltyAreaWidth});
  const Rect p_r = Rect::centred({kHalfLength - kPenaltyAreaLength / 2.0, 0.0}, {kPenaltyAreaLength, kPenaltyAreaWidth});
  const bool left_kicks = w.mode == PM::GoalKick_l;
  const int oppside = left_kicks ? R : L;
  const Rect& area = left_kicks ? p_l : p_r;
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i) || side_of(w, i) != oppside) continue;
    const double size = player_size(w, i);
    const Rect ex{area.left - size, area.right + size, area.top - size, area.bottom + size};
    const Vec2 pos = w.player(i).pos;
    if (!ex.contains(pos)) continue;
    Vec2 np = ex.nearest_edge(pos);
    if (np.x * oppside >= kHalfLength) np.x = (kHalfLength - kPenaltyAreaLength - size) * oppside;
    move_player_to(w, i, np);
  }
}

// ============================================================================================
// Awards (Referee::award*)
// ============================================================================================

void award_free_kick(World& w, Outbox& out, int side, Vec2 pos) {
  pos = truncate_to_pitch(pos);
  pos = move_out_of_penalty(-side, pos);
  if (side == L) place_ball(w, out, PM::FreeKick_l, L, pos);
  else if (side == R) place_ball(w, out, PM::FreeKick_r, R, pos);
}

void award_goal_kick(World& w, Outbox& out, int side, Vec2 pos) {
  pos.y = pos.y > 0 ? kGoalAreaWidth * 0.5 : -kGoalAreaWidth * 0.5;
  clear_ball_catcher(w);
  if (side == L) {
    pos.x = -kHalfLength + kGoalAreaLength;
    place_ball(w, out, PM::GoalKick_l, L, pos);
  } else {
    pos.x = kHalfLength - kGoalAreaLength;
    place_ball(w, out, PM::GoalKick_r, R, pos);
  }
}

void award_kick_in(World& w, Outbox& out, int side, Vec2 pos) {
  clear_ball_catcher(w);
  pos = truncate_to_pitch(pos);
  place_ball(w, out, mode_of(side, PM::KickIn_l, PM::KickIn_r), side, pos);
}

void award_corner_kick(World& w, Outbox& out, int side, Vec2 pos) {
  clear_ball_catcher(w);
  const double m = w.sp.ckick_margin;
  pos.y = pos.y > 0 ? kHalfWidth - m : -kHalfWidth + m;
  if (side == L) {
    pos.x = kHalfLength - m;
    place_ball(w, out, PM::CornerKick_l, L, pos);
  } else {
    pos.x = -kHalfLength + m;
    place_ball(w, out, PM::CornerKick_r, R, pos);
  }
}

/// Referee::crossGoalLine.
bool cross_goal_line(const World& w, int side, Vec2 prev) {
  const Vec2 b = w.ball.pos;
  const double line = kHalfLength + w.sp.ball_size;
  const double half_goal = w.sp.goal_width * 0.5 + kGoalPostRadius;
  if (prev.x == b.x) return false;
  if (std::fabs(b.x) <= line) return false;
  if (std::fabs(prev.x) > line) return false;
  if (side * b.x >= 0) return false;
  if (std::fabs(prev.y) > half_goal && std::fabs(prev.x) > kHalfLength) return false;
  const double gradient = (b.y - prev.y) / (b.x - prev.x);
  const double offset = prev.y - gradient * prev.x;
  const double x = line * -side;
  return std::fabs(gradient * x + offset) <= half_goal;
}

// ============================================================================================
// OffsideRef
// ============================================================================================

void call_offside(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  if (penalty_shoot_out(w.mode)) return;
  if (rs.off_last_kicker_side == N) return;
  const double m = w.sp.ckick_margin;
  const Rect pt = Rect::centred({0.0, 0.0}, {kPitchLength - 2.0 * m, kPitchWidth - 2.0 * m});
  const Rect g_l = Rect::centred({-kHalfLength + kGoalAreaLength / 2.0, 0.0}, {kGoalAreaLength, kGoalAreaWidth});
  const Rect g_r = Rect::centred({kHalfLength - kGoalAreaLength / 2.0, 0.0}, {kGoalAreaLength, kGoalAreaWidth});
  const Vec2 q = rs.offside_pos;
  Vec2 pos;
  if (q.x > kHalfLength || g_r.contains(q)) {
    pos = {kHalfLength - kGoalAreaLength, (q.y > 0 ? 1 : -1) * kGoalAreaWidth / 2.0};
  } else if (q.x < -kHalfLength || g_l.contains(q)) {
    pos = {-kHalfLength + kGoalAreaLength, (q.y > 0 ? 1 : -1) * kGoalAreaWidth / 2.0};
  } else if (!pt.contains(q)) {
    pos = pt.nearest_edge(q);
  } else {
    pos = q;
  }
  if (rs.off_last_kicker_side == L) place_ball(w, out, PM::OffSide_l, R, pos);
  else place_ball(w, out, PM::OffSide_r, L, pos);
  clear_ball_catcher(w);
  rs.offside_candidates.clear();
  place_players_in_field(w);
  rs.after_offside_time = 0;
}

void offside_set_mark(World& w, Outbox& out, int kicker, double accel_r) {
  RefereeState& rs = w.referee;
  if (!w.sp.use_offside) return;
  if (rs.off_last_kick_time == w.time && rs.off_last_kick_stoppage == w.stoppage_time) {
    // Two contacts in the same (time, stoppage): nobody can be offside from either.
    rs.off_last_kicker_side = N;
    rs.offside_candidates.clear();
    return;
  }
  if (rs.off_last_kick_time != w.time) rs.off_last_kick_accel = 0.0;
  rs.off_last_kick_time = w.time;
  rs.off_last_kick_stoppage = w.stoppage_time;
  if (rs.off_last_kick_accel < accel_r) {
    rs.off_last_kicker_side = side_of(w, kicker);
    rs.off_last_kick_accel = accel_r;
  }
  for (const OffsideCandidate& c : rs.offside_candidates) {
    if (c.player == kicker) {
      rs.offside_pos = c.pos;
      call_offside(w, out);
      return;
    }
  }
  rs.offside_candidates.clear();
  const PM pm = w.mode;
  if (pm == PM::GoalKick_l || pm == PM::GoalKick_r || pm == PM::KickIn_l || pm == PM::KickIn_r ||
      pm == PM::CornerKick_l || pm == PM::CornerKick_r)
    return;

  const int ks = side_of(w, kicker);
  if (ks == N) return;
  // Second-last opponent (running maxima start at 0: never behind the halfway line).
  double first = 0.0, second = 0.0;
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i) || side_of(w, i) != -ks) continue;
    const double x = w.player(i).pos.x * ks;  // mirrored so that the attack goes to +x
    if (x > second) {
      second = x;
      if (second > first) std::swap(first, second);
    }
  }
  const double bx = w.ball.pos.x * ks;
  const double line = second > bx ? second : bx;
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i) || side_of(w, i) != ks) continue;
    if (w.player(i).unum == w.player(kicker).unum) continue;
    if (w.player(i).pos.x * ks > line) {
      rs.offside_candidates.push_back({i, {line * ks, w.player(i).pos.y}});
    }
  }
}

void offside_check_intentional(World& w, Outbox& out, int kicker) {
  RefereeState& rs = w.referee;
  if (!w.sp.use_offside) return;
  const double r = w.sp.offside_active_area_size;
  for (const OffsideCandidate& c : rs.offside_candidates) {
    if (c.player == kicker && w.player(c.player).pos.dist2(w.ball.pos) < r * r) {
      rs.offside_pos = c.pos;
      call_offside(w, out);
      return;
    }
  }
}

void offside_check_players_after(World& w) {
  const RefereeState& rs = w.referee;
  int side;
  Vec2 centre, size;
  if (w.mode == PM::OffSide_r) {
    centre = {kPitchLength / 4 + rs.offside_pos.x / 2, 0.0};
    size = {kPitchLength / 2 - rs.offside_pos.x, kPitchWidth};
    side = R;
  } else if (w.mode == PM::OffSide_l) {
    centre = {-kPitchLength / 4 + rs.offside_pos.x / 2, 0.0};
    size = {kPitchLength / 2 + rs.offside_pos.x, kPitchWidth};
    side = L;
  } else {
    return;
  }
  const Circle c{rs.offside_pos, 2.5};
  const Rect fld = Rect::centred(centre, size);
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i) || side_of(w, i) != side) continue;
    if (c.contains(w.player(i).pos)) move_player_to(w, i, c.nearest_edge(w.player(i).pos));
    if (!fld.contains(w.player(i).pos)) {
      const Vec2 e = fld.nearest_v_edge(w.player(i).pos);
      const double margin = w.sp.offside_kick_margin;
      move_player_to(w, i, side == R ? Vec2{e.x + margin, e.y} : Vec2{e.x - margin, e.y});
    }
  }
}

void offside_analyse(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  if (!w.sp.use_offside) return;
  if (penalty_shoot_out(w.mode)) return;
  if (w.mode == PM::BeforeKickOff || w.mode == PM::KickOff_l || w.mode == PM::KickOff_r) {
    if (w.sp.forbid_kick_off_offside) place_players_in_their_field(w);
    return;
  }
  if (w.mode == PM::OffSide_l || w.mode == PM::OffSide_r) {
    const int side = w.mode == PM::OffSide_l ? L : R;
    ++rs.after_offside_time;
    if (rs.after_offside_time > kAfterOffsideWait - kClearPlayerTime) clear_players_from_ball(w, out, side);
    offside_check_players_after(w);
    if (rs.after_offside_time > kAfterOffsideWait) {
      change_play_mode(w, out, side == L ? PM::FreeKick_r : PM::FreeKick_l);
    }
    return;
  }
  if (w.mode != PM::PlayOn) rs.offside_candidates.clear();
}

void offside_mode_change(World& w, PM m) {
  if (m != PM::PlayOn) w.referee.offside_candidates.clear();
}

// ============================================================================================
// IllegalDefenseRef (§7.12; off unless illegal_defense_number != 0)
// ============================================================================================

bool use_illegal_defense(const World& w) { return w.sp.illegal_defense_number != 0; }

void illegal_defense_kick(World& w, int kicker) {
  RefereeState& rs = w.referee;
  if (!use_illegal_defense(w)) return;
  const int s = side_of(w, kicker);
  if (rs.ild_last_kick_time == w.time && (s != rs.ild_last_kicker_side || rs.ild_last_kicker_side == N)) {
    rs.ild_last_kicker_side = N;
    return;
  }
  rs.ild_last_kick_time = w.time;
  rs.ild_last_kicker_side = s;
}

void illegal_defense_analyse(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  if (!use_illegal_defense(w)) return;
  const PM pm = w.mode;
  if (penalty_shoot_out(pm)) return;
  if (pm != PM::PlayOn && pm != PM::IllegalDefense_l && pm != PM::IllegalDefense_r) return;
  if (pm == PM::IllegalDefense_l || pm == PM::IllegalDefense_r) {
    const int side = pm == PM::IllegalDefense_l ? L : R;
    ++rs.after_illegal_defense_time;
    if (rs.after_illegal_defense_time > kAfterIllegalDefenseWait - kClearPlayerTime)
      clear_players_from_ball(w, out, side);
    if (rs.after_illegal_defense_time > kAfterIllegalDefenseWait)
      change_play_mode(w, out, side == L ? PM::FreeKick_r : PM::FreeKick_l);
    return;
  }
  const double zone_x = kHalfLength - w.sp.illegal_defense_dist_x;
  const double half_w = w.sp.illegal_defense_width * 0.5;
  std::array<std::vector<int>, 2> counted;  // [0] left, [1] right
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i)) continue;
    const Vec2 p = w.player(i).pos;
    if (std::fabs(p.y) >= half_w) continue;
    if (side_of(w, i) == L && w.ball.pos.x < 0 && rs.ild_last_kicker_side == R && p.x < -zone_x) {
      counted[0].push_back(i);
    } else if (side_of(w, i) == R && w.ball.pos.x > 0 && rs.ild_last_kicker_side == L && p.x > zone_x) {
      counted[1].push_back(i);
    }
  }
  const int need = w.sp.illegal_defense_number;
  auto update = [&](int team, int& counter) {
    if (static_cast<int>(counted[static_cast<std::size_t>(team)].size()) >= need) {
      ++counter;
      for (int i : counted[static_cast<std::size_t>(team)]) w.player(i).state |= state::kIllegalDefense;
    } else {
      counter = 0;
      for (int i = 0; i < kNumPlayers; ++i) {
        if (side_of(w, i) == (team == 0 ? L : R)) w.player(i).state &= ~state::kIllegalDefense;
      }
    }
  };
  update(0, rs.ild_left_counter);
  update(1, rs.ild_right_counter);
  if (rs.ild_left_counter >= w.sp.illegal_defense_duration) {
    clear_ball_catcher(w);
    place_ball(w, out, PM::IllegalDefense_l, R, {-(kHalfLength - 11.0), 0.0});
    rs.ild_left_counter = 0;
    rs.after_illegal_defense_time = 0;
  }
  if (rs.ild_right_counter >= w.sp.illegal_defense_duration) {
    clear_ball_catcher(w);
    place_ball(w, out, PM::IllegalDefense_r, L, {kHalfLength - 11.0, 0.0});
    rs.ild_right_counter = 0;
    rs.after_illegal_defense_time = 0;
  }
}

void illegal_defense_mode_change(World& w, PM m) {
  if (m == PM::IllegalDefense_l || m == PM::IllegalDefense_r) w.referee.after_illegal_defense_time = 0;
}

// ============================================================================================
// FreeKickRef (§7.7)
// ============================================================================================

void call_free_kick_fault(World& w, Outbox& out, int side, Vec2 pos) {
  pos = truncate_to_pitch(pos);
  pos = move_out_of_penalty(side, pos);
  clear_ball_catcher(w);
  if (side == L) place_ball(w, out, PM::FreeKickFault_l, R, pos);
  else if (side == R) place_ball(w, out, PM::FreeKickFault_r, L, pos);
  w.referee.after_free_kick_fault_time = 0;
}

void free_kick_kick(World& w, Outbox& out, int kicker) {
  RefereeState& rs = w.referee;
  const PM pm = w.mode;
  if (penalty_shoot_out(pm)) return;
  const int ks = side_of(w, kicker);
  if (is_goal_kick(pm)) {
    if ((pm == PM::GoalKick_l && ks != L) || (pm == PM::GoalKick_r && ks != R)) {
      // An opponent played the ball inside the penalty area: the goal kick is retaken.
      award_goal_kick(w, out, -ks, w.ball.pos);
      rs.fk_goal_kick_count = -1;
      rs.fk_kick_taken = false;
      return;
    }
    if (rs.fk_kick_taken) {
      if (kicker != rs.fk_kick_taker) {
        if (w.sp.proper_goal_kicks) award_goal_kick(w, out, side_of(w, rs.fk_kick_taker), w.ball.pos);
      } else if (rs.fk_kick_taker_dashes != w.player(rs.fk_kick_taker).counters.dash) {
        if (w.sp.free_kick_faults) {
          set_player_state(w, rs.fk_kick_taker, state::kFreeKickFault);
          call_free_kick_fault(w, out, ks, w.ball.pos);
        } else if (w.sp.proper_goal_kicks) {
          award_goal_kick(w, out, side_of(w, rs.fk_kick_taker), w.ball.pos);
        }
      }
    }
    rs.fk_kick_taken = true;
    rs.fk_kick_taker = kicker;
    rs.fk_kick_taker_dashes = w.player(kicker).counters.dash;
  } else if (pm == PM::OffSide_l || pm == PM::OffSide_r) {
    // nothing
  } else if (pm != PM::PlayOn) {
    rs.fk_kick_taken = true;
    rs.fk_kick_taker = kicker;
    rs.fk_kick_taker_dashes = w.player(kicker).counters.dash;
    change_play_mode(w, out, PM::PlayOn);
  } else if (rs.fk_kick_taken) {
    if (rs.fk_kick_taker == kicker && w.sp.free_kick_faults) {
      if (w.player(kicker).counters.dash > rs.fk_kick_taker_dashes) {
        set_player_state(w, kicker, state::kFreeKickFault);
        call_free_kick_fault(w, out, ks, w.ball.pos);
      }
    } else {
      rs.fk_kick_taken = false;
    }
  }
}

void free_kick_touched(World& w, Outbox& out, int player) {
  RefereeState& rs = w.referee;
  const PM pm = w.mode;
  const int ps = side_of(w, player);
  if ((pm == PM::GoalKick_l && ps != L) || (pm == PM::GoalKick_r && ps != R)) {
    award_goal_kick(w, out, -ps, w.ball.pos);
    rs.fk_goal_kick_count = -1;
    rs.fk_kick_taken = false;
    return;
  }
  if (rs.fk_kick_taken) {
    if (rs.fk_kick_taker == player && w.sp.free_kick_faults) {
      // A collision of the taker counts only if he dashed since his kick.
      if (w.player(player).counters.dash > rs.fk_kick_taker_dashes) {
        set_player_state(w, player, state::kFreeKickFault);
        call_free_kick_fault(w, out, ps, w.ball.pos);
      }
    } else {
      rs.fk_kick_taken = false;
    }
  }
}

void free_kick_analyse(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  const PM pm = w.mode;
  if (penalty_shoot_out(pm)) return;
  if (pm == PM::FreeKickFault_l || pm == PM::FreeKickFault_r) {
    const int side = pm == PM::FreeKickFault_l ? L : R;
    ++rs.after_free_kick_fault_time;
    if (rs.after_free_kick_fault_time > kAfterFreeKickFaultWait - kClearPlayerTime)
      clear_players_from_ball(w, out, side);
    if (rs.after_free_kick_fault_time > kAfterFreeKickFaultWait)
      change_play_mode(w, out, side == L ? PM::FreeKick_r : PM::FreeKick_l);
    return;
  }
  if (pm == PM::BackPass_l || pm == PM::BackPass_r || pm == PM::CatchFault_l || pm == PM::CatchFault_r) {
    return;  // CatchRef
  }
  if (is_goal_kick(pm)) {
    place_players_for_goal_kick(w);
    place_players_in_field(w);
    if (!in_penalty_area(w, N, w.ball.pos)) {
      change_play_mode(w, out, PM::PlayOn);
    } else if (rs.fk_kick_taken && w.sp.proper_goal_kicks) {
      if (w.ball.vel.r() < w.sp.stopped_ball_vel) {
        const int taker_side = side_of(w, rs.fk_kick_taker);
        if (rs.fk_goal_kick_count >= w.sp.max_goal_kicks) award_free_kick(w, out, -taker_side, w.ball.pos);
        else award_goal_kick(w, out, taker_side, w.ball.pos);
      }
    } else {
      if (rs.fk_timer > -1) --rs.fk_timer;
      if (rs.fk_timer == 0) award_drop_ball(w, out, w.ball.pos);
    }
    return;
  }
  const bool waiting = pm != PM::PlayOn && !is_frozen_mode(pm);
  if (waiting && (w.ball.vel.x != 0.0 || w.ball.vel.y != 0.0)) change_play_mode(w, out, PM::PlayOn);
  place_players_in_field(w);
  // `pm` is the mode at the start of the analysis: the step in which a set piece starts
  // moving still clears the players from the ball.
  if (pm != PM::PlayOn && pm != PM::TimeOver && !is_goal_kick(pm) &&
      !(is_stoppage_mode(pm) && !is_goal_mode(pm))) {
    clear_players_from_ball(w, out, -w.referee.kick_off_side);
  }
  if (is_free_kick_like(pm)) {
    if (rs.fk_timer > -1) --rs.fk_timer;
    if (rs.fk_timer == 0) award_drop_ball(w, out, w.ball.pos);
  }
}

void free_kick_mode_change(World& w, Outbox& out, PM pm) {
  RefereeState& rs = w.referee;
  if (pm != PM::PlayOn) rs.fk_kick_taken = false;
  switch (pm) {
    case PM::KickOff_l: case PM::KickIn_l: case PM::FreeKick_l: case PM::IndFreeKick_l:
    case PM::CornerKick_l: case PM::GoalKick_l:
      clear_players_from_ball(w, out, R);
      break;
    case PM::KickOff_r: case PM::KickIn_r: case PM::FreeKick_r: case PM::IndFreeKick_r:
    case PM::CornerKick_r: case PM::GoalKick_r:
      clear_players_from_ball(w, out, L);
      break;
    case PM::DropBall:
      clear_players_from_ball(w, out, N);
      break;
    default:
      break;
  }
  if (is_goal_kick(pm)) {
    rs.fk_timer = w.sp.drop_ball_time;
    // rcssserver compares with the mode already set to `pm`, so every goal-kick award counts.
    ++rs.fk_goal_kick_count;
  } else {
    rs.fk_goal_kick_count = 0;
  }
  if (is_free_kick_like(pm)) rs.fk_timer = w.sp.drop_ball_time;
  if (!is_free_kick_like(pm) && !is_goal_kick(pm)) rs.fk_timer = -1;
  if (pm == PM::FreeKickFault_l || pm == PM::FreeKickFault_r) {
    clear_ball_catcher(w);
    rs.after_free_kick_fault_time = 0;
  }
}

// ============================================================================================
// TouchRef (§7.6)
// ============================================================================================

void touch_record(World& w, int player, double accel_r) {
  RefereeState& rs = w.referee;
  if (std::fabs(w.ball.pos.x) > kHalfLength + w.sp.ball_size) return;
  if (w.mode == PM::PlayOn && rs.last_indirect_kicker >= 0 && rs.last_indirect_kicker != player) {
    rs.last_indirect_kicker = -1;
    rs.indirect_mode = false;
  }
  if (rs.indirect_mode) rs.last_indirect_kicker = player;
  if (rs.last_touched_time == w.time && rs.last_touched_accel <= accel_r) {
    rs.last_touched = player;
    rs.last_touched_accel = accel_r;
  } else if (rs.last_touched_time < w.time) {
    rs.last_touched = player;
    rs.last_touched_time = w.time;
    rs.last_touched_accel = accel_r;
  }
}

bool touch_check_goal(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  const PM pm = w.mode;
  if (is_goal_mode(pm) || pm == PM::TimeOver) return false;
  if (rs.indirect_mode) return false;
  if (std::fabs(w.ball.pos.x) <= kHalfLength + w.sp.ball_size) return false;
  const int catcher_side = w.ball_catcher >= 0 ? side_of(w, w.ball_catcher) : N;
  const int normal = half_time_cycles(w.sp) * w.sp.nr_normal_halfs;
  for (int goal_side : {L, R}) {
    // goal_side = the side whose goal the ball entered; the other side scores.
    if ((w.ball_catcher < 0 || catcher_side == goal_side) && cross_goal_line(w, goal_side, rs.touch_prev_ball) &&
        !penalty_shoot_out(pm)) {
      const int scorer = -goal_side;
      if (team_enabled(w, scorer)) ++team_score(w, scorer);
      say(w, out, "goal_" + side_str(scorer) + "_" + std::to_string(team_score(w, scorer)));
      rs.after_goal_time = 0;
      place_ball(w, goal_side, w.ball.pos);
      if (w.sp.half_time >= 0 && w.sp.golden_goal && w.time >= normal) {
        change_play_mode(w, out, PM::TimeOver);
      } else {
        change_play_mode(w, out, scorer == L ? PM::AfterGoal_l : PM::AfterGoal_r);
      }
      return true;
    }
  }
  return false;
}

void touch_analyse_impl(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  if (penalty_shoot_out(w.mode)) return;
  if (is_goal_mode(w.mode)) {
    if (++rs.after_goal_time > kAfterGoalWait) {
      // The team that conceded kicks off.
      if (w.mode == PM::AfterGoal_l) place_ball(w, out, PM::KickOff_r, R, {0.0, 0.0});
      else place_ball(w, out, PM::KickOff_l, L, {0.0, 0.0});
      place_players_in_their_field(w);
    }
    return;
  }
  if (touch_check_goal(w, out)) return;
  if (w.mode == PM::TimeOver) return;
  const Vec2 b = w.ball.pos;
  const double bs = w.sp.ball_size;
  if (std::fabs(b.x) > kHalfLength + bs) {
    const int side = rs.last_touched >= 0 ? side_of(w, rs.last_touched) : N;
    if (b.x > kHalfLength + bs) {
      if (side == R) award_corner_kick(w, out, L, b);
      else if (w.ball_catcher < 0) award_goal_kick(w, out, R, b);
      // else: a goalie holds the ball beyond the line; CatchRef handles it.
    } else if (b.x < -(kHalfLength + bs)) {
      if (side == L) award_corner_kick(w, out, R, b);
      else if (w.ball_catcher < 0) award_goal_kick(w, out, L, b);
    }
  } else if (std::fabs(b.y) > kHalfWidth + bs) {
    const int side = rs.last_touched >= 0 ? side_of(w, rs.last_touched) : N;
    if (side == N) award_drop_ball(w, out, b);
    else award_kick_in(w, out, -side, b);
  }
}

void touch_analyse(World& w, Outbox& out) {
  touch_analyse_impl(w, out);
  w.referee.touch_prev_ball = w.ball.pos;
}

void touch_mode_change(World& w, PM pm) {
  RefereeState& rs = w.referee;
  if (pm != PM::PlayOn) rs.last_touched = -1;
  if (is_indirect_free_kick(pm)) {
    rs.last_indirect_kicker = -1;
    rs.indirect_mode = true;
  } else if (pm != PM::PlayOn && pm != PM::DropBall) {
    rs.last_indirect_kicker = -1;
    rs.indirect_mode = false;
  }
}

// ============================================================================================
// CatchRef (§7.9)
// ============================================================================================

void call_back_pass(World& w, Outbox& out, int side) {
  Vec2 pos = truncate_to_pitch(w.ball.pos);
  pos = move_out_of_goal_area(side, pos);
  clear_ball_catcher(w);
  if (side == L) place_ball(w, out, PM::BackPass_l, R, pos);
  else place_ball(w, out, PM::BackPass_r, L, pos);
  w.referee.last_back_passer = -1;
  w.referee.after_back_pass_time = 0;
}

void call_catch_fault(World& w, Outbox& out, int side, Vec2 pos) {
  pos = truncate_to_pitch(pos);
  pos = move_out_of_penalty(side, pos);
  clear_ball_catcher(w);
  if (side == L) place_ball(w, out, PM::CatchFault_l, R, pos);
  else if (side == R) place_ball(w, out, PM::CatchFault_r, L, pos);
  w.referee.after_catch_fault_time = 0;
}

void catch_team_touch(World& w, int player) {
  RefereeState& rs = w.referee;
  if (side_of(w, player) == L) rs.team_l_touched = true;
  else if (side_of(w, player) == R) rs.team_r_touched = true;
}

void catch_kick(World& w, int kicker) {
  RefereeState& rs = w.referee;
  catch_team_touch(w, kicker);
  if (rs.team_l_touched && rs.team_r_touched) {
    rs.last_back_passer = -1;
    rs.before_last_back_passer = -1;
    return;
  }
  if (rs.last_back_passer != kicker) {
    rs.before_last_back_passer = rs.last_back_passer;
    rs.last_back_passer = kicker;
  }
  rs.last_back_passer_time = w.time;
}

void catch_touched(World& w, int player) {
  RefereeState& rs = w.referee;
  catch_team_touch(w, player);
  if (rs.team_l_touched && rs.team_r_touched) {
    rs.last_back_passer = -1;
    rs.before_last_back_passer = -1;
  }
}

bool same_team(const World& w, int a, int b) { return a >= 0 && b >= 0 && side_of(w, a) == side_of(w, b); }

void catch_caught(World& w, Outbox& out, int catcher) {
  RefereeState& rs = w.referee;
  const PM pm = w.mode;
  if (penalty_shoot_out(pm)) return;
  const int cs = side_of(w, catcher);
  const bool judged = !is_goal_mode(pm) && pm != PM::TimeOver;
  if (judged && !in_penalty_area(w, cs, w.ball.pos)) {
    call_catch_fault(w, out, cs, w.ball.pos);
    return;
  }
  if (w.sp.back_passes && judged && rs.last_back_passer >= 0 && same_team(w, rs.last_back_passer, catcher)) {
    const int before = rs.before_last_back_passer;
    if (rs.last_back_passer == catcher && before >= 0 && !same_team(w, before, catcher)) {
      // the goalie kicked it himself after an opponent: fine
    } else if (w.time == rs.last_back_passer_time && (before < 0 || !same_team(w, before, catcher))) {
      // kick and catch in the same cycle: fine
    } else {
      set_player_state(w, rs.last_back_passer, state::kBackPass);
      call_back_pass(w, out, cs);
      return;
    }
  }
  rs.last_back_passer = -1;
  rs.before_last_back_passer = -1;
  award_free_kick(w, out, cs, w.ball.pos);
}

void catch_punched(World& w, Outbox& out, int catcher) {
  RefereeState& rs = w.referee;
  const PM pm = w.mode;
  if (penalty_shoot_out(pm)) return;
  const int cs = side_of(w, catcher);
  const bool judged = !is_goal_mode(pm) && pm != PM::TimeOver;
  if (judged && !in_penalty_area(w, cs, w.ball.pos)) {
    call_catch_fault(w, out, cs, w.ball.pos);
    return;
  }
  if (judged && w.time != rs.last_back_passer_time && rs.last_back_passer >= 0 &&
      same_team(w, rs.last_back_passer, catcher) && w.sp.back_passes) {
    const int before = rs.before_last_back_passer;
    if (!(rs.last_back_passer == catcher && before >= 0 && !same_team(w, before, catcher))) {
      set_player_state(w, rs.last_back_passer, state::kBackPass);
      call_back_pass(w, out, cs);
    }
    return;
  }
  rs.last_back_passer = -1;
  rs.before_last_back_passer = -1;
}

void catch_analyse(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  const PM pm = w.mode;
  rs.team_l_touched = false;
  rs.team_r_touched = false;
  if (penalty_shoot_out(pm)) return;
  if (pm == PM::BackPass_l || pm == PM::BackPass_r) {
    const int side = pm == PM::BackPass_l ? L : R;
    ++rs.after_back_pass_time;
    if (rs.after_back_pass_time > kAfterBackPassWait - kClearPlayerTime) clear_players_from_ball(w, out, side);
    if (rs.after_back_pass_time > kAfterBackPassWait)
      change_play_mode(w, out, side == L ? PM::IndFreeKick_r : PM::IndFreeKick_l);
    return;
  }
  if (pm == PM::CatchFault_l || pm == PM::CatchFault_r) {
    const int side = pm == PM::CatchFault_l ? L : R;
    ++rs.after_catch_fault_time;
    if (rs.after_catch_fault_time > kAfterCatchFaultWait - kClearPlayerTime) clear_players_from_ball(w, out, side);
    if (rs.after_catch_fault_time > kAfterCatchFaultWait)
      change_play_mode(w, out, side == L ? PM::FreeKick_r : PM::FreeKick_l);
    return;
  }
  if (w.ball_catcher >= 0 && !is_goal_mode(pm) && pm != PM::TimeOver &&
      !in_penalty_area(w, side_of(w, w.ball_catcher), w.ball.pos)) {
    call_catch_fault(w, out, side_of(w, w.ball_catcher), w.ball.pos);
  }
}

void catch_mode_change(World& w, PM pm) {
  RefereeState& rs = w.referee;
  if (pm != PM::PlayOn) {
    rs.last_back_passer = -1;
    rs.before_last_back_passer = -1;
  }
  // rcssserver tests only the _l modes here (a typo); the call_* functions reset the
  // counters for both sides anyway.
  if (pm == PM::BackPass_l) {
    clear_ball_catcher(w);
    rs.after_back_pass_time = 0;
  } else if (pm == PM::CatchFault_l) {
    clear_ball_catcher(w);
    rs.after_catch_fault_time = 0;
  }
}

// ============================================================================================
// FoulRef (§7.10)
// ============================================================================================

struct FoulOutcome {
  bool charge = false, yellow = false, red = false;
};

/// Referee::checkFoul.
FoulOutcome check_foul(World& w, int tackler, bool foul) {
  FoulOutcome o;
  const double p_detect = w.ptype(tackler).foul_detect_probability;
  const double p_red = w.sp.red_card_probability;
  const Vec2 tpos = w.player(tackler).pos;
  const double ball_dist2 = tpos.dist2(w.ball.pos);
  const double ball_angle = (w.ball.pos - tpos).th();
  const int ts = side_of(w, tackler);
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i) || side_of(w, i) == ts) continue;
    if (!ball_kickable(w, i)) continue;
    bool pre_check = false;
    if (foul) {
      Player& p = w.player(i);
      p.foul_cycles = w.sp.foul_cycles;
      p.command_done = true;
      p.state |= state::kFoulCharged;
      if (w.rng_referee.bernoulli(p_detect)) {
        pre_check = true;
        o.charge = true;
      }
    }
    // rcssserver Player::dashed() is dash_cycles >= 0: a dash in this or the previous cycle
    // (recorded: a charge called on a tackle in the cycle after the opponent's dash).
    if (w.player(i).dash_cycles < 0) continue;
    Vec2 rel = w.player(i).pos - tpos;
    if (rel.r2() > ball_dist2) continue;
    rel = rel.rotated(-ball_angle);
    if (rel.x < 0.0 || std::fabs(rel.y) > player_size(w, i) + player_size(w, tackler)) continue;
    const double body_diff = std::fabs(normalize_deg(w.player(i).body - ball_angle));
    if (body_diff > 90.0) continue;
    if (foul) {
      if (pre_check) {
        o.yellow = true;
        if (w.rng_referee.bernoulli(p_red)) {
          o.yellow = false;
          o.red = true;
        }
      }
    } else if (w.rng_referee.bernoulli(p_detect)) {
      o.charge = true;
      if (w.rng_referee.bernoulli(p_red)) o.yellow = true;  // sic: the red-card draw gives a yellow
    }
  }
  return o;
}

void red_card(World& w, Outbox& out, int i) {
  if (!enabled(w, i)) return;
  Player& p = w.player(i);
  say(w, out, "red_card_" + side_str(side_of(w, i)) + "_" + std::to_string(p.unum));
  p.state = (p.state & ~state::kYellowCard) | state::kDiscard | state::kRedCard;
  p.red_card = true;
  p.yellow_cards = 0;
  disable_player(w, i);
}

void yellow_card(World& w, Outbox& out, int i) {
  if (!enabled(w, i)) return;
  Player& p = w.player(i);
  say(w, out, "yellow_card_" + side_str(side_of(w, i)) + "_" + std::to_string(p.unum));
  if (p.state & state::kYellowCard) {
    say(w, out, "red_card_" + side_str(side_of(w, i)) + "_" + std::to_string(p.unum));
    p.state = (p.state & ~state::kYellowCard) | state::kDiscard | state::kRedCard;
    p.red_card = true;
    disable_player(w, i);
  } else {
    p.state |= state::kYellowCard;
    ++p.yellow_cards;
  }
}

void call_foul(World& w, Outbox& out, int tackler) {
  Vec2 pos = truncate_to_pitch(w.player(tackler).pos);
  pos = move_out_of_goal_area(N, pos);
  clear_ball_catcher(w);
  if (side_of(w, tackler) == L) {
    pos = move_out_of_penalty(R, pos);
    place_ball(w, out, PM::FoulCharge_l, R, pos);
  } else {
    pos = move_out_of_penalty(L, pos);
    place_ball(w, out, PM::FoulCharge_r, L, pos);
  }
  if (enabled(w, tackler)) ++w.player(tackler).foul_count;
  w.referee.after_foul_time = 0;
}

void foul_tackle(World& w, Outbox& out, int tackler, bool foul) {
  if (penalty_shoot_out(w.mode)) return;
  if (w.sp.keepaway) return;
  const FoulOutcome o = check_foul(w, tackler, foul);
  if (o.red) {
    call_foul(w, out, tackler);
    red_card(w, out, tackler);
  } else if (o.yellow) {
    call_foul(w, out, tackler);
    yellow_card(w, out, tackler);
  } else if (o.charge) {
    call_foul(w, out, tackler);
  }
}

void foul_analyse(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  const PM pm = w.mode;
  if (penalty_shoot_out(pm)) return;
  int side = N;
  if (pm == PM::FoulCharge_l || pm == PM::FoulPush_l) side = L;
  else if (pm == PM::FoulCharge_r || pm == PM::FoulPush_r) side = R;
  if (side == N) return;
  ++rs.after_foul_time;
  if (rs.after_foul_time > kAfterFoulWait - kClearPlayerTime) clear_players_from_ball(w, out, side);
  if (rs.after_foul_time > kAfterFoulWait) {
    // No penalty kicks: a foul in the offender's own area gives an indirect free kick.
    if (in_penalty_area(w, side, w.ball.pos))
      change_play_mode(w, out, side == L ? PM::IndFreeKick_r : PM::IndFreeKick_l);
    else
      change_play_mode(w, out, side == L ? PM::FreeKick_r : PM::FreeKick_l);
  }
}

void foul_mode_change(World& w, PM pm) {
  if (pm == PM::FoulCharge_l || pm == PM::FoulCharge_r || pm == PM::FoulPush_l || pm == PM::FoulPush_r)
    w.referee.after_foul_time = 0;
}

// ============================================================================================
// KeepawayRef (§7.14; only with `keepaway`; the .kwy episode log is the adapter's business)
// ============================================================================================

void keepaway_reset_field(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  const double kl = w.sp.keepaway_length * 0.5, kw = w.sp.keepaway_width * 0.5;
  int keeper_pos = w.rng_referee.irand(rs.ka_keepers);
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i)) continue;
    double x = 0, y = 0;
    if (side_of(w, i) == L) {
      switch (keeper_pos) {
        case 0: x = -kl + w.rng_referee.drand(0, 3); y = -kw + w.rng_referee.drand(0, 3); break;
        case 1: x = kl - w.rng_referee.drand(0, 3); y = -kw + w.rng_referee.drand(0, 3); break;
        case 2: x = kl - w.rng_referee.drand(0, 3); y = kw - w.rng_referee.drand(0, 3); break;
        default: x = w.rng_referee.drand(-1, 1); y = w.rng_referee.drand(-1, 1); break;
      }
      place_player(w, i, {x, y});
      keeper_pos = rs.ka_keepers > 0 ? (keeper_pos + 1) % rs.ka_keepers : 0;
    } else {
      x = -kl + w.rng_referee.drand(0, 3);
      y = kw - w.rng_referee.drand(0, 3);
      place_player(w, i, {x, y});
    }
  }
  place_ball(w, N, {-kl + 4.0, -kw + 4.0});
  for (int i = 0; i < kNumPlayers; ++i)
    if (enabled(w, i)) recover_all(w, i);
  rs.ka_take_time = 0;
  (void)out;
}

void keepaway_analyse(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  if (!w.sp.keepaway) return;
  if (w.mode == PM::PlayOn) {
    const Vec2 b = w.ball.pos;
    const bool in_area = std::fabs(b.x) < w.sp.keepaway_length * 0.5 && std::fabs(b.y) < w.sp.keepaway_width * 0.5;
    if (!in_area || rs.ka_take_time >= kKeepawayTurnoverTime) {
      ++rs.ka_episode;
      rs.ka_time = w.time;
      say(w, out, "training Keepaway 1");
      keepaway_reset_field(w, out);
    } else {
      bool keeper_poss = false;
      for (int i = 0; i < kNumPlayers; ++i) {
        if (!enabled(w, i)) continue;
        const double ka = w.sp.player_size + w.sp.kickable_margin + w.sp.ball_size;  // kickable_area()
        if (w.player(i).pos.dist2(b) < ka * ka) {
          if (side_of(w, i) == L) {
            keeper_poss = true;
          } else if (side_of(w, i) == R) {
            keeper_poss = false;
            ++rs.ka_take_time;
            break;
          }
        }
      }
      if (keeper_poss) rs.ka_take_time = 0;
    }
  } else if (w.sp.keepaway_start >= 0) {
    // rcssserver compares wall-clock seconds since start-up; a pure core counts steps.
    ++rs.ka_start_steps;
    if (rs.ka_start_steps * w.sp.simulator_step > w.sp.keepaway_start * 1000) change_play_mode(w, out, PM::PlayOn);
  }
}

void keepaway_mode_change(World& w, Outbox& out, PM pm) {
  RefereeState& rs = w.referee;
  if (!w.sp.keepaway) return;
  if (pm == PM::PlayOn && rs.ka_episode == 0) {
    rs.ka_episode = 1;
    for (int i = 0; i < kNumPlayers; ++i) {
      if (!enabled(w, i)) continue;
      if (side_of(w, i) == L) ++rs.ka_keepers;
      else ++rs.ka_takers;
    }
    keepaway_reset_field(w, out);
  }
}

// ============================================================================================
// PenaltyRef (§7.13)
// ============================================================================================

bool pen_taken_contains(const World& w, int side, int unum) {
  return w.referee.pen_taken[static_cast<std::size_t>(side == R ? 1 : 0)][static_cast<std::size_t>(unum)];
}

void pen_init(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  rs.pen_cur_taker = rs.pen_cur_taker == L ? R : L;
  const PM pm = rs.pen_cur_taker == L ? PM::PenaltySetup_l : PM::PenaltySetup_r;
  place_ball(w, out, pm, N, {-rs.pen_side * (kHalfLength - w.sp.pen_dist_x), 0.0});
}

void pen_check_score(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  const Team& tl = w.teams[0];
  const Team& tr = w.teams[1];
  const int nr = w.sp.pen_nr_kicks;
  if (rs.pen_nr_taken > 2 * nr) {
    if (rs.pen_nr_taken % 2 == 0 && tl.penalty_score != tr.penalty_score) {
      say(w, out, tl.penalty_score > tr.penalty_score ? "penalty_winner_l" : "penalty_winner_r");
      rs.pen_timeover = true;
    } else if (rs.pen_nr_taken % 2 == 0 && rs.pen_nr_taken >= 2 * (w.sp.pen_max_extra_kicks + nr)) {
      // All extra kicks taken and still level (spec §7.13): coin toss or draw. (The server
      // source tests this after the branch above, where it can never be reached; we follow
      // the documented behaviour so that a shoot-out always ends.)
      if (w.sp.pen_random_winner) {
        const bool left = w.rng_referee.drand(0, 1) < 0.5;
        say(w, out, left ? "penalty_winner_l" : "penalty_winner_r");
      } else {
        say(w, out, "penalty_draw");
      }
      rs.pen_timeover = true;
    }
  } else {
    const int left_kicks = nr - rs.pen_nr_taken / 2;
    int max_l = tl.penalty_score + left_kicks;
    int max_r = tr.penalty_score + left_kicks;
    if (rs.pen_nr_taken % 2 == 1) {
      if (rs.pen_cur_taker == L) --max_l;
      else if (rs.pen_cur_taker == R) --max_r;
    }
    if (max_l < tr.penalty_score) {
      say(w, out, "penalty_winner_r");
      change_play_mode(w, out, PM::TimeOver);
    } else if (max_r < tl.penalty_score) {
      say(w, out, "penalty_winner_l");
      rs.pen_timeover = true;
    }
  }
}

void pen_score(World& w, Outbox& out, int side) {
  change_play_mode(w, out, side == R ? PM::PenaltyScore_r : PM::PenaltyScore_l);
  if (team_enabled(w, side)) ++w.teams[static_cast<std::size_t>(side == R ? 1 : 0)].penalty_score;
  ++w.referee.pen_nr_taken;
  pen_check_score(w, out);
}

void pen_miss(World& w, Outbox& out, int side) {
  change_play_mode(w, out, side == L ? PM::PenaltyMiss_l : PM::PenaltyMiss_r);
  ++w.referee.pen_nr_taken;
  if (team_enabled(w, side)) ++w.teams[static_cast<std::size_t>(side == R ? 1 : 0)].penalty_miss;
  pen_check_score(w, out);
}

void pen_foul(World& w, Outbox& out, int side) {
  const int taker = w.referee.pen_cur_taker;
  say(w, out, side == L ? "penalty_foul_l" : "penalty_foul_r");
  if (side == taker) pen_miss(w, out, side);
  else pen_score(w, out, -side);
}

int pen_candidate_taker(const World& w) {
  const RefereeState& rs = w.referee;
  int candidate = -1, goalie = -1;
  double min_d2 = 1e300;
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i) || side_of(w, i) != rs.pen_cur_taker) continue;
    if (pen_taken_contains(w, rs.pen_cur_taker, w.player(i).unum)) continue;
    if (w.player(i).goalie) {
      goalie = i;
      continue;
    }
    const double d2 = w.player(i).pos.dist2(w.ball.pos);
    if (d2 < min_d2) {
      min_d2 = d2;
      candidate = i;
    }
  }
  return candidate < 0 ? goalie : candidate;
}

bool pen_check_players(const World& w, int side) {
  const RefereeState& rs = w.referee;
  const PM pm = w.mode;
  if (pm == PM::PenaltyMiss_l || pm == PM::PenaltyMiss_r || pm == PM::PenaltyScore_l || pm == PM::PenaltyScore_r)
    return true;
  int outside = 0;
  int outside_player = -1, goalie = -1;
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i) || side_of(w, i) != side) continue;
    if (w.player(i).goalie) {
      goalie = i;
      continue;
    }
    if (!Circle{{0.0, 0.0}, kKickOffClearDistance - player_size(w, i)}.contains(w.player(i).pos)) {
      ++outside;
      outside_player = i;
    }
  }
  if (goalie < 0) return false;
  const Vec2 gp = w.player(goalie).pos;
  const bool setup = pm == PM::PenaltySetup_l || pm == PM::PenaltySetup_r;
  bool ok = true;
  if (side == rs.pen_cur_taker) {
    if (outside == 0) {
      if (setup && gp.dist(w.ball.pos) <= 2.0) outside_player = goalie;  // the goalie takes it
    } else if (std::fabs(gp.x) < kHalfLength - 1.5 || std::fabs(gp.y) < kPenaltyAreaWidth / 2.0 - 1.5) {
      ok = false;
    } else if (outside > 1) {
      ok = false;
    } else if (setup && outside == 1) {
      if (outside_player >= 0 && w.player(outside_player).pos.dist(w.ball.pos) > 2.0) ok = false;
    }
  } else {
    if (pm != PM::PenaltyTaken_l && pm != PM::PenaltyTaken_r) {
      if (std::fabs(gp.x) < kHalfLength - w.sp.pen_max_goalie_dist_x || std::fabs(gp.y) > w.sp.goal_width * 0.5)
        ok = false;
    }
    if (outside != 0) ok = false;
  }
  if (ok && outside_player >= 0) {
    if ((side == L && pm == PM::PenaltySetup_l && pen_taken_contains(w, L, w.player(outside_player).unum)) ||
        (side == R && pm == PM::PenaltySetup_r && pen_taken_contains(w, R, w.player(outside_player).unum)))
      ok = false;
  }
  return ok;
}

void pen_place_taker_team(World& w) {
  const RefereeState& rs = w.referee;
  const bool taken = w.mode == PM::PenaltyTaken_l || w.mode == PM::PenaltyTaken_r;
  const int taker = rs.pen_last_taker >= 0 ? rs.pen_last_taker : pen_candidate_taker(w);
  const Vec2 wait_b{-rs.pen_side * (kHalfLength + 2.0), 25.0};
  const Vec2 wait_t{-rs.pen_side * (kHalfLength + 2.0), -25.0};
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i) || side_of(w, i) != rs.pen_cur_taker) continue;
    const Vec2 pos = w.player(i).pos;
    if (i == taker) {
      if (!taken && pos.dist(w.ball.pos) > 2.0) move_player_to(w, i, Circle{w.ball.pos, 2.0}.nearest_edge(pos));
    } else if (w.player(i).goalie) {
      const Circle c{pos.y > 0.0 ? wait_b : wait_t, 2.0};
      if (!c.contains(pos)) move_player_to(w, i, c.nearest_edge(pos));
    } else {
      const Circle c{{0.0, 0.0}, kKickOffClearDistance - player_size(w, i)};
      if (!c.contains(pos)) move_player_to(w, i, c.nearest_edge(pos));
    }
  }
}

void pen_place_other_team(World& w) {
  const RefereeState& rs = w.referee;
  const bool taken = w.mode == PM::PenaltyTaken_l || w.mode == PM::PenaltyTaken_r;
  const double goalie_line =
      rs.pen_side == L ? -kHalfLength + w.sp.pen_max_goalie_dist_x : kHalfLength - w.sp.pen_max_goalie_dist_x;
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i) || side_of(w, i) == rs.pen_cur_taker) continue;
    const Vec2 pos = w.player(i).pos;
    if (w.player(i).goalie) {
      if (!taken) {
        if (rs.pen_side == L && pos.x - goalie_line > 0.0) move_player_to(w, i, {goalie_line - 1.5, 0.0});
        else if (rs.pen_side != L && pos.x - goalie_line < 0.0) move_player_to(w, i, {goalie_line + 1.5, 0.0});
      }
    } else {
      const Circle c{{0.0, 0.0}, kKickOffClearDistance - player_size(w, i)};
      if (!c.contains(pos)) move_player_to(w, i, c.nearest_edge(pos));
    }
  }
}

void pen_place_all(World& w, int side) {
  if (side == w.referee.pen_cur_taker) pen_place_taker_team(w);
  else pen_place_other_team(w);
}

void pen_start(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  const ServerParams& sp = w.sp;
  const int h = half_time_cycles(sp);
  const bool over = (sp.half_time < 0 && sp.nr_normal_halfs + sp.nr_extra_halfs == 0) ||
                    (sp.half_time >= 0 && w.time >= h * sp.nr_normal_halfs + extra_half_time_cycles(sp) * sp.nr_extra_halfs);
  if (!(rs.pen_first_time && sp.penalty_shoot_outs && w.mode != PM::BeforeKickOff &&
        w.teams[0].score == w.teams[1].score && over))
    return;
  rs.pen_side = w.rng_referee.drand(0, 1) < 0.5 ? L : R;
  clear_ball_catcher(w);
  say(w, out, rs.pen_side == L ? "penalty_onfield_l" : "penalty_onfield_r");
  rs.pen_cur_taker = w.rng_referee.drand(0, 1) < 0.5 ? L : R;
  const int far_side = rs.pen_side == L ? R : L;
  for (int i = 0; i < kNumPlayers; ++i) {
    if (enabled(w, i) && side_of(w, i) == far_side && w.player(i).goalie)
      move_player_to(w, i, {-rs.pen_side * (kHalfLength - 10.0), 10.0});
  }
  pen_init(w, out);
  rs.pen_first_time = false;
}

void pen_handle_timeout(World& w, Outbox& out, bool ok_l, bool ok_r) {
  RefereeState& rs = w.referee;
  const PM pm = w.mode;
  if (w.sp.pen_coach_moves_players && (pm == PM::PenaltySetup_l || pm == PM::PenaltySetup_r)) {
    if (!ok_l) pen_place_all(w, L);
    if (!ok_r) pen_place_all(w, R);
    ok_l = ok_r = true;
  }
  if (pm == PM::PenaltyMiss_l || pm == PM::PenaltyScore_l || pm == PM::PenaltyMiss_r || pm == PM::PenaltyScore_r) {
    pen_init(w, out);
  } else if (ok_l && ok_r) {
    if (pm == PM::PenaltySetup_l) change_play_mode(w, out, PM::PenaltyReady_l);
    else if (pm == PM::PenaltySetup_r) change_play_mode(w, out, PM::PenaltyReady_r);
    else if (pm == PM::PenaltyTaken_l || pm == PM::PenaltyReady_l) pen_miss(w, out, L);
    else if (pm == PM::PenaltyTaken_r || pm == PM::PenaltyReady_r) pen_miss(w, out, R);
  } else if (rs.pen_cur_taker == L) {
    pen_foul(w, out, !ok_l ? L : R);
  } else if (rs.pen_cur_taker == R) {
    pen_foul(w, out, !ok_r ? R : L);
  }
}

void pen_handle_timer(World& w, Outbox& out, bool ok_l, bool ok_r) {
  RefereeState& rs = w.referee;
  const PM pm = w.mode;
  --rs.pen_timer;
  if (pm == PM::PenaltyScore_l || pm == PM::PenaltyScore_r || pm == PM::PenaltyMiss_l || pm == PM::PenaltyMiss_r) {
    place_ball(w, rs.pen_cur_taker, w.ball.pos);  // the ball is frozen
    return;
  }
  if (ok_l && ok_r) {
    if (cross_goal_line(w, rs.pen_side, rs.pen_prev_ball)) {
      if (pm == PM::PenaltyTaken_l) pen_score(w, out, L);
      else if (pm == PM::PenaltyTaken_r) pen_score(w, out, R);
      place_ball(w, rs.pen_side, w.ball.pos);
    } else if (std::fabs(w.ball.pos.x) > kHalfLength + w.sp.ball_size ||
               std::fabs(w.ball.pos.y) > kHalfWidth + w.sp.ball_size) {
      place_ball(w, rs.pen_side, w.ball.pos);
      if (pm == PM::PenaltyTaken_l) pen_miss(w, out, L);
      else if (pm == PM::PenaltyTaken_r) pen_miss(w, out, R);
    }
  } else if (pm == PM::PenaltyReady_l || pm == PM::PenaltyReady_r || pm == PM::PenaltyTaken_l ||
             pm == PM::PenaltyTaken_r) {
    if (w.sp.pen_coach_moves_players) {
      if (!ok_l) pen_place_all(w, L);
      if (!ok_r) pen_place_all(w, R);
    } else if (rs.pen_cur_taker == L) {
      pen_foul(w, out, !ok_l ? L : R);
    } else if (rs.pen_cur_taker == R) {
      pen_foul(w, out, !ok_r ? R : L);
    }
  }
}

void pen_analyse(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  pen_start(w, out);
  if (penalty_shoot_out(w.mode)) {
    if (rs.pen_timeover) {
      change_play_mode(w, out, PM::TimeOver);
    } else {
      const PM pm = w.mode;
      bool ok_l = pen_check_players(w, L);
      bool ok_r = pen_check_players(w, R);
      if (w.sp.pen_coach_moves_players && (pm == PM::PenaltyReady_l || pm == PM::PenaltyReady_r ||
                                           pm == PM::PenaltyTaken_l || pm == PM::PenaltyTaken_r)) {
        if (!ok_l) pen_place_all(w, L);
        if (!ok_r) pen_place_all(w, R);
        ok_l = ok_r = true;
      }
      if (rs.pen_timer == 0) pen_handle_timeout(w, out, ok_l, ok_r);
      else if (rs.pen_timer > 0) pen_handle_timer(w, out, ok_l, ok_r);
    }
  }
  rs.pen_prev_ball = w.ball.pos;
}

void pen_kick(World& w, Outbox& out, int kicker) {
  RefereeState& rs = w.referee;
  if (!penalty_shoot_out(w.mode)) return;
  const PM pm = w.mode;
  const int ks = side_of(w, kicker);
  const bool ready = pm == PM::PenaltyReady_l || pm == PM::PenaltyReady_r;
  const bool taken = pm == PM::PenaltyTaken_l || pm == PM::PenaltyTaken_r;
  if (w.ball_catcher >= 0) {
    // kick and catch at the same time: ignored
  } else if (pm == PM::PenaltySetup_l || pm == PM::PenaltySetup_r) {
    pen_foul(w, out, ks);
  } else if (!w.sp.pen_allow_mult_kicks && taken && ks == rs.pen_cur_taker) {
    pen_foul(w, out, rs.pen_cur_taker);
  } else if (ready || taken) {
    if (ready && ks == rs.pen_cur_taker && pen_taken_contains(w, ks, w.player(kicker).unum)) {
      pen_foul(w, out, rs.pen_cur_taker);
    } else if (rs.pen_last_taker >= 0 && side_of(w, rs.pen_last_taker) == rs.pen_cur_taker &&
               rs.pen_last_taker != kicker) {
      pen_foul(w, out, rs.pen_cur_taker);
    } else if (ks != rs.pen_cur_taker && !w.player(kicker).goalie) {
      pen_foul(w, out, -rs.pen_cur_taker);
    } else {
      rs.pen_last_taker = kicker;
    }
  }
  auto mark_taken = [&](int side) {
    const std::size_t t = side == R ? 1 : 0;
    auto& set = rs.pen_taken[t];
    if (!set[static_cast<std::size_t>(w.player(kicker).unum)]) {
      set[static_cast<std::size_t>(w.player(kicker).unum)] = true;
      ++rs.pen_taken_count[t];
    }
    if (rs.pen_taken_count[t] == kTeamSize) {
      set = {};
      rs.pen_taken_count[t] = 0;
    }
  };
  if (w.mode == PM::PenaltyReady_l) {
    mark_taken(L);
    change_play_mode(w, out, PM::PenaltyTaken_l);
  } else if (w.mode == PM::PenaltyReady_r) {
    mark_taken(R);
    change_play_mode(w, out, PM::PenaltyTaken_r);
  } else if (w.mode != PM::PenaltyTaken_l && w.mode != PM::PenaltyTaken_r) {
    place_ball(w, rs.pen_side, w.ball.pos);  // an illegal kick does not move the ball
  }
}

void pen_tackle(World& w, Outbox& out, int tackler, bool foul) {
  if (!penalty_shoot_out(w.mode)) return;
  const FoulOutcome o = check_foul(w, tackler, foul);
  if (o.charge || o.yellow || o.red) {
    const int taker = w.referee.pen_cur_taker;
    pen_foul(w, out, side_of(w, tackler) == taker ? taker : -taker);
  } else {
    pen_kick(w, out, tackler);
  }
}

void pen_caught(World& w, Outbox& out, int catcher) {
  RefereeState& rs = w.referee;
  if (!penalty_shoot_out(w.mode)) return;
  const PM pm = w.mode;
  if (pm == PM::PenaltyTaken_l || pm == PM::PenaltyTaken_r) {
    if (side_of(w, catcher) == rs.pen_cur_taker) pen_foul(w, out, -rs.pen_cur_taker);
    else if (!in_penalty_area(w, rs.pen_side, w.ball.pos)) pen_foul(w, out, -rs.pen_cur_taker);
    else pen_miss(w, out, rs.pen_cur_taker);
  } else if (pm == PM::PenaltyReady_l || pm == PM::PenaltyReady_r) {
    pen_foul(w, out, side_of(w, catcher));
  }
  place_ball(w, N, w.ball.pos);
}

void pen_mode_change(World& w, PM pm) {
  RefereeState& rs = w.referee;
  if (!penalty_shoot_out(w.mode)) return;
  if (pm == PM::PenaltySetup_l || pm == PM::PenaltySetup_r) {
    rs.pen_last_taker = -1;
    rs.pen_timer = w.sp.pen_setup_wait;
  } else if (pm == PM::PenaltyReady_l || pm == PM::PenaltyReady_r) {
    rs.pen_last_taker = -1;
    rs.pen_timer = w.sp.pen_ready_wait;
  } else if (pm == PM::PenaltyTaken_l || pm == PM::PenaltyTaken_r) {
    rs.pen_timer = w.sp.pen_taken_wait;
  } else if (pm == PM::PenaltyMiss_l || pm == PM::PenaltyMiss_r || pm == PM::PenaltyScore_l ||
             pm == PM::PenaltyScore_r) {
    rs.pen_last_taker = -1;
    rs.pen_timer = w.sp.pen_before_setup_wait;
  } else {
    rs.pen_last_taker = -1;
  }
}

// ============================================================================================
// TimeRef (§7.4), BallStuckRef (§7.11)
// ============================================================================================

void call_half_time(World& w, Outbox& out, int kick_off_side, int count) {
  const ServerParams& sp = w.sp;
  clear_ball_catcher(w);
  place_ball(w, kick_off_side, {0.0, 0.0});
  change_play_mode(w, out, PM::BeforeKickOff);
  const int h = half_time_cycles(sp);
  if (count < sp.nr_normal_halfs) w.time = h * count;
  else w.time = h * sp.nr_normal_halfs + extra_half_time_cycles(sp) * (count - sp.nr_normal_halfs);
  if (count == sp.nr_normal_halfs) {
    for (int i = 0; i < kNumPlayers; ++i)
      if (enabled(w, i)) w.player(i).capacity = sp.stamina_capacity;
  }
  w.wind = -w.wind;  // Weather::halfTime turns the wind round
  w.half = count + 1;
}

void time_analyse(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  if (is_frozen_mode(w.mode)) return;
  const ServerParams& sp = w.sp;
  const int h = half_time_cycles(sp);
  if (sp.half_time <= 0 || h <= 0) return;
  const int normal = h * sp.nr_normal_halfs;
  const int x = extra_half_time_cycles(sp);
  const int maximum = normal + x * sp.nr_extra_halfs;
  const bool level = w.teams[0].score == w.teams[1].score;
  if (w.time >= maximum) {
    if (sp.penalty_shoot_outs && level) return;  // PenaltyRef
    say(w, out, "time_up");
    change_play_mode(w, out, PM::TimeOver);
    return;
  }
  if (w.time >= normal) {
    const int extra_count = rs.half_time_count + 1 - sp.nr_normal_halfs;
    if (!team_enabled(w, L) || !team_enabled(w, R)) {
      say(w, out, "time_up_without_a_team");
      change_play_mode(w, out, PM::TimeOver);
      return;
    }
    if (sp.golden_goal && !level) {
      say(w, out, "time_up");
      change_play_mode(w, out, PM::TimeOver);
      return;
    }
    if (w.time >= normal + x * extra_count) {
      if (extra_count == 0 && !level) {
        say(w, out, "time_up");
        change_play_mode(w, out, PM::TimeOver);
      } else {
        ++rs.half_time_count;
        say(w, out, "time_extended");
        call_half_time(w, out, rs.half_time_count % 2 == 0 ? L : R, rs.half_time_count);
        place_players_in_their_field(w);
      }
    }
    return;
  }
  if (w.time >= h * (rs.half_time_count + 1)) {
    ++rs.half_time_count;
    say(w, out, "half_time");
    call_half_time(w, out, rs.half_time_count % 2 == 0 ? L : R, rs.half_time_count);
    place_players_in_their_field(w);
  }
}

void ball_stuck_analyse(World& w, Outbox& out) {
  RefereeState& rs = w.referee;
  if (w.sp.ball_stuck_area <= 0.0 || w.sp.drop_ball_time <= 0) return;
  if (w.mode != PM::PlayOn) {
    rs.stuck_anchor = w.ball.pos;
    rs.stuck_counter = 0;
    return;
  }
  if (w.ball.pos.dist2(rs.stuck_anchor) <= w.sp.ball_stuck_area * w.sp.ball_stuck_area) {
    if (++rs.stuck_counter >= w.sp.drop_ball_time) {
      rs.stuck_anchor = w.ball.pos;
      rs.stuck_counter = 0;
      award_drop_ball(w, out, w.ball.pos);
    }
  } else {
    rs.stuck_anchor = w.ball.pos;
    rs.stuck_counter = 0;
  }
}

}  // namespace

// ============================================================================================
// Public API
// ============================================================================================

void init(World& w) {
  w.referee = RefereeState{};
  w.referee.kick_off_wait = std::max(0, w.sp.kick_off_wait);
  w.referee.connect_wait = std::max(0, w.sp.connect_wait);
  w.referee.game_over_wait = 0;
  w.referee.stuck_anchor = w.ball.pos;
  w.referee.touch_prev_ball = w.ball.pos;
}

bool active(const World& w) { return !(w.sp.coach && !w.sp.coach_w_referee); }

int half_time_cycles(const ServerParams& sp) {
  return static_cast<int>(sp.half_time * 1000.0 / sp.simulator_step + 0.5);
}
int extra_half_time_cycles(const ServerParams& sp) {
  return static_cast<int>(sp.extra_half_time * 1000.0 / sp.simulator_step + 0.5);
}

Vec2 truncate_to_pitch(Vec2 p) {
  p.x = std::clamp(p.x, -kHalfLength, kHalfLength);
  p.y = std::clamp(p.y, -kHalfWidth, kHalfWidth);
  return p;
}

Vec2 move_out_of_penalty(int side, Vec2 p) {
  const double line = kHalfLength - kPenaltyAreaLength;
  const double hw = kPenaltyAreaWidth * 0.5;
  if (side != R && p.x <= -line && std::fabs(p.y) <= hw) {
    p.x = -line + kEps;
    p.y = p.y > 0 ? hw + kEps : -hw - kEps;
  }
  if (side != L && p.x >= line && std::fabs(p.y) <= hw) {
    p.x = line - kEps;
    p.y = p.y > 0 ? hw + kEps : -hw - kEps;
  }
  return p;
}

Vec2 move_out_of_goal_area(int side, Vec2 p) {
  const double line = kHalfLength - kGoalAreaLength;
  const double hw = kGoalAreaWidth * 0.5;
  if (side != R && p.x <= -line && std::fabs(p.y) <= hw) p.x = -line + kEps;
  if (side != L && p.x >= line && std::fabs(p.y) <= hw) p.x = line - kEps;
  return p;
}

bool in_penalty_area(const World& w, int side, Vec2 pos) {
  const double bs = w.sp.ball_size;
  const Vec2 size{kPenaltyAreaLength + bs * 2, kPenaltyAreaWidth + bs * 2};
  if (side != R && Rect::centred({-kHalfLength + kPenaltyAreaLength / 2.0, 0.0}, size).contains(pos)) return true;
  if (side != L && Rect::centred({kHalfLength - kPenaltyAreaLength / 2.0, 0.0}, size).contains(pos)) return true;
  return false;
}

void say(World& w, Outbox& out, std::string text) {
  out.referee.push_back(RefereeMessage{w.time, w.stoppage_time, std::move(text)});
}

void place_players_in_field(World& w) {
  const Rect fld = Rect::centred({0.0, 0.0}, {kPitchLength + kPitchMargin * 2.0, kPitchWidth + kPitchMargin * 2.0});
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!enabled(w, i)) continue;
    if (!fld.contains(w.player(i).pos)) move_player_to(w, i, fld.nearest_edge(w.player(i).pos));
  }
}

void change_play_mode(World& w, Outbox& out, PlayMode m) {
  w.mode = m;
  if (active(w)) {
    offside_mode_change(w, m);
    free_kick_mode_change(w, out, m);
    touch_mode_change(w, m);
    catch_mode_change(w, m);
    foul_mode_change(w, m);
    illegal_defense_mode_change(w, m);
    keepaway_mode_change(w, out, m);
    pen_mode_change(w, m);
  }
  switch (m) {
    case PM::KickOff_l: case PM::KickIn_l: case PM::FreeKick_l: case PM::IndFreeKick_l:
    case PM::CornerKick_l: case PM::GoalKick_l:
      w.referee.kick_off_side = L;
      break;
    case PM::KickOff_r: case PM::KickIn_r: case PM::FreeKick_r: case PM::IndFreeKick_r:
    case PM::CornerKick_r: case PM::GoalKick_r:
      w.referee.kick_off_side = R;
      break;
    case PM::DropBall:
      w.referee.kick_off_side = N;
      break;
    default:
      break;
  }
  if (m == PM::PlayOn) w.referee.last_playon_start = w.time;
  if (!is_goal_mode(m)) say(w, out, std::string(play_mode_name(m)));
}

void place_ball(World& w, int side, Vec2 pos) {
  w.ball.pos = pos;
  w.ball.vel = {};
  w.ball.acc = {};
  w.referee.kick_off_side = side;
}

void place_ball(World& w, Outbox& out, PlayMode m, int side, Vec2 pos) {
  place_ball(w, side, pos);
  if (penalty_shoot_out(w.mode) && (m == PM::PlayOn || m == PM::DropBall)) return;
  change_play_mode(w, out, m);
}

void award_drop_ball(World& w, Outbox& out, Vec2 pos) {
  clear_ball_catcher(w);
  pos = truncate_to_pitch(pos);
  pos = move_out_of_penalty(N, pos);
  place_ball(w, out, PM::DropBall, N, pos);
  place_players_in_field(w);
  if (!penalty_shoot_out(w.mode)) change_play_mode(w, out, PM::PlayOn);
}

void call_foul_at(World& w, Outbox& out, int side, Vec2 pos) {
  if (penalty_shoot_out(w.mode)) return;
  say(w, out, side == L ? "foul_r" : side == R ? "foul_l" : "foul_n");
  clear_ball_catcher(w);
  pos = truncate_to_pitch(pos);
  if (side == L) place_ball(w, out, PM::FreeKick_l, L, pos);
  else place_ball(w, out, PM::FreeKick_r, R, pos);
  place_players_in_field(w);
}

void give_yellow_card(World& w, Outbox& out, int index) { yellow_card(w, out, index); }
void give_red_card(World& w, Outbox& out, int index) { red_card(w, out, index); }

void drop_ball(World& w, Outbox& out, Vec2 pos) {
  clear_ball_catcher(w);
  pos = truncate_to_pitch(pos);
  place_ball(w, out, PM::DropBall, N, pos);
  place_players_in_field(w);
  if (!penalty_shoot_out(w.mode)) change_play_mode(w, out, PM::PlayOn);
}

void kick_off(World& w, Outbox& out) {
  const ServerParams& sp = w.sp;
  if (sp.keepaway) {
    change_play_mode(w, out, PM::PlayOn);
    return;
  }
  const int h = half_time_cycles(sp);
  const int x = extra_half_time_cycles(sp);
  const int normal = h * sp.nr_normal_halfs;
  const bool boundary = sp.half_time <= 0 || h <= 0 || (w.time <= normal && w.time % h == 0) ||
                        (w.time > normal && x > 0 && (w.time - normal) % x == 0);
  if (!boundary) return;
  int t = w.time;
  int half = h;
  if (t > normal) {
    t -= normal;
    half = x;
  }
  const bool left = half <= 0 || (t / half) % 2 == 0;
  if (sp.nr_normal_halfs >= 0 && w.time < normal) {
    for (int i = 0; i < kNumPlayers; ++i)
      if (enabled(w, i)) recover_all(w, i);
  }
  place_ball(w, left ? L : R, {0.0, 0.0});
  if (left && w.time == 0) {
    for (Side s : {kLeft, kRight}) {
      if (!team_enabled(w, s)) continue;
      for (int i : assign_player_types(w, s)) out.substitutions.push_back(i);
    }
  }
  change_play_mode(w, out, left ? PM::KickOff_l : PM::KickOff_r);
}

AutoAction auto_mode_after_step(World& w, Outbox& out, int connected_players) {
  const ServerParams& sp = w.sp;
  RefereeState& rs = w.referee;
  if (!sp.auto_mode) return AutoAction::None;
  AutoAction action = AutoAction::None;
  const int total = half_time_cycles(sp) * sp.nr_normal_halfs + extra_half_time_cycles(sp) * sp.nr_extra_halfs;
  if (w.mode == PM::BeforeKickOff && w.time < total) {
    if (connected_players == kNumPlayers || w.time > 0) {
      if (rs.kick_off_wait > 0) --rs.kick_off_wait;
    } else {
      if (rs.connect_wait > 0) --rs.connect_wait;
    }
    if (rs.kick_off_wait <= 0 || rs.connect_wait <= 0) {
      kick_off(w, out);
      action = AutoAction::KickOff;
    }
  } else {
    rs.kick_off_wait = std::max(0, sp.kick_off_wait);
    rs.connect_wait = std::max(0, sp.connect_wait);
  }
  if (w.mode == PM::TimeOver) {
    if (rs.game_over_wait > 0) --rs.game_over_wait;
    if (rs.game_over_wait <= 0) return AutoAction::GameOver;
  } else {
    rs.game_over_wait = sp.game_over_wait;
  }
  return action;
}

// ---- hooks ----

void on_kick(World& w, Outbox& out, int kicker, double accel_r) {
  if (!active(w)) return;
  offside_set_mark(w, out, kicker, accel_r);
  free_kick_kick(w, out, kicker);
  touch_record(w, kicker, accel_r);
  catch_kick(w, kicker);
  illegal_defense_kick(w, kicker);
  pen_kick(w, out, kicker);
}

void on_failed_kick(World& w, Outbox& out, int kicker) {
  if (!active(w)) return;
  offside_check_intentional(w, out, kicker);
}

void on_tackle(World& w, Outbox& out, int tackler, double accel_r, bool foul) {
  if (!active(w)) return;
  offside_set_mark(w, out, tackler, accel_r);
  free_kick_kick(w, out, tackler);
  touch_record(w, tackler, accel_r);
  catch_kick(w, tackler);
  foul_tackle(w, out, tackler, foul);
  illegal_defense_kick(w, tackler);
  pen_tackle(w, out, tackler, foul);
}

void on_failed_tackle(World& w, Outbox& out, int tackler, bool /*foul*/) {
  if (!active(w)) return;
  offside_check_intentional(w, out, tackler);
}

void on_ball_touched(World& w, Outbox& out, int player) {
  if (!active(w)) return;
  offside_set_mark(w, out, player, 0.0);
  free_kick_touched(w, out, player);
  touch_record(w, player, 0.0);
  catch_touched(w, player);
}

void on_ball_caught(World& w, Outbox& out, int catcher) {
  if (!penalty_shoot_out(w.mode)) say(w, out, "goalie_catch_ball_" + side_str(side_of(w, catcher)));
  resolve_collisions(w, out);
  if (active(w)) {
    on_ball_touched(w, out, catcher);
    catch_caught(w, out, catcher);
    pen_caught(w, out, catcher);
  }
  if (w.mode == PM::FreeKick_l || w.mode == PM::FreeKick_r) w.ball_catcher = catcher;
}

void on_ball_punched(World& w, Outbox& out, int catcher) {
  if (!active(w)) return;
  catch_punched(w, out, catcher);
  pen_caught(w, out, catcher);  // PenaltyRef::ballPunched = ballCaught
}

void analyse(World& w, Outbox& out) {
  if (!active(w)) return;
  time_analyse(w, out);
  ball_stuck_analyse(w, out);
  offside_analyse(w, out);
  free_kick_analyse(w, out);
  touch_analyse(w, out);
  catch_analyse(w, out);
  foul_analyse(w, out);
  illegal_defense_analyse(w, out);
  keepaway_analyse(w, out);
  pen_analyse(w, out);
}

}  // namespace gliders::sim::referee
