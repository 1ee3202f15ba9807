// Off-ball positioning with several desirable states (see positioning.h).
#include "gliders/agent/positioning.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include "gliders/agent/open_space.h"

namespace gliders::agent {

namespace {

constexpr Vec2 kOurGoal{-kPitchHalfLength, 0.0};
// Candidates stay this far inside the touch and goal lines.
constexpr double kFieldMarginX = 1.5;
constexpr double kFieldMarginY = 1.5;

Vec2 clamp_to_field(Vec2 p) {
  return {std::clamp(p.x, -kPitchHalfLength + kFieldMarginX, kPitchHalfLength - kFieldMarginX),
          std::clamp(p.y, -kPitchHalfWidth + kFieldMarginY, kPitchHalfWidth - kFieldMarginY)};
}

/// The x our attackers must stay behind (none when the scene has no offside line).
double onside_x(const Scene& s, const PositioningDef& def) {
  return s.offside_line_x > 0.0 ? s.offside_line_x - def.offside_margin : kPitchHalfLength;
}

/// A candidate point on the field and onside.
Vec2 legal_point(const Scene& s, Vec2 p, const PositioningDef& def) {
  p = clamp_to_field(p);
  p.x = std::min(p.x, onside_x(s, def));
  return p;
}

bool usable(const PlayerObject& o, const PositioningDef& def) {
  return o.pos_count <= def.max_pos_count && std::isfinite(o.pos.x) && std::isfinite(o.pos.y);
}

double nearest_opponent_dist(const Scene& s, Vec2 p, const PositioningDef& def) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : s.opponents)
    if (usable(o, def)) best = std::min(best, o.pos.dist(p));
  return best;
}

double nearest_teammate_dist(const Scene& s, Vec2 p, const PositioningDef& def) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& m : s.teammates)
    if (usable(m, def)) best = std::min(best, m.pos.dist(p));
  return best;
}

/// How far the opponents are from the ball's path from -> p, each needing more clearance the
/// farther along the path he stands (he has more time to run into it): min over opponents of
/// perpendicular distance - slope * along, capped at lane_cap.
double lane_clearance(const Scene& s, Vec2 from, Vec2 p, const PositioningDef& def) {
  const Vec2 d = p - from;
  const double len = d.r();
  double clear = def.lane_cap;
  if (len < 1e-6) return clear;
  const Vec2 u = d / len;
  for (const auto& o : s.opponents) {
    if (!usable(o, def)) continue;
    const Vec2 r = o.pos - from;
    const double along = r.dot(u);
    if (along < 0.0 || along > len) continue;
    clear = std::min(clear, std::fabs(u.cross(r)) - def.lane_slope * along);
  }
  return clear;
}

/// Where the ball will be played from when our team has it: the first intercept point of ours.
Vec2 pass_origin(const Scene& s, const InterceptTable& table) {
  if (table.teammate.steps < table.self.steps && table.teammate.steps < kUnknownCount) return table.teammate.point;
  if (table.self.steps < kUnknownCount) return table.self.point;
  return s.ball.pos;
}

/// Our player who chases the ball (left out of marking): the fastest of ours, 0 if unknown.
int chaser_unum(const Scene& s, const InterceptTable& table) {
  if (table.self.steps <= table.teammate.steps) return s.self.unum;
  return table.teammate.unum;
}

/// The opponent at the ball: nearest to it and within reach of a kick soon, -1 for none.
int opponent_at_ball(const Scene& s, const PositioningDef& def) {
  int best = -1;
  double best_d = 3.0;
  for (std::size_t i = 0; i < s.opponents.size(); ++i) {
    const auto& o = s.opponents[i];
    if (!usable(o, def)) continue;
    const double d = o.pos.dist(s.ball.pos);
    if (d < best_d) { best_d = d; best = static_cast<int>(i); }
  }
  return best;
}

Vec2 goal_side_point(Vec2 opponent, double dist) {
  const double to_goal = opponent.dist(kOurGoal);
  const double d = std::min(dist, 0.5 * to_goal);
  return opponent + (kOurGoal - opponent).with_length(d);
}

bool better(const PositionCandidate& a, const PositionCandidate& b) {
  // ties broken by tactic and position so the order never depends on generation details
  return std::tuple(a.rating, static_cast<int>(a.state.tactic), a.point.x, a.point.y) <
         std::tuple(b.rating, static_cast<int>(b.state.tactic), b.point.x, b.point.y);
}

