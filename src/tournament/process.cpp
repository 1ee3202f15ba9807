#include "gliders/tournament/process.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace gliders::tournament {

namespace fs = std::filesystem;

Result<pid_t> spawn_process(const std::vector<std::string>& argv_in, const SpawnOptions& opt) {
  if (argv_in.empty()) return fail("spawn", 0, "empty command");
  std::vector<std::string> args = argv_in;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // Everything the child needs is prepared before fork: after it only async-signal-safe calls.
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    const std::string kv = *e;
    const auto eq = kv.find('=');
    if (eq != std::string::npos && opt.env.count(kv.substr(0, eq))) continue;
    env_strings.push_back(kv);
  }
  for (const auto& [k, v] : opt.env) env_strings.push_back(k + "=" + v);
  std::vector<char*> envp;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  const std::string out = opt.stdout_path.empty() ? "/dev/null" : opt.stdout_path;
  const std::string err = opt.stderr_path.empty() ? "/dev/null" : opt.stderr_path;
  const bool search = args[0].find('/') == std::string::npos;
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) return fail("fork", 0, std::strerror(errno));
  if (pid == 0) {
    if (opt.new_session) setsid();
    if (opt.death_signal) {
      prctl(PR_SET_PDEATHSIG, opt.death_signal);
      if (getppid() != parent) _exit(127);
    }
    if (!opt.cwd.empty() && chdir(opt.cwd.c_str()) != 0) _exit(126);
    const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int in = ::open("/dev/null", O_RDONLY);
    if (o < 0 || e < 0 || in < 0) _exit(126);
    dup2(in, 0);
    dup2(o, 1);
    dup2(e, 2);
    // The runner's other descriptors (SQLite, sockets) must not leak into teams.
    for (int fd = 3; fd < 1024; ++fd) close(fd);
    if (search)
      execvpe(argv[0], argv.data(), envp.data());
    else
      execve(argv[0], argv.data(), envp.data());
    _exit(127);
  }
  return pid;
}

std::vector<pid_t> session_members(pid_t sid) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator("/proc", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "stat");
    std::string text;
    std::getline(in, text);
    // pid (comm) state ppid pgrp session ...; comm may hold spaces and parentheses.
    const auto close_paren = text.rfind(')');
    if (close_paren == std::string::npos) continue;
    std::istringstream rest(text.substr(close_paren + 1));
    char state = 0;
    long ppid = 0, pgrp = 0, session = 0;
    if (!(rest >> state >> ppid >> pgrp >> session)) continue;
    if (session == sid && state != 'Z' && state != 'X') out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

bool reap(pid_t pid, int& status) {
  int st = 0;
  pid_t w;
  do {
    w = waitpid(pid, &st, WNOHANG);
  } while (w < 0 && errno == EINTR);
  if (w == pid) {
    status = st;
    return true;
  }
  return w < 0;  // not our child (or already reaped): nothing to wait for
}

void kill_session(pid_t sid, double grace_s) {
  if (sid <= 0) return;
  auto signal_all = [sid](int sig) {
    kill(-sid, sig);
    for (pid_t p : session_members(sid)) kill(p, sig);
  };
  int st = 0;
  signal_all(SIGTERM);
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < grace_s) {
    reap(sid, st);
    if (session_members(sid).empty()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  signal_all(SIGKILL);
  while (waitpid(sid, &st, 0) < 0 && errno == EINTR) {
  }
}

bool udp_ports_free(int port, int count) {
  for (int p = port; p < port + count; ++p) {
    if (p <= 0 || p > 65535) return false;
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    if (fd < 0) return false;
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(p));
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    ::close(fd);
    if (!ok) return false;
  }
  return true;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

}  // namespace gliders::tournament
