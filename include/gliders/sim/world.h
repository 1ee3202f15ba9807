#pragma once
// The whole state of one simulated match (rcssserver 19 semantics). The simulation core is a
// pure function of this struct and the commands it receives: no I/O, no clocks, every random
// draw from one of the Rng streams held here. Physics engineer owns this file; others append
// their fields in the marked blocks at the end of Player / World (and say so in a comment).
//
// Conventions: global, unmirrored field frame (x right, y down), metres, angles in DEGREES
// (body in [-180, 180], neck relative to the body). Player index 0..10 = left unum 1..11,
// 11..21 = right unum 1..11.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/params.h"
#include "gliders/core/player_state.h"
#include "gliders/core/player_type.h"
#include "gliders/core/rng.h"
#include "gliders/core/vec2.h"
#include "gliders/sim/referee_state.h"
#include "gliders/sim/sensor_state.h"

namespace gliders::sim {

inline constexpr int kTeamSize = 11;
inline constexpr int kNumPlayers = 22;
inline constexpr int kMaxPlayerTypes = 18;

/// Team sides as rcssserver's integers (used in formulas as `side * x`).
enum Side : int { kLeft = 1, kNeutral = 0, kRight = -1 };

inline constexpr int player_index(Side side, int unum) { return (side == kRight ? kTeamSize : 0) + unum - 1; }
inline constexpr Side side_of_index(int index) { return index < kTeamSize ? kLeft : kRight; }
inline constexpr int unum_of_index(int index) { return index % kTeamSize + 1; }
inline constexpr int team_of_side(Side side) { return side == kRight ? 1 : 0; }  ///< 0 left, 1 right

/// Play modes with rcssserver's ids (spec §7.1).
enum class PlayMode : int {
  Null = 0, BeforeKickOff = 1, TimeOver = 2, PlayOn = 3, KickOff_l = 4, KickOff_r = 5,
  KickIn_l = 6, KickIn_r = 7, FreeKick_l = 8, FreeKick_r = 9, CornerKick_l = 10,
  CornerKick_r = 11, GoalKick_l = 12, GoalKick_r = 13, AfterGoal_l = 14, AfterGoal_r = 15,
  DropBall = 16, OffSide_l = 17, OffSide_r = 18, PK_l = 19, PK_r = 20, FirstHalfOver = 21,
  Pause = 22, Human = 23, FoulCharge_l = 24, FoulCharge_r = 25, FoulPush_l = 26,
  FoulPush_r = 27, FoulMultipleAttacker_l = 28, FoulMultipleAttacker_r = 29,
  FoulBallOut_l = 30, FoulBallOut_r = 31, BackPass_l = 32, BackPass_r = 33,
  FreeKickFault_l = 34, FreeKickFault_r = 35, CatchFault_l = 36, CatchFault_r = 37,
  IndFreeKick_l = 38, IndFreeKick_r = 39, PenaltySetup_l = 40, PenaltySetup_r = 41,
  PenaltyReady_l = 42, PenaltyReady_r = 43, PenaltyTaken_l = 44, PenaltyTaken_r = 45,
  PenaltyMiss_l = 46, PenaltyMiss_r = 47, PenaltyScore_l = 48, PenaltyScore_r = 49,
  IllegalDefense_l = 50, IllegalDefense_r = 51,
};
inline constexpr int kPlayModeCount = 52;
/// rcssserver's name ("kick_off_l"); "" for Null / out of range.
std::string_view play_mode_name(PlayMode m);
std::optional<PlayMode> play_mode_from_name(std::string_view name);
/// The stoppage modes of §1.5b (goal, offside, illegal defense, foul charge/push, back pass,
/// free-kick fault, catch fault): objects move, the cycle counter does not.
bool is_stoppage_mode(PlayMode m);
/// Modes in which a kick is a KICK_FAULT (§4.6.3): before_kick_off, time_over + stoppage modes.
bool is_kick_forbidden_mode(PlayMode m);
bool is_penalty_mode(PlayMode m);  ///< penalty_* (ids 40..49, and 19/20)

/// Player state bits (rcg STATE, spec Appendix C).
namespace state = ::gliders::state;

struct Ball {
  Vec2 pos;
  Vec2 vel;
  Vec2 acc;  ///< accumulated acceleration (kicks/tackles add up), cleared by each movement
};

enum class ViewWidth : int { Narrow = 0, Normal = 1, Wide = 2 };
enum class ViewQuality : int { Low = 0, High = 1 };

/// The command counters of §4.19 (never reset).
struct Counters {
  int kick = 0, dash = 0, turn = 0, say = 0, turn_neck = 0, catch_ = 0, move = 0,
      change_view = 0, change_focus = 0, tackle = 0, pointto = 0, attentionto = 0;
  bool operator==(const Counters&) const = default;
};

/// One leg's stored dash (bipedal model, §4.3): power and direction already clamped/rounded.
struct LegDash {
  bool set = false;
  double power = 0.0;
  double dir = 0.0;  ///< degrees relative to the body
};

struct Player {
  // --- identity and connection ---
  bool connected = false;  ///< a client holds this slot (ever connected and not gone)
  bool enabled = false;    ///< takes part in the simulation (false after bye / red card)
  Side side = kLeft;
  int unum = 1;
  bool goalie = false;
  int type = 0;            ///< heterogeneous player type id
  double version = 18.0;   ///< protocol version of the client (rcssserver keeps a double)

