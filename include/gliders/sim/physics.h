#pragma once
// The physics of rcssserver 19 (spec §3, §4, §5) as separate functions, so that the step, the
// command handlers, the conformance tool and the tests can use each piece on its own.
// Angles in degrees; every random draw from World::rng_physics (movement order from
// World::rng_shuffle).
#include "gliders/sim/commands.h"
#include "gliders/sim/simulator.h"
#include "gliders/sim/world.h"

namespace gliders::sim {

// ---- per-object parameters ----
/// Movement noise factor of a player (player_rand, × prand_factor_l/r with team_actuator_noise).
double player_rand(const World& w, int index);
/// kick_rand of the player's type (× kick_rand_factor_l/r with team_actuator_noise).
double kick_rand(const World& w, int index);
double player_max_accel(const World& w, int index);  ///< × slowness on top (y < 0)
double player_max_speed(const World& w, int index);
/// Kickable: |ball − player| ≤ player_size + ball_size + kickable_margin (on squares).
bool ball_kickable(const World& w, int index);

// ---- movement (§3.2) ----
/// One `_inc` of the ball: accel clamp, speed clamp, noise, wind, posts, decay.
void inc_ball(World& w);
/// One `_inc` of a player (also commits the pending body/neck angles).
void inc_player(World& w, int index);
/// "turn" of before_kick_off: commit pending angles, zero velocity and acceleration.
void turn_player_in_place(World& w, int index);
/// All enabled movable objects in random order, then collisions, then the held ball (§3.5).
void move_objects(World& w, Outbox& out);
/// Places the held ball in front of its catcher (§3.5); no-op without a catcher.
void place_held_ball(World& w);

// resolve_collisions(World&, Outbox&) is declared in referee.h (used by the referee too).

// ---- commands (receive phase; each checks the per-cycle limits of §4.2) ----
void cmd_dash(World& w, int index, const DashCmd& c);
void cmd_turn(World& w, int index, double moment);
void cmd_turn_neck(World& w, int index, double moment);
void cmd_kick(World& w, Outbox& out, int index, double power, double dir);
void cmd_tackle(World& w, Outbox& out, int index, double power_or_dir, bool foul);
void cmd_catch(World& w, Outbox& out, int index, double dir);
void cmd_move(World& w, Outbox& out, int index, double x, double y);
void cmd_change_view(World& w, int index, const ChangeViewCmd& c);
void cmd_change_focus(World& w, int index, double dist, double dir);
void cmd_pointto(World& w, int index, const PointToCmd& c);
void cmd_attentionto(World& w, int index, const AttentionToCmd& c);
void cmd_ear(World& w, Outbox& out, int index, const EarCmd& c);
void cmd_say(World& w, Outbox& out, int index, const SayCmd& c);

// ---- step pieces (§1.5b) ----
/// Applies the stored leg dashes (bipedal model, §4.3) and clears them.
void apply_dash_effect(World& w, int index);
/// resetCommandFlags of §1.5b.1b, plus leg slots; ages the arm.
void reset_command_flags(World& w, int index);
/// Stamina/effort/recovery/capacity update (§5).
void update_stamina(World& w, int index);
/// §1.5b.7: keep only STAND, GOALIE, DISCARD, cards, and the timed bits while their timers run.
void reset_transient_state(World& w, int index);

/// Dash direction rate r(D) of §4.3.5 (D in degrees).
double dash_dir_rate(const ServerParams& sp, double dir_deg);
/// Effective kick power factor of §4.6.5 (dir_diff in degrees, dist_ball in metres).
double kick_power_factor(const PlayerType& t, double dir_diff_deg, double dist_ball);

}  // namespace gliders::sim
