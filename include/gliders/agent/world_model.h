#pragma once
// The player's world model: everything a Brain may read, built from the player's own sensors
// only (sense_body, see, hear, parameter messages). Fullstate is never used for decisions; the
// accuracy tests compare this model against the game log instead.
//
// Frame: the TEAM frame. Our team always attacks towards +x (agent2d convention): for a
// right-side team every global position, velocity and angle is rotated by 180 degrees. The
// (move X Y) command also takes team-frame coordinates, so the Brain never sees the side.
// Angles in degrees, normalised to [-180, 180), positive clockwise on screen.
//
// Confidence: every object has `pos_count` / `vel_count` = cycles since it was last observed
// (0 = seen this cycle); counts saturate at kUnknownCount. Unseen objects are carried forward
// by the physics model (decay), so their error grows with the count.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gliders/agent/percept.h"
#include "gliders/core/params.h"
#include "gliders/core/player_type.h"
#include "gliders/core/vec2.h"

namespace gliders::agent {

class CommandSet;

inline constexpr int kUnknownCount = 1000;

// ------------------------------------------------------------------------------------------
// Play mode, relative to our team.
enum class PlayModeType : std::uint8_t {
  Unknown, BeforeKickOff, TimeOver, PlayOn, KickOff, KickIn, FreeKick, CornerKick, GoalKick,
  AfterGoal, DropBall, Offside, FoulCharge, FoulPush, BackPass, FreeKickFault, CatchFault,
  IndirectFreeKick, IllegalDefense, GoalieCatchBall, PenaltySetup, PenaltyReady, PenaltyTaken,
  PenaltyMiss, PenaltyScore, PenaltyKick, FirstHalfOver, HalfTime, TimeUp, TimeExtended, Pause,
  HumanJudge, Other
};
/// Which team the suffix of the mode name names (see spec 7.1: for restarts the taker, for
/// offences the offender, for goal_X the scorer).
enum class Team : std::uint8_t { Neutral, Ours, Theirs };

struct GameMode {
  PlayModeType type = PlayModeType::BeforeKickOff;
  Team side = Team::Neutral;  ///< the team named by the _l/_r suffix, mapped to us/them
  std::string raw = "before_kick_off";

  bool is_play_on() const { return type == PlayModeType::PlayOn; }
  /// The team that restarts the game now (kicks the ball next); Neutral for play_on, drop
  /// ball, before kick-off etc. Offences give the ball to the other team.
  Team kicker() const;
  bool our_set_play() const { return kicker() == Team::Ours; }
  bool their_set_play() const { return kicker() == Team::Theirs; }
  bool is_penalty() const;
};

/// Parses a play-mode or referee word ("kick_off_l", "goal_r_2", "yellow_card_l_5" gives
/// Other) for a team on `our_side`.
GameMode parse_game_mode(std::string_view name, Side our_side);

// ------------------------------------------------------------------------------------------
struct SelfState {
  int unum = 0;
  bool goalie = false;
  int type_id = 0;

  Vec2 pos;                 ///< team frame
  Vec2 vel;
  double body = 0.0;        ///< global body direction (team frame)
  double neck = 0.0;        ///< relative to the body (head_angle)
  double face() const;      ///< body + neck, normalised
  double pos_error = 100.0; ///< radius (m) of the localisation region
  int pos_count = kUnknownCount, vel_count = kUnknownCount, body_count = kUnknownCount;

  double stamina = 8000.0, effort = 1.0, recovery = 1.0, capacity = 130600.0;
  ViewWidth view_width = ViewWidth::Normal;
  ViewQuality view_quality = ViewQuality::High;

  // derived each cycle from the ball estimate and the own type
  bool kickable = false;
  bool catchable = false;   ///< goalie, ball inside the reliable catch area, play_on-ish
  double kickable_area = 1.085;

  int tackle_expires = 0;   ///< > 0: frozen by a tackle
  int foul_charged = 0;     ///< > 0: frozen by a foul
  Card card = Card::None;
  int catch_ban = 0;        ///< cycles until the next catch is allowed (own bookkeeping)
  int arm_movable = 0, arm_expires = 0;
  double focus_point_dist = 0.0, focus_point_dir = 0.0;
  std::optional<Side> attention_side;
  int attention_unum = 0;
  bool collision_ball = false, collision_player = false, collision_post = false;

