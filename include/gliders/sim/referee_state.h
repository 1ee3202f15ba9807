#pragma once
// Everything the referees remember between cycles (offside candidates, set-piece taker,
// back-pass chain, stuck-ball timer, foul bookkeeping, ...). Owned by referee.cpp; World holds
// one. Kept in its own header so world.h does not depend on the referee's code.
//
// rcssserver keeps this state inside its ten referee objects (and a few function-local
// statics); here it is plain data so that a World can be copied, hashed and replayed.
// Players are referred to by their World index (0..21), -1 = none. Sides use rcssserver's
// integers (+1 left, -1 right, 0 neutral).
#include <array>
#include <vector>

#include "gliders/core/vec2.h"

namespace gliders::sim {

struct OffsideCandidate {
  int player = -1;  ///< World player index
  Vec2 pos;         ///< offside position (line x, player's y at the pass)
};

struct RefereeState {
  // --- Stadium-level referee bookkeeping ---
  int kick_off_side = 1;        ///< side whose opponents are kept away from the ball (+1 left)
  int last_playon_start = 0;    ///< time of the last change to play_on

  // --- auto mode waits (§1.7), driven by auto_mode_after_step() ---
  int kick_off_wait = 100;      ///< reset to sp.kick_off_wait by init_referee
  int connect_wait = 300;
  int game_over_wait = 100;

  // --- TimeRef ---
  int half_time_count = 0;      ///< half-time calls so far (rcssserver: a function static)

  // --- BallStuckRef ---
  Vec2 stuck_anchor;
  int stuck_counter = 0;

  // --- OffsideRef ---
  std::vector<OffsideCandidate> offside_candidates;
  int off_last_kick_time = -1;
  int off_last_kick_stoppage = -1;
  double off_last_kick_accel = 0.0;
  int off_last_kicker_side = 0;
  Vec2 offside_pos;
  int after_offside_time = 0;

  // --- IllegalDefenseRef ---
  int ild_last_kick_time = -1;
  int ild_last_kicker_side = 0;
  int ild_left_counter = 0;
  int ild_right_counter = 0;
  int after_illegal_defense_time = 0;

  // --- FreeKickRef ---
  bool fk_kick_taken = false;
  int fk_kick_taker = -1;
  int fk_kick_taker_dashes = 0;
  int fk_goal_kick_count = 0;
  int fk_timer = -1;
  int after_free_kick_fault_time = 0;

  // --- TouchRef ---
  int last_touched = -1;
  int last_touched_time = 0;
  double last_touched_accel = 0.0;
  bool indirect_mode = false;
  int last_indirect_kicker = -1;
  int after_goal_time = 0;
  Vec2 touch_prev_ball;

  // --- CatchRef ---
  bool team_l_touched = false;
  bool team_r_touched = false;
  int last_back_passer = -1;
  int before_last_back_passer = -1;
  int last_back_passer_time = 0;
  int after_back_pass_time = 0;
  int after_catch_fault_time = 0;

  // --- FoulRef ---
  int after_foul_time = 0;

  // --- KeepawayRef ---
  int ka_episode = 0;
  int ka_keepers = 0;
  int ka_takers = 0;
  int ka_time = 0;
  int ka_take_time = 0;
  int ka_start_steps = 0;       ///< steps spent waiting for keepaway_start (stands in for wall time)

  // --- PenaltyRef ---
  bool pen_first_time = true;   ///< rcssserver: a function static
  int pen_timer = -1;
  int pen_nr_taken = 0;
  int pen_side = 0;             ///< goal used for the shoot-out (+1 left goal, -1 right)
  int pen_cur_taker = 0;        ///< side taking the current kick
  int pen_last_taker = -1;
  bool pen_timeover = false;
  Vec2 pen_prev_ball;
  std::array<std::array<bool, 12>, 2> pen_taken{};  ///< [team][unum]: took a kick this round
  std::array<int, 2> pen_taken_count{};
};

}  // namespace gliders::sim
