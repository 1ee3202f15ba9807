#pragma once
// Shared by the match e2e tests: a shortened fast-mode match configuration, its rcl's
// referee messages, and the summary of how the restarts went.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include "gliders/server/match.h"

namespace gliders::agent::testing {

/// A fresh directory for one test's logs (named after the test and the process).
inline std::string match_log_dir(const std::string& name) {
  const std::string dir = std::filesystem::temp_directory_path() / ("gliders-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

/// `cycles` cycles in two halves, no extra time or penalties, logs into `dir`.
inline server::MatchConfig short_match_config(int cycles, const std::string& dir, std::uint64_t seed) {
  server::MatchConfig cfg = server::MatchConfig::defaults();
  cfg.sp.half_time = cycles / 20;  // seconds of 10 cycles: cycles / 2 per half
  cfg.sp.nr_normal_halfs = 2;
  cfg.sp.nr_extra_halfs = 0;
  cfg.sp.penalty_shoot_outs = false;
  cfg.sp.game_log_dir = dir;
  cfg.sp.text_log_dir = dir;
  cfg.seed = seed;
  return cfg;
}

/// A log file, gzip-compressed or plain; empty if it cannot be read.
inline std::string read_maybe_gz(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return {};
  std::string out;
  char buf[1 << 15];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return out;
}

struct ModeChange {
  int time = 0;
  std::string mode;
};

/// The referee's messages of an rcl, in order.
inline std::vector<ModeChange> referee_modes(const std::string& rcl) {
  std::vector<ModeChange> out;
  std::istringstream in(rcl);
  std::string line;
  while (std::getline(in, line)) {
    const auto p = line.find("(referee ");
    if (p == std::string::npos) continue;
    ModeChange m;
    m.time = std::stoi(line.substr(0, line.find(',')));
    m.mode = line.substr(p + 9, line.find(')', p) - p - 9);
    out.push_back(m);
  }
  return out;
}

inline bool is_restart(const std::string& m) {
  for (const char* p : {"kick_off_", "kick_in_", "corner_kick_", "free_kick_", "goal_kick_", "indirect_free_kick_"})
    if (m.rfind(p, 0) == 0) return true;
  return false;
}

/// How the restarts of a match went (the done-when criteria: none late, no fault).
struct RestartSummary {
  int restarts = 0;
  int late = 0;    ///< restarts that ended in a drop ball
  int faults = 0;  ///< free-kick faults
  int longest = 0;
  std::string longest_mode;          ///< "<mode> at <cycle>"
  std::map<std::string, int> counts;  ///< referee messages by kind (side suffix dropped)
};

/// Summarises `modes`; prints each fault and each late restart as it finds them.
inline RestartSummary summarise_restarts(const std::vector<ModeChange>& modes) {
  RestartSummary r;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const std::string& m = modes[i].mode;
    r.counts[m.substr(0, m.find_last_of('_'))]++;
    if (m.rfind("free_kick_fault", 0) == 0) {
      ++r.faults;
      std::printf("  fault: %s at %d after %s at %d\n", m.c_str(), modes[i].time, i > 0 ? modes[i - 1].mode.c_str() : "",
                  i > 0 ? modes[i - 1].time : 0);
    }
    if (!is_restart(m) || i + 1 >= modes.size()) continue;
    ++r.restarts;
    const int dur = modes[i + 1].time - modes[i].time;
    if (dur > r.longest) {
      r.longest = dur;
      r.longest_mode = m + " at " + std::to_string(modes[i].time);
    }
    if (modes[i + 1].mode.rfind("drop_ball", 0) == 0) {
      ++r.late;
      std::printf("  stuck: %s at %d, then %s at %d\n", m.c_str(), modes[i].time, modes[i + 1].mode.c_str(), modes[i + 1].time);
    }
  }
  std::printf("%d restarts, longest %d cycles (%s), %d became drop balls, %d free-kick faults\n", r.restarts, r.longest,
              r.longest_mode.c_str(), r.late, r.faults);
  for (const auto& [k, v] : r.counts) std::printf("  %s: %d\n", k.c_str(), v);
  return r;
}

/// Every set play restarted in time: none became a drop ball or lasted drop_ball_time, no
/// free-kick fault.
inline void expect_restarts_in_time(const RestartSummary& r, int drop_ball_time) {
  EXPECT_GT(r.restarts, 0);
  EXPECT_EQ(r.late, 0);
  EXPECT_EQ(r.faults, 0);
  EXPECT_LT(r.longest, drop_ball_time) << r.longest_mode;
}

}  // namespace gliders::agent::testing