  // command counters from the last sense_body (spec 4.19)
  int kick_count = 0, dash_count = 0, turn_count = 0, say_count = 0, turn_neck_count = 0,
      catch_count = 0, move_count = 0, change_view_count = 0, change_focus_count = 0,
      tackle_count = 0, arm_count = 0, attentionto_count = 0;
};

struct BallState {
  Vec2 pos, vel;              ///< team frame
  int pos_count = kUnknownCount;
  int vel_count = kUnknownCount;
  int seen_pos_count = kUnknownCount;  ///< cycles since seen (hearing does not reset it)
  double pos_error = 100.0;   ///< rough radius of the estimate's error (m)
  // relative to self, refreshed with every update
  Vec2 rpos;
  double dist_from_self = 1000.0;
  double angle_from_self = 0.0;  ///< global direction from self to the ball
  bool known() const { return pos_count < 30; }
};

struct PlayerObject {
  Team team = Team::Neutral;  ///< Neutral: seen as (p) without team
  int unum = 0;               ///< 0 = unknown
  bool goalie = false;
  int type_id = -1;           ///< -1 = unknown (teammates: from change_player_type / coach)
  Vec2 pos, vel;              ///< team frame
  double body = 0.0, face = 0.0;
  std::optional<double> pointto_dir;  ///< global, when seen pointing
  bool tackling = false, kicking = false;
  Card card = Card::None;
  int pos_count = kUnknownCount, vel_count = kUnknownCount, body_count = kUnknownCount;
  int heard_pos_count = kUnknownCount;  ///< cycles since a teammate said its position
  double dist_from_self = 1000.0;
  double angle_from_self = 0.0;
};

/// Commands that the server did not execute by the next sense_body, from its counters (spec
/// 4.19): lost on the way, or late (executed a cycle later). helios-base logs "lost kick?".
struct LostCommands {
  int kick = 0, dash = 0, turn = 0, tackle = 0, catch_ = 0, move = 0, say = 0, turn_neck = 0;
  int total() const { return kick + dash + turn + tackle + catch_ + move + say + turn_neck; }
};

struct HeardMessage {
  int time = 0;
  HearSender sender = HearSender::Referee;
  int unum = 0;
  std::optional<double> dir;
  std::string text;
};

/// The game time: cycle number T of the messages plus the count of sense_body messages at the
/// same T (stoppage: the cycle does not advance during non-play_on modes before a kick-off).
struct GameTime {
  int cycle = 0;
  int stopped = 0;
  bool operator==(const GameTime&) const = default;
};

// ------------------------------------------------------------------------------------------
/// Who a player is, read from where the server put it (a lost init reply, faults).
struct InitialPlace {
  Side side = Side::Left;
  int unum = 0;
  Vec2 pos;  ///< the position found, global (left team's) frame
};
/// A player that has not moved since it connected stands where rcssserver places a new player:
/// (-3 unum side, -37), neck 0, facing 0 or 180 degrees (spec 3.6; rcssserver 19 faces right-team
/// players towards +x too). From a see
/// of such a player the side and the uniform number follow; nullopt when the see does not fit
/// that place (too few flags, or the player has moved).
std::optional<InitialPlace> initial_place_from_see(const See& see);

class WorldModel {
 public:
  WorldModel();

  // ---------------- what the brain reads ----------------
  const SelfState& self() const { return self_; }
  const BallState& ball() const { return ball_; }
  /// All tracked players of each team, including ones remembered from earlier cycles;
  /// teammates never include self.
  const std::vector<PlayerObject>& teammates() const { return teammates_; }
  const std::vector<PlayerObject>& opponents() const { return opponents_; }
  /// Tracked player by unum or nullptr. teammate(self().unum) is nullptr.
  const PlayerObject* teammate(int unum) const;
  const PlayerObject* opponent(int unum) const;
  /// Opponent goalie if known.
  const PlayerObject* their_goalie() const;

