#include "reference_support.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <thread>

#include "e2e_support.h"

namespace fs = std::filesystem;

namespace e2e {

std::optional<fs::path> reference_dir(std::string& why) {
  // GLIDERS_REFERENCE in the environment overrides the configured path (e.g. to see the skip).
  const char* env = std::getenv("GLIDERS_REFERENCE");
  const fs::path ref = env && *env ? fs::path(env) : fs::path(GLIDERS_REFERENCE);
  std::error_code ec;
  for (const char* f : {"rcssserver", "rcg-tool", "helios-base/start.sh", "bin/rcssserver.bin"}) {
    if (!fs::exists(ref / f, ec)) {
      why = "the reference software is absent (" + (ref / f).string() +
            " not found; ../shared/reference holds the real rcssserver, helios-base and librcsc's tools)";
      return std::nullopt;
    }
  }
  return ref;
}

std::optional<fs::path> reference_view(const fs::path& ref, const fs::path& out, std::string& error) {
  const fs::path log = out.string() + ".log";
  const pid_t p = start({"/bin/sh", GLIDERS_SOURCE_DIR "/scripts/reference_view", ref.string(), out.string()}, log);
  const int st = wait_bounded(p, std::chrono::seconds(30));
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
    error = "scripts/reference_view failed: " + read_text(log);
    return std::nullopt;
  }
  return out;
}

bool wait_udp_bound(int port, std::chrono::seconds limit) {
  const auto t0 = std::chrono::steady_clock::now();
  while (free_ports(port, 1, false) == port) {
    if (std::chrono::steady_clock::now() - t0 > limit) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return true;
}

std::vector<std::string> game_options(int port, int half_time, const fs::path& logs) {
  return {"server::port=" + std::to_string(port),
          "server::coach_port=" + std::to_string(port + 1),
          "server::olcoach_port=" + std::to_string(port + 2),
          "server::synch_mode=true",
          "server::auto_mode=true",
          "server::half_time=" + std::to_string(half_time),
          "server::nr_extra_halfs=0",
          "server::penalty_shoot_outs=false",
          "server::game_logging=true",
          "server::text_logging=true",
          "server::game_log_dir=" + logs.string(),
          "server::text_log_dir=" + logs.string()};
}

Session& Session::operator=(Session&& o) noexcept {
  if (this != &o) {
    kill();
    pid = o.pid;
    o.pid = -1;
  }
  return *this;
}

void Session::kill() {
  if (pid <= 0) return;
  ::kill(-pid, SIGKILL);
  ::kill(pid, SIGKILL);
  int st = 0;
  waitpid(pid, &st, WNOHANG);
  pid = -1;
}

std::vector<pid_t> Session::members() const {
  std::vector<pid_t> out;
  if (pid <= 0) return out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string st;
    std::getline(in, st);
    const auto paren = st.rfind(')');
    if (paren == std::string::npos) continue;
    // After ") ": state ppid pgrp session ...
    char state = 0;
    long ppid = 0, pgrp = 0, sid = 0;
    if (std::sscanf(st.c_str() + paren + 1, " %c %ld %ld %ld", &state, &ppid, &pgrp, &sid) != 4) continue;
    if (state == 'Z' || state == 'X') continue;
    if (sid == pid) out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

bool wait_sessions_empty(const std::vector<const Session*>& sessions, std::chrono::seconds limit) {
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    // Reap the session leaders (our children) so that they do not linger as zombies.
    for (const Session* s : sessions) {
      int st = 0;
      if (s->pid > 0) waitpid(s->pid, &st, WNOHANG);
    }
    bool empty = true;
    for (const Session* s : sessions) empty = empty && s->members().empty();
    if (empty) return true;
    if (std::chrono::steady_clock::now() - t0 > limit) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

fs::path only_file(const fs::path& dir, const std::string& suffix) {
  fs::path found;
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      found = e.path();
      ++n;
    }
  }
  return n == 1 ? found : fs::path();
}

}  // namespace e2e
