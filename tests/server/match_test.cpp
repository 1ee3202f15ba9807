// Fast mode: a whole match with scripted clients, the logs it writes, and determinism.
#include "gliders/server/match.h"
#include "gliders/log/rcg_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "gliders/log/rcg.h"
#include "gliders/log/rcl.h"
#include "scripted_clients.h"

namespace gliders::server {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("gliders_server_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

MatchConfig short_config(const fs::path& dir, std::uint64_t seed, int half_time_s = 20) {
  MatchConfig c = MatchConfig::defaults();
  c.seed = seed;
  c.sp.half_time = half_time_s;
  c.sp.kick_off_wait = 10;
  c.sp.game_over_wait = 5;
  c.sp.nr_extra_halfs = 0;  // a draw ends the game (no extra time, no penalties)
  c.sp.penalty_shoot_outs = false;
  c.sp.game_log_dir = dir.string();
  c.sp.text_log_dir = dir.string();
  return c;
}

TEST(FastMatch, ShortMatchWritesLogs) {
  const fs::path dir = fresh_dir("short");
  auto r = run_match(short_config(dir, 11), testing::scripted_match_clients("Alpha", "Beta"));
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(r->team_l, "Alpha");
  EXPECT_EQ(r->team_r, "Beta");
  EXPECT_EQ(r->cycles, 400);
  // File names as the real server's: [DATE]LEFT_SCORE-vs-RIGHT_SCORE.rcg, date from the config.
  const std::string expect_name = "20260101000000-Alpha_" + std::to_string(r->score_l) + "-vs-Beta_" +
                                  std::to_string(r->score_r);
  EXPECT_EQ(fs::path(r->logs.rcg).filename().string(), expect_name + ".rcg");
  EXPECT_EQ(fs::path(r->logs.rcl).filename().string(), expect_name + ".rcl");
  EXPECT_FALSE(fs::exists(dir / "incomplete.rcg"));

  auto game = log::read_rcg(r->logs.rcg);
  ASSERT_TRUE(game) << game.error().to_string();
  EXPECT_EQ(game->format, log::Format::V6);
  EXPECT_EQ(game->player_types.size(), 18u);
  ASSERT_FALSE(game->frames.empty());
  EXPECT_EQ(game->frames.front().cycle, 1);
  EXPECT_EQ(game->frames.back().cycle, 400);
  EXPECT_EQ(game->playmodes.front().name, "kick_off_l");
  EXPECT_EQ(game->playmodes.back().name, "time_over");
  EXPECT_EQ(game->team_l(), "Alpha");
  EXPECT_EQ(game->team_r(), "Beta");
  EXPECT_EQ(game->final_score(), std::make_pair(r->score_l, r->score_r));
  // No show for the half-time cycle (§10.1), every other cycle present.
  const auto missing = game->missing_cycles();
  EXPECT_EQ(missing, std::vector<int>{200});
  // All 22 players connected in every show.
  for (const auto& p : game->frames.back().players) EXPECT_TRUE(p.connected());
  ASSERT_FALSE(game->msgs.empty());
  EXPECT_EQ(game->msgs.back().text, "(result 202601010000 Alpha_" + std::to_string(r->score_l) + "-vs-Beta_" +
                                        std::to_string(r->score_r) + ")");

  auto rcl = log::read_rcl(r->logs.rcl);
  ASSERT_TRUE(rcl) << rcl.error().to_string();
  int inits = 0, referee_kickoffs = 0, dones = 0;
  for (const auto& l : rcl->lines) {
    if (l.kind == log::RclLine::Kind::Recv && l.message.rfind("(init ", 0) == 0) ++inits;
    if (l.kind == log::RclLine::Kind::Referee && (l.message == "kick_off_l" || l.message == "kick_off_r")) ++referee_kickoffs;
    if (l.kind == log::RclLine::Kind::Recv && l.message.find("(done)") != std::string::npos) ++dones;
  }
  EXPECT_EQ(inits, 24);  // 22 players + 2 coaches
  EXPECT_GE(referee_kickoffs, 2);
  EXPECT_GT(dones, 22 * 400);
  fs::remove_all(dir);
}

TEST(FastMatch, SameSeedSameBytesOtherSeedDiffers) {
  // One directory for all three runs: the directory is part of the logged server_param.
  const fs::path dir = fresh_dir("det");
  auto play = [&](std::uint64_t seed) {
    auto r = run_match(short_config(dir, seed, 10), testing::scripted_match_clients("Alpha", "Beta"));
    EXPECT_TRUE(r);
    std::pair<std::string, std::string> bytes;
    if (!r) return bytes;
    bytes = {log::read_file(r->logs.rcg).value(), log::read_file(r->logs.rcl).value()};
    fs::remove(r->logs.rcg);
    fs::remove(r->logs.rcl);
    return bytes;
  };
  const auto a = play(42), b = play(42), c = play(43);
  ASSERT_GT(a.first.size(), 100000u);
  EXPECT_TRUE(a.first == b.first) << "same seed gave different rcg bytes";
  EXPECT_TRUE(a.second == b.second) << "same seed gave different rcl bytes";
  EXPECT_FALSE(a.first == c.first) << "another seed gave the same rcg";
  fs::remove_all(dir);
}

TEST(FastMatch, FullMatch6000Cycles) {
  const fs::path dir = fresh_dir("full");
  MatchConfig c = short_config(dir, 2026, 300);  // default half_time: 3000 cycles per half
  auto r = run_match(c, testing::scripted_match_clients("Alpha", "Beta"));
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(r->cycles, 6000);
  auto game = log::read_rcg(r->logs.rcg);
  ASSERT_TRUE(game) << game.error().to_string();
  EXPECT_EQ(game->frames.back().cycle, 6000);
  EXPECT_EQ(game->missing_cycles(), std::vector<int>{3000});
  EXPECT_EQ(game->final_score(), std::make_pair(r->score_l, r->score_r));
  // The scripted players do reach and kick the ball.
  int kicks = 0;
  for (const auto& p : game->frames.back().players) kicks += p.counters.kick;
  EXPECT_GT(kicks, 0);
  fs::remove_all(dir);
}

TEST(FastMatch, CompressedLogs) {
  const fs::path dir = fresh_dir("gz");
  MatchConfig c = short_config(dir, 5, 5);
  c.sp.game_log_compression = 6;
  c.sp.text_log_compression = 6;
  auto r = run_match(c, testing::scripted_match_clients("Alpha", "Beta", false));
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(fs::path(r->logs.rcg).extension(), ".gz");
  auto game = log::read_rcg(r->logs.rcg);
  ASSERT_TRUE(game) << game.error().to_string();
  EXPECT_EQ(game->frames.back().cycle, 100);
  auto rcl = log::read_rcl(r->logs.rcl);
  ASSERT_TRUE(rcl) << rcl.error().to_string();
  fs::remove_all(dir);
}

TEST(FastMatch, TeamRegistryMatch) {
  TeamRegistry reg;
  reg.add(TeamEntry{"scripted", "test fixture",
                    [](const MemberSpec& m) { return std::make_unique<testing::ScriptedPlayer>(m.team_name, m.unum, m.goalie); },
                    [](const MemberSpec& m) { return std::make_unique<testing::ScriptedCoach>(m.team_name); }});
  const fs::path dir = fresh_dir("reg");
  auto r = run_team_match(short_config(dir, 3, 5), reg, "scripted", "scripted");
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(r->team_l, "scripted");
  EXPECT_EQ(r->team_r, "scripted_2");
  EXPECT_FALSE(run_team_match(short_config(dir, 3, 5), reg, "scripted", "nope"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gliders::server
