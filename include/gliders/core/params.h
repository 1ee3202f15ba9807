#pragma once
// Server and player parameters of rcssserver 19.0.0.
//
// One table per module (GLIDERS_SERVER_PARAMS, GLIDERS_PLAYER_PARAMS) lists every parameter:
//   X(name, type, default, version, meaning)
// type is I (int), D (double), B (bool, printed 0/1) or S (string, printed quoted); version is
// the first client protocol whose (server_param ...) contains the item (999: only logs and
// monitors). Everything else -- the structs, the name lookup, the readers of messages, conf
// files and command-line options, and the writers of the exact server messages -- is derived
// from these tables. Names and defaults are rcssserver's (params/default_conf in the fixtures).
// Values are raw as configured: half_time in seconds, *_step in milliseconds.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "gliders/core/error.h"

// clang-format off
#define GLIDERS_SERVER_PARAMS(X) \
  X(audio_cut_dist, D, 50.0, 7, "max distance for hearing players") \
  X(auto_mode, B, false, 9, "automatic kick-off/exit (spec 1.7)") \
  X(back_dash_rate, D, 0.7, 13, "dash rate at 180 deg (spec 4.3)") \
  X(back_passes, B, true, 8, "back-pass rule (spec 7.9)") \
  X(ball_accel_max, D, 2.7, 7, "ball acceleration clamp") \
  X(ball_decay, D, 0.94, 7, "ball velocity decay") \
  X(ball_rand, D, 0.05, 7, "ball movement noise") \
  X(ball_size, D, 0.085, 7, "ball radius") \
  X(ball_speed_max, D, 3.0, 7, "ball speed clamp") \
  X(ball_stuck_area, D, 3.0, 11, "drop-ball stuck radius (spec 7.11)") \
  X(ball_weight, D, 0.2, 7, "wind weight of the ball") \
  X(catch_ban_cycle, I, 5, 7, "cycles between catch attempts") \
  X(catch_probability, D, 1.0, 7, "catch success in the inner area") \
  X(catchable_area_l, D, 1.2, 7, "catch area length") \
  X(catchable_area_w, D, 1.0, 7, "catch area width") \
  X(ckick_margin, D, 1.0, 7, "corner kick inset") \
  X(clang_advice_win, I, 1, 7, "CLang advice messages allowed per window") \
  X(clang_define_win, I, 1, 7, "CLang define messages allowed per window") \
  X(clang_del_win, I, 1, 8, "CLang delete messages allowed per window") \
  X(clang_info_win, I, 1, 7, "CLang info messages allowed per window") \
  X(clang_mess_delay, I, 50, 7, "CLang delay in play_on") \
  X(clang_mess_per_cycle, I, 1, 7, "CLang messages delivered per cycle") \
  X(clang_meta_win, I, 1, 7, "CLang meta messages allowed per window") \
  X(clang_rule_win, I, 1, 8, "CLang rule messages allowed per window") \
  X(clang_win_size, I, 300, 7, "CLang window (cycles)") \
  X(coach, B, false, 7, "coach mode (no referees unless coach_w_referee)") \
  X(coach_msg_file, S, "", 999, "file sent to online coaches (never to clients)") \
  X(coach_port, I, 6001, 8, "UDP port of the offline coach (trainer)") \
  X(coach_w_referee, B, false, 7, "coach mode with the referees active") \
  X(connect_wait, I, 300, 9, "auto-mode wait for players (steps)") \
  X(control_radius, D, 2.0, 7, "unused") \
  X(dash_angle_step, D, 1.0, 13, "dash direction discretisation (deg)") \
  X(dash_power_rate, D, 0.006, 7, "default type dash power rate") \
  X(dist_noise_rate, D, 0.0125, 19, "Gaussian see, objects") \
  X(drop_ball_time, I, 100, 7, "set-piece timeout / stuck ball (cycles)") \
  X(effort_dec, D, 0.005, 7, "effort decrease per step below the threshold") \
  X(effort_dec_thr, D, 0.3, 7, "stamina fraction below which effort decreases") \
  X(effort_inc, D, 0.01, 7, "effort increase per step above the threshold") \
  X(effort_inc_thr, D, 0.6, 7, "stamina fraction above which effort recovers") \
  X(effort_init, D, 1.0, 7, "initial effort (default type effort_max)") \
  X(effort_min, D, 0.6, 7, "minimum effort (default type)") \
  X(extra_half_time, I, 100, 13, "seconds per extra half") \
  X(extra_stamina, D, 50.0, 12, "default type extra stamina") \
  X(fixed_teamname_l, S, "", 16, "name the left team is shown under (a team asking for this name is refused)") \
  X(fixed_teamname_r, S, "", 16, "name the right team is shown under (a team asking for this name is refused)") \
  X(focus_dist_noise_rate, D, 0.0125, 19, "Gaussian see, focus term") \
  X(forbid_kick_off_offside, B, true, 7, "keep players in own half at kick-off") \
  X(foul_cycles, I, 5, 14, "freeze after intentional foul") \
  X(foul_detect_probability, D, 0.5, 14, "default type foul detection") \
  X(foul_exponent, D, 10.0, 14, "tackle exponent for foul tackles") \
  X(free_kick_faults, B, true, 8, "double-touch rule") \
  X(freeform_send_period, I, 20, 8, "cycles a coach freeform window stays open") \
  X(freeform_wait_period, I, 600, 8, "cycles between coach freeform windows") \
  X(fullstate_l, B, false, 7, "send fullstate to left team") \
  X(fullstate_r, B, false, 7, "send fullstate to right team") \
  X(game_log_compression, I, 0, 8, "zlib level for the rcg (0 = plain)") \
  X(game_log_dated, B, true, 8, "date prefix in the rcg file name") \
  X(game_log_dir, S, "./", 8, "directory of the rcg file") \
  X(game_log_fixed, B, false, 8, "use a fixed rcg file name") \
  X(game_log_fixed_name, S, "rcssserver", 8, "fixed rcg file name") \
  X(game_log_version, I, 6, 8, "rcg format") \
  X(game_logging, B, true, 8, "write the game log (rcg)") \
  X(game_over_wait, I, 100, 9, "auto-mode wait after time_over") \
  X(goal_width, D, 14.02, 7, "goal width") \
  X(goalie_max_moves, I, 2, 7, "moves after a catch") \
  X(golden_goal, B, false, 14, "end extra time at first goal") \
  X(half_time, I, 300, 7, "seconds per half") \
  X(hear_decay, I, 1, 7, "hear capacity cost") \
  X(hear_inc, I, 1, 7, "hear capacity regain per step") \
  X(hear_max, I, 1, 7, "hear capacity max") \
  X(illegal_defense_dist_x, D, 16.5, 16, "depth of the illegal-defense zone") \
  X(illegal_defense_duration, I, 20, 16, "cycles before illegal defense is called") \
  X(illegal_defense_number, I, 0, 16, "defenders that make illegal defense (0: rule off)") \
  X(illegal_defense_width, D, 40.32, 16, "width of the illegal-defense zone") \
  X(inertia_moment, D, 5.0, 7, "default type inertia") \
  X(keepaway, B, false, 9, "keepaway mode") \
  X(keepaway_length, D, 20.0, 9, "keepaway field length") \
  X(keepaway_log_dated, B, true, 9, "date prefix in the keepaway log name") \
  X(keepaway_log_dir, S, "./", 9, "directory of the keepaway log") \
  X(keepaway_log_fixed, B, false, 9, "use a fixed keepaway log name") \
  X(keepaway_log_fixed_name, S, "rcssserver", 9, "fixed keepaway log name") \
  X(keepaway_logging, B, true, 9, "write the keepaway log") \
  X(keepaway_start, I, -1, 9, "keepaway start delay (-1: manual)") \
  X(keepaway_width, D, 20.0, 9, "keepaway field width") \
  X(kick_off_wait, I, 100, 9, "auto-mode wait before kick-off (steps)") \
  X(kick_power_rate, D, 0.027, 7, "default type kick power rate") \
  X(kick_rand, D, 0.1, 7, "default type kick noise") \
  X(kick_rand_factor_l, D, 1.0, 7, "kick noise factor, left team") \
  X(kick_rand_factor_r, D, 1.0, 7, "kick noise factor, right team") \
  X(kickable_margin, D, 0.7, 7, "default type kickable margin") \
  X(land_dist_noise_rate, D, 0.00125, 19, "Gaussian see, landmarks") \
  X(land_focus_dist_noise_rate, D, 0.00125, 19, "Gaussian see, landmarks, focus term") \
  X(landmark_file, S, "~/.rcssserver-landmark.xml", 8, "landmark definition file") \
  X(log_date_format, S, "%Y%m%d%H%M%S-", 8, "strftime format of the log date prefix") \
  X(log_times, B, false, 8, "log per-cycle timing") \
  X(max_back_tackle_power, D, 0.0, 12, "tackle power upper clamp backwards") \
  X(max_catch_angle, D, 90.0, 17, "catch direction upper clamp (deg)") \
  X(max_dash_angle, D, 180.0, 13, "dash direction upper clamp (deg)") \
  X(max_dash_power, D, 100.0, 13, "dash power upper clamp") \
  X(max_goal_kicks, I, 3, 8, "goal kicks before a drop ball") \
  X(max_monitors, I, -1, 999, "monitor limit (never sent to clients)") \
  X(max_tackle_power, D, 100.0, 12, "tackle power upper clamp") \
  X(maxmoment, D, 180.0, 7, "turn/kick dir upper clamp") \
  X(maxneckang, D, 90.0, 7, "neck angle upper limit") \
  X(maxneckmoment, D, 180.0, 7, "turn_neck moment upper clamp") \
  X(maxpower, D, 100.0, 7, "kick power upper clamp") \
  X(min_catch_angle, D, -90.0, 17, "catch direction lower clamp (deg)") \
  X(min_dash_angle, D, -180.0, 13, "dash direction lower clamp (deg)") \
  X(min_dash_power, D, 0.0, 13, "dash power lower clamp") \
  X(minmoment, D, -180.0, 7, "turn/kick dir lower clamp") \
  X(minneckang, D, -90.0, 7, "neck angle lower limit") \
  X(minneckmoment, D, -180.0, 7, "turn_neck moment lower clamp") \
  X(minpower, D, -100.0, 7, "kick power lower clamp") \
  X(nr_extra_halfs, I, 2, 9, "extra-time halves after a draw") \
  X(nr_normal_halfs, I, 2, 9, "normal halves per game") \
  X(offside_active_area_size, D, 2.5, 7, "failed-kick offside radius") \
  X(offside_kick_margin, D, 9.15, 7, "offside push-back distance") \
  X(olcoach_port, I, 6002, 8, "UDP port of the online coaches") \
  X(old_coach_hear, B, false, 7, "old-style hear messages for coaches") \
  X(pen_allow_mult_kicks, B, true, 9, "penalty taker may dribble") \
  X(pen_before_setup_wait, I, 10, 9, "penalty: cycles before setup") \
  X(pen_coach_moves_players, B, true, 9, "penalty: server positions the players") \
  X(pen_dist_x, D, 42.5, 9, "penalty spot distance from the goal line") \
  X(pen_max_extra_kicks, I, 5, 9, "penalty: extra kicks after a draw") \
  X(pen_max_goalie_dist_x, D, 14.0, 9, "penalty: goalie distance from goal line") \
  X(pen_nr_kicks, I, 5, 9, "penalty kicks per team") \
  X(pen_random_winner, B, false, 9, "penalty: random winner after all kicks") \
  X(pen_ready_wait, I, 10, 9, "penalty: cycles in penalty_ready") \
  X(pen_setup_wait, I, 70, 9, "penalty: cycles in penalty_setup") \
  X(pen_taken_wait, I, 150, 9, "penalty: cycles after the kick") \
  X(penalty_shoot_outs, B, true, 9, "penalty shoot-out after a drawn game") \
  X(player_accel_max, D, 1.0, 7, "player acceleration clamp") \
  X(player_decay, D, 0.4, 7, "default type decay") \
  X(player_rand, D, 0.1, 7, "player movement/turn noise") \
  X(player_size, D, 0.3, 7, "default type radius") \
  X(player_speed_max, D, 1.05, 7, "default type speed max") \
  X(player_speed_max_min, D, 0.75, 12, "lower bound for type speed") \
  X(player_weight, D, 60.0, 7, "wind weight of a player") \
  X(point_to_ban, I, 5, 8, "cycles between pointto commands") \
  X(point_to_duration, I, 20, 8, "cycles a pointto lasts") \
  X(port, I, 6000, 8, "UDP port of the players") \
  X(prand_factor_l, D, 1.0, 7, "player noise factor, left team") \
  X(prand_factor_r, D, 1.0, 7, "player noise factor, right team") \
  X(profile, B, false, 8, "print profiling output") \
  X(proper_goal_kicks, B, false, 8, "goal kicks must leave the penalty area") \
  X(quantize_step, D, 0.1, 7, "see distance quantisation (objects)") \
  X(quantize_step_l, D, 0.01, 7, "see distance quantisation (landmarks, lines)") \
  X(record_messages, B, false, 8, "messages into rcg") \
  X(recover_dec, D, 0.002, 7, "recovery decrease per step below the threshold") \
  X(recover_dec_thr, D, 0.3, 7, "recovery decrease threshold") \
  X(recover_init, D, 1.0, 9, "initial recovery") \
  X(recover_min, D, 0.5, 7, "minimum recovery") \
  X(recv_step, I, 10, 7, "receive period (ms)") \
  X(red_card_probability, D, 0.0, 15, "probability that a detected foul gives a red card") \
  X(say_coach_cnt_max, I, 128, 7, "coach say messages per game") \
  X(say_coach_msg_size, I, 128, 7, "max coach say length") \
  X(say_msg_size, I, 10, 7, "max say length") \
  X(send_comms, B, false, 8, "messages to monitors") \
  X(send_step, I, 150, 7, "see period for normal width (ms)") \
  X(send_vi_step, I, 100, 7, "coach visual period (ms)") \
  X(sense_body_step, I, 100, 7, "sense_body period (ms)") \
  X(side_dash_rate, D, 0.4, 13, "dash rate at 90 deg") \
  X(simulator_step, I, 100, 7, "cycle length (ms)") \
  X(slow_down_factor, I, 1, 7, "time scaling") \
  X(slowness_on_top_for_left_team, D, 1.0, 8, "dash slowdown on the top half, left team") \
  X(slowness_on_top_for_right_team, D, 1.0, 8, "dash slowdown on the top half, right team") \
  X(stamina_capacity, D, 130600.0, 13, "capacity per half (negative: off)") \
  X(stamina_inc_max, D, 45.0, 7, "default type stamina recovery") \
  X(stamina_max, D, 8000.0, 7, "max stamina") \
  X(start_goal_l, I, 0, 7, "initial score of the left team") \
  X(start_goal_r, I, 0, 7, "initial score of the right team") \
  X(stopped_ball_vel, D, 0.01, 8, "speed under which the ball counts as stopped") \
  X(synch_micro_sleep, I, 1, 8, "synch-mode polling sleep (us)") \
  X(synch_mode, B, false, 8, "synchronous timer") \
  X(synch_offset, I, 60, 8, "think phase offset (ms)") \
  X(synch_see_offset, I, 0, 12, "synch see offset (ms)") \
  X(tackle_back_dist, D, 0.0, 8, "tackle reach behind") \
  X(tackle_cycles, I, 10, 8, "tackle freeze") \
  X(tackle_dist, D, 2.0, 8, "tackle reach ahead") \
  X(tackle_exponent, D, 6.0, 8, "tackle probability exponent") \
  X(tackle_power_rate, D, 0.027, 8, "tackle power to ball acceleration") \
  X(tackle_rand_factor, D, 2.0, 14, "tackle noise factor") \
  X(tackle_width, D, 1.25, 8, "tackle half width") \
  X(team_actuator_noise, B, false, 7, "use the per-team noise factors") \
  X(team_l_start, S, "", 9, "command that starts the left team") \
  X(team_r_start, S, "", 9, "command that starts the right team") \
  X(text_log_compression, I, 0, 8, "zlib level for the rcl (0 = plain)") \
  X(text_log_dated, B, true, 8, "date prefix in the rcl file name") \
  X(text_log_dir, S, "./", 8, "directory of the rcl file") \
  X(text_log_fixed, B, false, 8, "use a fixed rcl file name") \
  X(text_log_fixed_name, S, "rcssserver", 8, "fixed rcl file name") \
  X(text_logging, B, true, 8, "write the text log (rcl)") \
  X(use_offside, B, true, 7, "offside rule") \
  X(verbose, B, false, 8, "verbose server output") \
  X(visible_angle, D, 90.0, 7, "base view angle (deg)") \
  X(visible_distance, D, 3.0, 7, "close-object radius") \
  X(wind_ang, D, 0.0, 7, "wind direction noise") \
  X(wind_dir, D, 0.0, 7, "wind direction (deg)") \
  X(wind_force, D, 0.0, 7, "wind force") \
  X(wind_none, B, false, 7, "no wind at all") \
  X(wind_rand, D, 0.0, 7, "wind noise") \
  X(wind_random, B, false, 7, "random wind force and direction")

