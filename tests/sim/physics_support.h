#pragma once
// Helpers for the physics tests: a match with 22 connected players in play_on.
#include <cmath>

#include "gliders/core/params.h"
#include "gliders/core/player_type.h"
#include "gliders/sim/physics.h"
#include "gliders/sim/referee.h"
#include "gliders/sim/simulator.h"
#include "gliders/sim/world.h"

namespace gliders::sim::test {

/// A fresh world with default (noisy) parameters, all 22 players connected and parked far
/// apart on a grid, the ball at the centre, play_on. `noise_free` zeroes the noise parameters.
inline World make_world(bool noise_free = true, std::uint64_t seed = 7) {
  ServerParams sp;
  PlayerParams pp;
  pp.random_seed = 4242;
  if (noise_free) {
    sp.player_rand = sp.ball_rand = sp.kick_rand = 0.0;
    sp.tackle_rand_factor = 0.0;
    pp.kick_rand_delta_factor = 0.0;
  }
  World w;
  init_world(w, sp, pp, nullptr, seed);
  if (noise_free)
    for (auto& t : w.types) t.kick_rand = 0.0;
  referee::init(w);
  w.teams[0].name.assign(1, 'L');
  w.teams[1].name.assign(1, 'R');
  for (int i = 0; i < kNumPlayers; ++i) {
    connect_player(w, i, unum_of_index(i) == 1, 18.0);
    Player& p = w.player(i);
    // Grid, 8 m apart, inside the field and clear of the ball and the goals.
    p.pos = {-40.0 + 8.0 * (i % 11), i < 11 ? -20.0 : 20.0};
  }
  w.mode = PlayMode::PlayOn;
  w.time = 100;
  return w;
}

/// Puts player `i` at `pos` with body `body`, at rest.
inline void place(World& w, int i, Vec2 pos, double body = 0.0) {
  Player& p = w.player(i);
  p.pos = pos;
  p.vel = p.acc = {};
  p.body = p.pending_body = body;
}

inline void apply(World& w, int i, std::string_view text) {
  Outbox out;
  apply_player_datagram(w, i, text, out);
}

}  // namespace gliders::sim::test
