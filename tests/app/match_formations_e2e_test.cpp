// `gliders match --formations DIR` and `gliders tournament --formations DIR` as processes: a
// moved formation moves the team in the log, the match names the directory next to its rcg,
// and a missing or bad directory is a clear error before any game. Short games
// (server::half_time=8), every process waited for with a bound.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "e2e_support.h"
#include "gliders/log/rcg.h"

namespace fs = std::filesystem;

namespace {

using e2e::TempDir;

struct Outcome {
  int status = -1;
  std::string out;
};

Outcome gliders(const std::vector<std::string>& args, const fs::path& out_file) {
  std::vector<std::string> argv{GLIDERS_BIN};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = e2e::start(argv, out_file);
  Outcome r;
  const int status = e2e::wait_bounded(pid, std::chrono::seconds(240));
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = e2e::read_text(out_file);
  return r;
}

// team/formations with every player of the Delaunay files moved `dx` metres up the pitch.
void shifted_copy(const fs::path& to, double dx) {
  fs::create_directories(to);
  for (const auto& e : fs::directory_iterator(fs::path(GLIDERS_SOURCE_DIR) / "team" / "formations")) {
    std::ifstream in(e.path());
    std::ofstream out(to / e.path().filename());
    std::string line;
    bool data = false;
    while (std::getline(in, line)) {
      if (data && !line.empty() && line[0] != '#' && line.rfind("idx", 0) != 0 && line.rfind("Size", 0) != 0) {
        std::vector<std::string> f;
        std::string cur;
        std::istringstream ss(line);
        while (std::getline(ss, cur, ',')) f.push_back(cur);
        for (std::size_t k = 3; k < f.size(); k += 2) f[k] = std::to_string(std::stod(f[k]) + dx);  // players' x
        line.clear();
        for (std::size_t k = 0; k < f.size(); ++k) line += (k ? "," : "") + f[k];
      }
      if (line == "SampleData") data = true;
      out << line << "\n";
    }
  }
}

std::string rcg_of(const std::string& out) {
  std::smatch m;
  return std::regex_search(out, m, std::regex("rcg: (\\S+)")) ? m[1].str() : std::string();
}

// Mean x of the left team's field players relative to the ball over the play-on shows: a
// formation is a function of the ball, so its shift shows there whatever way the game went
// (the team's plain mean x follows where the ball happened to be in a short game).
double mean_left_x(const std::string& rcg) {
  auto g = gliders::log::read_rcg(rcg);
  EXPECT_TRUE(g.has_value()) << rcg;
  if (!g) return 0;
  const int play_on = gliders::log::playmode_id("play_on");
  double sum = 0;
  int n = 0;
  for (const auto& f : g->frames) {
    if (f.playmode != play_on) continue;
    for (int u = 2; u <= 11; ++u) {
      sum += f.player('l', u).x - f.ball.x;
      ++n;
    }
  }
  return n ? sum / n : 0;
}

const std::vector<std::string> kShort = {"server::half_time=8", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};

// Long enough that the shape, not one attack, decides where the players stand relative to the
// ball (the chaser and the blocker leave their formation spots).
const std::vector<std::string> kShape = {"server::half_time=30", "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};

std::vector<std::string> match_args(const fs::path& out, std::vector<std::string> extra,
                                    const std::vector<std::string>& length = kShort) {
  std::vector<std::string> a = {"match", "--left", "base", "--right", "base", "--seed", "5", "--threads", "1", "--out", out.string()};
  a.insert(a.end(), extra.begin(), extra.end());
  a.insert(a.end(), length.begin(), length.end());
  return a;
}

TEST(MatchFormations, AMovedFormationMovesTheTeam) {
  TempDir tmp("match-formations");
  shifted_copy(tmp.path / "same", 0.0);
  shifted_copy(tmp.path / "forward", 8.0);
  const Outcome same = gliders(match_args(tmp.path / "a", {"--formations", (tmp.path / "same").string()}, kShape), tmp.path / "a.out");
  ASSERT_EQ(same.status, 0) << same.out;
  const Outcome fwd = gliders(match_args(tmp.path / "b", {"--formations", (tmp.path / "forward").string()}, kShape), tmp.path / "b.out");
  ASSERT_EQ(fwd.status, 0) << fwd.out;
  // The left team plays as base_f (the right one is base with the built-in formations).
  EXPECT_NE(same.out.find("base_f "), std::string::npos) << same.out;
  const std::string rcg_same = rcg_of(same.out), rcg_fwd = rcg_of(fwd.out);
  ASSERT_FALSE(rcg_same.empty());
  ASSERT_FALSE(rcg_fwd.empty());
  const double x_same = mean_left_x(rcg_same), x_fwd = mean_left_x(rcg_fwd);
  EXPECT_GT(x_fwd, x_same + 3.0) << "left players' mean x from the ball: " << x_same << " vs " << x_fwd
                                 << " with the formation 8 m forward";
  // The log names the directory each side played with.
  const auto source = fs::path(rcg_fwd).parent_path() / (fs::path(rcg_fwd).stem().string() + ".formations.json");
  ASSERT_TRUE(fs::exists(source)) << source;
  const auto j = nlohmann::json::parse(e2e::read_text(source));
  EXPECT_EQ(fs::path(j["l"].get<std::string>()), fs::absolute(tmp.path / "forward").lexically_normal());
  EXPECT_TRUE(j["r"].is_null());
}

TEST(MatchFormations, MissingOrBadDirectoryIsAClearError) {
  TempDir tmp("match-formations");
  const Outcome missing = gliders(match_args(tmp.path / "m", {"--formations", (tmp.path / "nowhere").string()}), tmp.path / "m.out");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("formation directory not found"), std::string::npos) << missing.out;
  fs::create_directories(tmp.path / "empty");
  const Outcome empty = gliders(match_args(tmp.path / "e", {"--right-formations", (tmp.path / "empty").string()}), tmp.path / "e.out");
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.out.find("no formation file"), std::string::npos) << empty.out;
  fs::create_directories(tmp.path / "bad");
  std::ofstream(tmp.path / "bad" / "normal.conf") << "Method,DelaunayTriangulation\nSampleData\nSize,1\n0,1,2,oops\n";
  const Outcome bad = gliders(match_args(tmp.path / "x", {"--formations", (tmp.path / "bad").string()}), tmp.path / "x.out");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("normal.conf"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("25 fields"), std::string::npos) << bad.out;
  for (const char* d : {"m", "e", "x"}) EXPECT_FALSE(fs::exists(tmp.path / d)) << "a game was played for " << d;
  // The tournament checks the directory before any game too.
  const Outcome t = gliders({"tournament", "--left", "base", "--right", "base", "--games", "1", "--out", (tmp.path / "t").string(),
                         "--formations", (tmp.path / "nowhere").string()},
                        tmp.path / "t.out");
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.out.find("formation directory not found"), std::string::npos) << t.out;
}

