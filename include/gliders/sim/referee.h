#pragma once
// The referees of rcssserver 19.0.0 (spec §7): play modes, restarts, offside, set pieces,
// goals and ball out of play, goalie catches and back passes, fouls and cards, stuck ball,
// illegal defense, keepaway, penalty shoot-out, half time / time over, kick-off and the
// auto-mode waits. All state lives in World::referee (referee_state.h); every random draw
// comes from World::rng_referee. Announcements go to Outbox::referee with the current
// (time, stoppage_time), exactly the texts rcssserver sends (`kick_off_l`, `goal_r_2`,
// `yellow_card_l_6`, ...).
//
// Call protocol (the physics code calls these at the moments rcssserver's Stadium does):
//   receive phase: on_kick / on_failed_kick / on_tackle / on_failed_tackle / on_ball_caught /
//                  on_ball_punched, right after the ball was pushed (kick/tackle/punch);
//   collisions:    on_ball_touched for every ball-player contact found (Stadium::collisions);
//   step():        analyse() at the point of §1.5b (after movement and the time update in
//                  normal modes; after movement, before the time update in stoppage modes;
//                  without movement in before_kick_off; never in time_over).
// The referees run in rcssserver's registration order (TimeRef, BallStuckRef, OffsideRef,
// FreeKickRef, TouchRef, CatchRef, FoulRef, IllegalDefenseRef, KeepawayRef, PenaltyRef) for
// every hook. With `coach` on and `coach_w_referee` off all of them are inactive.
#include <string>

#include "gliders/core/vec2.h"
#include "gliders/sim/simulator.h"
#include "gliders/sim/world.h"

namespace gliders::sim {

// PHYSICS: provided by the physics code — the collision resolution of §3.4 (rcssserver's
// Stadium::collisions: ball-player contacts call on_ball_touched, outside play_on only
// players are pushed). The referee calls it after each round of pushing players away from
// the ball and when a goalie catches the ball, as rcssserver does.
void resolve_collisions(World& w, Outbox& out);

namespace referee {

/// Resets the referee state for a fresh match (auto-mode counters from the parameters).
/// init_world leaves RefereeState default-constructed; call this once after it.
void init(World& w);

/// True if any referee is active (false with coach=true and coach_w_referee=false).
bool active(const World& w);

// ---- hooks from the physics code ----
/// A successful kick by `kicker` (ball already pushed, ball catcher already cleared);
/// `accel_r` = |acceleration given to the ball|.
void on_kick(World& w, Outbox& out, int kicker, double accel_r);
/// A kick command while the ball was not kickable.
void on_failed_kick(World& w, Outbox& out, int kicker);
/// A successful tackle (ball pushed); `foul` = the (tackle P on) form.
void on_tackle(World& w, Outbox& out, int tackler, double accel_r, bool foul);
/// A failed tackle.
void on_failed_tackle(World& w, Outbox& out, int tackler, bool foul);
/// A ball-player collision found by the collision resolution.
void on_ball_touched(World& w, Outbox& out, int player);
/// A successful catch by goalie `catcher` (Stadium::ballCaught): announces
/// `goalie_catch_ball_S`, resolves collisions, runs the referees (catch fault, back pass or
/// free kick) and, if the result is a free kick, makes the goalie the ball catcher.
void on_ball_caught(World& w, Outbox& out, int catcher);
/// A failed catch that still touched the ball (Stadium::ballPunched; ball already pushed).
/// As in Stadium::ballPunched the caller first reports the contact with on_ball_touched.
void on_ball_punched(World& w, Outbox& out, int catcher);

/// The referees' analysis of one step (§1.5b).
void analyse(World& w, Outbox& out);

// ---- mode changes and placements (also used by the server adapters / offline coach) ----
/// Stadium::changePlayMode: set the mode, notify the referees, update the kick-off side,
/// remember the play_on start, announce the mode name (except goal_l/goal_r).
void change_play_mode(World& w, Outbox& out, PlayMode m);
/// Stadium::placeBall: ball at `pos` at rest, kick-off side ← side (no mode change).
void place_ball(World& w, int side, Vec2 pos);
/// Stadium::placeBall with a mode: as above, then change_play_mode (except play_on and
/// drop_ball during a penalty shoot-out).
void place_ball(World& w, Outbox& out, PlayMode m, int side, Vec2 pos);
/// Stadium::kickOff (§7.5): acts only at a half boundary; kick_off_l/r, recovery, type
/// assignment at time 0 (changed types are appended to out.substitutions).
void kick_off(World& w, Outbox& out);
/// Stadium::dropBall (offline coach `(drop_ball)`): drop ball at pos then play_on.
void drop_ball(World& w, Outbox& out, Vec2 pos);
/// Stadium::callFoul (monitor `(dispfoul X Y SIDE)`, SIDE ±1): nothing in a penalty
/// shoot-out; the referee says foul_r for a left free kick (foul_l for right), free kick for
/// `side` at pos truncated to the pitch, players put back into the field.
void call_foul_at(World& w, Outbox& out, int side, Vec2 pos);
/// Stadium::yellowCard / redCard (monitor `(dispcard)`): nothing for a disabled player; a
/// second yellow card is a red one.
void give_yellow_card(World& w, Outbox& out, int index);
void give_red_card(World& w, Outbox& out, int index);
/// Referee::awardDropBall (moved out of both penalty areas first).
void award_drop_ball(World& w, Outbox& out, Vec2 pos);
/// Stadium::placePlayersInField: enabled players outside ±57.5 × ±39 onto its boundary.
void place_players_in_field(World& w);
/// Sends `(referee TEXT)` with the current time.
void say(World& w, Outbox& out, std::string text);

// ---- auto mode (§1.7) ----
enum class AutoAction { None, KickOff, GameOver };
/// Stadium::checkAutoMode, to be called by the server once after every step when
/// sp.auto_mode is on: counts connect_wait / kick_off_wait down in before_kick_off and calls
/// kick_off() when due (returns KickOff then), counts game_over_wait in time_over (returns
/// GameOver when the server should write the results and exit). `connected_players` = number
/// of connected player clients. Does nothing (None) without auto_mode.
AutoAction auto_mode_after_step(World& w, Outbox& out, int connected_players);

// ---- small helpers (public for tests and other modules) ----
bool in_penalty_area(const World& w, int side, Vec2 pos);  ///< enlarged by ball_size; 0 = either
Vec2 truncate_to_pitch(Vec2 p);
Vec2 move_out_of_penalty(int side, Vec2 p);  ///< 0 = both areas
Vec2 move_out_of_goal_area(int side, Vec2 p);
/// Cycles of `half_time` / `extra_half_time` seconds (§1.2).
int half_time_cycles(const ServerParams& sp);
int extra_half_time_cycles(const ServerParams& sp);

}  // namespace referee
}  // namespace gliders::sim