  const GameMode& game_mode() const { return mode_; }
  GameTime time() const { return time_; }
  int cycle() const { return time_.cycle; }
  Side our_side() const { return side_; }
  const std::string& team_name() const { return team_name_; }
  const std::string& their_team_name() const { return their_team_name_; }
  int our_score() const { return our_score_; }
  int their_score() const { return their_score_; }

  /// x of the second-last opponent (or the ball if further), clamped to >= 0: our attackers
  /// must stay behind it. Computed from the tracked opponents each cycle.
  double offside_line_x() const { return offside_line_x_; }
  /// x of our second-last defender (their offside line), <= 0 when known.
  double our_defense_line_x() const { return defense_line_x_; }

  const ServerParams& sp() const { return sp_; }
  const PlayerParams& pp() const { return pp_; }
  const std::vector<PlayerType>& player_types() const { return types_; }
  /// The type by id (type 0 for an unknown id).
  const PlayerType& player_type(int id) const;
  const PlayerType& self_type() const { return player_type(self_.type_id); }
  /// Types of our players by unum (index 1..11; -1 unknown). Filled from change_player_type.
  const std::array<int, 12>& teammate_types() const { return teammate_types_; }
  /// Opponents whose type changed during the game (we only know "changed").
  const std::array<bool, 12>& opponent_type_changed() const { return opponent_type_changed_; }
  /// Opponents' types by unum as our coach estimated them (index 1..11; -1 unknown).
  const std::array<int, 12>& opponent_types() const { return opponent_types_; }

  /// Heard this cycle (cleared at every new cycle), in arrival order.
  const std::vector<HeardMessage>& heard() const { return heard_; }
  /// True when a see message arrived in the current cycle.
  bool see_this_cycle() const { return see_time_ == time_.cycle; }
  int last_see_cycle() const { return see_time_; }
  int last_sense_body_cycle() const { return sense_time_; }

  // ---------------- how the agent feeds it ----------------
  void set_identity(Side side, int unum, bool goalie, std::string team_name);
  void set_play_mode(std::string_view mode_name);
  void set_server_params(const ServerParams& sp);
  void set_player_params(const PlayerParams& pp);
  void add_player_type(const PlayerType& t);
  void on_change_player_type(const ChangePlayerType& c);

  /// Feeds one parsed server message (`text` is its source, needed for the parameter
  /// messages). Init replies set the side and unum; returns false for messages it ignores.
  bool update(const Percept& p, std::string_view text);
  void update_sense_body(const SenseBody& sb);
  void update_see(const See& see);
  void update_hear(const Hear& h);
  /// Records the commands the brain sent this cycle, used to predict the next cycle's state.
  void update_after_commands(const CommandSet& commands);

  // ---------------- faults (world_model_faults.cpp) ----------------
  /// Real time, no sense_body for the next cycle yet (lost or late): carries the model one
  /// cycle forward by prediction (self by its velocity and the last turn, the others as every
  /// cycle). If that cycle's sense_body comes later it replaces the predicted self state.
  void predict_next_cycle();
  /// True while the current cycle is a prediction (no sense_body of it has arrived).
  bool predicted_cycle() const { return predicted_time_ >= 0 && predicted_time_ == time_.cycle; }
  /// The current cycle was reached from a see or hear before its sense_body: predict up to `cycle`
  /// (at most 10 cycles; nothing when `cycle` is not ahead).
  void catch_up_to(int cycle);
  const LostCommands& lost_commands() const { return lost_; }
  /// Every command sent (counted as lost_commands() counts), for the share that was lost.
  const LostCommands& sent_commands() const { return sent_total_; }
  /// Real time only: play modes inferred because their referee message was evidently lost: a
  /// kick-off whose clock runs, a set play whose ball is seen moving fast, a stoppage whose
  /// clock runs again. A referee message that does arrive always wins.
  int inferred_modes() const { return inferred_modes_; }

  /// For tests and diagnostics: the localisation of the last see (team frame), if any.
  std::optional<Vec2> last_see_position() const { return last_see_pos_; }