TEST(MatchFormations, ATournamentPlaysTeamAWithItsFormationsOnBothSides) {
  TempDir tmp("match-formations");
  shifted_copy(tmp.path / "edited", 3.0);
  std::vector<std::string> args = {"tournament", "--left", "base", "--right", "base", "--games", "2", "--jobs", "1",
                                   "--out", (tmp.path / "t").string(), "--formations", (tmp.path / "edited").string()};
  args.insert(args.end(), kShort.begin(), kShort.end());
  const Outcome t = gliders(args, tmp.path / "t.out");
  ASSERT_EQ(t.status, 0) << t.out;
  const auto rows = e2e::rows(tmp.path / "t" / "results.sqlite");
  ASSERT_EQ(rows.size(), 2u);
  int sides_seen = 0;
  for (const auto& r : rows) {
    EXPECT_EQ(r.status, "ok") << r.reason;
    const fs::path rcg = r.rcg;
    const auto source = rcg.parent_path() / (rcg.stem().string() + ".formations.json");
    ASSERT_TRUE(fs::exists(source)) << source;
    const auto j = nlohmann::json::parse(e2e::read_text(source));
    // Team A (the edited formations) is on the left in even games, on the right in odd ones.
    const std::string a_side = r.a_left ? "l" : "r", b_side = r.a_left ? "r" : "l";
    EXPECT_TRUE(j[a_side].is_string()) << j.dump();
    EXPECT_TRUE(j[b_side].is_null()) << j.dump();
    sides_seen |= r.a_left ? 1 : 2;
  }
  EXPECT_EQ(sides_seen, 3);
}

}  // namespace
