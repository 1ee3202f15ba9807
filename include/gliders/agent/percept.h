#pragma once
// Percepts: what the server tells a player or an online coach, parsed into plain structs.
// Pure functions over gliders::sexp; no I/O, no state. Positions in percepts are exactly as the
// server sent them (relative polar for `see`, global unmirrored for fullstate / see_global);
// the world model turns them into the team frame.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/core/params.h"
#include "gliders/core/player_type.h"
#include "gliders/core/vec2.h"

namespace gliders::agent {

enum class ViewWidth : std::uint8_t { Narrow, Normal, Wide };
enum class ViewQuality : std::uint8_t { High, Low };
enum class Card : std::uint8_t { None, Yellow, Red };

/// 'l' or 'r' in messages; Left = +1 and Right = -1 when used as a mirroring sign.
enum class Side : std::int8_t { Left = 1, Right = -1, Neutral = 0 };

std::string_view view_width_name(ViewWidth w);
/// Full view angle in degrees for synch-see mode (60/120/180 with visible_angle 90).
double view_angle_deg(ViewWidth w, double visible_angle = 90.0);
/// Cycles between two see messages in synch-see mode (1/2/3).
int see_interval(ViewWidth w);

// ------------------------------------------------------------------------------------------
// sense_body (spec 8.2)
struct SenseBody {
  int time = 0;
  ViewQuality view_quality = ViewQuality::High;
  ViewWidth view_width = ViewWidth::Normal;
  double stamina = 0.0, effort = 0.0, capacity = 0.0;
  double speed = 0.0;      ///< |v| quantised to 0.01
  double speed_dir = 0.0;  ///< direction of v relative to the HEAD, integer degrees
  double head_angle = 0.0; ///< neck relative to body, degrees
  int kick = 0, dash = 0, turn = 0, say = 0, turn_neck = 0, catch_ = 0, move = 0,
      change_view = 0, change_focus = 0;
  int arm_movable = 0, arm_expires = 0, arm_count = 0;
  double arm_target_dist = 0.0, arm_target_dir = 0.0;
  std::optional<Side> focus_side;  ///< attentionto target (absolute side), if any
  int focus_unum = 0, focus_count = 0;
  int tackle_expires = 0, tackle_count = 0;
  bool collision_ball = false, collision_player = false, collision_post = false;
  int foul_charged = 0;
  Card card = Card::None;
  double focus_point_dist = 0.0, focus_point_dir = 0.0;
};

// ------------------------------------------------------------------------------------------
// see (spec 8.3)
enum class LineId : std::uint8_t { Left, Right, Top, Bottom };

struct SeenLandmark {
  std::string name;         ///< canonical name as in the message without parens: "f c t 10", "g l"
  bool close_only = false;  ///< (F) / (G): name unknown
  double dist = 0.0, dir = 0.0;
  std::optional<double> dist_chg, dir_chg;
};
struct SeenLine {
  LineId id = LineId::Left;
  double dist = 0.0, dir = 0.0;
};
struct SeenBall {
  bool close_only = false;  ///< (B)
  double dist = 0.0, dir = 0.0;
  std::optional<double> dist_chg, dir_chg;
};
struct SeenPlayer {
  std::string team;          ///< empty: team unknown ((p) or (P))
  int unum = 0;              ///< 0: unknown
  bool goalie = false;
  bool close_only = false;   ///< (P)
  double dist = 0.0, dir = 0.0;
  std::optional<double> dist_chg, dir_chg;
  std::optional<double> body_dir, head_dir;  ///< relative to the observer's head
  std::optional<double> pointto_dir;
  bool tackling = false, kicking = false;
};
struct See {
  int time = 0;
  bool low_quality = false;  ///< objects without distances (non-synch low quality)
  std::vector<SeenLandmark> landmarks;
  std::vector<SeenLine> lines;
  std::optional<SeenBall> ball;
  std::vector<SeenPlayer> players;
};

// ------------------------------------------------------------------------------------------
// hear (spec 8.4)
enum class HearSender : std::uint8_t {
  Referee, Self, Teammate, Opponent, OnlineCoach, Coach, Player /* coach hears players */
};
struct Hear {
  int time = 0;
  HearSender sender = HearSender::Referee;
  std::optional<double> dir;  ///< direction to a speaking player relative to the body
  int unum = 0;               ///< teammate's unum (0 for partial or unknown)
  bool partial = false;       ///< `(hear T our U)` / `(hear T opp)`: no message text
  Side coach_side = Side::Neutral;  ///< online_coach_left/right
  std::string team;           ///< coach hearing a player: the player's team
  bool goalie = false;        ///< coach hearing a player
  std::string message;        ///< referee mode text, unquoted say text, or coach CLang text
};

// ------------------------------------------------------------------------------------------
// fullstate (spec 8.5; for measuring only) and coach see_global (8.6)
struct GlobalPlayer {
  Side side = Side::Left;
  std::string team;  ///< see_global only
  int unum = 0;
  bool goalie = false;
  int type = -1;     ///< fullstate only
  Vec2 pos, vel;
  double body = 0.0, neck = 0.0;  ///< degrees: body absolute, neck relative to body
  std::optional<double> pointto_dir;
  double stamina = 0.0, effort = 0.0, recovery = 0.0, capacity = 0.0;  ///< fullstate only
  bool tackling = false, kicking = false, foul_charged = false;
  Card card = Card::None;
};
struct GlobalState {
  int time = 0;
  std::string play_mode;  ///< fullstate only
  int score_our = 0, score_their = 0;  ///< fullstate only
  Vec2 ball_pos, ball_vel;
  std::vector<GlobalPlayer> players;
};

// ------------------------------------------------------------------------------------------
// connection messages
struct InitReply {
  bool coach = false;
  Side side = Side::Left;
  int unum = 0;              ///< players
  std::string play_mode;     ///< players
  bool reconnect = false;
};
struct ChangePlayerType {
  int unum = 0;
  std::optional<int> type;   ///< teammate: the new type; opponent: unknown
  bool goalie = false;       ///< "(change_player_type l|r U goalie)" form
};
struct ServerError {
  bool warning = false;      ///< (warning …) rather than (error …)
  std::string text;
};

/// Parses one S2C message for a player or a coach. Heads handled: init, reconnect,
/// server_param, player_param, player_type, sense_body, see, see_global, ok (look, eye, …),
/// hear, fullstate, change_player_type, error, warning, think, score, clang.
enum class PerceptKind : std::uint8_t {
  Init, ServerParam, PlayerParam, PlayerType, SenseBody, See, SeeGlobal, Hear, Fullstate,
  ChangePlayerType, Error, Think, Ok, Score, Clang
};
struct Percept {
  PerceptKind kind = PerceptKind::Ok;
  std::string_view head;
  // exactly the member for `kind` is meaningful
  InitReply init;
  SenseBody sense_body;
  See see;
  Hear hear;
  GlobalState global;
  ChangePlayerType change_type;
  ServerError error;
  PlayerType player_type;
  std::string ok_text;        ///< text after "(ok " for Ok / Clang / Score, raw
  int score_time = 0, score_our = 0, score_their = 0;
};

Result<InitReply> parse_init(std::string_view text);
Result<SenseBody> parse_sense_body(std::string_view text);
Result<See> parse_see(std::string_view text);
Result<Hear> parse_hear(std::string_view text);
Result<GlobalState> parse_fullstate(std::string_view text);
/// `(see_global …)` and `(ok look …)`.
Result<GlobalState> parse_see_global(std::string_view text);
Result<ChangePlayerType> parse_change_player_type(std::string_view text);

/// Dispatches on the head. `sp` is used for player_type defaults. Server/player param messages
/// are recognised (kind only); apply them with apply_server_param_message & co.
Result<Percept> parse_percept(std::string_view text, const ServerParams& sp);

}  // namespace gliders::agent
