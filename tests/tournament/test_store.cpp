#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "gliders/tournament/store.h"

using namespace gliders::tournament;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / "gliders-tour" / name / std::to_string(getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
GameRecord game(int i, int a, int b, bool ok = true) {
  GameRecord g;
  g.index = i;
  g.seed = 100 + static_cast<std::uint64_t>(i);
  g.team_a = std::string("team-a");
  g.team_b = std::string("team-b");
  g.a_left = i % 2 == 0;
  g.score_a = a;
  g.score_b = b;
  g.duration_s = 1.5;
  g.rcg = "x.rcg";
  g.ok = ok;
  if (!ok) g.reason = "worker killed by signal 9";
  return g;
}
}  // namespace

TEST(Store, WalModeAndRoundTrip) {
  const fs::path d = temp_dir("rt");
  const std::map<std::string, std::string> params = {{"team_a", "A"}, {"games", "4"}};
  {
    auto s = Store::open((d / "r.sqlite").string(), params);
    ASSERT_TRUE(s) << s.error().to_string();
    EXPECT_EQ((*s)->journal_mode(), "wal");
    ASSERT_TRUE((*s)->put(game(1, 2, 0)));
    ASSERT_TRUE((*s)->put(game(0, 0, 1)));
    ASSERT_TRUE((*s)->put(game(3, 0, 0, false)));
  }
  auto s = Store::open((d / "r.sqlite").string(), params);  // resume with the same parameters
  ASSERT_TRUE(s) << s.error().to_string();
  auto gs = (*s)->games();
  ASSERT_TRUE(gs);
  ASSERT_EQ(gs->size(), 3u);
  EXPECT_EQ((*gs)[0].index, 0);
  EXPECT_EQ((*gs)[1].index, 1);
  EXPECT_EQ((*gs)[1].score_a, 2);
  EXPECT_EQ((*gs)[1].goal_diff(), 2);
  EXPECT_FALSE((*gs)[1].a_left);
  EXPECT_EQ((*gs)[1].seed, 101u);
  EXPECT_EQ((*gs)[1].rcg, "x.rcg");
  EXPECT_TRUE((*gs)[1].ok);
  EXPECT_FALSE((*gs)[2].ok);
  EXPECT_EQ((*gs)[2].reason, "worker killed by signal 9");
  // Re-putting a game replaces it rather than duplicating it.
  ASSERT_TRUE((*s)->put(game(3, 1, 1)));
  gs = (*s)->games();
  ASSERT_EQ(gs->size(), 3u);
  EXPECT_TRUE((*gs)[2].ok);
  fs::remove_all(d);
}

TEST(Store, RefusesDifferentParameters) {
  const fs::path d = temp_dir("mm");
  ASSERT_TRUE(Store::open((d / "r.sqlite").string(), {{"team_a", "A"}, {"games", "4"}}));
  auto changed = Store::open((d / "r.sqlite").string(), {{"team_a", "A"}, {"games", "5"}});
  ASSERT_FALSE(changed);
  EXPECT_NE(changed.error().what.find("games"), std::string::npos);
  auto extra = Store::open((d / "r.sqlite").string(), {{"team_a", "A"}, {"games", "4"}, {"seed", "2"}});
  ASSERT_FALSE(extra);
  EXPECT_NE(extra.error().what.find("seed"), std::string::npos);
  auto missing = Store::open((d / "r.sqlite").string(), {{"team_a", "A"}});
  EXPECT_FALSE(missing);
  EXPECT_TRUE(Store::open((d / "r.sqlite").string(), {{"team_a", "A"}, {"games", "4"}}));
  fs::remove_all(d);
}