void add_mobility_candidates(const Scene& s, Vec2 home, Vec2 from, const PositioningDef& def,
                             std::vector<PositionCandidate>& out) {
  std::vector<Vec2> points;
  std::vector<Vec2> opponents;
  for (const auto& o : s.opponents)
    if (usable(o, def)) opponents.push_back(o.pos);
  OpenSpaceDef od;
  const double r = def.mobility_radius;
  od.area = Rect::from_edges(std::max(home.x - r, -kPitchHalfLength + kFieldMarginX),
                             std::max(home.y - r, -kPitchHalfWidth + kFieldMarginY),
                             std::min(home.x + r, kPitchHalfLength - kFieldMarginX),
                             std::min(home.y + r, kPitchHalfWidth - kFieldMarginY));
  od.offside_x = onside_x(s, def);
  od.max_points = 8;
  if (od.area.size.x > 0.0 && od.area.size.y > 0.0)
    for (const auto& p : open_space_points(opponents, {}, od)) points.push_back(p.pos);
  for (int k = 0; k < def.ring_points; ++k)
    points.push_back(home + Vec2::polar(def.ring_radius, 360.0 * k / def.ring_points));
  for (Vec2 p : points) {
    p = legal_point(s, p, def);
    // a point that clamping moved onto home is home, not a second candidate
    if (p.dist(home) < 1.0 || p.dist(home) > def.mobility_radius + 1e-9 || p.dist(from) < def.holder_min_dist) continue;
    PositionCandidate c;
    c.point = p;
    c.state = {Tactic::Mobility, p, receive_value(s, p, from, def)};
    c.rating = rate_mobility(s, c.state, home, def);
    out.push_back(c);
  }
}

void add_control_candidates(const Scene& s, int opponent, Vec2 home, const PositioningDef& def,
                            std::vector<PositionCandidate>& out) {
  const auto& o = s.opponents[static_cast<std::size_t>(opponent)];
  const double danger = opponent_danger(o.pos, def);
  const bool at_ball = opponent_at_ball(s, def) == opponent;
  // the chaser already presses the opponent at the ball: mark only the others
  if (!at_ball) {
    PositionCandidate m;
    m.point = clamp_to_field(goal_side_point(o.pos, def.mark_dist));
    m.state = {Tactic::Mark, m.point, def.mark_weight * danger};
    m.rating = rate_control(s, m.state, home, def);
    m.opponent = opponent;
    out.push_back(m);
  }
  PositionCandidate b;
  b.point = clamp_to_field(goal_side_point(o.pos, def.block_dist));
  b.state = {Tactic::Block, b.point, (def.block_weight + (at_ball ? def.holder_block_bonus : 0.0)) * danger};
  b.rating = rate_control(s, b.state, home, def);
  b.opponent = opponent;
  out.push_back(b);
}

}  // namespace

double opponent_danger(Vec2 p, const PositioningDef& def) {
  if (def.danger_range <= 0.0) return 0.0;
  return std::clamp(1.0 - p.dist(kOurGoal) / def.danger_range, 0.0, 1.0);
}

std::vector<MarkAssignment> assign_markers(const Scene& s, const std::array<Vec2, 11>& homes, int chaser,
                                           const PositioningDef& def) {
  // markers: the deepest homes (defensive roles), goalie and chaser excluded
  std::vector<int> markers;
  for (int u = 2; u <= 11; ++u)
    if (u != chaser) markers.push_back(u);
  std::sort(markers.begin(), markers.end(), [&](int a, int b) {
    return std::tuple(homes[static_cast<std::size_t>(a - 1)].x, a) < std::tuple(homes[static_cast<std::size_t>(b - 1)].x, b);
  });
  if (markers.size() > static_cast<std::size_t>(std::max(0, def.markers))) markers.resize(static_cast<std::size_t>(std::max(0, def.markers)));

  // dangerous opponents, most dangerous first
  std::vector<int> dangerous;
  for (std::size_t i = 0; i < s.opponents.size(); ++i) {
    const auto& o = s.opponents[i];
    if (usable(o, def) && !o.goalie && opponent_danger(o.pos, def) > 0.0) dangerous.push_back(static_cast<int>(i));
  }
  const auto key = [&](int i) {
    const Vec2 p = s.opponents[static_cast<std::size_t>(i)].pos;
    return std::tuple(p.dist(kOurGoal), p.x, p.y, i);
  };
  std::sort(dangerous.begin(), dangerous.end(), [&](int a, int b) { return key(a) < key(b); });
  if (dangerous.size() > static_cast<std::size_t>(std::max(0, def.max_dangerous))) dangerous.resize(static_cast<std::size_t>(std::max(0, def.max_dangerous)));

  // each opponent, most dangerous first, takes the free marker whose home is nearest
  std::vector<MarkAssignment> out;
  for (const int i : dangerous) {
    const Vec2 p = s.opponents[static_cast<std::size_t>(i)].pos;
    int best = -1;
    double best_d = def.max_mark_from_home;
    for (std::size_t k = 0; k < markers.size(); ++k) {
      const double d = homes[static_cast<std::size_t>(markers[k] - 1)].dist(p);
      if (d < best_d || (best < 0 && d <= best_d)) {  // ties: the deeper home (earlier in markers)
        best_d = d;
        best = static_cast<int>(k);
      }
    }
    if (best < 0) continue;
    out.push_back({markers[static_cast<std::size_t>(best)], i});
    markers.erase(markers.begin() + best);
  }
  return out;
}

