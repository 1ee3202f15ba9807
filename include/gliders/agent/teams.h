#pragma once
// The agent module's teams for the team registry (see gliders/server/teams.h):
//   "base"  -- PlayerAgent with the base decision policy (decision.h) and the CoachAgent.
#include "gliders/server/teams.h"

namespace gliders::agent {

void register_teams(gliders::server::TeamRegistry& registry);

}  // namespace gliders::agent
