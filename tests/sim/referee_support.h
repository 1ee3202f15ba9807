#pragma once
// Shared set-up for the referee tests: a noise-free World with 22 connected players parked in
// their own halves far from the ball, both team names set, referee state initialised.
#include <algorithm>
#include <string>
#include <vector>

#include "gliders/sim/referee.h"
#include "gliders/sim/simulator.h"
#include "gliders/sim/world.h"

namespace gliders::sim::test {

inline ServerParams quiet_params() {
  ServerParams sp = ServerParams::defaults();
  sp.player_rand = 0;
  sp.ball_rand = 0;
  sp.kick_rand = 0;
  sp.wind_none = true;
  sp.wind_force = 0;
  sp.wind_rand = 0;
  return sp;
}

/// Players in two rows deep in their own halves (left at x = -45..-25, right mirrored),
/// far away from the centre, bodies towards the opponents.
inline World make_world(const ServerParams& sp = quiet_params(), std::uint64_t seed = 7) {
  World w;
  init_world(w, sp, PlayerParams::defaults(), nullptr, seed);
  for (int i = 0; i < kNumPlayers; ++i) {
    connect_player(w, i, unum_of_index(i) == 1, 18.0);
    const double side = side_of_index(i);
    const int u = unum_of_index(i);
    w.player(i).pos = {-side * (25.0 + 2.0 * (u % 5)), -30.0 + 5.5 * u};
  }
  w.teams[0].name = "LEFT";
  w.teams[1].name = "RIGHT";
  referee::init(w);
  return w;
}

/// Moves every player far from `p` (to the opposite corner region) so that nobody touches
/// the ball in a physics test, keeping each in its own half.
inline void clear_area(World& w, Vec2 p, double radius = 12.0) {
  for (int i = 0; i < kNumPlayers; ++i) {
    Player& pl = w.player(i);
    if (pl.pos.dist(p) < radius) pl.pos.y = p.y > 0 ? p.y - radius - 1.0 : p.y + radius + 1.0;
  }
}

inline std::vector<std::string> texts(const Outbox& out) {
  std::vector<std::string> v;
  for (const auto& m : out.referee) v.push_back(m.text);
  return v;
}

inline bool said(const Outbox& out, const std::string& text) {
  const auto v = texts(out);
  return std::find(v.begin(), v.end(), text) != v.end();
}

inline int L(int unum) { return player_index(kLeft, unum); }
inline int R(int unum) { return player_index(kRight, unum); }

}  // namespace gliders::sim::test