  // --- kinematics (§3) ---
  Vec2 pos;
  Vec2 vel;
  Vec2 acc;                 ///< accumulated acceleration for the next movement
  double body = 0.0;        ///< committed body direction, degrees
  double neck = 0.0;        ///< committed neck angle relative to the body, degrees
  double pending_body = 0.0;  ///< set by turn / dash rotation / catch; committed at movement
  double pending_neck = 0.0;  ///< set by turn_neck; committed at movement

  // --- stamina (§5) ---
  double stamina = 8000.0;
  double effort = 1.0;
  double recovery = 1.0;
  double capacity = 130600.0;

  // --- per-cycle command bookkeeping (§4.2) ---
  bool command_done = false;   ///< a body command was accepted this cycle
  bool turn_neck_done = false;
  std::array<bool, 2> leg_done{};      ///< [0] left leg, [1] right leg: per-cycle slots
  std::array<LegDash, 2> leg_dash{};   ///< stored dashes applied at the next step
  int kick_cycles = 0;    ///< "k" flag / KICK bit timer (1 after a kick command)
  int tackle_cycles = 0;  ///< freeze after a tackle (tackle_cycles param)
  int foul_cycles = 0;    ///< freeze of a fouled player (foul_cycles param)
  int dash_cycles = 0;    ///< "dashed recently" for the foul referee
  int catch_ban = 0;      ///< cycles until the next legal catch
  int moves_since_catch = 0;  ///< goalie moves since the last catch (goalie_max_moves)
  std::uint32_t state = 0;    ///< live state bits (namespace state); transient bits are
                              ///< reduced at the end of step() as the server's resetState does
  std::uint32_t shown_state = 0;  ///< the bits as of the end of the last step, before that
                                  ///< reduction: what the rcg show / monitor of that step carries
  Counters counters;

  // --- collision flags for sense_body (cleared after each sense_body) ---
  bool collided_ball = false;
  bool collided_player = false;
  bool collided_post = false;

  // --- arm (§4.12) ---
  int arm_timer = 20;       ///< point_to_duration at start; +1 per step
  Vec2 arm_target;          ///< global target point
  bool pointing(int point_to_duration) const { return arm_timer < point_to_duration; }

  // --- attentionto (§4.13) ---
  Side attention_side = kNeutral;  ///< kNeutral = no focus
  int attention_unum = 0;

  // --- view (§4.14-4.16) ---
  ViewWidth view_width = ViewWidth::Normal;
  ViewQuality view_quality = ViewQuality::High;
  bool synch_see = true;      ///< automatic for protocol >= 18
  bool gaussian_see = false;
  double focus_dist = 0.0;    ///< change_focus (v18+)
  double focus_dir = 0.0;     ///< degrees relative to the neck direction

  // --- ear (§4.17): [team 0 left / 1 right] ---
  std::array<bool, 2> ear_complete{true, true};
  std::array<bool, 2> ear_partial{false, false};

  // --- clang, synch barrier ---
  int clang_min = 0, clang_max = 0;
  bool done = false;          ///< sent (done) since the last step

  // --- cards (set by the referee through its code; physics only reads them) ---
  int yellow_cards = 0;
  bool red_card = false;

  // --- substitutions (§6.3) ---
  bool substituted = false;   ///< type set explicitly by the coach (kept by auto assignment)

  const PlayerType& ptype(const struct World& w) const;

