// `gliders stats` as a process: text, CSV and JSON on fixture logs, and a truncated or foreign
// file named in a clear error while the other logs are still done. `scripts/vs-helios` without
// the reference software says so and fails.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "gliders/log/rcg.h"

namespace fs = std::filesystem;

namespace {

struct Outcome {
  int code = -1;
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class StatsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gliders-stats-cli-" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // Runs `cmd` (a shell command line) with stdout and stderr to files.
  Outcome run(const std::string& cmd) {
    const fs::path o = dir_ / "out.txt", e = dir_ / "err.txt";
    const int st = std::system((cmd + " > '" + o.string() + "' 2> '" + e.string() + "' < /dev/null").c_str());
    return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(o), slurp(e)};
  }
  fs::path dir_;
};

const std::string kBin = GLIDERS_BIN;
const std::string kFixtures = GLIDERS_FIXTURES;

TEST_F(StatsCli, TextCsvAndJsonForBothSides) {
  const std::string v6 = kFixtures + "/rcg/v6-text-short.rcg.gz", json = kFixtures + "/rcg/json-short.rcg.gz";
  if (!fs::exists(v6) || !fs::exists(json)) GTEST_SKIP() << "fixtures missing under " << kFixtures;
  Outcome text = run(kBin + " stats " + v6);
  ASSERT_EQ(text.code, 0) << text.err;
  EXPECT_NE(text.out.find("HELIOS_L"), std::string::npos);
  EXPECT_NE(text.out.find("HELIOS_R"), std::string::npos);
  for (const char* row : {"shots_on_target", "possession", "passes_completed", "tackles_won", "stamina_end_mean"})
    EXPECT_NE(text.out.find(row), std::string::npos) << row;

  Outcome csv = run(kBin + " stats --csv " + v6 + " " + json);
  ASSERT_EQ(csv.code, 0) << csv.err;
  std::istringstream lines(csv.out);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) ++n;
  EXPECT_EQ(n, 5);  // the header and one line per side of each log
  EXPECT_EQ(csv.out.rfind("file,side,team,goals,", 0), 0u);

  Outcome j = run(kBin + " stats --json " + json);
  ASSERT_EQ(j.code, 0) << j.err;
  const auto doc = nlohmann::json::parse(j.out, nullptr, false);
  ASSERT_TRUE(doc.is_object()) << j.out.substr(0, 200);
  auto game = gliders::log::read_rcg(json);
  ASSERT_TRUE(game);
  const auto [sl, sr] = game->final_score();
  EXPECT_EQ(doc["sides"]["l"]["goals"].get<double>(), sl);
  EXPECT_EQ(doc["sides"]["r"]["goals"].get<double>(), sr);
  EXPECT_EQ(doc["cycles"].get<int>(), game->frames.back().cycle);
}

TEST_F(StatsCli, BadLogsAreNamedAndTheOthersStillDone) {
  const std::string full = kFixtures + "/rcg/full-v6-match.rcg.gz", v6 = kFixtures + "/rcg/v6-text-short.rcg.gz";
  if (!fs::exists(full) || !fs::exists(v6)) GTEST_SKIP() << "fixtures missing under " << kFixtures;
  // The first 100 kB of a text log: it ends inside a record.
  const fs::path truncated = dir_ / "truncated.rcg";
  ASSERT_EQ(std::system(("gzip -dc '" + full + "' | head -c 100000 > '" + truncated.string() + "'").c_str()), 0);
  const fs::path foreign = dir_ / "notes.rcg";
  std::ofstream(foreign) << "not a game log\n";
  Outcome r = run(kBin + " stats '" + truncated.string() + "' '" + foreign.string() + "' " + v6);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(truncated.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(foreign.string()), std::string::npos) << r.err;
  EXPECT_NE(r.out.find(v6), std::string::npos) << "the good log was not done: " << r.out;
  EXPECT_NE(r.out.find("possession"), std::string::npos);
}

TEST_F(StatsCli, VsHeliosWithoutTheReferenceSaysSoAndFails) {
  const std::string script = std::string(GLIDERS_SOURCE_DIR) + "/scripts/vs-helios";
  Outcome r = run("GLIDERS_REFERENCE='" + (dir_ / "no-reference").string() + "' GLIDERS_BIN='" + kBin + "' '" + script +
              "' 2 --out '" + (dir_ / "vs").string() + "'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("reference software is not there"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rcssserver"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "vs" / "real")) << "nothing may be played";
}

}  // namespace