#define GLIDERS_PLAYER_PARAMS(X) \
  X(allow_mult_default_type, B, false, 12, "several players may use type 0") \
  X(catchable_area_l_stretch_max, D, 1.3, 14, "max catch area length stretch") \
  X(catchable_area_l_stretch_min, D, 1.0, 14, "min catch area length stretch") \
  X(dash_power_rate_delta_max, D, 0.0, 7, "dash_power_rate delta upper bound (old model)") \
  X(dash_power_rate_delta_min, D, 0.0, 7, "dash_power_rate delta lower bound (old model)") \
  X(effort_max_delta_factor, D, -0.004, 7, "effort_max change per extra_stamina delta") \
  X(effort_min_delta_factor, D, -0.004, 7, "effort_min change per extra_stamina delta") \
  X(extra_stamina_delta_max, D, 50.0, 7, "extra_stamina delta upper bound") \
  X(extra_stamina_delta_min, D, 0.0, 7, "extra_stamina delta lower bound") \
  X(foul_detect_probability_delta_factor, D, 0.0, 14, "foul detection change per kick_power_rate delta") \
  X(inertia_moment_delta_factor, D, 25.0, 7, "inertia_moment change per decay delta") \
  X(kick_power_rate_delta_max, D, 0.0, 14, "kick_power_rate delta upper bound") \
  X(kick_power_rate_delta_min, D, 0.0, 14, "kick_power_rate delta lower bound") \
  X(kick_rand_delta_factor, D, 1.0, 7, "kick_rand change per kickable_margin delta") \
  X(kickable_margin_delta_max, D, 0.1, 7, "kickable_margin delta upper bound") \
  X(kickable_margin_delta_min, D, -0.1, 7, "kickable_margin delta lower bound") \
  X(new_dash_power_rate_delta_max, D, 0.0008, 8, "dash_power_rate delta upper bound") \
  X(new_dash_power_rate_delta_min, D, -0.0012, 8, "dash_power_rate delta lower bound") \
  X(new_stamina_inc_max_delta_factor, D, -6000.0, 8, "stamina_inc_max change per dash_power_rate delta") \
  X(player_decay_delta_max, D, 0.1, 7, "player_decay delta upper bound") \
  X(player_decay_delta_min, D, -0.1, 7, "player_decay delta lower bound") \
  X(player_size_delta_factor, D, -100.0, 7, "player_size change per old dash_power_rate delta") \
  X(player_speed_max_delta_max, D, 0.0, 7, "player_speed_max delta upper bound") \
  X(player_speed_max_delta_min, D, 0.0, 7, "player_speed_max delta lower bound") \
  X(player_types, I, 18, 7, "number of player types") \
  X(pt_max, I, 1, 7, "max players of one type per team") \
  X(random_seed, I, -1, 8, "seed of the type generator (-1: simulator seed)") \
  X(stamina_inc_max_delta_factor, D, 0.0, 7, "stamina_inc_max change per speed_max delta") \
  X(subs_max, I, 3, 7, "substitutions per team and game")
