// The HTTP routes, against an in-process server on 127.0.0.1 and a free port. The converter
// here is a test double that records its calls; `gliders view` wires the real one.
#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <thread>

#include "gliders/view/server.h"
#include "tmpdir.h"

namespace gliders::view {
namespace {

using test::TempDir;

class ServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    outer_.write("secret.rcg", "secret");
    outer_.write("web/index.html", "<!doctype html><title>player</title>");
    outer_.write("web/src/app.js", "export const x = 1;");
    outer_.write("web/css/player.css", "body{}");
    outer_.write("web/package.json", "{}");
    outer_.write("root/games/one.rcg", "ULG6 one");
    outer_.write("root/ready" + kReplayExtensions.front(), "REPLAYBYTES");
    outer_.write("root/broken.rcg", "bad");
    outer_.write("root/notes.txt", "text");
    fs::create_symlink(outer_.path() / "secret.rcg", outer_.path() / "root/escape.rcg");

    ServerOptions o;
    o.root = outer_.path() / "root";
    o.web_dir = outer_.path() / "web";
    o.cache_dir = outer_.path() / "cache";
    o.port = 0;
    adjust(o);
    // As `gliders view`: the debug stream directory next to a log feeds its conversion.
    o.conversion_inputs = [](const fs::path& rcg) {
      const fs::path stream = rcg.parent_path() / (rcg.stem().string() + ".debug");
      return fs::is_directory(stream) ? std::vector<fs::path>{stream} : std::vector<fs::path>{};
    };
    server_ = std::make_unique<Server>(o, [this](const fs::path& rcg, const fs::path& out) -> Result<void> {
      ++conversions_;
      if (rcg.filename() == "broken.rcg") return fail(rcg.string(), 0, "not an rcg");
      std::ofstream(out, std::ios::binary) << "CONVERTED:" << rcg.filename().string();
      return {};
    });
    auto port = server_->bind();
    ASSERT_TRUE(port) << port.error().to_string();
    port_ = *port;
    thread_ = std::thread([this] { (void)server_->run(); });
  }
  void TearDown() override {
    server_->stop();
    if (thread_.joinable()) thread_.join();
  }

  virtual void adjust(ServerOptions&) {}

  httplib::Result get(const std::string& path) {
    httplib::Client c("127.0.0.1", port_);
    c.set_connection_timeout(5);
    c.set_read_timeout(10);
    return c.Get(path);
  }

  TempDir outer_;
  std::unique_ptr<Server> server_;
  std::thread thread_;
  int port_ = 0;
  std::atomic<int> conversions_{0};
};

TEST_F(ServerTest, ServesThePlayerFiles) {
  auto index = get("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->status, 200);
  EXPECT_NE(index->body.find("<title>player</title>"), std::string::npos);
  EXPECT_NE(index->get_header_value("Content-Type").find("text/html"), std::string::npos);
  auto js = get("/src/app.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->status, 200);
  EXPECT_NE(js->get_header_value("Content-Type").find("javascript"), std::string::npos);
  auto css = get("/css/player.css");
  ASSERT_TRUE(css);
  EXPECT_EQ(css->status, 200);
  auto other = get("/package.json");
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 404);
}

// scripts/main: the page opens on the match just played; the player's own URLs still work.
class OpeningServerTest : public ServerTest {
  void adjust(ServerOptions& o) override { o.open_replay = "games/one b.rcg"; }
};

TEST_F(OpeningServerTest, RedirectsTheBarePageToTheMatch) {
  auto bare = get("/");
  ASSERT_TRUE(bare);
  EXPECT_EQ(bare->status, 302);
  // httplib's client percent-decodes Location (player_url's encoding: reports_test).
  EXPECT_EQ(bare->get_header_value("Location"), "/?replay=games/one b.rcg");
  auto chosen = get("/?replay=ready" + kReplayExtensions.front());
  ASSERT_TRUE(chosen);
  EXPECT_EQ(chosen->status, 200);
  EXPECT_NE(chosen->body.find("<title>player</title>"), std::string::npos);
}

TEST_F(ServerTest, ListsReplaysAndLogs) {
  auto res = get("/api/list");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  const auto j = nlohmann::json::parse(res->body);
  std::vector<std::string> paths;
  for (const auto& e : j.at("logs")) paths.push_back(e.at("path").get<std::string>());
  const std::vector<std::string> want = {"broken.rcg", "games/one.rcg", "ready" + kReplayExtensions.front()};
  EXPECT_EQ(paths, want);
  EXPECT_EQ(j["logs"][1]["kind"], "rcg");
  EXPECT_EQ(j["logs"][2]["kind"], "replay");
  EXPECT_EQ(j["logs"][1]["bytes"], 8);
}

TEST_F(ServerTest, ServesReplaysAndConvertsLogsOnceIntoTheCache) {
  auto ready = get("/api/replay?path=ready" + kReplayExtensions.front());
  ASSERT_TRUE(ready);
  EXPECT_EQ(ready->status, 200);
  EXPECT_EQ(ready->body, "REPLAYBYTES");
  EXPECT_EQ(conversions_, 0);

  auto one = get("/api/replay?path=games%2Fone.rcg");
  ASSERT_TRUE(one);
  EXPECT_EQ(one->status, 200);
  EXPECT_EQ(one->body, "CONVERTED:one.rcg");
  EXPECT_EQ(conversions_, 1);
  auto again = get("/api/replay?path=games/one.rcg");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->body, "CONVERTED:one.rcg");
  EXPECT_EQ(conversions_, 1);
  EXPECT_TRUE(fs::exists(cache_path(outer_.path() / "cache", outer_.path() / "root/games/one.rcg")));
}

