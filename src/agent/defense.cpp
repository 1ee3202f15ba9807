// Blocking a dribbler (see defense.h).
#include "gliders/agent/defense.h"

#include <algorithm>
#include <cmath>

namespace gliders::agent {

namespace {
const Vec2 kOurGoal{-kPitchHalfLength, 0.0};
}  // namespace

Vec2 dribbler_position(Vec2 start_point, Vec2 dir, int start, int t, const BlockDef& def) {
  const int run = std::max(0, t - start);
  Vec2 p = start_point + dir * (def.dribble_speed * run);
  p.x = std::max(p.x, -kPitchHalfLength + 1.0);
  p.y = std::clamp(p.y, -kPitchHalfWidth + 1.0, kPitchHalfWidth - 1.0);
  return p;
}

Vec2 dribble_direction(const Scene& s, Vec2 start, const BlockDef& def) {
  const Vec2 to_goal = (kOurGoal - start).with_length(1.0);
  const Vec2 v = s.ball.vel;
  const double speed = v.r();
  if (s.ball.vel_count > 2 || speed < def.heading_min_speed) return to_goal;
  const Vec2 heading = v * (1.0 / speed);
  if (heading.dot(to_goal) < -0.2) return to_goal;  // going back: he will turn round
  const Vec2 d = heading * def.heading_weight + to_goal * (1.0 - def.heading_weight);
  return d.r() > 1e-6 ? d.with_length(1.0) : to_goal;
}

std::optional<BlockPlan> block_plan(const Scene& s, const InterceptTable& table, const BlockDef& def) {
  const int opp = table.opponent.steps;
  if (opp > def.max_dribbler_steps || opp >= std::min(table.self.steps, table.teammate.steps)) return std::nullopt;
  const Vec2 start = table.opponent.point;

  struct Runner {
    int unum;
    const PlayerType* type;
    Vec2 pos, vel;
    double body;
    bool body_known;
    int stale;  // a teammate seen a while ago may be elsewhere now
  };
  std::vector<Runner> runners;
  runners.push_back({s.self.unum, &s.self_type, s.self.pos, s.self.vel, s.self.body, true, 0});
  for (const auto& m : s.teammates)
    if (!m.goalie && m.unum > 0 && m.pos_count <= 10)
      runners.push_back({m.unum, &s.type_of(m), m.pos, m.vel, m.body, m.body_count < 2, std::min(m.pos_count, 3)});

  const Vec2 dir = dribble_direction(s, start, def);
  for (int t = opp; t <= opp + def.horizon; ++t) {
    const Vec2 q = dribbler_position(start, dir, opp, t, def);
    // stand goal side of his way, so that he runs into us rather than past us
    const Vec2 p = q + (kOurGoal - q).with_length(std::min(def.goal_side, q.dist(kOurGoal)));
    int best = -1;
    int best_steps = 1 << 20;
    for (std::size_t i = 0; i < runners.size(); ++i) {
      const Runner& r = runners[i];
      const int n = player_reach_steps(*r.type, s.sp, r.pos, r.vel, r.body, p, def.control, r.body_known, t + 1) + r.stale;
      // ties go to the lower unum: every player of ours computes the same blocker
      if (n <= t && (n < best_steps || (n == best_steps && r.unum < runners[static_cast<std::size_t>(best)].unum))) {
        best = static_cast<int>(i);
        best_steps = n;
      }
    }
    if (best >= 0) return BlockPlan{p, t, runners[static_cast<std::size_t>(best)].unum};
    if (q.dist(kOurGoal) < 1.0 || q.x <= -kPitchHalfLength + 1.0) break;
  }
  return std::nullopt;
}

}  // namespace gliders::agent
