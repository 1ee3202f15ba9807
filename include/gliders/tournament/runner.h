#pragma once
// The tournament runner: plays N games of team A against team B, alternating sides (even game
// index: A on the left), game i with seed `seed + i`, each in its own worker process (so a crash
// kills only that game), `jobs` at a time, or as a Slurm job array (slurm.h). Each game's result
// goes to the Store when it ends; a rerun skips recorded games.
//   - Two built-in teams: the worker is `gliders match` (in-process fast mode, deterministic).
//   - A team directory with a start.sh, or an external --server: the worker is
//     `gliders tournament play-game` (netgame.h), a synch-mode game over UDP on 127.0.0.1.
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
  std::string server_cmd;                  ///< external server command line ("" = ours)
  int port_base = 16000;                   ///< network games: job slot k starts probing at base + 3k
  bool slurm = false;                      ///< submit the games as a Slurm job array
  std::vector<std::string> sbatch_args;    ///< extra sbatch options (e.g. --partition=x)
  double slurm_poll_s = 1;                 ///< how often squeue and the result files are checked
  std::string formations_a, formations_b;  ///< built-in teams: formation directories ("" = built-in)
  /// True if the games are played over the network (a team directory or an external server).
  bool network() const;
  /// The command line of game `index`, with its logs in `dir`; `port` for network games.
  std::vector<std::string> game_command(int index, const std::string& dir, int port) const;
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

/// The names team A and team B play under over the network (distinct, see team_play_name).
std::pair<std::string, std::string> play_names(const std::string& team_a, const std::string& team_b);

/// How a game's worker ended, locally (from waitpid) or on Slurm (from its result.json).
struct WorkerExit {
  bool timed_out = false;
  int signal = 0;     ///< killed by this signal (0: exited)
  int exit_code = 0;
  double duration_s = 0;
};
/// The record of game `index` from its worker's exit and its stdout.txt/stderr.txt in `dir`.
GameRecord game_record(const TournamentConfig& cfg, int index, const std::string& dir, const WorkerExit& how);

/// Parses the first line of `gliders match` output "LEFT SL - SR RIGHT" into (SL, SR).
std::optional<std::pair<int, int>> parse_match_score(const std::string& line);

}  // namespace gliders::tournament