TEST_F(ServerTest, ADebugStreamAddedLaterIsConvertedAgain) {
  auto first = get("/api/replay?path=games%2Fone.rcg");
  ASSERT_TRUE(first);
  EXPECT_EQ(first->status, 200);
  EXPECT_EQ(conversions_, 1);
  outer_.write("root/games/one.debug/base-l-7.jsonl", "{}\n");
  auto with_stream = get("/api/replay?path=games%2Fone.rcg");
  ASSERT_TRUE(with_stream);
  EXPECT_EQ(with_stream->status, 200);
  EXPECT_EQ(conversions_, 2);
  auto again = get("/api/replay?path=games%2Fone.rcg");
  ASSERT_TRUE(again);
  EXPECT_EQ(conversions_, 2);
  outer_.write("root/games/one.debug/base-l-7.jsonl", "{}\n{}\n");  // the stream rewritten
  auto rewritten = get("/api/replay?path=games%2Fone.rcg");
  ASSERT_TRUE(rewritten);
  EXPECT_EQ(conversions_, 3);
}

TEST_F(ServerTest, FailedConversionIs500AndNotCached) {
  auto res = get("/api/replay?path=broken.rcg");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 500);
  EXPECT_NE(res->body.find("not an rcg"), std::string::npos);
  auto again = get("/api/replay?path=broken.rcg");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 500);
  EXPECT_EQ(conversions_, 2);
}

TEST_F(ServerTest, RefusesPathsOutsideTheRoot) {
  const std::string secret = (outer_.path() / "secret.rcg").string();
  for (const char* q : {"..%2Fsecret.rcg", "../secret.rcg", "%2E%2E/secret.rcg", "%252e%252e%252fsecret.rcg",
                              "escape.rcg", "games%2F..%2F..%2Fsecret.rcg", "notes.txt"}) {
    auto res = get(std::string("/api/replay?path=") + q);
    ASSERT_TRUE(res) << q;
    EXPECT_EQ(res->status, 403) << q << ": " << res->body;
    EXPECT_EQ(res->body.find("secret"), std::string::npos) << q;
  }
  auto abs = get("/api/replay?path=" + httplib::detail::encode_query_param(secret));
  ASSERT_TRUE(abs);
  EXPECT_EQ(abs->status, 403);
  for (const char* p : {"/src/../../secret.rcg", "/src/%2e%2e/%2e%2e/secret.rcg", "/css/..%2f..%2fsecret.rcg"}) {
    auto res = get(p);
    ASSERT_TRUE(res) << p;
    EXPECT_TRUE(res->status == 403 || res->status == 404) << p << " gave " << res->status;
    EXPECT_EQ(res->body.find("secret\n"), std::string::npos) << p;
    EXPECT_NE(res->body, "secret");
  }
  auto missing = get("/api/replay?path=nope.rcg");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  auto no_param = get("/api/replay");
  ASSERT_TRUE(no_param);
  EXPECT_EQ(no_param->status, 400);
  EXPECT_EQ(conversions_, 0);
}

TEST(ServerBind, RefusesMissingDirectories) {
  TempDir d;
  ServerOptions o;
  o.root = d.path() / "missing";
  o.web_dir = d.path();
  o.port = 0;
  Server s(o, [](const fs::path&, const fs::path&) -> Result<void> { return {}; });
  EXPECT_FALSE(s.bind());
}

}  // namespace
}  // namespace gliders::view
