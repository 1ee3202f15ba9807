#pragma once
// Helpers of the network and Slurm end-to-end tests: processes by PID, bounded waits, the games
// table, and the processes still running with a given text in their command line.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace e2e {

/// fork + exec, stdout and stderr to `out` (append), optionally in a new session.
pid_t start(const std::vector<std::string>& argv, const std::filesystem::path& out, bool new_session = false);
/// Waits up to `limit`; kills the process (and records a test failure) if it runs longer.
int wait_bounded(pid_t pid, std::chrono::seconds limit);
/// SIGTERM, up to 3 s, SIGKILL; reaps it.
void stop(pid_t pid);

struct Row {
  int idx = 0, a_left = 0, score_a = 0, score_b = 0, gd = 0;
  double duration = 0;
  std::string status, reason, rcg;
};
std::vector<Row> rows(const std::filesystem::path& db_path);

/// PIDs of live processes whose command line contains `text` (the test itself excluded).
std::vector<pid_t> processes_with(const std::string& text);

/// A free TCP (tcp = true) or UDP block of `count` ports at or above `from`.
int free_ports(int from, int count, bool tcp);

std::string read_text(const std::filesystem::path& p);

/// A fresh directory $TMPDIR/gliders-TAG-PID, removed with everything below it at the end (made
/// writable again first: tests make read-only copies in it).
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

}  // namespace e2e
