#pragma once
// Private helpers shared by the sensor message generators (src/sim/sensors_*.cpp).
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "gliders/core/vec2.h"
#include "gliders/sim/sensors.h"
#include "gliders/sim/world.h"

namespace gliders::sim::sensors_detail {

// rcssserver keeps angles in radians; our World keeps degrees. These mirror its helpers.
inline constexpr double kServerPi = 3.14159265358979323846;
inline constexpr double kRad2Deg = 180.0 / kServerPi;
inline constexpr double kDeg2Rad = kServerPi / 180.0;

inline double normalize_rad(double a) {
  constexpr double two_pi = 2.0 * kServerPi;
  if (std::fabs(a) > two_pi) a = std::fmod(a, two_pi);
  if (a < -kServerPi) a += two_pi;
  if (a > kServerPi) a -= two_pi;
  return a;
}
inline int rad2ideg(double a) { return static_cast<int>(a * kRad2Deg); }               // truncated
inline int rad2ideg_round(double a) { return static_cast<int>(std::rint(a * kRad2Deg)); }  // half-even
inline double th(Vec2 v) { return (v.x == 0.0 && v.y == 0.0) ? 0.0 : std::atan2(v.y, v.x); }

/// The "k" flag of see / see_global / fullstate: the player issued a kick command (successful
/// or not) that the last step has taken into account. The KICK state bit is exactly that: set
/// at the kick, shown by the next step, removed by the step after (rcg STATE, Appendix C).
inline bool kicked(const Player& p) { return (p.state & state::kKick) != 0; }

/// Body / head direction of a player in radians.
inline double body_rad(const Player& p) { return p.body * kDeg2Rad; }
inline double neck_rad(const Player& p) { return p.neck * kDeg2Rad; }

/// A landmark (flag or goal) of §2.2.
struct Landmark {
  std::string_view name;  ///< "(f c)" / "(g r)"
  bool goal;
  Vec2 pos;
};
/// The 55 landmarks in the server's order.
const std::array<Landmark, 55>& landmarks();

/// Appends a double / int as the server prints them.
void append_num(std::string& s, double v);
void append_int(std::string& s, int v);

/// The name the receiver uses for the team of `p`: real name for its own team, the fixed
/// team name (if set) for the other team. `rx_side` kNeutral = real names.
std::string team_name_for(const World& w, const Player& p, Side rx_side);
/// "l" / "r".
inline const char* side_letter(Side s) { return s == kRight ? "r" : "l"; }

}  // namespace gliders::sim::sensors_detail
