// Following the decision streams of running players (gliders view --live-debug): whole lines
// only, appends, truncation, a long file read from its end, and the fan-out with its backlog.
#include "gliders/view/decision_tail.h"

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

#include "tmpdir.h"

namespace gliders::view {
namespace {

void append(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::app) << text;
}

TEST(JsonlFollower, WholeLinesAsTheyGrow) {
  test::TempDir dir;
  JsonlFollower f(dir.path());
  EXPECT_TRUE(f.poll().empty());
  const auto a = dir.path() / "gliders-l-7.jsonl";
  append(a, "{\"t\":1}\n{\"t\":2");  // the second line is not written to its end yet
  append(dir.path() / "notes.txt", "ignored\n");
  EXPECT_EQ(f.poll(), (std::vector<std::string>{"{\"t\":1}"}));
  append(a, ",\"x\":0}\n\n");
  append(dir.path() / "base-r-2.jsonl", "{\"t\":9}\n");
  EXPECT_EQ(f.poll(), (std::vector<std::string>{"{\"t\":9}", "{\"t\":2,\"x\":0}"}));  // files in name order
  EXPECT_TRUE(f.poll().empty());
  std::ofstream(a, std::ios::binary | std::ios::trunc) << "{\"t\":0}\n";  // the player started again
  EXPECT_EQ(f.poll(), (std::vector<std::string>{"{\"t\":0}"}));
}

TEST(JsonlFollower, ALongFileFromItsLastBytes) {
  test::TempDir dir;
  std::string text;
  for (int i = 0; i < 100; ++i) text += "{\"t\":" + std::to_string(i) + "}\n";
  dir.write("p.jsonl", text);
  JsonlFollower f(dir.path(), 40);
  const auto got = f.poll();
  ASSERT_FALSE(got.empty());
  EXPECT_LE(got.size(), 5u);
  EXPECT_EQ(got.back(), "{\"t\":99}");
  for (const auto& line : got) EXPECT_EQ(line.front(), '{') << "a line cut in the middle: " << line;
}

TEST(DecisionTail, FansOutWithABacklog) {
  test::TempDir dir;
  DecisionTailOptions o;
  o.dir = dir.path() / "not-yet";  // the players create it later
  o.poll = std::chrono::milliseconds(5);
  o.backlog = 2;
  o.max_queued = 3;
  DecisionTail tail(o);
  ASSERT_TRUE(tail.start());
  auto early = tail.subscribe();
  std::filesystem::create_directories(o.dir);
  append(o.dir / "a-l-1.jsonl", "1\n2\n3\n4\n");
  std::vector<std::string> got;
  for (int i = 0; i < 200 && got.size() < 3; ++i)
    for (auto& l : tail.next(*early, std::chrono::milliseconds(20))) got.push_back(l);
  EXPECT_EQ(got, (std::vector<std::string>{"1", "2", "3"}));  // the 4th found its queue full
  EXPECT_EQ(tail.counts().dropped, 1u);
  auto late = tail.subscribe();
  EXPECT_EQ(tail.next(*late, std::chrono::milliseconds(10)), (std::vector<std::string>{"3", "4"}));
  tail.stop();
  EXPECT_TRUE(tail.stopped());
  EXPECT_TRUE(tail.next(*late, std::chrono::milliseconds(10)).empty());
}

TEST(DecisionTail, RefusesAFileAsItsDirectory) {
  test::TempDir dir;
  DecisionTailOptions o;
  o.dir = dir.write("file", "x");
  DecisionTail tail(o);
  EXPECT_FALSE(tail.start());
}

}  // namespace
}  // namespace gliders::view
