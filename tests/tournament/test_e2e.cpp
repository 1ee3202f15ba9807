// Runs `gliders tournament` as a process, SIGKILLs it once a game is recorded, reruns the same
// command and checks that every game is there exactly once and the JSON summary matches the rows.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {
pid_t start(const std::vector<std::string>& args, const fs::path& out) {
  std::vector<std::string> a = args;
  std::vector<char*> argv;
  for (auto& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  const std::string o = out.string();
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(o.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) dup2(fd, 1);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// Waits up to `limit` for pid; kills it (and fails) when it runs longer. Returns the wait status.
int wait_bounded(pid_t pid, std::chrono::seconds limit) {
  const auto t0 = Clock::now();
  int st = 0;
  while (waitpid(pid, &st, WNOHANG) == 0) {
    if (Clock::now() - t0 > limit) {
      kill(pid, SIGKILL);
      waitpid(pid, &st, 0);
      ADD_FAILURE() << "process ran longer than " << limit.count() << " s";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return st;
}

struct Row {
  int idx, a_left, score_a, score_b, gd;
  double duration;
  std::string status, reason;
};

std::vector<Row> rows(const fs::path& db_path) {
  std::vector<Row> out;
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_path.string().c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return out;
  }
  sqlite3_busy_timeout(db, 2000);
  sqlite3_stmt* q = nullptr;
  if (sqlite3_prepare_v2(db, "SELECT idx, a_left, score_a, score_b, goal_diff, duration_s, status, reason FROM games ORDER BY idx",
                         -1, &q, nullptr) == SQLITE_OK) {
    while (sqlite3_step(q) == SQLITE_ROW)
      out.push_back({sqlite3_column_int(q, 0), sqlite3_column_int(q, 1), sqlite3_column_int(q, 2),
                     sqlite3_column_int(q, 3), sqlite3_column_int(q, 4), sqlite3_column_double(q, 5),
                     reinterpret_cast<const char*>(sqlite3_column_text(q, 6)),
                     reinterpret_cast<const char*>(sqlite3_column_text(q, 7))});
  }
  sqlite3_finalize(q);
  sqlite3_close(db);
  return out;
}
// The stored match figures (docs/stats.md) of each game, by index.
std::map<int, std::string> figures(const fs::path& db_path) {
  std::map<int, std::string> out;
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_path.string().c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(db);
    return out;
  }
  sqlite3_busy_timeout(db, 2000);
  sqlite3_stmt* q = nullptr;
  if (sqlite3_prepare_v2(db, "SELECT idx, stats FROM games ORDER BY idx", -1, &q, nullptr) == SQLITE_OK) {
    while (sqlite3_step(q) == SQLITE_ROW) {
      const auto* t = sqlite3_column_text(q, 1);
      out[sqlite3_column_int(q, 0)] = t ? reinterpret_cast<const char*>(t) : "";
    }
  }
  sqlite3_finalize(q);
  sqlite3_close(db);
  return out;
}
}  // namespace

TEST(TournamentE2E, KilledRunResumesWithEveryGameOnce) {
  const fs::path dir = fs::temp_directory_path() / ("gliders-tour-e2e-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "t";
  // Short games (no extra time, no penalties) that still last long enough to be killed mid-run.
  const std::vector<std::string> args = {GLIDERS_BIN, "tournament", "--left", "base", "--right", "base",
                                         "--games", "4", "--jobs", "2", "--seed", "7", "--out", out.string(),
                                         "--json", "--game-timeout", "120", "server::half_time=40",
                                         "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
  const pid_t first = start(args, dir / "first.json");
  ASSERT_GT(first, 0);
  const auto t0 = Clock::now();
  int st = 0;
  bool exited = false;
  while (rows(out / "results.sqlite").empty() && Clock::now() - t0 < std::chrono::seconds(90)) {
    if (waitpid(first, &st, WNOHANG) == first) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(exited) << "the first run ended before a game was recorded";
  kill(first, SIGKILL);
  waitpid(first, &st, 0);
  const std::vector<Row> before = rows(out / "results.sqlite");
  const std::map<int, std::string> figures_before = figures(out / "results.sqlite");
  ASSERT_GE(before.size(), 1u);
  EXPECT_LT(before.size(), 4u) << "the kill came after the whole tournament";

  const pid_t second = start(args, dir / "second.json");
  ASSERT_GT(second, 0);
  st = wait_bounded(second, std::chrono::seconds(120));
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "status " << st;

  const std::vector<Row> after = rows(out / "results.sqlite");
  ASSERT_EQ(after.size(), 4u);
  int sum_gd = 0, w = 0, d = 0, l = 0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(after[i].idx, i);
    EXPECT_EQ(after[i].status, "ok");
    EXPECT_EQ(after[i].a_left, i % 2 == 0 ? 1 : 0);
    EXPECT_EQ(after[i].gd, after[i].score_a - after[i].score_b);
    sum_gd += after[i].gd;
    (after[i].gd > 0 ? w : after[i].gd == 0 ? d : l)++;
  }
  // Games recorded before the kill were kept, not played again.
  for (const Row& b : before)
    EXPECT_DOUBLE_EQ(after[b.idx].duration, b.duration) << "game " << b.idx << " was re-run";

  std::ifstream in(dir / "second.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto j = nlohmann::json::parse(ss.str(), nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << ss.str();
  EXPECT_EQ(j.at("games").get<int>(), 4);
  EXPECT_EQ(j.at("failed").get<int>(), 0);
  EXPECT_EQ(j.at("wins").get<int>(), w);
  EXPECT_EQ(j.at("draws").get<int>(), d);
  EXPECT_EQ(j.at("losses").get<int>(), l);
  EXPECT_NEAR(j.at("mean_gd").get<double>(), sum_gd / 4.0, 1e-9);
  EXPECT_LE(j.at("ci95_low").get<double>(), j.at("mean_gd").get<double>());
  EXPECT_GE(j.at("ci95_high").get<double>(), j.at("mean_gd").get<double>());

  // Every game's match figures were computed from its rcg and stored; the resumed run kept those
  // of the games recorded before the kill, and the summary and report show the per-team means.
  const std::map<int, std::string> figures_after = figures(out / "results.sqlite");
  ASSERT_EQ(figures_after.size(), 4u);
  for (const auto& [idx, text] : figures_after) {
    const auto f = nlohmann::json::parse(text, nullptr, false);
    ASSERT_FALSE(f.is_discarded()) << "game " << idx << ": '" << text << "'";
    EXPECT_GT(f["a"]["kicks"].get<double>(), 0) << idx;
    EXPECT_NEAR(f["a"]["possession"].get<double>() + f["b"]["possession"].get<double>(), 1.0, 1e-9) << idx;
    EXPECT_EQ(f["a"]["goals"].get<double>(), after[static_cast<std::size_t>(idx)].score_a) << idx;
    EXPECT_EQ(f["b"]["goals"].get<double>(), after[static_cast<std::size_t>(idx)].score_b) << idx;
  }
  for (const auto& [idx, text] : figures_before) EXPECT_EQ(figures_after.at(idx), text) << "game " << idx;
  EXPECT_EQ(j.at("figures").at("shots").at("a").at("n").get<int>(), 4);
  EXPECT_GT(j.at("figures").at("kicks").at("b").at("mean").get<double>(), 0);
  {
    std::ifstream rep(out / "report.html");
    std::stringstream html;
    html << rep.rdbuf();
    EXPECT_NE(html.str().find("id=\"figures\""), std::string::npos);
    EXPECT_NE(html.str().find("id=\"stamina-time\""), std::string::npos);
  }

  // Resuming with different parameters is refused.
  std::vector<std::string> other = args;
  other[7] = "5";
  const pid_t third = start(other, dir / "third.json");
  st = wait_bounded(third, std::chrono::seconds(30));
  EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) != 0);
  EXPECT_EQ(rows(out / "results.sqlite").size(), 4u);
  fs::remove_all(dir);
}

TEST(TournamentE2E, HungAndFailingGamesAreRecordedAndTheTournamentGoesOn) {
  const fs::path dir = fs::temp_directory_path() / ("gliders-tour-e2e-fail-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Full-length halves with a 1 s timeout: every game is killed as hung.
  const fs::path hung = dir / "hung";
  const pid_t p1 = start({GLIDERS_BIN, "tournament", "--left", "base", "--right", "base", "--games", "2", "--jobs",
                          "2", "--out", hung.string(), "--json", "--game-timeout", "1", "server::half_time=300"},
                         dir / "hung.json");
  int st = wait_bounded(p1, std::chrono::seconds(60));
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "status " << st;
  std::vector<Row> r = rows(hung / "results.sqlite");
  ASSERT_EQ(r.size(), 2u);
  for (const Row& row : r) {
    EXPECT_EQ(row.status, "failed");
    EXPECT_NE(row.reason.find("timeout"), std::string::npos) << row.reason;
  }
  std::ifstream in(dir / "hung.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const auto j = nlohmann::json::parse(ss.str(), nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << ss.str();
  EXPECT_EQ(j.at("games").get<int>(), 0);
  EXPECT_EQ(j.at("failed").get<int>(), 2);

  // A worker that exits with an error (a bad server option value) is recorded failed with its message.
  const fs::path bad = dir / "bad";
  const pid_t p2 = start({GLIDERS_BIN, "tournament", "--left", "base", "--right", "base", "--games", "1", "--jobs",
                          "1", "--out", bad.string(), "--json", "server::half_time=not_a_number"},
                         dir / "bad.json");
  st = wait_bounded(p2, std::chrono::seconds(60));
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0) << "status " << st;
  r = rows(bad / "results.sqlite");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].status, "failed");
  EXPECT_NE(r[0].reason.find("half_time"), std::string::npos) << r[0].reason;
  fs::remove_all(dir);
}
