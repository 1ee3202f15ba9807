#pragma once
// Heterogeneous player types (spec section 6): generation from player::random_seed exactly as
// rcssserver 19.0.0 does it, the (player_type ...) message, and the derived quantities agents
// need (real maximum speed, kickable area, dash distances), computed as librcsc does.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/core/params.h"

// The items of (player_type (id N) ...), in the server's fixed (non-alphabetical) order:
//   X(name, version) -- version = first protocol that receives the item.
// clang-format off
#define GLIDERS_PLAYER_TYPE_FIELDS(X) \
  X(player_speed_max, 7) \
  X(stamina_inc_max, 7) \
  X(player_decay, 7) \
  X(inertia_moment, 7) \
  X(dash_power_rate, 7) \
  X(player_size, 7) \
  X(kickable_margin, 7) \
  X(kick_rand, 7) \
  X(extra_stamina, 7) \
  X(effort_max, 7) \
  X(effort_min, 7) \
  X(kick_power_rate, 14) \
  X(foul_detect_probability, 14) \
  X(catchable_area_l_stretch, 14) \
  X(unum_far_length, 18) \
  X(unum_too_far_length, 18) \
  X(team_far_length, 18) \
  X(team_too_far_length, 18) \
  X(player_max_observation_length, 18) \
  X(ball_vel_far_length, 18) \
  X(ball_vel_too_far_length, 18) \
  X(ball_max_observation_length, 18) \
  X(flag_chg_far_length, 18) \
  X(flag_chg_too_far_length, 18) \
  X(flag_max_observation_length, 18) \
  X(dist_noise_rate, 19) \
  X(focus_dist_noise_rate, 19) \
  X(land_dist_noise_rate, 19) \
  X(land_focus_dist_noise_rate, 19)
// clang-format on

namespace gliders {

/// One heterogeneous player type, as in (player_type (id N) ...). All values are doubles
/// kept at full precision (messages print 6 significant digits).
struct PlayerType {
  int id = 0;
#define GLIDERS_PT_FIELD(name, ver) double name = 0.0;
  GLIDERS_PLAYER_TYPE_FIELDS(GLIDERS_PT_FIELD)
#undef GLIDERS_PT_FIELD

  /// Type 0: the values of the server parameters (spec 6.1 table), observation defaults (6.2).
  static PlayerType default_type(const ServerParams& sp);

  // ---- derived quantities (librcsc's PlayerType conventions; full-power = max_dash_power) ----
  /// player_size + kickable_margin + ball_size.
  double kickable_area(const ServerParams& sp) const;
  /// catchable_area_l * catchable_area_l_stretch (the stretched catch length).
  double max_catchable_length(const ServerParams& sp) const;
  /// (2 - stretch) * catchable_area_l: inside it a catch succeeds with catch_probability.
  double reliable_catchable_length(const ServerParams& sp) const;
  /// Terminal speed when dashing forward at full power with effort_max:
  /// min(player_speed_max, max_dash_power*dash_power_rate*effort_max / (1 - player_decay)).
  double real_speed_max(const ServerParams& sp) const;
  /// Dash power (at `effort`) whose acceleration exactly replaces the decay loss at
  /// player_speed_max, capped at max_dash_power.
  double dash_power_to_keep_max_speed(const ServerParams& sp, double effort) const;
  /// Stamina-limited steady state: the terminal speed when dashing every cycle with power
  /// stamina_inc_max (so that recovery at recovery 1 balances consumption and stamina never
  /// drops), i.e. min(real_speed_max, stamina_inc_max*dash_power_rate*effort_max/(1-decay)).
  double sustainable_speed(const ServerParams& sp) const;
  /// Net stamina loss per cycle when running at player_speed_max with effort_max
  /// (power to keep max speed minus stamina_inc_max); > 0 means the stamina drains.
  double stamina_drain_at_max_speed(const ServerParams& sp) const;
  /// Full-power forward dash cycles from rest until the speed comes within 0.01 of
  /// real_speed_max (from the closed-form geometric series, as librcsc).
  int cycles_to_reach_max_speed(const ServerParams& sp) const;
  /// dash_distance_table(sp, n)[k] = distance covered after k+1 cycles of forward dashes at
  /// full power from rest and full stamina (no noise; the last dash of the speed ramp only
  /// tops up to player_speed_max; effort follows the stamina model of spec 5 without
  /// capacity). Stops early if stamina runs out.
  std::vector<double> dash_distance_table(const ServerParams& sp, int n = 50) const;
  /// Cycles of full-power dashing needed to cover `distance` from rest, using a 50-step
  /// table and real_speed_max beyond it (0 for distance <= 0.001).
  int cycles_to_cover_distance(const ServerParams& sp, double distance) const;

  bool operator==(const PlayerType&) const = default;
};

/// Generates all pp.player_types types (type 0 = default) with rcssserver's algorithm:
/// a std::mt19937 seeded with `seed` (normally pp.random_seed; it must be >= 0: the caller
/// replaces -1 by the simulator seed and writes it back into pp.random_seed), draws in the
/// server's order, trade-offs and acceptance test (spec 6.1).
std::vector<PlayerType> generate_player_types(const ServerParams& sp, const PlayerParams& pp,
                                              std::uint32_t seed);
/// Same with seed = pp.random_seed (which must be >= 0).
std::vector<PlayerType> generate_player_types(const ServerParams& sp, const PlayerParams& pp);

/// `(player_type (id N)(player_speed_max V)...)` for `protocol` (>= 8; v18 has 25 items after
/// the id, v19 and logs 29).
std::string player_type_message(const PlayerType& t, int protocol = kLogParamVersion);

/// Parses a (player_type ...) message. Unknown items are warnings; missing items keep the
/// values of type 0 built from `sp`.
Result<PlayerType> parse_player_type_message(std::string_view message, const ServerParams& sp,
                                             Warnings* warnings = nullptr);

}  // namespace gliders
