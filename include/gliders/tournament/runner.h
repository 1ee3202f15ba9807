#pragma once
// The tournament runner: plays N games of team A against team B, alternating sides (even game
// index: A on the left), game i with seed `seed + i`, each in its own worker process (the
// `gliders match` subcommand of the same executable, so a crash kills only that game), `jobs`
// at a time. Each game's result goes to the Store when it ends; a rerun skips recorded games.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/tournament/stats.h"
#include "gliders/tournament/store.h"

namespace gliders::tournament {

struct TournamentConfig {
  std::string team_a, team_b;
  int games = 10;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::string out = "tournament";          ///< DIR: results.sqlite and games/
  std::vector<std::string> options;        ///< server::x=y / player::x=y, passed to every game
  double game_timeout_s = 600;             ///< a game running longer is killed and recorded failed
  std::optional<SprtParams> sprt;          ///< stop early once the SPRT decides
  std::string exe;                         ///< the gliders executable the workers run
  /// The parameters that identify the tournament in its store (not jobs, timeout or output form).
  std::map<std::string, std::string> identity() const;
};

struct Progress {
  int done = 0, total = 0;  ///< recorded games (ok + failed) out of `games`
  Summary summary;
  double eta_s = -1;        ///< estimated seconds left (-1: unknown yet)
  const GameRecord* last = nullptr;  ///< the game that just ended
};

struct TournamentResult {
  Summary summary;
  std::optional<SprtResult> sprt;
  bool stopped_early = false;
  std::vector<GameRecord> games;
};

/// Summary (+ SPRT) of recorded games.
TournamentResult evaluate(std::vector<GameRecord> games, const std::optional<SprtParams>& sprt);

/// Runs (or resumes) the tournament. `on_progress` is called after every game that ends.
Result<TournamentResult> run_tournament(const TournamentConfig& cfg,
                                        const std::function<void(const Progress&)>& on_progress = {});

/// Parses the first line of `gliders match` output "LEFT SL - SR RIGHT" into (SL, SR).
std::optional<std::pair<int, int>> parse_match_score(const std::string& line);

}  // namespace gliders::tournament