// clang-format on

namespace gliders {

namespace param_detail {
using I = int;
using D = double;
using B = bool;
using S = std::string;
}  // namespace param_detail

enum class ParamType : std::uint8_t { Int, Double, Bool, String };

/// A value of one parameter, of the parameter's own type.
using ParamValue = std::variant<int, double, bool, std::string>;

/// Protocol "version" that receives every server parameter (logs and monitors).
inline constexpr int kLogParamVersion = 999;

/// One row of a parameter table.
struct ParamInfo {
  std::string_view name;
  ParamType type;
  std::string_view default_text;  ///< the default as the server prints it in messages
  int version;                    ///< first protocol receiving it; 999 = logs/monitors only
  std::string_view meaning;
};

/// Warnings from a reader (unknown names, ignored lines); the caller decides where they go.
using Warnings = std::vector<std::string>;

#define GLIDERS_PARAM_FIELD(name, type, def, ver, doc) ::gliders::param_detail::type name = def;

/// Every `server::` parameter (the `(server_param ...)` message).
struct ServerParams {
  GLIDERS_SERVER_PARAMS(GLIDERS_PARAM_FIELD)

  /// rcssserver 19.0.0 defaults (default_conf/server.conf).
  static ServerParams defaults() { return ServerParams{}; }
  /// The table, in message order (byte-wise alphabetical).
  static std::span<const ParamInfo> table();
  static const ParamInfo* find(std::string_view name);

