#pragma once
// Per-client sensor bookkeeping kept in the World (visual send counters, hear capacity and
// buffers, coach eye, ...). Owned by the sensor code (src/sim/sensors*.cpp); World holds one
// per player slot and one per online coach. Plain values only, so the World stays copyable and
// its evolution deterministic.
#include <string>
#include <vector>

namespace gliders::sim {

/// A player's say waiting in a listener's buffer until its next sense_body (§8.4).
struct QueuedSay {
  int speaker = -1;   ///< player index of the speaker
  std::string text;   ///< the message as said (without quotes)
};

/// A coach message buffered for a player (offline coach `say`: `(hear T coach "MSG")`).
struct QueuedCoachSay {
  std::string sender;  ///< "coach" (offline coach); "online_coach_left"/"_right" for old protocols
  std::string text;
};

struct PlayerSensorState {
  /// Visual send counter (§8.3.1): +1 per call of the visual sender, message due when it
  /// reaches the interval, then reset to 0. Starts at 0 at connection.
  int visual_count = 0;
  /// Hear capacity (§8.4) from teammates / opponents; refilled by hear_inc per step up to
  /// hear_max, spent by hear_decay per full message. Set to hear_max at connection.
  int hear_capacity_team = 1;
  int hear_capacity_opp = 1;
  /// Buffers delivered after the next sense_body, in this order.
  std::vector<QueuedCoachSay> coach_msgs;
  std::vector<std::string> self_msgs;
  /// Other players' says, kept ordered by speaker index (stable for one speaker): the
  /// server keeps them in a multimap keyed by the speaker.
  std::vector<QueuedSay> player_msgs;
};

struct CoachSensorState {
  bool connected = false;  ///< an online coach holds this side
  double version = 18.0;   ///< protocol version of the coach
  bool eye_on = false;     ///< `(eye on)`: see_global every send_vi_step
};

}  // namespace gliders::sim
