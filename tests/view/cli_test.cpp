// `gliders view` as a process: it prints its address for --port 0, serves the list and a
// converted replay, refuses a path outside its directory, and exits 0 on SIGTERM; a debug
// stream written after the first view of its log is attached at the next request.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <regex>
#include <string>
#include <thread>

#include "tmpdir.h"

namespace {

namespace fs = std::filesystem;

struct Child {
  pid_t pid = -1;
  int out_fd = -1;
  ~Child() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
    if (out_fd >= 0) close(out_fd);
  }
};

// Reads the child's stdout until the address line shows up (bounded).
int read_port(int fd) {
  std::string out;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  const std::regex addr(R"(http://127\.0\.0\.1:(\d+)/)");
  while (std::chrono::steady_clock::now() < until) {
    fd_set set;
    FD_ZERO(&set);
    FD_SET(fd, &set);
    timeval tv{0, 200000};
    if (select(fd + 1, &set, nullptr, nullptr, &tv) > 0) {
      char buf[512];
      const ssize_t n = read(fd, buf, sizeof buf);
      if (n <= 0) return -1;
      out.append(buf, static_cast<std::size_t>(n));
      std::smatch m;
      if (std::regex_search(out, m, addr)) return std::stoi(m[1].str());
    }
  }
  return -1;
}

// Starts `gliders view ROOT --port 0 --cache CACHE` with its stdout on a pipe and returns the
// port it prints (-1 when it did not start or print one).
int start_view(Child& child, const std::string& root, const std::string& cache) {
  int pipefd[2];
  if (pipe(pipefd) != 0) return -1;
  child.pid = fork();
  if (child.pid == 0) {
    dup2(pipefd[1], 1);
    close(pipefd[0]);
    close(pipefd[1]);
    execl(GLIDERS_BIN, GLIDERS_BIN, "view", root.c_str(), "--host", "127.0.0.1", "--port", "0", "--cache",
          cache.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  close(pipefd[1]);
  child.out_fd = pipefd[0];
  return child.pid > 0 ? read_port(child.out_fd) : -1;
}

TEST(ViewCommand, ServesAndStopsOnSigterm) {
  const fs::path fixtures = GLIDERS_FIXTURES;
  if (!fs::is_directory(fixtures / "rcg")) GTEST_SKIP() << "fixtures not found";
  gliders::view::test::TempDir tmp;
  Child child;
  const int port = start_view(child, fixtures.string(), (tmp.path() / "cache").string());
  ASSERT_GT(port, 0) << "no address printed";

  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(120);
  auto list = c.Get("/api/list");
  ASSERT_TRUE(list);
  EXPECT_EQ(list->status, 200);
  EXPECT_NE(list->body.find("rcg/full-v6-match.rcg.gz"), std::string::npos);
  auto index = c.Get("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->status, 200);
  EXPECT_NE(index->body.find("src/main.js"), std::string::npos);
  auto replay = c.Get("/api/replay?path=rcg%2Fv6-text-short.rcg.gz");
  ASSERT_TRUE(replay);
  EXPECT_EQ(replay->status, 200) << replay->body;
  EXPECT_EQ(replay->body.substr(0, 4), "GLRP");
  auto out = c.Get("/api/replay?path=..%2Ffixtures%2Frcg%2Fv6-text-short.rcg.gz");
  ASSERT_TRUE(out);
  EXPECT_EQ(out->status, 403);
  // The match statistics for the player's panel (docs/stats.md), from the rcg.
  auto stats = c.Get("/api/stats?path=rcg%2Fv6-text-short.rcg.gz");
  ASSERT_TRUE(stats);
  EXPECT_EQ(stats->status, 200) << stats->body;
  EXPECT_NE(stats->body.find("\"timeline\""), std::string::npos);
  EXPECT_NE(stats->body.find("\"possession\""), std::string::npos);
  auto stats_out = c.Get("/api/stats?path=..%2Ffixtures%2Frcg%2Fv6-text-short.rcg.gz");
  ASSERT_TRUE(stats_out);
  EXPECT_EQ(stats_out->status, 403);

  ASSERT_EQ(kill(child.pid, SIGTERM), 0);
  int status = 0;
  pid_t done = 0;
  for (int i = 0; i < 100 && done == 0; ++i) {
    done = waitpid(child.pid, &status, WNOHANG);
    if (done == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(done, child.pid) << "gliders view did not stop within 5 s of SIGTERM";
  child.pid = -1;
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

// The stream a log's conversion attaches is part of the cache key: written after the first
// view, it is there at the next request (no `touch LOG.rcg` needed).
TEST(ViewCommand, ADebugStreamWrittenAfterTheFirstViewIsAttached) {
  const fs::path fixtures = GLIDERS_FIXTURES;
  if (!fs::is_regular_file(fixtures / "rcg/v6-text-short.rcg.gz")) GTEST_SKIP() << "fixtures not found";
  gliders::view::test::TempDir tmp;
  fs::create_directories(tmp.path() / "root");
  fs::copy_file(fixtures / "rcg/v6-text-short.rcg.gz", tmp.path() / "root/g.rcg.gz");
  const std::string root = (tmp.path() / "root").string(), cache = (tmp.path() / "cache").string();
  Child child;
  const int port = start_view(child, root, cache);
  ASSERT_GT(port, 0) << "no address printed";
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(60);
  auto plain = client.Get("/api/replay?path=g.rcg.gz");
  ASSERT_TRUE(plain);
  ASSERT_EQ(plain->status, 200) << plain->body;

  tmp.write("root/g.debug/base-l-7.jsonl",
            R"({"t":2,"side":"l","unum":7,"role":"position","chosen":{"kind":"home","x":-10.0,"y":5.0}})"
            "\n");
  auto with_stream = client.Get("/api/replay?path=g.rcg.gz");
  ASSERT_TRUE(with_stream);
  ASSERT_EQ(with_stream->status, 200) << with_stream->body;
  EXPECT_GT(with_stream->body.size(), plain->body.size()) << "the decision section was not attached";
  int entries = 0;
  for (const auto& e : fs::directory_iterator(cache)) entries += e.path().extension() == ".glr";
  EXPECT_EQ(entries, 2) << "one cache entry without the stream, one with it";
}

}  // namespace
