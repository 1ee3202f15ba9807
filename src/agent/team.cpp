// Registration of the agent module's teams.
#include <memory>

#include "gliders/agent/coach_agent.h"
#include "gliders/agent/debug_stream.h"
#include "gliders/agent/decision.h"
#include "gliders/agent/player_agent.h"
#include "gliders/agent/teams.h"

namespace gliders::agent {

void register_teams(gliders::server::TeamRegistry& registry) {
  gliders::server::TeamEntry base;
  base.name = "base";
  base.description = "Gliders runtime + world model with the base (agent2d-like) policy and coach";
  base.make_player = [](const gliders::server::MemberSpec& m) -> std::unique_ptr<Client> {
    PlayerConfig cfg;
    cfg.team = m.team_name;
    cfg.goalie = m.goalie;
    cfg.version = m.version;
    if (!m.debug_dir.empty()) cfg.on_trace = make_debug_file_sink(m.debug_dir);
    return std::make_unique<PlayerAgent>(cfg, make_base_brain());
  };
  base.make_coach = [](const gliders::server::MemberSpec& m) -> std::unique_ptr<Client> {
    CoachConfig cfg;
    cfg.team = m.team_name;
    cfg.version = m.version;
    return std::make_unique<CoachAgent>(cfg);
  };
  registry.add(std::move(base));
}

}  // namespace gliders::agent
