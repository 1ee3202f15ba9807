// librcsc's log tools (rcg2txt, rcgresultprinter from ../shared/reference) read every kind of
// rcg we write, and what they read equals what we wrote: team names, score, and the shows (their
// number and cycles). Kinds: our UDP server's log (plain and gzipped), the fast mode's, and the
// converter's v6 output from each recorded format. Skipped where ../shared/reference is absent.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <sstream>
#include <thread>
#include <string>
#include <vector>

#include "e2e_support.h"
#include "gliders/log/rcg.h"
#include "reference_support.h"

namespace fs = std::filesystem;

namespace {

using e2e::TempDir;

int run(const std::vector<std::string>& argv, const fs::path& out, int limit_s = 60) {
  fs::remove(out);
  return e2e::wait_bounded(e2e::start(argv, out), std::chrono::seconds(limit_s));
}

// One rcg through both tools, compared with our own reading of it.
void expect_tools_agree(const fs::path& view, const fs::path& rcg, const fs::path& work) {
  SCOPED_TRACE(rcg.filename().string());
  auto game = gliders::log::read_rcg(rcg.string());
  ASSERT_TRUE(game.has_value()) << game.error().to_string();
  const auto [sl, sr] = game->final_score();

  const fs::path res = work / "result.txt";
  int st = run({(view / "rcg-tool").string(), "rcgresultprinter", rcg.string()}, res);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(res);
  // rcgresultprinter: "[DATE] LEFT RIGHT SL SR [PENALTIES_L PENALTIES_R]" after the parser's
  // own diagnostic lines (which start with '(').
  std::vector<std::string> words;
  {
    std::istringstream in(e2e::read_text(res));
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] == '(') continue;
      std::istringstream ws(line);
      words.clear();
      for (std::string w; ws >> w;) words.push_back(w);
    }
  }
  const bool dated = words.size() == 5 || words.size() == 7;
  ASSERT_TRUE(words.size() >= 4 && words.size() <= 7) << e2e::read_text(res);
  const std::size_t k = dated ? 1 : 0;
  EXPECT_EQ(words[k], game->team_l());
  EXPECT_EQ(words[k + 1], game->team_r());
  EXPECT_EQ(words[k + 2], std::to_string(sl));
  EXPECT_EQ(words[k + 3], std::to_string(sr));
  ASSERT_FALSE(game->teams.empty());
  const auto& last_team = game->teams.back();
  EXPECT_EQ(words.size() - k == 6, last_team.has_penalties) << e2e::read_text(res);
  if (last_team.has_penalties && words.size() - k == 6) {
    EXPECT_EQ(words[k + 4], std::to_string(last_team.pen_score_l));
    EXPECT_EQ(words[k + 5], std::to_string(last_team.pen_score_r));
  }

  const fs::path txt = work / "rcg2txt.txt";
  st = run({(view / "rcg-tool").string(), "rcg2txt", rcg.string()}, txt);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(txt).substr(0, 2000);
  const std::string text = e2e::read_text(txt);
  // One "(Info (state CYCLE MODE SL SR) ...)" line per show, then "(Result "L" "R" SL SR)".
  std::vector<int> cycles;
  std::smatch m;
  static const std::regex info(R"(^\(Info \(state (\d+) )");
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (std::regex_search(line, m, info)) cycles.push_back(std::stoi(m[1]));
  std::vector<int> ours;
  for (const auto& f : game->frames) ours.push_back(f.cycle);
  EXPECT_EQ(cycles.size(), ours.size());
  EXPECT_EQ(cycles, ours);
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"re(\(Result "([^"]*)" "([^"]*)" (\d+) (\d+)\))re"))) << text.substr(0, 500);
  EXPECT_EQ(m[1], game->team_l());
  EXPECT_EQ(m[2], game->team_r());
  EXPECT_EQ(std::stoi(m[3]), sl);
  EXPECT_EQ(std::stoi(m[4]), sr);
}

}  // namespace

TEST(RcgToolsE2E, LibrcscReadsOurServerFastModeAndConvertedLogs) {
  std::string why;
  const auto ref = e2e::reference_dir(why);
  if (!ref) GTEST_SKIP() << why;
  TempDir tmp("rcg-tools");
  const auto view = e2e::reference_view(*ref, tmp.path / "ref", why);
  ASSERT_TRUE(view) << why;
  std::vector<fs::path> logs;

  // Fast mode.
  const fs::path fast = tmp.path / "fast";
  int st = run({GLIDERS_BIN, "match", "--left", "base", "--right", "gliders", "--seed", "4", "--out", fast.string(),
                "server::half_time=5", "server::nr_extra_halfs=0"},
               tmp.path / "match.out", 120);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(tmp.path / "match.out");
  logs.push_back(e2e::only_file(fast, ".rcg"));

  // Our UDP server in synch mode, plain and gzipped logs: two short games of two built-in teams.
  for (int compression : {0, 1}) {
    const fs::path dir = tmp.path / ("server" + std::to_string(compression));
    fs::create_directories(dir);
    const int port = e2e::free_ports(26000 + static_cast<int>(getpid() % 500) * 6, 3, false);
    ASSERT_GT(port, 0);
    std::vector<std::string> server = {GLIDERS_BIN, "server", "--quiet", "--seed", "5"};
    for (const auto& o : e2e::game_options(port, 5, dir)) server.push_back(o);
    server.push_back("server::game_log_compression=" + std::to_string(compression));
    e2e::Session srv(e2e::start(server, dir / "server.out", true));
    ASSERT_TRUE(e2e::wait_udp_bound(port, std::chrono::seconds(15)));
    const std::string tag = std::to_string(getpid() % 10000) + "_" + std::to_string(compression);
    std::vector<e2e::Session> teams;
    for (const std::string& name : {"L" + tag, "R" + tag}) {
      teams.emplace_back(e2e::start({"/usr/bin/env", "GLIDERS_RUN_DIR=" + (dir / "run").string(), "/bin/sh",
                                     GLIDERS_SOURCE_DIR "/team/start.sh", "-b", GLIDERS_BIN, "-p",
                                     std::to_string(port), "-t", name, "--policy", "base"},
                                    dir / (name + ".out"), true));
      std::this_thread::sleep_for(std::chrono::seconds(2));
    }
    st = e2e::wait_bounded(srv.pid, std::chrono::seconds(90));
    srv.pid = -1;
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(dir / "server.out");
    logs.push_back(e2e::only_file(dir, compression ? ".rcg.gz" : ".rcg"));
  }

  // The converter's rcg v6 from every recorded format (binary v1-v3, text v4-v6, JSON).
  const fs::path conv = tmp.path / "converted";
  fs::create_directories(conv);
  for (const char* f : {"v1-binary-short", "v2-binary-short", "v3-binary-short", "v4-text-short", "v5-text-short",
                        "json-short", "v6-text-short"}) {
    const fs::path in = fs::path(GLIDERS_FIXTURES) / "rcg" / (std::string(f) + ".rcg.gz");
    if (!fs::exists(in)) continue;
    const fs::path out = conv / (std::string(f) + "-v6.rcg");
    st = run({GLIDERS_BIN, "convert", in.string(), "-o", out.string()}, conv / "convert.out", 120);
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << e2e::read_text(conv / "convert.out");
    logs.push_back(out);
  }
  EXPECT_GE(logs.size(), 4u);
  for (const auto& rcg : logs) {
    ASSERT_FALSE(rcg.empty());
    expect_tools_agree(*view, rcg, tmp.path);
  }
}
