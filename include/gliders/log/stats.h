#pragma once
// Match statistics from a game log: goals, shots, possession, passes, dribbles, duels, set
// pieces and stamina, per side, computed from the show records and play-mode changes of a
// `log::Game` (any rcg version the reader understands). docs/stats.md defines every figure by
// the state bits, command counters and play modes it comes from.
//
// Pure: no I/O, no global state; the same Game always gives the same figures.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "gliders/log/rcg.h"

namespace gliders::log {

/// Slices of match time for the stamina and possession curves: 10 per half.
inline constexpr int kSlicesPerHalf = 10;
inline constexpr int kSlices = 2 * kSlicesPerHalf;

/// Thirds of the pitch in a side's own attacking frame.
enum Third : int { kDefensiveThird = 0, kMiddleThird = 1, kAttackingThird = 2 };

/// A set piece kind and its count.
struct SetPieceCount {
  int taken = 0;  ///< set pieces awarded to the side (play mode changes into the mode)
  int kept = 0;   ///< ... after which the side kept the ball (docs/stats.md)
};

struct SideStats {
  // Goals and shots.
  int goals = 0;
  int own_goals = 0;        ///< goals this side scored into its own goal (credited to the other)
  int shots = 0;            ///< kicks whose ball would cross the opponent goal line inside the posts
  int shots_on_target = 0;  ///< shots that became goals or were touched by the opponent goalie first
  int shots_saved = 0;      ///< shots whose next touch was the opponent goalie's (catch, punch or kick)
  int shots_blocked = 0;    ///< shots whose next touch was an opponent field player's
  // Touches.
  int kicks = 0;            ///< successful kicks (kick counter steps)
  int catches = 0;          ///< successful goalie catches
  // Possession (play_on cycles with a known last touch).
  int possession_cycles = 0;
  std::array<int, 3> possession_cycles_by_third{};  ///< ball in that third (own frame) and ours
  std::array<int, 3> ball_cycles_by_third{};        ///< play_on cycles with the ball in that third (own frame)
  std::array<int, kSlices> possession_cycles_by_slice{};
  // Passing.
  int passes = 0;            ///< kicks that ended with another player's touch or a stoppage
  int passes_completed = 0;  ///< ... received by a teammate
  int passes_intercepted = 0;  ///< ... whose next touch was an opponent's
  int interceptions = 0;     ///< opponent passes this side's players touched first
  int through_passes = 0;    ///< completed passes received beyond the opponents' offside line
  double pass_length_sum = 0;  ///< metres, over completed passes
  // Dribbles.
  int dribbles = 0;
  double dribble_distance = 0;  ///< metres gained toward the opponent goal, over all dribbles
  // Duels.
  int tackles = 0;           ///< tackle commands (tackle counter steps), each counted once
  int tackles_won = 0;       ///< ... that reached the ball (TACKLE bit without TACKLE_FAULT)
  int tackles_lost = 0;      ///< ... that failed (TACKLE_FAULT)
  int tackle_bit_cycles = 0;  ///< player-cycles with the TACKLE bit set (not events: for comparison)
  int fouls = 0;             ///< foul_charge_X / foul_push_X called against this side
  int yellow_cards = 0, red_cards = 0;
  int offsides = 0;          ///< offside_X against this side
  SetPieceCount kick_ins, corners, free_kicks, goal_kicks;
  // Stamina.
  std::array<double, kSlices> stamina_mean{};  ///< mean over the slice's cycles and the side's players
  std::array<double, kSlices> stamina_min{};   ///< minimum over the same
  double stamina_end_mean = 0;                 ///< mean stamina of the side's players at the last show
  double stamina_overall_mean = 0;             ///< mean over all cycles of the two halves
  double stamina_overall_min = 0;              ///< minimum over all cycles of the two halves
  int below_recovery_cycles = 0;  ///< player-cycles with stamina < recover_dec_thr × stamina_max
  std::array<double, 11> distance{};  ///< metres run by unum 1..11
  double distance_total() const;
  double pass_completion() const { return passes ? static_cast<double>(passes_completed) / passes : 0; }
  double possession_share = 0;  ///< possession_cycles / both sides' possession_cycles
};

struct GoalEvent {
  int cycle = 0;
  char side = 'l';      ///< the side the goal counts for
  char scorer_side = 0;  ///< side of the last player to touch the ball (0: nobody touched it)
  int scorer_unum = 0;
  bool own_goal() const { return scorer_side != 0 && scorer_side != side; }
};

enum class ShotOutcome { Goal, Saved, Blocked, Missed };
const char* to_string(ShotOutcome o);

struct ShotEvent {
  int cycle = 0;
  char side = 'l';
  int unum = 0;
  double x = 0, y = 0;  ///< where the ball was kicked from
  ShotOutcome outcome = ShotOutcome::Missed;
};

struct PassEvent {
  int cycle = 0;       ///< cycle of the kick
  int end_cycle = 0;   ///< cycle of the next touch or stoppage
  char side = 'l';
  int from = 0, to = 0;  ///< unums; to = 0 when not received by a teammate
  bool completed = false, intercepted = false, through = false;
  double length = 0;   ///< metres from the kick to the reception (completed passes)
};

struct TackleEvent {
  int cycle = 0;
  char side = 'l';
  int unum = 0;
  bool won = false;
};

/// Samples over the match for the log player's "at the current cycle" panel: cumulative
/// possession cycles and the sides' mean stamina, every `step` cycles and at the last show.
struct Timeline {
  int step = 10;
  std::vector<int> cycles;
  std::vector<int> possession_l, possession_r;  ///< cumulative possession cycles
  std::vector<double> stamina_l, stamina_r;     ///< mean stamina at that cycle
};

struct MatchStats {
  std::string team_l, team_r;
  int score_l = 0, score_r = 0;
  int cycles = 0;          ///< last show's cycle
  int play_on_cycles = 0;
  int half_cycles = 3000;  ///< from server_param half_time (or half the last cycle)
  bool counters = true;    ///< the log had command counters (v3+); else kicks come from state bits
  std::array<SideStats, 2> sides;  ///< [0] left, [1] right
  std::vector<GoalEvent> goals;
  std::vector<ShotEvent> shots;
  std::vector<PassEvent> passes;
  std::vector<TackleEvent> tackles;
  Timeline timeline;

  const SideStats& side(char s) const { return sides[s == 'r' ? 1 : 0]; }
};

/// The figures of a game.
MatchStats compute_stats(const Game& game);

/// The scalar figures of one side, by name, in a fixed order (the rows of `gliders stats`, the
/// columns of its CSV and the per-game figures of a tournament). Shares are in [0, 1].
std::vector<std::pair<std::string, double>> side_figures(const MatchStats& stats, char side);

/// The whole of `stats` as JSON text (figures, curves, goals and the event lists).
std::string stats_json(const MatchStats& stats, const std::string& source = "");

/// A text table: one row per figure, one column per side.
std::string stats_table(const MatchStats& stats, const std::string& source = "");

/// CSV: the header line (when `header`) and one line per side: file, side, team, figures.
std::string stats_csv(const MatchStats& stats, const std::string& source, bool header);

}  // namespace gliders::log
