#pragma once
// Child processes of the tournament: started in their own session (setsid) so that a team's
// start.sh and every player it backgrounds can be found and killed together, by session id,
// without touching anything else on the machine.
#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

#include "gliders/core/error.h"

namespace gliders::tournament {

struct SpawnOptions {
  std::string cwd;               ///< working directory ("" = inherit)
  std::string stdout_path, stderr_path;  ///< "" = /dev/null
  bool new_session = true;       ///< setsid(): the child leads its own session and process group
  int death_signal = 0;          ///< prctl(PR_SET_PDEATHSIG) signal (0 = none)
  std::map<std::string, std::string> env;  ///< added to (or replacing in) the inherited environment
};

/// fork + exec of argv[0] (a path; no PATH search unless it has no '/').
Result<pid_t> spawn_process(const std::vector<std::string>& argv, const SpawnOptions& opt);

/// The live (non-zombie) processes whose session id is `sid`, from /proc.
std::vector<pid_t> session_members(pid_t sid);

/// Kills a session: SIGTERM to its process group and every member, up to `grace_s` for them to
/// go, then SIGKILL to whatever is left. Reaps `sid` itself if it is our child.
void kill_session(pid_t sid, double grace_s = 1.0);

/// Non-blocking waitpid: true (and the status) once `pid` has ended.
bool reap(pid_t pid, int& status);

/// True if the UDP ports [port, port + count) can be bound on every address right now.
bool udp_ports_free(int port, int count = 3);

/// Single-quotes `s` for /bin/sh.
std::string shell_quote(const std::string& s);

}  // namespace gliders::tournament
