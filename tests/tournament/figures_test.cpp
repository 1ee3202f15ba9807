// Match figures in tournaments: from a game's rcg per team, through the store (also one written
// before the figures existed), to the per-team means with CIs and the report's plots.
#include "gliders/tournament/figures.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "gliders/tournament/report.h"
#include "gliders/tournament/store.h"

namespace gliders::tournament {
namespace {

namespace fs = std::filesystem;

const std::string kFullMatch = std::string(GLIDERS_FIXTURES) + "/rcg/full-v6-match.rcg.gz";

fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / "gliders-figures" / name / std::to_string(getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(Figures, PerTeamFromTheRcgFollowTheSides) {
  if (!fs::exists(kFullMatch)) GTEST_SKIP() << "fixture missing: " << kFullMatch;
  auto left_is_a = game_figures_json(kFullMatch, true);
  auto right_is_a = game_figures_json(kFullMatch, false);
  ASSERT_TRUE(left_is_a) << left_is_a.error().to_string();
  ASSERT_TRUE(right_is_a);
  const auto j1 = nlohmann::json::parse(*left_is_a), j2 = nlohmann::json::parse(*right_is_a);
  // HELIOS_L won 7:1.
  EXPECT_EQ(j1["a"]["goals"].get<double>(), 7);
  EXPECT_EQ(j1["b"]["goals"].get<double>(), 1);
  EXPECT_EQ(j2["a"], j1["b"]);
  EXPECT_EQ(j2["b"], j1["a"]);
  EXPECT_EQ(j1["a"]["stamina_slices"].size(), 20u);
  EXPECT_EQ(j1["a"]["possession_slices"].size(), 20u);
  EXPECT_FALSE(game_figures_json("/nonexistent/x.rcg", true));
}

TEST(Figures, StoreWrittenBeforeTheFiguresIsMigratedAndKeepsItsRows) {
  const fs::path d = temp_dir("migrate");
  const std::string path = (d / "results.sqlite").string();
  {
    // The schema of the stores written before this column existed.
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    const char* sql =
        "CREATE TABLE params(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
        "INSERT INTO params VALUES('team_a', 'A');"
        "CREATE TABLE games(idx INTEGER PRIMARY KEY, seed INTEGER, team_a TEXT, team_b TEXT, a_left INTEGER,"
        " score_a INTEGER, score_b INTEGER, goal_diff INTEGER, duration_s REAL, rcg TEXT, rcl TEXT, status TEXT,"
        " reason TEXT);"
        "INSERT INTO games VALUES(0, 7, 'A', 'B', 1, 2, 1, 1, 3.5, 'x.rcg', 'x.rcl', 'ok', '');";
    ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
  }
  auto s = Store::open(path, {{"team_a", "A"}});
  ASSERT_TRUE(s) << s.error().to_string();
  auto gs = (*s)->games();
  ASSERT_TRUE(gs) << gs.error().to_string();
  ASSERT_EQ(gs->size(), 1u);
  EXPECT_EQ((*gs)[0].score_a, 2);
  EXPECT_TRUE((*gs)[0].stats.empty());
  GameRecord g = (*gs)[0];
  g.stats = R"({"a":{"shots":3},"b":{"shots":1}})";
  ASSERT_TRUE((*s)->put(g));
  s->reset();
  auto again = Store::open(path, {{"team_a", "A"}});  // a second open finds the column there
  ASSERT_TRUE(again) << again.error().to_string();
  gs = (*again)->games();
  ASSERT_TRUE(gs);
  EXPECT_EQ((*gs)[0].stats, g.stats);
  fs::remove_all(d);
}

GameRecord with_figures(int i, double shots_a, double shots_b, double poss_a) {
  GameRecord g;
  g.index = i;
  g.team_a = "A";
  g.team_b = "B";
  g.ok = true;
  nlohmann::json j;
  j["a"] = {{"shots", shots_a}, {"possession", poss_a}, {"stamina_end_mean", 5000 + i},
            {"stamina_slices", std::vector<double>(20, 6000)}, {"possession_slices", std::vector<double>(20, poss_a)}};
  j["b"] = {{"shots", shots_b}, {"possession", 1 - poss_a}, {"stamina_end_mean", 4000},
            {"stamina_slices", std::vector<double>(20, 4000)}, {"possession_slices", std::vector<double>(20, 1 - poss_a)}};
  g.stats = j.dump();
  return g;
}

TEST(Figures, MeansWithCisAndCurvesOverTheGames) {
  std::vector<GameRecord> games = {with_figures(0, 10, 2, 0.6), with_figures(1, 20, 4, 0.4), with_figures(2, 30, 6, 0.5)};
  GameRecord failed;
  failed.index = 3;  // a failed game and a game without figures do not count
  games.push_back(failed);
  GameRecord bare;
  bare.index = 4;
  bare.ok = true;
  games.push_back(bare);
  const auto means = figure_means(games);
  const FigureMeans* shots = nullptr;
  for (const auto& m : means)
    if (m.name == "shots") shots = &m;
  ASSERT_NE(shots, nullptr);
  EXPECT_EQ(shots->a.n, 3);
  EXPECT_DOUBLE_EQ(shots->a.mean, 20);
  EXPECT_DOUBLE_EQ(shots->b.mean, 4);
  EXPECT_LT(shots->a.low, 20);
  EXPECT_GT(shots->a.high, 20);
  const SliceCurves c = slice_curves(games);
  EXPECT_EQ(c.games, 3);
  ASSERT_EQ(c.stamina_a.size(), 20u);
  EXPECT_DOUBLE_EQ(c.stamina_a[7], 6000);
  EXPECT_DOUBLE_EQ(c.stamina_b[7], 4000);
  EXPECT_NEAR(c.possession_a[0], 0.5, 1e-12);
  const auto pg = per_game(games, "possession");
  ASSERT_EQ(pg.size(), 3u);
  EXPECT_DOUBLE_EQ(pg[1].a, 0.4);
}

TEST(Figures, ReportShowsTheMeansAndThePlots) {
  const fs::path d = temp_dir("report");
  {
    auto s = Store::open((d / "results.sqlite").string(), {{"team_a", "A"}, {"team_b", "B"}, {"games", "3"}});
    ASSERT_TRUE(s);
    for (const auto& g : {with_figures(0, 10, 2, 0.6), with_figures(1, 20, 4, 0.4), with_figures(2, 30, 6, 0.5)})
      ASSERT_TRUE((*s)->put(g));
  }
  auto data = load_report_data(d);
  ASSERT_TRUE(data) << data.error().to_string();
  const std::string html = render_report(*data, d);
  EXPECT_NE(html.find("id=\"figures\""), std::string::npos);
  EXPECT_NE(html.find("<tr data-figure=\"shots\"><th>shots</th><td>20.0 ["), std::string::npos) << html;
  for (const char* id : {"possession-games", "stamina-games", "stamina-time", "possession-time"})
    EXPECT_NE(html.find(std::string("id=\"") + id + "\""), std::string::npos) << id;
  // Over match time: 20 slices per curve; over the games: one point per game.
  EXPECT_NE(html.find("data-name=\"A\" data-points=\"20\""), std::string::npos);
  EXPECT_NE(html.find("data-name=\"A possession\" data-points=\"3\""), std::string::npos);
  fs::remove_all(d);
}

}  // namespace
}  // namespace gliders::tournament
