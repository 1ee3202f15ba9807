// Dash power without the ball (see stamina.h).
#include "gliders/agent/stamina.h"

#include <algorithm>

namespace gliders::agent {

double positioning_dash_power(const Scene& s, const InterceptTable& table, bool& recovering,
                              const StaminaDef& def) {
  const double max_power = s.sp.max_dash_power;
  // no capacity left: recovery has stopped, so whatever is left may as well be used
  if (s.sp.stamina_capacity >= 0.0 && s.self.capacity <= 1.0)
    return std::clamp(s.self.stamina + s.self_type.extra_stamina, 0.0, max_power);
  const double share = s.self.stamina / std::max(1.0, s.sp.stamina_max);
  if (share < def.recover_below) recovering = true;
  else if (share > def.recover_until) recovering = false;

  const double inc = s.self_type.stamina_inc_max * s.self.recovery;  // recovered per cycle
  const int ours = std::min(table.self.steps, table.teammate.steps);
  const bool their_ball = table.opponent.steps < ours;
  // a defender the ball has passed (or is about to pass) in our half runs back at full speed
  const bool beaten = their_ball && s.ball.pos.x < 0.0 && s.ball.pos.x < s.self.pos.x + def.urgent_back &&
                      s.self.pos.x > s.ball.pos.x - 2.0 && s.self.pos.x < 0.0;
  if (beaten && !recovering) return max_power;
  // their ball deep in our half: every defender's step late is an attacker free in our box
  if (their_ball && s.ball.pos.x < def.danger_x && !recovering) return max_power;
  if (recovering) return std::max(0.0, inc - def.recover_pace);
  if (s.offside_line_x > 0.0 && s.self.pos.x > s.offside_line_x) return max_power;  // back onside
  const bool teammate_holds = table.teammate.steps == 0 && s.ball.dist_from_self < 20.0;
  if (teammate_holds) return std::min(inc * def.support_pace, max_power);
  const bool safely_ours = table.self.steps + 6 < table.opponent.steps && table.teammate.steps + 6 < table.opponent.steps;
  if (s.ball.pos.x > 25.0 && s.ball.pos.x > s.self.pos.x + 10.0 && safely_ours)
    return std::clamp(inc * def.idle_pace, 0.1 * max_power, max_power);
  return std::min(inc * def.calm_pace, max_power);
}

}  // namespace gliders::agent
