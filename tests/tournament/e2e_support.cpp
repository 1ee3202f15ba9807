#include "e2e_support.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace e2e {

pid_t start(const std::vector<std::string>& args, const fs::path& out, bool new_session) {
  std::vector<std::string> a = args;
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  const std::string o = out.string();
  const pid_t pid = fork();
  if (pid == 0) {
    if (new_session) setsid();
    const int fd = ::open(o.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, 1);
      dup2(fd, 2);
    }
    const int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0) dup2(in, 0);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int wait_bounded(pid_t pid, std::chrono::seconds limit) {
  const auto t0 = Clock::now();
  int st = 0;
  while (waitpid(pid, &st, WNOHANG) == 0) {
    if (Clock::now() - t0 > limit) {
      kill(pid, SIGTERM);
      std::this_thread::sleep_for(std::chrono::seconds(2));
      kill(pid, SIGKILL);
      waitpid(pid, &st, 0);
      ADD_FAILURE() << "process ran longer than " << limit.count() << " s";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return st;
}

void stop(pid_t pid) {
  if (pid <= 0) return;
  kill(pid, SIGTERM);
  const auto t0 = Clock::now();
  int st = 0;
  while (waitpid(pid, &st, WNOHANG) == 0) {
    if (Clock::now() - t0 > std::chrono::seconds(3)) {
      kill(pid, SIGKILL);
      waitpid(pid, &st, 0);
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

std::vector<Row> rows(const fs::path& db_path) {
  std::vector<Row> out;
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_path.string().c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return out;
  }
  sqlite3_busy_timeout(db, 2000);
  sqlite3_stmt* q = nullptr;
  if (sqlite3_prepare_v2(db,
                         "SELECT idx, a_left, score_a, score_b, goal_diff, duration_s, status, reason, rcg FROM games "
                         "ORDER BY idx",
                         -1, &q, nullptr) == SQLITE_OK) {
    auto text = [q](int i) {
      const unsigned char* t = sqlite3_column_text(q, i);
      return std::string(t ? reinterpret_cast<const char*>(t) : "");
    };
    while (sqlite3_step(q) == SQLITE_ROW)
      out.push_back({sqlite3_column_int(q, 0), sqlite3_column_int(q, 1), sqlite3_column_int(q, 2),
                     sqlite3_column_int(q, 3), sqlite3_column_int(q, 4), sqlite3_column_double(q, 5), text(6), text(7),
                     text(8)});
  }
  sqlite3_finalize(q);
  sqlite3_close(db);
  return out;
}

std::vector<pid_t> processes_with(const std::string& text) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(name));
    if (pid == getpid()) continue;
    std::ifstream stat(e.path() / "stat");
    std::string st;
    std::getline(stat, st);
    const auto paren = st.rfind(')');
    if (paren != std::string::npos && paren + 2 < st.size() && (st[paren + 2] == 'Z' || st[paren + 2] == 'X')) continue;
    std::string cmd = read_text(e.path() / "cmdline");
    for (char& c : cmd)
      if (c == '\0') c = ' ';
    if (cmd.find(text) != std::string::npos) out.push_back(pid);
  }
  return out;
}

int free_ports(int from, int count, bool tcp) {
  for (int base = from; base + count < 65535; base += count) {
    bool ok = true;
    for (int p = base; p < base + count && ok; ++p) {
      const int fd = socket(AF_INET, tcp ? SOCK_STREAM : SOCK_DGRAM, 0);
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_port = htons(static_cast<std::uint16_t>(p));
      a.sin_addr.s_addr = htonl(INADDR_ANY);
      ok = fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
      if (fd >= 0) ::close(fd);
    }
    if (ok) return base;
  }
  return -1;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TempDir::TempDir(const std::string& tag) {
  path = std::filesystem::temp_directory_path() / ("gliders-" + tag + "-" + std::to_string(getpid()));
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
}

TempDir::~TempDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(path, ec))
    if (e.is_directory(ec)) fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(path, ec);
}

}  // namespace e2e
