// Base vs base in the in-process fast mode: set plays are restarted in time (no drop ball
// after an untaken restart, no free-kick fault), and the game flows (goals, restarts).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

#include <zlib.h>

#include "gliders/agent/teams.h"
#include "gliders/server/match.h"

namespace gliders::agent {
namespace {

std::string read_maybe_gz(const std::string& path) {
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

std::vector<ModeChange> referee_modes(const std::string& rcl) {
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

bool is_restart(const std::string& m) {
  for (const char* p : {"kick_off_", "kick_in_", "corner_kick_", "free_kick_", "goal_kick_", "indirect_free_kick_"})
    if (m.rfind(p, 0) == 0) return true;
  return false;
}

TEST(SetPlayMatch, BaseVsBaseRestartsInTime) {
  const std::string dir = std::filesystem::temp_directory_path() / ("gliders-setplay-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  server::MatchConfig cfg = server::MatchConfig::defaults();
  cfg.sp.half_time = 50;  // 500 cycles per half
  cfg.sp.nr_extra_halfs = 0;
  cfg.sp.penalty_shoot_outs = false;
  cfg.sp.game_log_dir = dir;
  cfg.sp.text_log_dir = dir;
  cfg.seed = 11;
  server::TeamRegistry reg;
  register_teams(reg);
  const auto t0 = std::chrono::steady_clock::now();
  auto r = server::run_team_match(cfg, reg, "base", "base");
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(r.has_value()) << r.error().to_string();
  EXPECT_EQ(r->cycles, 1000);

  std::string rcl_path;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().string().find(".rcl") != std::string::npos) rcl_path = e.path().string();
  ASSERT_FALSE(rcl_path.empty());
  const auto modes = referee_modes(read_maybe_gz(rcl_path));
  ASSERT_FALSE(modes.empty());

  std::map<std::string, int> counts;
  int restarts = 0, late = 0, faults = 0, longest = 0;
  std::string longest_mode;
  for (std::size_t i = 0; i < modes.size(); ++i) {
    const std::string& m = modes[i].mode;
    counts[m.substr(0, m.find_last_of('_'))]++;
    if (m.rfind("free_kick_fault", 0) == 0) ++faults;
    if (!is_restart(m) || i + 1 >= modes.size()) continue;
    ++restarts;
    const int dur = modes[i + 1].time - modes[i].time;
    if (dur > longest) {
      longest = dur;
      longest_mode = m + " at " + std::to_string(modes[i].time);
    }
    if (modes[i + 1].mode.rfind("drop_ball", 0) == 0) ++late;
  }
  std::printf("match %d - %d in %.1f s wall (%.3f ms per player-cycle incl. server); %d restarts, "
              "longest %d cycles (%s), %d became drop balls, %d free-kick faults\n",
              r->score_l, r->score_r, secs, secs * 1000.0 / (r->cycles * 22.0), restarts, longest,
              longest_mode.c_str(), late, faults);
  for (const auto& [k, v] : counts) std::printf("  %s: %d\n", k.c_str(), v);
  EXPECT_GT(restarts, 0);
  EXPECT_EQ(late, 0);
  EXPECT_EQ(faults, 0);
  EXPECT_LT(longest, cfg.sp.drop_ball_time);
  if (!::testing::Test::HasFailure()) std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gliders::agent
