// Registry names longer than the protocol's 15 characters still play: run_team_match cuts the
// name it sends in (init TEAM ...), so both sides connect (a longer name was refused and the
// game was played, and scored, against an empty side).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "gliders/server/match.h"
#include "scripted_clients.h"

namespace gliders::server {
namespace {

namespace fs = std::filesystem;

TeamEntry scripted(const std::string& name) {
  return TeamEntry{name, "test fixture",
                   [](const MemberSpec& m) { return std::make_unique<testing::ScriptedPlayer>(m.team_name, m.unum, m.goalie); },
                   [](const MemberSpec& m) { return std::make_unique<testing::ScriptedCoach>(m.team_name); }};
}

MatchConfig tiny_config(const fs::path& dir) {
  MatchConfig c = MatchConfig::defaults();
  c.seed = 5;
  c.sp.half_time = 5;
  c.sp.kick_off_wait = 10;
  c.sp.game_over_wait = 5;
  c.sp.nr_extra_halfs = 0;
  c.sp.penalty_shoot_outs = false;
  c.sp.game_log_dir = dir.string();
  c.sp.text_log_dir = dir.string();
  return c;
}

TEST(TeamNames, LongRegistryNamesAreCutToFifteen) {
  TeamRegistry reg;
  reg.add(scripted("gliders_position"));     // 16 characters
  reg.add(scripted("gliders_positionX"));    // same first 15
  const fs::path dir = fs::temp_directory_path() / ("gliders_team_name_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);

  auto r = run_team_match(tiny_config(dir), reg, "gliders_position", "gliders_positionX");
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(r->team_l, "gliders_positio");
  EXPECT_EQ(r->team_r, "gliders_posit_2");  // the cut names collide: the right one gets _2

  auto same = run_team_match(tiny_config(dir), reg, "gliders_position", "gliders_position");
  ASSERT_TRUE(same) << same.error().to_string();
  EXPECT_EQ(same->team_l, "gliders_positio");
  EXPECT_EQ(same->team_r, "gliders_posit_2");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gliders::server
