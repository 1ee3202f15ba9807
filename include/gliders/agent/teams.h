#pragma once
// The agent module's teams for the team registry (see gliders/server/teams.h). All are the
// PlayerAgent with the base decision policy (decision.h) and the CoachAgent; they differ only
// in BaseConfig (how the ball holder rates its chains, how the others position):
//   "base"             -- tropism (agent2d) + formation positioning
//   "gliders"          -- tactics (Gliders2012) + desirable-state positioning
//   "gliders_holder"   -- tactics + formation        (ablation: the holder evaluation alone)
//   "gliders_position" -- tropism + desirable states (ablation: the positioning alone)
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/agent/decision.h"
#include "gliders/server/teams.h"

namespace gliders::agent {

void register_teams(gliders::server::TeamRegistry& registry);

/// The names above, in that order.
std::vector<std::string> team_names();
/// The policy configuration of a team by name; nullopt for an unknown name.
std::optional<BaseConfig> team_config(std::string_view name);

/// The registry entry of team `name` (one of the above) whose players position with
/// `formations` instead of the built-in ones (`gliders match --formations DIR`); registered
/// under `key` (the name the match plays it under). Fails for an unknown name.
Result<gliders::server::TeamEntry> team_with_formations(std::string_view name, const std::string& key,
                                                        FormationSet formations);

}  // namespace gliders::agent
