#pragma once
// One game over the network, as `gliders tournament play-game` runs it in a worker process:
// a server in synch + auto mode on a free port block (P players, P+1 trainer, P+2 online coach),
// the left team started first, then the right team, each in its own session (setsid), the
// score read from the rcg file name (rcssserver's `L_3-vs-R_1.rcg`) or the server's output, and
// every process of the game killed by session id at the end, on a crash or when told to stop.
//
// A team is either a built-in registry name (run as 11 `gliders player` + 1 `gliders coach`
// processes, as team/start.sh does) or a directory holding a competition start.sh, run from that
// directory as `./start.sh -h 127.0.0.1 -p P -t NAME`.
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "gliders/core/error.h"

namespace gliders::tournament {

/// True if `spec` names a directory with a start.sh file (a competition team package).
bool is_team_dir(const std::string& spec);

/// The (init NAME) name a team plays under: the registry name, or the directory's base name,
/// restricted to [A-Za-z0-9_-] and 15 characters ("team" if nothing is left).
std::string team_play_name(const std::string& spec);

struct RcgScore {
  std::string left, right;  ///< team names (with the coach name, if any, as rcssserver writes it)
  int score_l = 0, score_r = 0;
  std::optional<int> penalties_l, penalties_r;  ///< penalty shoot-out goals, when written
};
/// Reads the result from an rcssserver rcg/rcl file name such as
/// `20261216120000-L_3-vs-R_1.rcg`, `L_2_4-vs-R_2_3.rcg.gz` (a draw decided on penalties) or a
/// path ending in one. Nullopt for anything else (e.g. incomplete.rcg).
std::optional<RcgScore> parse_rcg_name(const std::string& path);

struct NetGameConfig {
  std::string exe;                  ///< the gliders executable (built-in teams, our server)
  std::string left, right;          ///< team specs (registry name or team directory)
  std::string left_name, right_name;  ///< the names they play under (must differ)
  std::uint64_t seed = 1;           ///< our server's seed (an external server picks its own)
  std::string out;                  ///< game directory: logs and every process's output
  int port = 16000;                 ///< first port block to try; probed upward in steps of 3
  std::string server_cmd;           ///< "" = our `gliders server`; else a shell command line
  std::vector<std::string> options; ///< server::x=y for the server
  double team_start_wait_s = 5;     ///< how long the left start.sh may run before the right starts
  double server_ready_wait_s = 10;  ///< how long the server may take to bind its port
  double team_gone_grace_s = 15;    ///< a team without processes: how long the server may still run
};

struct NetGameResult {
  std::string left, right;  ///< the names as they played: left = the left side of the field
  int score_l = 0, score_r = 0;
  bool swapped = false;     ///< the right team got the left side (it connected first)
  std::string rcg, rcl;
};

/// Plays the game. `stop` (e.g. set by SIGTERM) ends it early with an error; every process the
/// game started is gone when this returns, whatever the outcome.
Result<NetGameResult> play_net_game(const NetGameConfig& cfg, const std::atomic<bool>* stop = nullptr);

}  // namespace gliders::tournament
