// Logs of a server that crashed: the file ends in a run of NUL bytes (blocks reserved, never
// written). The reader keeps the complete part, without an error, and warns naming the offset.
#include <gtest/gtest.h>

#include <string>

#include "gliders/log/rcg.h"
#include "gliders/log/rcg_writer.h"
#include "test_util.h"

namespace gliders::log {
namespace {

// What a crash leaves: `data` cut at `at`, then NULs up to the next 4096-byte block and one more.
std::string crashed(const std::string& data, std::size_t at) {
  std::string out = data.substr(0, at);
  out.append(4096 - at % 4096 + 4096, '\0');
  return out;
}

bool has_warning_at(const Game& g, std::size_t offset, const std::string& what) {
  std::string at(1, ':');
  at += std::to_string(offset);
  at += ": ";
  for (const std::string& w : g.warnings)
    if (w.find(at) != std::string::npos && w.find(what) != std::string::npos) return true;
  return false;
}

class NulTail : public ::testing::TestWithParam<const char*> {};

TEST_P(NulTail, ReadsTheCompletePartAndWarns) {
  const std::string data = read_plain(fixture(std::string("rcg/") + GetParam() + ".rcg.gz"));
  const auto full = read_rcg_memory(data, "full");
  ASSERT_TRUE(full) << full.error().to_string();
  const bool binary = full->format == Format::V1 || full->format == Format::V2 || full->format == Format::V3;
  // Cut in the middle of a record, after a byte that is not 0 (so the NULs start at the cut):
  // from 0.6 of the file on, the first place where the plain cut fails.
  std::size_t at = data.size() * 6 / 10;
  while (at < data.size() && (data[at - 1] == '\0' || !read_rcg_partial(data.substr(0, at)).error)) ++at;
  const std::string padded = crashed(data, at);
  const ReadOutcome r = read_rcg_partial(padded, "crashed.rcg");
  ASSERT_FALSE(r.error) << r.error->to_string();
  EXPECT_TRUE(has_warning_at(r.game, at, "NUL bytes")) << (r.game.warnings.empty() ? "" : r.game.warnings.back());
  // The same records as the plain cut (which fails on its last record) give: nothing invented.
  const ReadOutcome cut = read_rcg_partial(data.substr(0, at), "cut.rcg");
  ASSERT_TRUE(cut.error);
  ASSERT_GT(cut.game.frames.size(), 10u);
  // A binary record reaching into the NULs is read with them (its length is fixed); text and JSON
  // drop the line the cut went through.
  if (binary) {
    ASSERT_GE(r.game.frames.size(), cut.game.frames.size());
    ASSERT_LE(r.game.frames.size(), cut.game.frames.size() + 1);
  } else {
    ASSERT_EQ(r.game.frames.size(), cut.game.frames.size());
  }
  for (std::size_t i = 0; i < cut.game.frames.size(); ++i) ASSERT_EQ(r.game.frames[i], full->frames[i]) << i;
  EXPECT_LT(r.game.frames.size(), full->frames.size());
  EXPECT_TRUE(read_rcg_memory(padded)) << "the strict reader takes it too (gliders view)";
}

INSTANTIATE_TEST_SUITE_P(EveryFormat, NulTail,
                         ::testing::Values("v1-binary-short", "v2-binary-short", "v3-binary-short", "v4-text-short",
                                           "v5-text-short", "v6-text-short", "json-short"));

TEST(NulTail, CutAtALineEndDropsNothing) {
  const std::string text = read_plain(fixture("rcg/v6-text-short.rcg.gz"));
  const std::size_t at = text.find('\n', text.size() / 2) + 1;
  const ReadOutcome r = read_rcg_partial(crashed(text, at), "crashed.rcg");
  ASSERT_FALSE(r.error) << r.error->to_string();
  const ReadOutcome whole_lines = read_rcg_partial(text.substr(0, at));
  ASSERT_FALSE(whole_lines.error);
  EXPECT_EQ(r.game.frames, whole_lines.game.frames);
  ASSERT_FALSE(r.game.warnings.empty());
  EXPECT_EQ(r.game.warnings.back().find("dropped"), std::string::npos) << r.game.warnings.back();
}

TEST(NulTail, GzipStreamCutByNuls) {
  const std::string text = read_plain(fixture("rcg/v6-text-short.rcg.gz"));
  const std::string gz = gzip_bytes(text);
  const std::size_t at = gz.size() / 2;
  const ReadOutcome r = read_rcg_partial(crashed(gz, at), "crashed.rcg.gz");
  ASSERT_FALSE(r.error) << r.error->to_string();
  EXPECT_TRUE(has_warning_at(r.game, at, "gzip stream")) << (r.game.warnings.empty() ? "" : r.game.warnings.back());
  const auto full = read_rcg_memory(text);
  ASSERT_TRUE(full);
  ASSERT_GT(r.game.frames.size(), 20u);
  ASSERT_LT(r.game.frames.size(), full->frames.size());
  for (std::size_t i = 0; i < r.game.frames.size(); ++i) ASSERT_EQ(r.game.frames[i], full->frames[i]) << i;
}

TEST(NulTail, AnEarlierBadRecordStaysAnError) {
  std::string text = read_plain(fixture("rcg/v6-text-short.rcg.gz"));
  const std::size_t b = text.find("((b)", text.size() / 4);
  text.replace(b, 4, "((q)");
  const ReadOutcome r = read_rcg_partial(crashed(text, text.size() * 6 / 10), "bad.rcg");
  ASSERT_TRUE(r.error);
  EXPECT_LT(r.error->offset, b);
  EXPECT_NE(r.error->what.find("ball"), std::string::npos) << r.error->what;
}

TEST(NulTail, OnlyNulsIsNoLog) {
  EXPECT_TRUE(read_rcg_partial(std::string(4096, '\0'), "zeros.rcg").error);
}

}  // namespace
}  // namespace gliders::log
