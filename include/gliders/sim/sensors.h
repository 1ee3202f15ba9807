#pragma once
// Sensor messages of rcssserver 19 (spec §8): the exact text a player or coach receives,
// generated from the World. Pure functions of the World (plus its `rng_sensor` stream where the
// server draws random numbers); no I/O. The server adapters call the phase functions at the
// times of §1.3/§1.4 and send each Delivery as one datagram (+ the trailing NUL).
//
// Protocol support: players 7..19 (v18 and v19 give identical text; older versions drop the
// parts they never had, §8.2/§8.3). `sensors_support_player_protocol` says which versions the
// text generators serve; the init code must refuse the others. Simplification: hear uses the
// v8+ buffered delivery for every protocol (v7 clients would get theirs after sense_body too).
//
// World fields read: Player kinematics, stamina, counters, view, focus, ear, attention, arm,
// tackle_cycles (` t`), foul_cycles, cards, collision flags, and the KICK state bit for the
// ` k` flag (set by the kick, shown after the next step, as in the rcg).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/sim/simulator.h"
#include "gliders/sim/world.h"

namespace gliders::sim {

bool sensors_support_player_protocol(int protocol);  ///< 7..19
/// The protocol the server serves a client declaring `version`: floor(version).
int protocol_of(double version);

// ---- numbers (§0.3) -------------------------------------------------------------------------

/// A double as rcssserver prints it (iostream defaults: 6 significant digits, `-0` kept).
std::string fmt_num(double v);
/// rcssserver's Quantize: rint(v / q) * q (half-even), v unchanged for q < 1e-10.
double quantize(double v, double q);

// ---- who receives what ----------------------------------------------------------------------

/// One message for one client: players by index 0..21, online coaches by side (0 left, 1 right).
struct Delivery {
  enum class To : std::uint8_t { Player, OnlineCoach };
  To to = To::Player;
  int index = 0;
  std::string text;  ///< without the trailing NUL
};
using Deliveries = std::vector<Delivery>;

// ---- single messages ------------------------------------------------------------------------

/// `(sense_body T ...)` for player `index` (§8.2).
std::string sense_body_message(const World& w, int index);

/// `(see T ...)` for player `index` now (§8.3). Draws from w.rng_sensor (information-level
/// decisions, pointing noise, Gaussian distances). Does not touch the visual counter.
std::string see_message(World& w, int index);

/// `(fullstate T ...)` (§8.5) for player `index`.
std::string fullstate_message(const World& w, int index);

/// Coach visual (§8.6). `coach_side` 0/1 = online coach of the left/right team (opponent names
/// use fixed_teamname), -1 = offline coach (real names). `look` gives the `(ok look T ...)`
/// reply (only the ` t` flag).
std::string see_global_message(const World& w, int coach_side, bool look = false);

/// `(init l 2 before_kick_off)` + server_param, player_param, player types,
/// change_player_type for non-default slots, `(ok synch_see)` for protocol >= 18 (§8.7).
/// `reconnect` gives `(reconnect l MODE)` first instead.
std::vector<std::string> player_init_replies(const World& w, int index, bool reconnect = false);
/// Online coach init replies: `(init l ok)`, params, types, change_player_type, the clang
/// versions of the connected players of its team (§8.7). `side` 0 left / 1 right.
std::vector<std::string> online_coach_init_replies(const World& w, int side);

/// Substitution notifications (§8.8) for the player in slot `changed`: every connected
/// player (v7+) and online coach gets `(change_player_type U T)` (own team) or
/// `(change_player_type U)` (opponents). `goalie_change` gives `(change_player_type U goalie)`.
Deliveries change_player_type_notifications(const World& w, int changed);
/// `(change_player_type U T)` / `(change_player_type U)` as seen by a receiver of `rx_side`.
std::string change_player_type_text(const World& w, int changed, Side rx_side);

// ---- hear (§8.4) ----------------------------------------------------------------------------

/// A player's `(say MSG)` at parse time: queues the message for every enabled player within
/// audio_cut_dist whose ear is open to the speaker's side, a self copy for the speaker, and
/// returns the online coaches' immediate `(hear T (p "TEAM" U) "MSG")`. Messages longer than
/// say_msg_size are dropped (nothing happens; the caller does not count them).
Deliveries player_say(World& w, int speaker, std::string_view msg);
/// The same without the length check and the say counter (the command code did both and put
/// the say in its Outbox): queues the message for the listeners and returns the online
/// coaches' immediate hears.
Deliveries queue_say(World& w, int speaker, std::string_view msg);
/// Offline coach `(say MSG)`: buffered `(hear T coach "MSG")` for every player, immediate
/// `(hear T referee MSG)` for the online coaches.
Deliveries offline_coach_say(World& w, std::string_view msg);
/// A referee announcement, immediately to every connected player and online coach:
/// `(hear T referee MSG)`.
Deliveries referee_say(const World& w, std::string_view msg);
/// The same stamped with `time` (the time of the announcement).
Deliveries referee_say(const World& w, std::string_view msg, int time);
/// An online coach's released freeform/CLang message (§9.2) to its own team's players:
/// `(hear T online_coach_left MSG)`; MSG is the CLang text, e.g. `(freeform "text")`. Players
/// whose `(clang (ver ...))` range excludes `clang_version` get `(unsupported_clang)`.
/// `clang_version` <= 0 means supported by everyone.
Deliveries online_coach_message(const World& w, int coach_side, std::string_view msg,
                                int release_time, int clang_version = 0);
/// The buffered hear messages of `listener` in delivery order (coach, self, players; one
/// full message per team per cycle, §8.4), emptying its buffers. Called right after its
/// sense_body. Draws from w.rng_sensor when several messages compete.
std::vector<std::string> deliver_hears(World& w, int listener);
/// `(ear (on|off) ...)` effect (§4.17). `team` = 0 left, 1 right, -1 both.
void set_ear(World& w, int index, bool on, int team, bool complete, bool partial);
/// The hear capacity refill of one step (§1.5b item 4): +hear_inc up to hear_max for every
/// enabled player. The sense phase calls it; call it directly only if you drive it yourself.
void refill_hear_capacity(World& w);
/// Resets the sensor state of a (re)connecting player: visual counter 0, full hear capacity,
/// empty buffers.
void reset_player_sensors(World& w, int index);

// ---- the per-cycle schedule (§1.3-§1.5c) ----------------------------------------------------

/// The see interval of a player in visual-sender calls: synch-see 1/2/3 (narrow/normal/wide),
/// otherwise in 37.5 ms ticks 2/4/8, halved for low quality (§4.14).
int visual_interval(const Player& p);
/// The full view angle in degrees (synch: 60/120/180, otherwise 45/90/180).
double view_angle_deg(const World& w, const Player& p);

/// Turns what the core left in `out` (simulator.h) into messages, in this order: referee
/// announcements (`(hear T referee MSG)` to every connected player and online coach), says
/// (queued for their listeners, online coaches' immediate hears), substitutions
/// (change_player_type notifications), `(sense_body)` requests (an immediate sense_body).
/// Those four lists are cleared; the rest of `out` (direct replies, byes, compression) is left
/// for the adapter. Call it after every receive phase and after every step, before the sense
/// phase, so that a cycle's referee hears precede its sense_body as on the real server.
Deliveries route_outbox(World& w, Outbox& out);

/// One call of a player's visual sender: counter +1; when it reaches the interval it is reset
/// and the see message is produced. Returns true if a message was appended to `out`.
bool visual_tick(World& w, int index, Deliveries& out);

/// The sense_body phase after a step: hear capacity refill, then for each connected & enabled
/// player (in a w.rng_shuffle order, as the server shuffles) its sense_body, its fullstate if
/// fullstate_l/r is on, its collision flags cleared; then every player's buffered hears.
void sense_body_phase(World& w, Deliveries& out);
/// Synchronous visuals (once per step, synch_see_offset after it): visual_tick for every
/// connected & enabled synch-see player, in a shuffled order.
void synch_visual_phase(World& w, Deliveries& out);
/// Asynchronous visuals (every send_step/4 ms in real time): visual_tick for the others.
void async_visual_phase(World& w, Deliveries& out);
/// Coach visuals (every send_vi_step): see_global to each online coach whose eye is on.
void coach_visual_phase(const World& w, Deliveries& out);

}  // namespace gliders::sim
