#pragma once
// Skills: pure functions from a snapshot of the world (Scene) to one action (Act).
//
// Why a Scene and not the WorldModel directly: the skills, the intercept table, the kick
// search and the decision policy must be testable headless with hand-built situations, and a
// WorldModel can only be filled from sensor messages. scene_from_world() copies what the
// skills read out of a WorldModel once per cycle; tests build a Scene field by field.
//
// Frame: the team frame of the WorldModel (we attack +x). Angles in degrees, clockwise.
#include <optional>
#include <string>
#include <vector>

#include "gliders/agent/brain.h"
#include "gliders/agent/world_model.h"
#include "gliders/core/params.h"
#include "gliders/core/player_type.h"
#include "gliders/core/vec2.h"

namespace gliders::agent {

// ---- field constants (spec 2.1) ----
inline constexpr double kPitchHalfLength = 52.5;
inline constexpr double kPitchHalfWidth = 34.0;
inline constexpr double kPenaltyAreaX = 36.0;        ///< |x| of the penalty area front line
inline constexpr double kPenaltyAreaHalfWidth = 20.16;
inline constexpr double kCenterCircleRadius = 9.15;

/// What the skills read: a copy of the relevant parts of the WorldModel.
struct Scene {
  ServerParams sp = ServerParams::defaults();
  PlayerType self_type = PlayerType::default_type(ServerParams::defaults());
  PlayerType default_type = PlayerType::default_type(ServerParams::defaults());
  SelfState self;
  BallState ball;
  std::vector<PlayerObject> teammates;  ///< never includes self
  std::vector<PlayerObject> opponents;
  GameMode mode;
  int cycle = 0;
  int our_score = 0, their_score = 0;
  double offside_line_x = 0.0;  ///< our attackers stay behind it

  // helpers
  double kickable_area() const { return self_type.kickable_area(sp); }
  bool kickable() const { return ball.pos.dist(self.pos) <= kickable_area(); }
  /// The world's type list (null: every other player has the default type). Not owned: a
  /// Scene lives within one think.
  const std::vector<PlayerType>* types = nullptr;
  /// The type used to predict another player: teammates' from the server's change_player_type,
  /// opponents' as our coach estimated them; the default type when unknown.
  const PlayerType& type_of(const PlayerObject& p) const {
    if (!types || p.type_id < 0) return default_type;
    const auto id = static_cast<std::size_t>(p.type_id);
    if (id < types->size() && (*types)[id].id == p.type_id) return (*types)[id];
    for (const auto& t : *types)
      if (t.id == p.type_id) return t;
    return default_type;
  }
};

/// Builds a Scene from the world model (types by id from the world's type list).
Scene scene_from_world(const WorldModel& world);
/// Which team restarts the game in `m` (independent of GameMode::kicker(), same rule).
Team set_play_kicker(const GameMode& m);

/// One decided action: a body command with its arguments plus the independent commands.
struct Act {
  BodyCommand body = BodyCommand::None;
  double a1 = 0.0, a2 = 0.0;  ///< as CommandSet: dash(power, dir), turn(moment), kick(power, dir)...
  std::optional<double> neck;  ///< turn_neck moment
  std::optional<ViewWidth> view;
  std::string label;           ///< what decided it (for logs and tests)

