#pragma once
// The team registry: team name -> factory of the 11 player Clients and the online coach Client
// of one team. `gliders match --left NAME --right NAME` and run_match() look teams up here.
//
// Header-only on purpose: an agent module registers its teams without linking gliders_server.
// Contract for team providers: a module that provides teams declares, in its own header
//     include/gliders/agent/teams.h:   void gliders::agent::register_teams(gliders::server::TeamRegistry&);
// and the `gliders match` command (src/app/cmd_match.cpp) calls it when that header exists.
// Nothing here is global: each caller builds its own TeamRegistry.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gliders/core/client.h"

namespace gliders::server {

/// What one client of a team is built with.
struct MemberSpec {
  std::string team_name;  ///< the name to send in (init TEAM ...); may differ from the registry
                          ///< name (e.g. "base" vs "base" gives "base" and "base_2")
  int unum = 1;           ///< 1..11 for players, 0 for the online coach
  bool goalie = false;    ///< this player should send (goalie) in its init (unum 1 by default)
  std::uint64_t seed = 0; ///< seed of the client's own random stream (from the match seed,
                          ///< the side and the unum; use Rng(seed) or Rng::derive(seed, ...))
  double version = 19.0;  ///< protocol version the client should declare
  bool left = true;       ///< the side the match expects it on (informative: the server decides)
  std::string debug_dir;  ///< non-empty: write the decision debug stream there (docs/debug-format.md)
};

using ClientFactory = std::function<std::unique_ptr<Client>(const MemberSpec&)>;

struct TeamEntry {
  std::string name;         ///< registry key, e.g. "base"
  std::string description;  ///< one line for --help / `gliders match --list`
  ClientFactory make_player;
  ClientFactory make_coach; ///< may be empty: the team plays without an online coach
};

class TeamRegistry {
 public:
  /// Adds or replaces a team.
  void add(TeamEntry entry) {
    for (auto& e : entries_)
      if (e.name == entry.name) {
        e = std::move(entry);
        return;
      }
    entries_.push_back(std::move(entry));
  }
  const TeamEntry* find(std::string_view name) const {
    for (const auto& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.name);
    std::sort(out.begin(), out.end());
    return out;
  }
  const std::vector<TeamEntry>& entries() const { return entries_; }

 private:
  std::vector<TeamEntry> entries_;
};

}  // namespace gliders::server