  // ===== fields added by other engineers (append below; tell the physics engineer) =====
  // REFEREE: fouls called against this player (Stadium::punishFoulPlay), set by referee.cpp.
  int foul_count = 0;
};

/// Per-team bookkeeping.
struct Team {
  std::string name;          ///< "" when no team connected yet
  int score = 0;
  int penalty_score = 0, penalty_miss = 0;
  int subs_used = 0;         ///< substitutions at time > 0 (subs_max)
  std::array<int, kMaxPlayerTypes> type_used{};  ///< per type: how often assigned (pt_max)
  int say_coach_count = 0;   ///< online coach freeform allowance used
  // ===== fields added by other engineers (append below) =====
};

struct World {
  ServerParams sp;
  PlayerParams pp;
  std::array<PlayerType, kMaxPlayerTypes> types{};  ///< the generated player types (§6.1)
  int num_types = kMaxPlayerTypes;

  Ball ball;
  std::array<Player, kNumPlayers> players{};
  std::array<Team, 2> teams{};   ///< [0] left, [1] right

  PlayMode mode = PlayMode::BeforeKickOff;
  int time = 0;             ///< cycle counter
  int stoppage_time = 0;    ///< steps since the cycle counter last moved
  int half = 1;             ///< half-time calls so far + 1
  int ball_catcher = -1;    ///< player index of the goalie holding the ball, -1 none

  // Wind (§3.3), set by init_world from the parameters.
  Vec2 wind;
  double wind_rand = 0.0;

  // Random streams (derived from `seed` by init_world; one per purpose).
  std::uint64_t seed = 0;
  Rng rng_physics{0};   ///< movement noise, dash/turn noise, kick/tackle noise, collisions, catch
  Rng rng_shuffle{0};   ///< shuffles of the movable list and send orders
  Rng rng_referee{0};   ///< referee draws (foul detection, relocation spots)
  Rng rng_sensor{0};    ///< see noise, hear choice

  RefereeState referee;
  std::array<PlayerSensorState, kNumPlayers> player_sensors{};
  std::array<CoachSensorState, 2> coach_sensors{};

  const PlayerType& ptype(int player_index) const { return types[static_cast<std::size_t>(players[static_cast<std::size_t>(player_index)].type)]; }
  Player& player(int index) { return players[static_cast<std::size_t>(index)]; }
  const Player& player(int index) const { return players[static_cast<std::size_t>(index)]; }

  // ===== fields added by other engineers (append below; tell the physics engineer) =====
};

inline const PlayerType& Player::ptype(const World& w) const { return w.types[static_cast<std::size_t>(type)]; }

/// Sets up a fresh match: parameters, player types (already generated by the caller or
/// generated here from pp.random_seed when `types_given` is false), random streams from
/// `seed`, every slot parked off the field (§3.6), wind, before_kick_off at time 0.
void init_world(World& w, const ServerParams& sp, const PlayerParams& pp,
                const std::array<PlayerType, kMaxPlayerTypes>* types, std::uint64_t seed);

/// The parking position of an absent slot: (-3·unum·side, -37) (§3.6).
Vec2 parking_position(int player_index);

/// Connects a player to slot `index` (a fresh client; §3.6): parked, body 0/180, neck 0,
/// full stamina, synch view for protocol >= 18, state STAND (|GOALIE).
void connect_player(World& w, int index, bool goalie, double version);
/// Disables a player (bye, disconnection): state 0, parked. `discard` keeps the DISCARD bit.
void disable_player(World& w, int index);

/// Full recovery (§5 "recoverAll").
void recover_all(World& w, int index);
/// Changes the type of a player (substitution data path, §6.3): type, full recovery, state
/// reduced to STAND|GOALIE|DISCARD, cards cleared. No checks (the coach code checks).
void substitute_player(World& w, int index, int type);
/// `(change_player_type UNUM goalie)` data path: the player becomes the goalie (state
/// STAND|GOALIE exactly). No checks (the coach code checks).
void change_to_goalie(World& w, int index);
/// Automatic type assignment at the first kick-off (§6.3, team.cpp:assignPlayerTypes).
/// Returns the indices of players whose type changed (for change_player_type broadcasts).
std::vector<int> assign_player_types(World& w, Side side);

/// A 64-bit hash of the whole simulated state (positions, velocities, angles, stamina,
/// counters, state bits, play mode, time, scores, RNG engine states). For determinism tests.
std::uint64_t world_hash(const World& w);

}  // namespace gliders::sim