  static Act dash(double power, double dir = 0.0) { return {BodyCommand::Dash, power, dir, {}, {}, "dash"}; }
  static Act turn(double moment) { return {BodyCommand::Turn, moment, 0.0, {}, {}, "turn"}; }
  static Act kick(double power, double dir) { return {BodyCommand::Kick, power, dir, {}, {}, "kick"}; }
  static Act tackle(double dir) { return {BodyCommand::Tackle, dir, 0.0, {}, {}, "tackle"}; }
  static Act catch_ball(double dir) { return {BodyCommand::Catch, dir, 0.0, {}, {}, "catch"}; }
  static Act move(Vec2 p) { return {BodyCommand::Move, p.x, p.y, {}, {}, "move"}; }
  Act& named(std::string l) { label = std::move(l); return *this; }
};

/// Writes `act` into the command set.
void apply(const Act& act, CommandSet& out);

// ---- physics helpers (spec 3-5) ----
/// Position of a free ball after n steps (no noise): p + v (1 - d^n) / (1 - d).
Vec2 ball_pos_after(Vec2 pos, Vec2 vel, int n, double decay);
/// Distance a ball with first speed v0 travels in n steps.
double ball_travel(double v0, int n, double decay);
/// Steps a ball with first speed v0 needs to travel `dist` (nullopt if it stops before).
std::optional<int> ball_steps_to_travel(double v0, double dist, double decay);
/// First speed so that the ball covers `dist` and still has `end_speed` there.
double first_speed_for(double dist, double end_speed, double decay);
/// Kick power -> ball acceleration rate for a ball at `ball` seen from a player at `self`
/// with body `body` (spec 4.6 step 5).
double kick_rate(const PlayerType& t, const ServerParams& sp, Vec2 self, double body, Vec2 ball);
/// Dash direction rate (spec 4.3 step 5).
double dash_dir_rate(const ServerParams& sp, double dir);
/// Turn moment needed to turn the body by `angle` at speed `speed` (may exceed the limit).
double turn_moment_for(const PlayerType& t, double angle, double speed);

// ---- stamina ----
/// `power` reduced so that the stamina never falls below the recovery/effort threshold plus
/// a margin (spec 5): below it, the player dashes only what it recovers per cycle.
double stamina_safe_power(const Scene& s, double power);

// ---- movement ----
struct GoToOptions {
  double dist_thr = 0.5;      ///< arrived when the predicted position is this close
  double max_power = 100.0;
  bool save_stamina = true;   ///< apply stamina_safe_power
  bool allow_omni = true;     ///< dash sideways/backwards for short corrections
};
/// Turn or dash towards `target`; nullopt when already there (then the caller may turn).
std::optional<Act> go_to_point(const Scene& s, Vec2 target, const GoToOptions& opt = {});
/// Turn the body to face `point` (moment clamped); nullopt if within `tol` degrees.
std::optional<Act> turn_to_point(const Scene& s, Vec2 point, double tol = 1.0);

// ---- tackle ----
/// Success probability of a tackle now (spec 4.8, normal tackle); 0 behind the player.
double tackle_probability(const Scene& s);
/// A normal tackle now could be called a foul: an opponent at the ball stands between us and
/// it, facing along our line to the ball (spec 7.10; his dash is assumed).
bool tackle_may_be_foul(const Scene& s);
/// The ball's acceleration from a successful tackle in direction `dir` (degrees, body frame):
/// full straight ahead, fading to max_back_tackle_power behind, less for a ball off the body axis.
Vec2 tackle_push(const Scene& s, double dir);
/// The tackle whose push sends the ball (its current velocity included) where a clear would go:
/// the path the opponents reach latest, away from our goal (see clear_plan).
Act tackle_clear(const Scene& s);

// ---- shoot, pass, dribble ----
struct KickPlan {
  Vec2 target;           ///< where the ball should go
  double first_speed = 0.0;
  int ball_steps = 0;    ///< steps until the ball reaches the target
  double score = 0.0;    ///< higher is better (the rating of the evaluation that made it)
  int receiver = 0;      ///< pass receiver unum (0: none)
  std::string kind;      ///< "shoot", "pass", "dribble", "clear"
};

/// Steps the fastest opponent needs to touch a ball that starts at `from` with first velocity
/// `vel`, minus the ball's steps at that point (negative = they get there first), over the first
/// `max_steps` steps. `goalie_catch` lets their goalie use the catch area in his penalty area.
int opponent_margin(const Scene& s, Vec2 from, Vec2 vel, int max_steps, bool goalie_catch);

/// Candidate generation, prediction and rating are separate so a search can reuse them.
std::vector<KickPlan> shoot_candidates(const Scene& s);
std::vector<KickPlan> pass_candidates(const Scene& s);
std::vector<KickPlan> dribble_candidates(const Scene& s);
/// Best shot with a positive margin against every opponent (the goalie in particular).
std::optional<KickPlan> best_shoot(const Scene& s);
/// Best safe pass (receivers checked against the opponents' reach); forward passes rate higher.
std::optional<KickPlan> best_pass(const Scene& s);
/// Best dribble (small kick ahead that we reach before any opponent).
std::optional<KickPlan> best_dribble(const Scene& s);
/// A clearing kick: as far forward as possible, away from opponents.
KickPlan clear_plan(const Scene& s);

}  // namespace gliders::agent