double receive_value(const Scene& s, Vec2 p, Vec2 from, const PositioningDef& def) {
  const double open = std::min(nearest_opponent_dist(s, p, def), def.open_cap);
  const double lane = std::clamp(lane_clearance(s, from, p, def), -def.lane_cap, def.lane_cap);
  const double crowd = std::max(0.0, def.spacing - nearest_teammate_dist(s, p, def));
  return def.open_weight * open + def.lane_weight * lane + def.forward_weight * p.x - def.spacing_weight * crowd;
}

double rate_home(const Scene& s, const DesirableState& home, const PositioningDef& def) {
  return def.travel_weight * state_distance(s.self.pos, home) - home.value;
}

double rate_mobility(const Scene& s, const DesirableState& state, Vec2 home, const PositioningDef& def) {
  return def.travel_weight * state_distance(s.self.pos, state) +
         def.mobility_shape_weight * state_distance(home, state) - state.value;
}

double rate_control(const Scene& s, const DesirableState& state, Vec2 home, const PositioningDef& def) {
  return def.travel_weight * state_distance(s.self.pos, state) +
         def.control_shape_weight * state_distance(home, state) - state.value;
}

PositionChoice choose_position(const Scene& s, const Formation& f, const InterceptTable& table,
                               const PositioningDef& def) {
  PositionChoice out;
  out.our_ball = table.our_ball();
  // Formation::positions has no answer for a NaN ball: use the centre spot then
  const bool ball_ok = std::isfinite(s.ball.pos.x) && std::isfinite(s.ball.pos.y);
  const std::array<Vec2, 11> homes = f.positions(ball_ok ? s.ball.pos : Vec2{});
  const int unum = std::clamp(s.self.unum, 1, 11);
  const Vec2 home = legal_point(s, homes[static_cast<std::size_t>(unum - 1)], def);
  const Vec2 from = pass_origin(s, table);

  PositionCandidate h;
  h.point = home;
  h.state = {Tactic::Home, home, out.our_ball ? receive_value(s, home, from, def) : 0.0};
  h.rating = rate_home(s, h.state, def);
  out.candidates.push_back(h);

  if (out.our_ball) {
    add_mobility_candidates(s, home, from, def, out.candidates);
  } else {
    for (const MarkAssignment& a : assign_markers(s, homes, chaser_unum(s, table), def))
      if (a.unum == s.self.unum) add_control_candidates(s, a.opponent, home, def, out.candidates);
  }
  // garbage in (a NaN estimate) must not break the sort: such candidates go, home stays (rated last)
  std::erase_if(out.candidates, [](const PositionCandidate& c) {
    return c.state.tactic != Tactic::Home && !(std::isfinite(c.point.x) && std::isfinite(c.point.y) && std::isfinite(c.rating));
  });
  for (auto& c : out.candidates)
    if (!std::isfinite(c.rating)) c.rating = std::numeric_limits<double>::max();
  std::sort(out.candidates.begin(), out.candidates.end(), better);
  out.chosen = out.candidates.front();
  return out;
}

Act go_to_position(const Scene& s, const PositionChoice& c, double calm_power) {
  const Vec2 p = c.chosen.point;
  const Tactic t = c.chosen.state.tactic;
  const std::string label = "position_" + std::string(tactic_name(t));
  GoToOptions opt;
  switch (t) {
    case Tactic::Mark:
      opt.dist_thr = 0.7;
      break;
    case Tactic::Block:
      opt.dist_thr = 1.0;
      break;
    default:
      // like the formation positioning: loose when far from the ball, at the stamina's pace
      opt.dist_thr = std::max(1.0, s.ball.pos.dist(p) * 0.08);
      opt.max_power = calm_power;
      break;
  }
  if (auto g = go_to_point(s, p, opt)) return g->named(label);
  if (auto turn = turn_to_point(s, s.ball.pos, 15.0)) return turn->named(label + "_face");
  return Act{}.named(label + "_wait");
}

DecisionTrace position_trace(const Scene& s, const PositionChoice& c, const PositioningDef& def) {
  const auto to_trace = [](const PositionCandidate& p) {
    TraceCandidate t;
    t.kind = std::string(tactic_name(p.state.tactic));
    t.target = p.point;
    t.state = p.state;
    t.rating = p.rating;
    return t;
  };
  DecisionTrace tr;
  tr.cycle = s.cycle;
  tr.unum = s.self.unum;
  tr.role = "position";
  tr.chosen = to_trace(c.chosen);
  const std::size_t n = std::min(c.candidates.size(), static_cast<std::size_t>(std::max(0, def.trace_top)));
  for (std::size_t i = 0; i < n; ++i) tr.top.push_back(to_trace(c.candidates[i]));
  for (const auto& p : c.candidates) tr.states.push_back(p.state);
  return tr;
}

}  // namespace gliders::agent
