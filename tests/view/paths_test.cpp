#include <gtest/gtest.h>

#include <algorithm>

#include "gliders/view/server.h"
#include "tmpdir.h"

namespace gliders::view {
namespace {

using test::TempDir;

TEST(Classify, ByName) {
  EXPECT_EQ(classify("a/b/x.rcg"), FileKind::Rcg);
  EXPECT_EQ(classify("x.rcg.gz"), FileKind::Rcg);
  EXPECT_EQ(classify("X.RCG.GZ"), FileKind::Rcg);
  EXPECT_EQ(classify("x" + kReplayExtensions.front()), FileKind::Replay);
  EXPECT_EQ(classify("x.rcl.gz"), FileKind::Other);
  EXPECT_EQ(classify("rcg"), FileKind::Other);
  EXPECT_EQ(classify("x.rcg.txt"), FileKind::Other);
}

TEST(ResolveInside, AcceptsFilesBelowRoot) {
  TempDir d;
  d.write("a/b/game.rcg", "x");
  auto r = resolve_inside(d.path(), "a/b/game.rcg");
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(*r, fs::canonical(d.path() / "a/b/game.rcg"));
  EXPECT_TRUE(resolve_inside(d.path(), "./a/b/game.rcg"));
}

TEST(ResolveInside, RefusesEscapes) {
  TempDir outer;
  outer.write("secret.rcg", "s");
  outer.write("root/inside.rcg", "i");
  const fs::path root = outer.path() / "root";
  const std::vector<std::string> bads = {"../secret.rcg", "a/../../secret.rcg", "..", "/etc/passwd",
                                (outer.path() / "secret.rcg").string(), "%2e%2e/secret.rcg",
                                "..%2fsecret.rcg", "..\\secret.rcg", std::string("inside.rcg\0x", 12),
                                "~/secret.rcg", ""};
  for (const std::string& bad : bads) {
    auto r = resolve_inside(root, bad);
    ASSERT_FALSE(r) << "accepted " << bad;
    EXPECT_EQ(r.error().what.rfind("forbidden", 0), 0u) << bad << ": " << r.error().what;
  }
}

TEST(ResolveInside, RefusesSymlinksOutButFollowsLinksInside) {
  TempDir outer;
  outer.write("secret.rcg", "s");
  outer.write("root/real/inside.rcg", "i");
  const fs::path root = outer.path() / "root";
  fs::create_symlink(outer.path() / "secret.rcg", root / "link.rcg");
  fs::create_directory_symlink(outer.path(), root / "up");
  fs::create_symlink(root / "real/inside.rcg", root / "alias.rcg");
  auto out = resolve_inside(root, "link.rcg");
  ASSERT_FALSE(out);
  EXPECT_EQ(out.error().what.rfind("forbidden", 0), 0u);
  auto out_dir = resolve_inside(root, "up/secret.rcg");
  ASSERT_FALSE(out_dir);
  EXPECT_EQ(out_dir.error().what.rfind("forbidden", 0), 0u);
  auto alias = resolve_inside(root, "alias.rcg");
  ASSERT_TRUE(alias) << alias.error().to_string();
  EXPECT_EQ(*alias, fs::canonical(root / "real/inside.rcg"));
}

TEST(ResolveInside, MissingAndDirectoriesAreNotFound) {
  TempDir d;
  d.write("dir/x.rcg", "x");
  fs::create_symlink(d.path() / "nowhere.rcg", d.path() / "dangling.rcg");
  for (const char* rel : {"nope.rcg", "dir", "dangling.rcg"}) {
    auto r = resolve_inside(d.path(), rel);
    ASSERT_FALSE(r) << rel;
    EXPECT_EQ(r.error().what.rfind("not found", 0), 0u) << rel << ": " << r.error().what;
  }
}

TEST(ListLogs, FindsLogsRecursivelyAndSkipsTheRest) {
  TempDir outer;
  outer.write("outside.rcg", "o");
  const fs::path root = outer.path() / "root";
  TempDir& d = outer;
  d.write("root/a.rcg", "12345");
  d.write("root/sub/b.rcg.gz", "1");
  d.write("root/sub/deeper/c" + kReplayExtensions.front(), "1");
  d.write("root/sub/b.rcl.gz", "1");
  d.write("root/notes.txt", "1");
  d.write("root/.cache/hidden.rcg", "1");
  d.write("root/cache/conv.rcg", "1");
  fs::create_symlink(outer.path() / "outside.rcg", root / "out.rcg");
  fs::create_directory_symlink(outer.path(), root / "loop");

  auto logs = list_logs(root, 6, root / "cache");
  ASSERT_TRUE(logs) << logs.error().to_string();
  std::vector<std::string> paths;
  for (const auto& e : *logs) paths.push_back(e.path);
  const std::vector<std::string> want = {"a.rcg", "sub/b.rcg.gz", "sub/deeper/c" + kReplayExtensions.front()};
  EXPECT_EQ(paths, want);
  EXPECT_EQ(logs->front().bytes, 5u);
  EXPECT_EQ(logs->front().kind, FileKind::Rcg);
  EXPECT_EQ(logs->back().kind, FileKind::Replay);

  auto shallow = list_logs(root, 2);
  ASSERT_TRUE(shallow);
  EXPECT_EQ(shallow->size(), 3u);  // cache/conv.rcg now counted, deeper/ not reached
  EXPECT_TRUE(std::none_of(shallow->begin(), shallow->end(), [](const LogEntry& e) {
    return e.path.find("deeper") != std::string::npos;
  }));
}

TEST(ListLogs, MissingRootIsAnError) {
  TempDir d;
  EXPECT_FALSE(list_logs(d.path() / "missing", 3));
}

TEST(CachePath, DependsOnFileAndContent) {
  TempDir d;
  const auto a = d.write("a.rcg.gz", "1");
  const auto b = d.write("b.rcg", "1");
  const fs::path ca = cache_path(d.path() / "c", a);
  EXPECT_EQ(ca.parent_path(), d.path() / "c");
  EXPECT_EQ(classify(ca), FileKind::Replay);
  EXPECT_EQ(ca.filename().string().rfind("a-", 0), 0u);
  EXPECT_NE(ca, cache_path(d.path() / "c", b));
  EXPECT_EQ(ca, cache_path(d.path() / "c", a));
  d.write("a.rcg.gz", "longer");
  EXPECT_NE(ca, cache_path(d.path() / "c", a));
}

TEST(CachePath, DependsOnTheConversionInputs) {
  TempDir d;
  const auto rcg = d.write("g.rcg", "log");
  const fs::path cache = d.path() / "c";
  const fs::path dir = d.path() / "g.debug", file = d.path() / "g.debug.jsonl";
  const fs::path plain = cache_path(cache, rcg);
  EXPECT_EQ(plain, cache_path(cache, rcg, {dir}));  // a missing input counts as none

  d.write("g.debug/a-l-1.jsonl", "1");
  const fs::path one = cache_path(cache, rcg, {dir});
  EXPECT_NE(one, plain);
  EXPECT_EQ(one, cache_path(cache, rcg, {dir}));
  EXPECT_EQ(one.filename().string().rfind("g-", 0), 0u);

  d.write("g.debug/a-l-2.jsonl", "2");  // another player's file
  const fs::path two = cache_path(cache, rcg, {dir});
  EXPECT_NE(two, one);
  d.write("g.debug/a-l-2.jsonl", "22");  // rewritten
  EXPECT_NE(cache_path(cache, rcg, {dir}), two);
  fs::remove_all(dir);
  EXPECT_EQ(cache_path(cache, rcg, {dir}), plain);

  d.write("g.debug.jsonl", "1");  // a single-file stream
  EXPECT_NE(cache_path(cache, rcg, {file}), plain);
}

}  // namespace
}  // namespace gliders::view
