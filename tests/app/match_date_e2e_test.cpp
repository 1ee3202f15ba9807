// `gliders match` names its logs with the start time, as rcssserver does (YYYYmmddHHMMSS-),
// unless --date gives the name; the bytes of the logs do not depend on it.
#include <gtest/gtest.h>

#include <ctime>
#include <filesystem>
#include <string>

#include "e2e_support.h"

namespace {

namespace fs = std::filesystem;

// The rcg a match wrote into `dir` (its only one).
fs::path play(const fs::path& dir, const std::vector<std::string>& extra) {
  fs::create_directories(dir);
  std::vector<std::string> argv = {GLIDERS_BIN, "match", "--left", "base", "--right", "base", "--seed", "4",
                                   "--threads", "1", "--out", dir.string(), "server::half_time=1"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  const pid_t pid = e2e::start(argv, dir / "out.txt");
  EXPECT_EQ(e2e::wait_bounded(pid, std::chrono::seconds(100)), 0) << e2e::read_text(dir / "out.txt");
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".rcg") return e.path();
  return {};
}

TEST(MatchDate, NamesCarryTheStartTimeContentsDoNot) {
  const fs::path root = fs::temp_directory_path() / (std::string("gliders_match_date_").append(std::to_string(::getpid())));
  fs::remove_all(root);
  const std::time_t before = std::time(nullptr);
  std::tm tm{};
  localtime_r(&before, &tm);
  char year[8];
  std::strftime(year, sizeof year, "%Y", &tm);
  // The same output directory for both runs, so that even its name in server_param repeats.
  const fs::path a = play(root / "out", {});
  ASSERT_FALSE(a.empty());
  const std::string a_bytes = e2e::read_text(a);
  const std::string a_name = a.filename().string();
  fs::rename(root / "out", root / "first");
  const fs::path b = play(root / "out", {"--date", "20200101000000-"});
  ASSERT_FALSE(b.empty());
  const std::string name = b.filename().string();
  EXPECT_TRUE(name.starts_with("20200101000000-base_")) << name;
  // YYYYmmddHHMMSS- of the start, not the old fixed 20260101000000-.
  ASSERT_GE(a_name.size(), 15u);
  EXPECT_EQ(a_name.substr(0, 4), year) << a_name;
  EXPECT_EQ(a_name[14], '-') << a_name;
  EXPECT_EQ(a_name.find_first_not_of("0123456789"), 14u) << a_name;
  EXPECT_NE(a_name.substr(0, 15), "20260101000000-");
  EXPECT_EQ(a_name.substr(15), name.substr(15));
  // --date also dates the (result ...) message; without it that stays fixed. Everything else is equal.
  std::string b_bytes = e2e::read_text(b);
  const auto at = b_bytes.rfind("(result 202001010000 ");
  ASSERT_NE(at, std::string::npos);
  b_bytes.replace(at, 20, "(result 202601010000");
  EXPECT_TRUE(a_bytes == b_bytes) << "the log's bytes depend on the date of its name";
  fs::remove_all(root);
}

}  // namespace