 private:
  void new_cycle(int cycle);
  void predict_objects();
  void localize(const See& see);
  void update_ball_from_see(const See& see);
  void update_players_from_see(const See& see);
  void update_derived();
  void decode_say(const HeardMessage& m);
  PlayerObject* find_or_add(std::vector<PlayerObject>& list, Team team, int unum);
  /// Compares the sense_body counters with the commands sent since the last one (faults).
  void check_lost_commands(const SenseBody& sb);
  /// Counts a sent command set for check_lost_commands (faults).
  void note_sent(const CommandSet& c);
  /// The play-mode inferences (faults) from a sense_body (before its counters are taken) / a see.
  void infer_mode_from_sense_body(const SenseBody& sb);
  void infer_mode_from_see();

  ServerParams sp_;
  PlayerParams pp_;
  std::vector<PlayerType> types_;

  Side side_ = Side::Left;
  std::string team_name_, their_team_name_;
  GameMode mode_;
  GameTime time_;
  int sense_time_ = -1, see_time_ = -1;
  int our_score_ = 0, their_score_ = 0;

  SelfState self_;
  BallState ball_;
  std::vector<PlayerObject> teammates_, opponents_;
  std::array<int, 12> teammate_types_{};
  std::array<bool, 12> opponent_type_changed_{};
  std::array<int, 12> opponent_types_{};
  std::vector<HeardMessage> heard_;

  double offside_line_x_ = 0.0, defense_line_x_ = 0.0;
  std::optional<Vec2> last_see_pos_;

  // prediction inputs from the last commands
  std::optional<double> last_dash_power_, last_dash_dir_, last_turn_moment_;
  std::optional<Vec2> last_move_;
  std::optional<std::pair<double, double>> last_kick_;
  double last_turn_neck_ = 0.0;
  std::optional<double> last_neck_moment_;  ///< the turn_neck sent this cycle (for a prediction)

  // faults: commands sent since the last sense_body, and the self state before a prediction
  struct SentSince {
    int kick = 0, dash = 0, turn = 0, tackle = 0, catch_ = 0, move = 0, say = 0, turn_neck = 0;
    int ball_vel_count = kUnknownCount;  ///< the ball's vel_count before our last kick
    Vec2 ball_pos, ball_vel;              ///< the ball before our last kick
    bool ball_vel_estimated = false;      ///< the kick's effect was added to the ball (real time)
  } sent_;
  LostCommands lost_;
  LostCommands sent_total_;
  int inferred_modes_ = 0;
  int mode_cycle_ = 0;  ///< the cycle in which the current play mode began
  int predicted_time_ = -1;
  SelfState self_before_prediction_;
  std::optional<double> turn_before_prediction_;
  std::optional<Vec2> move_before_prediction_;
};

// ------------------------------------------------------------------------------------------
// The say protocol: messages of at most 10 characters from the server's allowed set
// (spec 4.1/4.11), sharing the ball and the speaker's view.
namespace say {
// Items are concatenated into one say message (at most 10 characters in total), e.g.
// encode_ball(...) + encode_self(...) is 8 + 5 = 13 characters: too long; send one or the other.
// Characters come from [0-9A-Za-z+-] (6 bits each), all allowed in a quoted say.
/// Ball position (0.05 m) and velocity (0.02 m/cycle, |v| <= 3), team frame: 'b' + 7 chars.
std::string encode_ball(Vec2 pos, Vec2 vel);
/// Speaker's own position (0.1 m): 'p' + 4 chars.
std::string encode_self(Vec2 pos);
/// A player's position (0.1 m): 'o'/'t' (opponent/teammate) + unum char + 4 chars.
std::string encode_player(bool teammate, int unum, Vec2 pos);
struct Decoded {
  enum class Kind : std::uint8_t { Ball, Self, Player } kind = Kind::Ball;
  Vec2 pos, vel;
  bool teammate = false;
  int unum = 0;
};
/// Decodes all items of one message (empty if it is not ours). Positions in the team frame.
std::vector<Decoded> decode(std::string_view text);
/// Largest quantisation error of encode/decode for positions (m) and velocities (m/cycle).
inline constexpr double kBallPosResolution = 0.036;    ///< 0.05 m grid, diagonal
inline constexpr double kPlayerPosResolution = 0.071;  ///< 0.1 m grid, diagonal
inline constexpr double kVelResolution = 0.015;        ///< 0.02 m/cycle grid, diagonal
}  // namespace say

}  // namespace gliders::agent