  /// The value of `name`, or nullopt for an unknown name.
  std::optional<ParamValue> get(std::string_view name) const;
  /// The value as the server prints it ("0.94", "1", "\"./\""); nullopt for an unknown name.
  std::optional<std::string> get_text(std::string_view name) const;
  /// Sets `name` from a value of the right type (an int is accepted for a double).
  Result<void> set(std::string_view name, const ParamValue& value);
  /// Sets `name` from text: numbers as in messages, bools as 0/1/true/false/on/off, strings
  /// with or without double or single quotes.
  Result<void> set_text(std::string_view name, std::string_view text);

  /// half_time / extra_half_time in cycles: round(seconds * 1000 / simulator_step), with the
  /// raw (configured) simulator_step; slow_down_factor does not change the cycle count.
  int half_time_cycles() const { return seconds_to_cycles(half_time); }
  int extra_half_time_cycles() const { return seconds_to_cycles(extra_half_time); }
  int seconds_to_cycles(int seconds) const {
    return simulator_step > 0 ? static_cast<int>(seconds * 1000.0 / simulator_step + 0.5) : 0;
  }

  bool operator==(const ServerParams&) const = default;
};

/// Every `player::` parameter (the `(player_param ...)` message).
struct PlayerParams {
  GLIDERS_PLAYER_PARAMS(GLIDERS_PARAM_FIELD)

