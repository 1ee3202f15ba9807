// Registration of the agent module's teams: one policy (BaseBrain), four configurations.
#include <memory>

#include "gliders/agent/coach_agent.h"
#include "gliders/agent/debug_stream.h"
#include "gliders/agent/decision.h"
#include "gliders/agent/player_agent.h"
#include "gliders/agent/teams.h"

namespace gliders::agent {

namespace {

struct TeamChoice {
  const char* name;
  const char* description;
  HolderEvaluation holder;
  OffBallPositioning positioning;
};

constexpr TeamChoice kTeams[] = {
    {"base", "agent2d-like: chain search rated by tropism (the goal), formation positioning",
     HolderEvaluation::Tropism, OffBallPositioning::Formation},
    {"gliders", "Gliders2012: chain search rated by action-dependent tactics, desirable-state positioning",
     HolderEvaluation::Tactics, OffBallPositioning::DesirableStates},
    {"gliders_holder", "ablation: tactics for the ball holder, formation positioning",
     HolderEvaluation::Tactics, OffBallPositioning::Formation},
    {"gliders_position", "ablation: tropism for the ball holder, desirable-state positioning",
     HolderEvaluation::Tropism, OffBallPositioning::DesirableStates},
};

}  // namespace

std::vector<std::string> team_names() {
  std::vector<std::string> out;
  for (const auto& t : kTeams) out.emplace_back(t.name);
  return out;
}

std::optional<BaseConfig> team_config(std::string_view name) {
  for (const auto& t : kTeams)
    if (name == t.name) {
      BaseConfig cfg;
      cfg.holder = t.holder;
      cfg.positioning = t.positioning;
      if (t.holder == HolderEvaluation::Tactics) {
        // The tactics evaluator takes contested (margin 0) actions aimed at the goal in their
        // half (EvalConfig::attack_risk_x) and rejects the others itself (accepts()): the
        // generator must offer contested candidates there. Tropism keeps the safe-only floor.
        cfg.search.gen.contested_from_x = cfg.search.eval.attack_risk_x;
      }
      return cfg;
    }
  return std::nullopt;
}

namespace {

gliders::server::TeamEntry make_entry(const TeamChoice& t, BaseConfig cfg) {
  gliders::server::TeamEntry e;
  e.name = t.name;
  e.description = t.description;
  // The registry's teams play in the in-process fast mode, which waits for every player:
  // a slow decision cannot miss a cycle there, and a wall-time cap would make the games
  // depend on the machine's load. The node budget alone limits the search.
  cfg.search.time_budget_ms = 0.0;
  e.make_player = [cfg](const gliders::server::MemberSpec& m) -> std::unique_ptr<Client> {
    PlayerConfig pc;
    pc.team = m.team_name;
    pc.goalie = m.goalie;
    pc.version = m.version;
    if (!m.debug_dir.empty()) pc.on_trace = make_debug_file_sink(m.debug_dir);
    return std::make_unique<PlayerAgent>(pc, make_base_brain(cfg));
  };
  e.make_coach = [](const gliders::server::MemberSpec& m) -> std::unique_ptr<Client> {
    CoachConfig cc;
    cc.team = m.team_name;
    cc.version = m.version;
    return std::make_unique<CoachAgent>(cc);
  };
  return e;
}

}  // namespace

void register_teams(gliders::server::TeamRegistry& registry) {
  for (const auto& t : kTeams) registry.add(make_entry(t, *team_config(t.name)));
}

Result<gliders::server::TeamEntry> team_with_formations(std::string_view name, const std::string& key,
                                                        FormationSet formations) {
  for (const auto& t : kTeams)
    if (name == t.name) {
      BaseConfig cfg = *team_config(t.name);
      cfg.formations = std::move(formations);
      auto e = make_entry(t, std::move(cfg));
      e.name = key;
      return e;
    }
  return fail("team", 0, "unknown team '" + std::string(name) + "' (formations apply to the built-in teams)");
}

}  // namespace gliders::agent
