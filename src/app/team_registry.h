#pragma once
// The built-in teams, for the subcommands that play matches (match, bench, tournament).
#include "gliders/server/teams.h"
#if __has_include("gliders/agent/teams.h")
#include "gliders/agent/teams.h"
#define GLIDERS_HAVE_AGENT_TEAMS 1
#endif

namespace gliders::app {

inline server::TeamRegistry build_team_registry() {
  server::TeamRegistry reg;
#ifdef GLIDERS_HAVE_AGENT_TEAMS
  gliders::agent::register_teams(reg);
#endif
  return reg;
}

}  // namespace gliders::app
