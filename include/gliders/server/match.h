#pragma once
// The in-process fast mode: a whole match with Client objects, no sockets, no sleeps. Each
// think phase the datagrams of the Stadium are handed to the clients in production order, the
// clients' answers are fed back as the receive phase exactly as synch mode over UDP would do.
// Deterministic: same seed + same clients -> byte-identical rcg and rcl.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gliders/core/client.h"
#include "gliders/core/error.h"
#include "gliders/core/params.h"
#include "gliders/server/stadium.h"
#include "gliders/server/teams.h"

namespace gliders::server {

struct MatchConfig {
  ServerParams sp;  ///< fast mode forces synch_mode=true; auto_mode on by default
  PlayerParams pp;
  std::uint64_t seed = 1;
  std::string log_date = "20260101000000-";  ///< fixed date of the file names (see StadiumOptions)
  std::string result_date = "202601010000";
  bool write_logs = true;
  /// Non-empty: the players write their decision debug stream there (MemberSpec::debug_dir).
  std::string debug_dir;
  /// Threads the clients think on within a phase (1: all on the calling thread). The logs do
  /// not depend on it: answers are applied in the same order whatever thread made them.
  int threads = 1;
  /// Measurement only (tests, bench; agents never see it): called after every think phase, before
  /// the next step, with the simulator's state and the clients (in the order given); once more
  /// with `finished` true after the game ended, before the clients are destroyed.
  std::function<void(const sim::World&, std::span<const std::unique_ptr<Client>> clients, bool finished)> observe;
  /// Defaults for a match: synch mode, auto mode, logs into sp.game_log_dir/text_log_dir.
  static MatchConfig defaults();
};

struct MatchResult {
  std::string team_l, team_r;
  int score_l = 0, score_r = 0;
  int cycles = 0;          ///< final World::time
  std::int64_t steps = 0;  ///< simulation steps run (incl. stoppage / before_kick_off steps)
  LogPaths logs;
};

/// Plays a match with `clients` (each connects with its init_message() on its port(), in the
/// vector's order, at the start). Online coaches should come after the players of their team.
Result<MatchResult> run_match(const MatchConfig& config, std::vector<std::unique_ptr<Client>> clients);

/// Builds the 11 players (+ coach) of registry teams `left` and `right` and plays them.
/// The same registry name on both sides gives the right team the name NAME_2.
Result<MatchResult> run_team_match(const MatchConfig& config, const TeamRegistry& registry,
                                   const std::string& left, const std::string& right);

/// The clients of one registry team (players 1..11 with unum 1 as goalie, then the coach).
Result<std::vector<std::unique_ptr<Client>>> make_team(const TeamEntry& team, const std::string& team_name,
                                                       bool left, std::uint64_t match_seed,
                                                       double version = 19.0, const std::string& debug_dir = {});

}  // namespace gliders::server
