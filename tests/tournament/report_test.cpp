// The HTML report: built from a real Store in a temporary directory, then read back as text.
#include "gliders/tournament/report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "gliders/tournament/runner.h"
#include "gliders/tournament/stats.h"
#include "gliders/tournament/store.h"

namespace gliders::tournament {
namespace {

namespace fs = std::filesystem;

class ReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("gliders-report-test-" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // Game i: ok with the given score (team A's goals first), its rcg written into its game dir.
  GameRecord ok_game(int i, int a, int b) {
    GameRecord g;
    g.index = i;
    g.seed = 100 + static_cast<std::uint64_t>(i);
    g.team_a = "gliders";
    g.team_b = "base";
    g.a_left = i % 2 == 0;
    g.score_a = a;
    g.score_b = b;
    g.duration_s = 20 + i;
    g.ok = true;
    const fs::path gd = dir_ / "games" / ("game_000" + std::to_string(i));
    fs::create_directories(gd);
    // A name with a space and a '+': the link must be percent-encoded.
    g.rcg = (gd / ("20260101000000-Gliders " + std::to_string(i) + "+x.rcg")).string();
    std::ofstream(g.rcg) << "ULG6\n";
    return g;
  }

  void write_store(const std::vector<GameRecord>& games) {
    auto store = Store::open((dir_ / "results.sqlite").string(),
                             {{"team_a", "gliders"}, {"team_b", "base"}, {"games", "10"}, {"seed", "100"},
                              {"options", ""}, {"sprt", "none"}});
    ASSERT_TRUE(store) << store.error().to_string();
    for (const auto& g : games) ASSERT_TRUE((*store)->put(g));
  }

  std::string report() {
    auto out = write_report(dir_);
    EXPECT_TRUE(out) << (out ? "" : out.error().to_string());
    if (!out) return {};
    EXPECT_EQ(*out, dir_ / "report.html");
    std::ifstream in(*out);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  static int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
    return n;
  }

  fs::path dir_;
};

std::string url_decode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

TEST_F(ReportTest, HasOneRowPerGameTheSummaryAndTheMeanWithItsCi) {
  std::vector<GameRecord> games = {ok_game(0, 3, 1), ok_game(1, 0, 2), ok_game(2, 1, 1), ok_game(3, 4, 0)};
  GameRecord failed;
  failed.index = 4;
  failed.seed = 104;
  failed.team_a = "gliders";
  failed.team_b = "base";
  failed.reason = "worker killed by signal 9 <Killed>";
  games.push_back(failed);
  write_store(games);
  const std::string html = report();

  for (int i = 0; i < 5; ++i) EXPECT_NE(html.find("data-index=\"" + std::to_string(i) + "\""), std::string::npos) << i;
  EXPECT_EQ(count(html, "<tr class=\"game "), 5);
  // Game 1 has B on the left: the score is shown left-right, the gd from A's view.
  EXPECT_NE(html.find("<td>base</td><td>gliders</td><td>2 – 0</td><td>-2</td>"), std::string::npos);
  EXPECT_NE(html.find("failed: worker killed by signal 9 &lt;Killed&gt;"), std::string::npos);
  EXPECT_EQ(html.find("<Killed>"), std::string::npos);

  const MeanCi m = mean_ci({2, -2, 0, 4});
  char expected[128];
  std::snprintf(expected, sizeof expected, "%+.2f ± %.2f (95%% CI [%+.2f, %+.2f], n = 4", m.mean,
                (m.high - m.low) / 2, m.low, m.high);
  EXPECT_NE(html.find(expected), std::string::npos) << expected;
  EXPECT_NE(html.find("<td id=\"wdl\">2 / 1 / 1</td>"), std::string::npos);
  EXPECT_NE(html.find("<td id=\"points\">7 "), std::string::npos);
  EXPECT_NE(html.find("<td id=\"goals\">8 : 4</td>"), std::string::npos);
  EXPECT_NE(html.find("4 finished, 1 failed, 10 planned"), std::string::npos);

  // Histogram: one bar per goal difference from -2 to +4, with the game counts.
  EXPECT_EQ(count(html, "<rect class=\"bar"), 7);
  EXPECT_NE(html.find("data-gd=\"-2\" data-count=\"1\""), std::string::npos);
  EXPECT_NE(html.find("data-gd=\"-1\" data-count=\"0\""), std::string::npos);
  EXPECT_NE(html.find("data-gd=\"0\" data-count=\"1\""), std::string::npos);
  EXPECT_NE(html.find("data-gd=\"4\" data-count=\"1\""), std::string::npos);
  // Running mean: the line and the CI band.
  EXPECT_NE(html.find("id=\"running-mean\""), std::string::npos);
  EXPECT_NE(html.find("<polyline class=\"mean\""), std::string::npos);
  EXPECT_NE(html.find("<polygon class=\"band\""), std::string::npos);
  // Self-contained: no external script, style sheet or image.
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
}

TEST_F(ReportTest, EveryReplayLinkPointsAtTheGamesLogRelativeToThePage) {
  write_store({ok_game(0, 1, 0), ok_game(1, 2, 2), ok_game(2, 0, 1)});
  const std::string html = report();
  const std::regex href("class=\"replay\" href=\"([^\"]+)\"");
  int links = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), href); it != std::sregex_iterator(); ++it) {
    const std::string target = (*it)[1].str();
    EXPECT_EQ(target.find(' '), std::string::npos) << target;  // percent-encoded
    EXPECT_EQ(target.find('+'), std::string::npos) << target;
    EXPECT_EQ(target.rfind("games/game_000", 0), 0u) << target;
    EXPECT_TRUE(fs::is_regular_file(dir_ / url_decode(target))) << target;
    ++links;
  }
  EXPECT_EQ(links, 3);
}

TEST_F(ReportTest, LinksSurviveAMovedDirectoryAndSkipMissingLogs) {
  GameRecord g = ok_game(0, 1, 0);
  g.rcg = "/elsewhere/old/place/" + fs::path(g.rcg).filename().string();  // recorded before a move
  GameRecord lost = ok_game(1, 0, 0);
  fs::remove(lost.rcg);
  write_store({g, lost});
  EXPECT_EQ(game_log_link(dir_, g), "games/game_0000/" + fs::path(g.rcg).filename().string());
  EXPECT_EQ(game_log_link(dir_, lost), "");
  const std::string html = report();
  EXPECT_EQ(count(html, "class=\"replay\""), 1);
  EXPECT_NE(html.find("(no log)"), std::string::npos);
}

TEST_F(ReportTest, NoFinishedGameAndOneGame) {
  write_store({});
  std::string html = report();
  EXPECT_NE(html.find("No finished games yet"), std::string::npos);
  EXPECT_EQ(html.find("<rect class=\"bar"), std::string::npos);
  write_store({ok_game(0, 2, 0)});
  html = report();
  EXPECT_NE(html.find("+2.00 (n = 1: no confidence interval"), std::string::npos);
  EXPECT_EQ(count(html, "<rect class=\"bar"), 3);  // 0, +1, +2
}

TEST_F(ReportTest, MissingStoreIsAClearError) {
  auto out = write_report(dir_ / "nothing");
  ASSERT_FALSE(out);
  EXPECT_NE(out.error().to_string().find("results.sqlite"), std::string::npos);
  EXPECT_NE(out.error().to_string().find("no tournament results"), std::string::npos);
}

}  // namespace
}  // namespace gliders::tournament