  static PlayerParams defaults() { return PlayerParams{}; }
  static std::span<const ParamInfo> table();
  static const ParamInfo* find(std::string_view name);

  std::optional<ParamValue> get(std::string_view name) const;
  std::optional<std::string> get_text(std::string_view name) const;
  Result<void> set(std::string_view name, const ParamValue& value);
  Result<void> set_text(std::string_view name, std::string_view text);

  /// The seed of the hetero type generator: random_seed if >= 0, else the simulator seed (the
  /// server then writes that value back into random_seed, so player_param shows it).
  std::uint32_t hetero_seed(std::uint32_t simulator_seed) const {
    return random_seed >= 0 ? static_cast<std::uint32_t>(random_seed) : simulator_seed;
  }

  bool operator==(const PlayerParams&) const = default;
};

#undef GLIDERS_PARAM_FIELD

// ---- Writing: the exact text the server sends (no trailing NUL) ----------------------------

/// `(server_param (NAME VALUE)...)` for a client speaking `protocol` (>= 8): the items with
/// version <= protocol (v18: 196 items, v19: 200). kLogParamVersion gives all 202 (rcg logs).
std::string server_param_message(const ServerParams& sp, int protocol = kLogParamVersion);
/// `(player_param (NAME VALUE)...)`, 29 items.
std::string player_param_message(const PlayerParams& pp, int protocol = kLogParamVersion);

// ---- Reading ---------------------------------------------------------------------------------

/// Applies every `(NAME VALUE)` item of a `(server_param ...)` message to `sp`. Unknown names
/// are returned as warnings; a value of the wrong type is an Error naming parameter and value.
Result<Warnings> apply_server_param_message(std::string_view message, ServerParams& sp);
Result<Warnings> apply_player_param_message(std::string_view message, PlayerParams& pp);

/// Parses a complete message starting from the defaults.
Result<ServerParams> parse_server_param_message(std::string_view message, Warnings* warnings = nullptr);
Result<PlayerParams> parse_player_param_message(std::string_view message, Warnings* warnings = nullptr);

/// Applies one option "server::NAME=VALUE" or "player::NAME=VALUE" (leading "-" or "--"
/// allowed; "NAME VALUE" with a space is accepted too). Unknown names and other namespaces
/// give a warning.
Result<Warnings> apply_option(std::string_view option, ServerParams& sp, PlayerParams& pp);
/// Applies several options in order; stops at the first Error.
Result<Warnings> apply_options(std::span<const std::string> options, ServerParams& sp, PlayerParams& pp);

/// Applies the text of an rcssserver configuration file (server.conf / player.conf format:
/// `server::NAME = VALUE` lines, `#` line comments and `/* ... */` comments, strings in single
/// quotes). `where` names the file in errors and warnings. `include` lines are not followed
/// (core does no I/O): they are returned as warnings.
Result<Warnings> apply_conf(std::string_view text, std::string_view where, ServerParams& sp, PlayerParams& pp);

/// The text of a conf file in rcssserver's format that sets every parameter of `sp` (or `pp`).
std::string server_conf_text(const ServerParams& sp);
std::string player_conf_text(const PlayerParams& pp);

/// The type name used in tables ("int", "double", "bool", "string").
std::string_view param_type_name(ParamType t);

}  // namespace gliders
