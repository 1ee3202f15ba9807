#pragma once
// The engine API used by the server adapters (UDP server, in-process fast mode) and by the
// conformance tool. Pure: the World and the Outbox are the only things touched.
//
// One cycle = receive phase (apply_player_datagram / apply_coach_datagram for every datagram,
// in arrival order) then step(). The sensor phase (sense_body, see, hear) is done by the
// adapters with include/gliders/sim/sensors.h after step().
#include <string>
#include <string_view>
#include <vector>

#include "gliders/sim/commands.h"
#include "gliders/sim/world.h"

namespace gliders::sim {

/// A referee announcement: `(referee MODE)` in the rcl and `(hear T referee MODE)` to players.
struct RefereeMessage {
  int time = 0;
  int stoppage_time = 0;
  std::string text;  ///< e.g. "kick_off_l", "goal_l_1", "yellow_card_r_5"
};

/// A player's say, to be delivered after the next sense_body (sensors decide who hears it).
struct SayMessage {
  int time = 0;
  int speaker = 0;   ///< player index
  std::string text;
};

/// Messages produced by the core for delivery by the adapters.
struct Outbox {
  /// Immediate replies to one player (index, text without NUL), e.g. "(error illegal_command_form)".
  std::vector<std::pair<int, std::string>> to_player;
  /// Immediate replies to an online coach (team 0 left / 1 right).
  std::vector<std::pair<int, std::string>> to_coach;
  /// Messages to everybody connected (players, coaches, monitors as the adapters see fit),
  /// e.g. change_player_type notifications are produced by the sensors code from `substitutions`.
  std::vector<RefereeMessage> referee;
  std::vector<SayMessage> says;
  /// Players whose type changed (index), in order: the sensors/adapters send change_player_type.
  std::vector<int> substitutions;
  /// Players that asked for (sense_body) now (index): the adapter sends one immediately.
  std::vector<int> sense_body_requests;
  /// Players that sent (bye) (index): the adapter disconnects them.
  std::vector<int> byes;
  /// Players that asked for compression (index, level).
  std::vector<std::pair<int, int>> compression;

  void clear() { *this = Outbox{}; }
};

/// Receive phase: parses `text` (one datagram of the player in slot `player_index`) and
/// executes each command as it is parsed (§1.5a, §4): kick/tackle/catch/move immediately,
/// dashes stored for the next step, turns pending. Replies go to `out`.
void apply_player_datagram(World& w, int player_index, std::string_view text, Outbox& out);

/// Executes already parsed commands (as apply_player_datagram without the parse).
void apply_player_command(World& w, int player_index, const Command& cmd, Outbox& out);

/// The simulation step (§1.5b): stored dashes, flag resets, movement and collisions (per play
/// mode), time/stoppage counters, the referees' analysis, stamina, catch ban, transient state
/// bits. The state bits of the step's show are in the World right after this returns; they
/// are reduced at the start of the next step (call `reset_transient_state` after writing the
/// show if the adapter writes logs in between; step() does it itself at its beginning).
void step(World& w, Outbox& out);

/// Announces a play-mode change the way the referee does (`(referee MODE)` message + mode).
/// Physics code uses it only where rcssserver's physics changes the mode itself (none in
/// play); exposed for the referee and tests.
void announce(World& w, Outbox& out, std::string text);

}  // namespace gliders::sim
