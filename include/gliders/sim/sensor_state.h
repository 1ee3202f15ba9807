#pragma once
// Per-client sensor bookkeeping kept in the World (visual send counters, hear capacity and
// buffers, ear settings, ...). Owned by the sensor code; World holds one per player/coach.
namespace gliders::sim {

struct PlayerSensorState {
  // Filled in by the sensor implementation.
};

struct CoachSensorState {
  // Filled in by the sensor implementation.
};

}  // namespace gliders::sim
