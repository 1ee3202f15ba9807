#pragma once
// Opponent heterogeneous types, estimated by the online coach from see_global.
//
// Why player_decay: the server moves a player by its velocity and then multiplies the velocity
// by the type's player_decay, so two consecutive exact (coach) observations give
// decay = |vel(t+1)| / |pos(t+1) - pos(t)|, whatever the dash, the noise or the stamina. The
// hetero types' decays are random and distinct, so the median of these ratios names the type;
// the observed top speed must also be reachable by it (player_speed_max). Collisions, tackles
// and moves break the relation for a cycle: the median ignores them.
//
// The coach tells its players with a freeform message (only allowed outside play_on) in
// agent2d's form, so helios-base coaches and players understand it too: "(pt " + 11
// characters + ")", the type of opponent 1..11 as 'A' + id, or '-' for unknown.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/player_type.h"
#include "gliders/core/vec2.h"

namespace gliders::agent {

class TypeEstimator {
 public:
  /// Feeds one observation of player `unum` (1..11) at `cycle` (field frame; exact coach data).
  void observe(int cycle, int unum, Vec2 pos, Vec2 vel);
  /// The player's type changed (change_player_type broadcast): forget its samples.
  void reset(int unum);
  /// The type id for `unum`, or -1 while the samples do not name one type clearly.
  int estimate(int unum, const std::vector<PlayerType>& types) const;
  std::array<int, 12> estimates(const std::vector<PlayerType>& types) const;
  int samples(int unum) const;
  /// Median of the decay ratios so far (-1 without samples); for diagnostics.
  double median_decay(int unum) const;

  static constexpr int kMinSamples = 8;

 private:
  struct Track {
    int last_cycle = -1;
    Vec2 last_pos;
    std::vector<double> decay_ratios;
    std::vector<double> steps;  ///< |pos(t+1) - pos(t)| of the accepted samples
  };
  std::array<Track, 12> tracks_{};
};

/// The coach's freeform text for estimated types (index 1..11, -1 unknown): "(pt ABC-...)".
std::string encode_opponent_types(const std::array<int, 12>& types);
/// Finds an opponent-types item in a heard coach message (e.g. `(freeform "(pt ---K-----F-)")`).
std::optional<std::array<int, 12>> decode_opponent_types(std::string_view message);

}  // namespace gliders::agent
