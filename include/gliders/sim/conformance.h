#pragma once
// Physics conformance against a recorded rcssserver game (rcg + rcl): for every pair of
// consecutive show records, start from the logged state, apply the logged commands, step our
// simulator once and compare with the next logged state.
//
// What the log does not show is inferred:
//  * hidden per-player state (command/tackle/foul/kick timers, catch ban, goalie moves, arm,
//    stored referee state, the goalie holding the ball) is carried over from our own previous
//    step; the ball holder is re-derived from the log when ours disagrees;
//  * random outcomes that noise-free options do not remove (tackle success, catches in the
//    stretched area, foul detection) are matched to the log by re-drawing our random streams
//    (up to `retries` times; only in steps with a tackle or catch) until the logged TACKLE_FAULT / CATCH_FAULT bits and play mode agree;
//  * datagrams are applied in the rcl's line order (the order the server received them);
//    online-coach substitutions `(change_player_type U T)` are applied at their place in that
//    order when the next record shows the new type (the coach's checks are not re-done).
// Logged numbers have 4 decimals; the tolerances absorb that rounding, and objects that the
// log shows in contact but overlapping by less than the rounding (1.5e-4 m) are moved apart
// before the step (the server had them exactly touching).
// Library gliders_conformance (src/sim/conformance/), used by `gliders conformance`.
#include <string>
#include <vector>

#include "gliders/core/error.h"

namespace gliders::log {
struct Game;
struct Rcl;
}  // namespace gliders::log

namespace gliders::sim::conformance {

struct Options {
  double pos_tol = 1e-3;  ///< metres, per component, position and velocity
  double ang_tol = 0.1;   ///< degrees, body and neck
  int worst = 15;         ///< worst cases listed
  int retries = 1000;       ///< re-draws to match random outcomes
};

struct GroupStats {
  std::string name;
  long transitions = 0;
  long within = 0;
  double max_pos_err = 0.0, max_vel_err = 0.0, max_ang_err = 0.0;
  double fraction() const { return transitions ? static_cast<double>(within) / static_cast<double>(transitions) : 1.0; }
};

struct Case {
  int cycle = 0, stoppage = 0;
  std::string object;  ///< "ball" or "l7"
  std::string group;
  double pos_err = 0.0, vel_err = 0.0, ang_err = 0.0;
  std::string detail;  ///< logged vs simulated values and the commands
  double score() const;
};

struct Report {
  long frames = 0;             ///< show records read
  long steps = 0;              ///< transitions simulated (consecutive records)
  long skipped = 0;            ///< record pairs that are not one step apart
  long retried = 0;            ///< steps where random outcomes had to be re-drawn
  long unmatched_random = 0;   ///< steps whose random outcomes could not be matched
  GroupStats ball, players;    ///< totals
  std::vector<GroupStats> ball_groups, player_groups;
  GroupStats stamina;          ///< players' stamina within 0.01, effort/recovery within 1e-6 (info)
  std::vector<Case> worst;

  long transitions() const { return ball.transitions + players.transitions; }
  long within_tolerance() const { return ball.within + players.within; }
  double fraction() const {
    return transitions() ? static_cast<double>(within_tolerance()) / static_cast<double>(transitions()) : 1.0;
  }
  std::string text() const;
  std::string json() const;
};

Result<Report> run(const log::Game& game, const log::Rcl& rcl, const Options& opt = {});
Result<Report> run_files(const std::string& rcg_path, const std::string& rcl_path, const Options& opt = {});

}  // namespace gliders::sim::conformance
