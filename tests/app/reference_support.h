#pragma once
// The reference software (../shared/reference: the real rcssserver, helios-base, librcsc's log
// tools) for end-to-end tests: where it is, a runnable view of it (scripts/reference_view), and
// short synch-mode games with every process started in its own session and stopped by PID.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace e2e {

/// The reference directory (GLIDERS_REFERENCE from the environment, else the configured one), or
/// nullopt (with `why`) when it is absent: tests then GTEST_SKIP.
std::optional<std::filesystem::path> reference_dir(std::string& why);

/// scripts/reference_view REF OUT: OUT holds runnable rcssserver, rcg-tool, helios-base/start.sh.
std::optional<std::filesystem::path> reference_view(const std::filesystem::path& ref, const std::filesystem::path& out,
                                                    std::string& error);

/// Waits until something listens on UDP 127.0.0.1:port (the port can no longer be bound).
bool wait_udp_bound(int port, std::chrono::seconds limit);

/// server::port=P coach_port=P+1 olcoach_port=P+2, synch mode, auto mode, short halves, logs in `logs`.
std::vector<std::string> game_options(int port, int half_time, const std::filesystem::path& logs);

/// A process group started in its own session: killed (SIGKILL to the group) on destruction.
struct Session {
  pid_t pid = -1;
  Session() = default;
  explicit Session(pid_t p) : pid(p) {}
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  Session(Session&& o) noexcept : pid(o.pid) { o.pid = -1; }
  Session& operator=(Session&& o) noexcept;
  ~Session() { kill(); }
  void kill();
  /// Processes of this session still alive (not zombies).
  std::vector<pid_t> members() const;
};

/// Waits until none of `sessions` has a live process; false after `limit`.
bool wait_sessions_empty(const std::vector<const Session*>& sessions, std::chrono::seconds limit);

/// The single file in `dir` whose name ends with `suffix` ("" when none or several).
std::filesystem::path only_file(const std::filesystem::path& dir, const std::string& suffix);

}  // namespace e2e
