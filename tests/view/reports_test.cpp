// Tournament reports in the view server (in-process, 127.0.0.1, free port): the /reports list,
// the report page itself, its replay links turned into the player, and path safety. The report
// is the real one (gliders_tournament) written from a real Store.
#include "gliders/view/reports.h"

#include <gtest/gtest.h>
#include <httplib.h>

#include <regex>
#include <thread>

#include "gliders/tournament/report.h"
#include "gliders/tournament/store.h"
#include "gliders/view/server.h"
#include "tmpdir.h"

namespace gliders::view {
namespace {

using test::TempDir;

class ReportRoutesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    outer_.write("secret/report.html", "<p>secret</p>");
    outer_.write("secret/x.rcg", "ULG6");
    outer_.write("web/index.html", "<!doctype html><title>player</title>");
    outer_.write("root/notes.txt", "text");
    write_tournament(outer_.path() / "root" / "runs" / "t1");
    fs::create_symlink(outer_.path() / "secret", outer_.path() / "root" / "escape");

    ServerOptions o;
    o.root = outer_.path() / "root";
    o.web_dir = outer_.path() / "web";
    o.cache_dir = outer_.path() / "cache";
    o.port = 0;
    server_ = std::make_unique<Server>(o, [](const fs::path&, const fs::path& out) -> Result<void> {
      std::ofstream(out, std::ios::binary) << "CONVERTED";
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

  static void write_tournament(const fs::path& dir) {
    fs::create_directories(dir);
    auto store = tournament::Store::open((dir / "results.sqlite").string(), {{"team_a", "gliders"}, {"team_b", "base"}});
    ASSERT_TRUE(store) << store.error().to_string();
    for (int i = 0; i < 3; ++i) {
      tournament::GameRecord g;
      g.index = i;
      g.team_a = "gliders";
      g.team_b = "base";
      g.a_left = i % 2 == 0;
      g.score_a = i;
      g.ok = true;
      const fs::path gd = dir / "games" / ("game_000" + std::to_string(i));
      fs::create_directories(gd);
      g.rcg = (gd / ("2026 game" + std::to_string(i) + ".rcg")).string();
      std::ofstream(g.rcg) << "ULG6";
      ASSERT_TRUE((*store)->put(g));
    }
    auto written = tournament::write_report(dir);
    ASSERT_TRUE(written) << written.error().to_string();
  }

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
};

TEST_F(ReportRoutesTest, ListsTheReportsBelowTheRootOnly) {
  auto listed = list_reports(outer_.path() / "root", 6);
  ASSERT_TRUE(listed);
  EXPECT_EQ(*listed, std::vector<std::string>{"runs/t1/report.html"});  // not the one behind the link out
  auto page = get("/reports");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("href=\"/report/runs/t1/report.html\""), std::string::npos) << page->body;
  EXPECT_EQ(page->body.find("secret"), std::string::npos);
}

TEST_F(ReportRoutesTest, ServesTheReportAndItsLinksOpenThePlayerOnThatGame) {
  auto page = get("/report/runs/t1/report.html");
  ASSERT_TRUE(page);
  ASSERT_EQ(page->status, 200);
  EXPECT_NE(page->get_header_value("Content-Type").find("text/html"), std::string::npos);
  EXPECT_NE(page->body.find("W / D / L"), std::string::npos);

  const std::regex href("class=\"replay\" href=\"([^\"]+)\"");
  int links = 0;
  for (auto it = std::sregex_iterator(page->body.begin(), page->body.end(), href); it != std::sregex_iterator(); ++it) {
    // The browser resolves the relative link against /report/runs/t1/report.html.
    auto hop = get("/report/runs/t1/" + (*it)[1].str());
    ASSERT_TRUE(hop);
    EXPECT_EQ(hop->status, 302) << (*it)[1].str();
    // (httplib's client percent-decodes Location; player_url's encoding is checked below.)
    const std::string location = hop->get_header_value("Location");
    const std::string n = std::to_string(links);
    const std::string rel = "runs/t1/games/game_000" + n + "/2026 game" + n + ".rcg";
    EXPECT_EQ(location, "/?replay=" + rel);
    // The player then asks for exactly that path, which the server can hand out.
    httplib::Client c("127.0.0.1", port_);
    auto replay = c.Get("/api/replay", httplib::Params{{"path", rel}}, httplib::Headers{});
    ASSERT_TRUE(replay);
    EXPECT_EQ(replay->status, 200) << replay->body;
    EXPECT_EQ(replay->body, "CONVERTED");
    ++links;
  }
  EXPECT_EQ(links, 3);
}

TEST_F(ReportRoutesTest, RefusesPathsOutsideTheRootAndOtherFiles) {
  for (const std::string bad : {"/report/../secret/report.html", "/report/%2e%2e/secret/report.html",
                                "/report/escape/report.html", "/report/escape/x.rcg", "/report/%252e%252e/secret/x.rcg",
                                "/report//etc/passwd"}) {
    auto r = get(bad);
    ASSERT_TRUE(r) << bad;
    EXPECT_TRUE(r->status == 403 || r->status == 400 || r->status == 404) << bad << " -> " << r->status;
    EXPECT_EQ(r->body.find("secret</p>"), std::string::npos) << bad;
  }
  auto other = get("/report/notes.txt");
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 403);
  EXPECT_EQ(other->body.find("text\n"), std::string::npos);
  auto sqlite = get("/report/runs/t1/results.sqlite");
  ASSERT_TRUE(sqlite);
  EXPECT_EQ(sqlite->status, 403);
  auto missing = get("/report/runs/t2/report.html");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
}

TEST(PlayerUrl, EncodesThePathAsOneQueryValue) {
  EXPECT_EQ(player_url("a b/c+d&e.rcg"), "/?replay=a%20b%2Fc%2Bd%26e.rcg");
}

}  // namespace
}  // namespace gliders::view
