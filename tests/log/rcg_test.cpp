// The rcg readers against every recorded fixture log, with the counts of the fixtures README.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "gliders/log/rcg.h"
#include "gliders/log/rcg_writer.h"
#include "test_util.h"

namespace gliders::log {
namespace {

struct Expect {
  const char* file;
  Format format;
  int shows;
  int repeated;
  int missing;
  int last_cycle;
  int score_l, score_r;
};

// From shared/fixtures/README.md (the rcg table, physics/ and transcripts/).
const Expect kFixtures[] = {
    {"rcg/v1-binary-short.rcg.gz", Format::V1, 429, 30, 200, 400, 0, 0},
    {"rcg/v2-binary-short.rcg.gz", Format::V2, 429, 30, 200, 400, 0, 0},
    {"rcg/v3-binary-short.rcg.gz", Format::V3, 519, 120, 200, 400, 0, 0},
    {"rcg/v4-text-short.rcg.gz", Format::V4, 399, 0, 200, 400, 0, 0},
    {"rcg/v5-text-short.rcg.gz", Format::V5, 489, 90, 200, 400, 0, 0},
    {"rcg/v6-text-short.rcg.gz", Format::V6, 259, 60, 100, 200, 0, 0},
    {"rcg/v6-servergzip-short.rcg.gz", Format::V6, 489, 90, 200, 400, 0, 0},
    {"rcg/json-short.rcg.gz", Format::Json, 429, 30, 200, 400, 0, 0},
    {"rcg/full-v6-match.rcg.gz", Format::V6, 6699, 700, 3000, 6000, 7, 1},
    {"physics/20261214033454-HELIOS_L_0-vs-HELIOS_R_6.rcg.gz", Format::V6, 6629, 630, 3000, 6000, 0, 6},
    {"transcripts/20261214033839-HELIOS_A_0-vs-HELIOS_B_0.rcg.gz", Format::V6, 589, 90, 250, 500, 0, 0},
};

class FixtureRead : public ::testing::TestWithParam<Expect> {};

// The first differing line, for a readable failure.
std::string first_difference(const std::string& a, const std::string& b) {
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  if (i == a.size() && i == b.size()) return "identical";
  const std::size_t ls = i == 0 ? std::string::npos : a.rfind('\n', i - 1);
  const std::size_t from = ls == std::string::npos ? 0 : ls + 1;
  return "at byte " + std::to_string(i) + ":\n  want: " + a.substr(from, std::min<std::size_t>(300, a.size() - from)) +
         "\n  got:  " + b.substr(from, std::min<std::size_t>(300, b.size() - from));
}

// Reads the fixture, checks the README's counts and, for the text formats, that writing the game
// back gives the decompressed file byte for byte (one read per fixture keeps the suite fast).
TEST_P(FixtureRead, CountsMatchTheReadme) {
  const Expect& e = GetParam();
  const std::string original = read_plain(fixture(e.file));
  auto g = read_rcg_memory(read_bytes(fixture(e.file)), e.file);
  ASSERT_TRUE(g) << g.error().to_string();
  if (e.format == Format::V4 || e.format == Format::V5 || e.format == Format::V6) {
    const std::string written = write_rcg_text(*g, g->version);
    EXPECT_EQ(written.size(), original.size());
    EXPECT_TRUE(written == original) << first_difference(original, written);
  }
  EXPECT_EQ(g->format, e.format);
  EXPECT_EQ(static_cast<int>(g->frames.size()), e.shows);
  EXPECT_EQ(static_cast<int>(g->repeated_shows()), e.repeated);
  EXPECT_EQ(g->missing_cycles(), std::vector<int>{e.missing});
  ASSERT_FALSE(g->frames.empty());
  EXPECT_EQ(g->frames.front().cycle, 1);
  EXPECT_EQ(g->frames.back().cycle, e.last_cycle);
  EXPECT_EQ(g->final_score(), std::make_pair(e.score_l, e.score_r));
  EXPECT_TRUE(g->warnings.empty()) << g->warnings.front();
  // Every frame has 22 slots in l1..r11 order, and the goalies carry the goalie bit.
  for (const Frame& f : g->frames) {
    for (std::size_t i = 0; i < 22; ++i) {
      ASSERT_EQ(f.players[i].side, i < 11 ? 'l' : 'r');
      ASSERT_EQ(f.players[i].unum, static_cast<int>(i % 11) + 1);
    }
  }
  const Frame& last = g->frames.back();
  EXPECT_TRUE(last.player('l', 1).goalie());
  EXPECT_TRUE(last.player('r', 1).goalie());
  EXPECT_FALSE(last.player('l', 2).goalie());
  EXPECT_EQ(last.playmode, playmode_id("time_over"));
  const std::string name_l = std::string(e.file).find("transcripts") != std::string::npos ? "HELIOS_A" : "HELIOS_L";
  EXPECT_EQ(g->team_l(), name_l);
  // Players move: some player is not at the same place in the first and last frames.
  bool moved = false;
  for (std::size_t i = 0; i < 22; ++i)
    moved = moved || g->frames.front().players[i].x != last.players[i].x;
  EXPECT_TRUE(moved);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, FixtureRead, ::testing::ValuesIn(kFixtures), [](const ::testing::TestParamInfo<Expect>& p) {
  std::string n = p.param.file;
  n = n.substr(n.find('/') + 1);
  n = n.substr(0, n.find('.'));
  std::string out;
  for (char c : n) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out.substr(0, 40);
});

}  // namespace
}  // namespace gliders::log
