#pragma once
// Game-level figures of one recorded game, for comparing two servers on the same pairing
// (`gliders fidelity`, scripts/fidelity): goals, how often each restart was called, kicks and
// tackles, how fast and where the ball went, and the players' stamina. Everything is read from
// the rcg alone, so that logs of the real rcssserver and of ours are measured alike.
#include <string>
#include <utility>
#include <vector>

#include "gliders/log/rcg.h"

namespace gliders::log {

/// One game's figures, in a fixed order (the same names for every game).
struct GameFigures {
  std::vector<std::pair<std::string, double>> values;
  double get(const std::string& name) const;  ///< NaN when absent
};

/// The figures of `g`:
///   goals; play-mode calls: kick_in, corner_kick, goal_kick, free_kick (incl. after a catch),
///   indirect_free_kick, foul (charge + push), offside, back_pass, free_kick_fault, catch_fault,
///   drop_ball (each the number of play-mode records of that kind, both sides);
///   kicks, tackles (the players' command counters at the last show, all 22);
///   ball_speed (mean |v| over the play_on shows), ball_left_third, ball_middle_third,
///   ball_right_third (shares of the play_on shows, |x| split at 52.5/3), play_on_share (of all
///   shows); stamina_end (mean over the connected players at the last show), stamina_mean (over
///   every show and player).
GameFigures game_figures(const Game& g);

}  // namespace gliders::log
