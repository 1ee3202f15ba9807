// The server with the real converter (gliders_log) on the recorded fixtures: every fixture rcg
// is listed, and short logs of a text and a binary format convert into replays that decode to
// as many frames as the rcg has show records.
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "gliders/log/rcg.h"
#include "gliders/log/replay.h"
#include "gliders/view/server.h"
#include "tmpdir.h"

namespace gliders::view {
namespace {

const fs::path kFixtures = GLIDERS_FIXTURES;

class FixtureServer : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_directory(kFixtures / "rcg")) GTEST_SKIP() << "fixtures not found at " << kFixtures;
    ServerOptions o;
    o.root = kFixtures;
    o.web_dir = GLIDERS_WEB_SOURCE_DIR;
    o.cache_dir = tmp_.path() / "cache";
    o.port = 0;
    server_ = std::make_unique<Server>(o, [](const fs::path& in, const fs::path& out) {
      return log::convert_rcg_to_replay(in.string(), out.string());
    });
    auto port = server_->bind();
    ASSERT_TRUE(port) << port.error().to_string();
    port_ = *port;
    thread_ = std::thread([this] { (void)server_->run(); });
  }
  void TearDown() override {
    if (server_) server_->stop();
    if (thread_.joinable()) thread_.join();
  }
  httplib::Result get(const std::string& path) {
    httplib::Client c("127.0.0.1", port_);
    c.set_connection_timeout(5);
    c.set_read_timeout(120);
    return c.Get(path);
  }

  test::TempDir tmp_;
  std::unique_ptr<Server> server_;
  std::thread thread_;
  int port_ = 0;
};

TEST_F(FixtureServer, ListsEveryFixtureLog) {
  std::set<std::string> want;
  for (const char* sub : {"rcg", "physics", "transcripts"})
    for (const auto& e : fs::directory_iterator(kFixtures / sub))
      if (classify(e.path()) == FileKind::Rcg) want.insert(std::string(sub) + "/" + e.path().filename().string());
  ASSERT_EQ(want.size(), 11u);
  auto res = get("/api/list");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  std::set<std::string> got;
  const auto list = nlohmann::json::parse(res->body);
  for (const auto& e : list.at("logs")) got.insert(e.at("path").get<std::string>());
  EXPECT_EQ(got, want);
}

TEST_F(FixtureServer, ConvertsShortLogsOnDemand) {
  for (const char* rel : {"rcg/v6-text-short.rcg.gz", "rcg/v2-binary-short.rcg.gz"}) {
    auto res = get(std::string("/api/replay?path=") + rel);
    ASSERT_TRUE(res) << rel;
    ASSERT_EQ(res->status, 200) << rel << ": " << res->body;
    ASSERT_GE(res->body.size(), 8u);
    EXPECT_EQ(res->body.substr(0, 4), "GLRP");
    auto replay = log::decode_replay(res->body);
    ASSERT_TRUE(replay) << replay.error().to_string();
    auto game = log::read_rcg((kFixtures / rel).string());
    ASSERT_TRUE(game) << game.error().to_string();
    EXPECT_EQ(replay->frames.size(), game->frames.size()) << rel;
    EXPECT_EQ(replay->team_l, "HELIOS_L");
    EXPECT_TRUE(fs::exists(cache_path(tmp_.path() / "cache", kFixtures / rel))) << rel;
    auto again = get(std::string("/api/replay?path=") + rel);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->body, res->body);
  }
}

}  // namespace
}  // namespace gliders::view
