// The formation editor's routes against an in-process server on 127.0.0.1 (free port): listing
// the served and the team directory, documents, saving atomically with a backup, and refusing
// every path outside the two directories.
#include <gtest/gtest.h>
#include <httplib.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "gliders/view/formations.h"
#include "gliders/view/server.h"
#include "tmpdir.h"

namespace gliders::view {
namespace {

using test::TempDir;
using nlohmann::json;

std::string small_csv() {
  std::string t = "Method,DelaunayTriangulation\nRoleNumber,1,2,3,4,5,6,7,8,9,10,11\n"
                  "RoleName,Goalie,CenterBack,CenterBack,SideBack,SideBack,DefensiveHalf,OffensiveHalf,OffensiveHalf,"
                  "SideForward,SideForward,CenterForward\nSymmetryNumber,0,-1,2,-1,4,0,-1,7,-1,9,0\nSampleData\nSize,3\n"
                  "idx,ballX,ballY\n";
  const double balls[3][2] = {{0, 0}, {20, -10}, {20, 10}};
  for (int k = 0; k < 3; ++k) {
    std::ostringstream row;
    row << k << ',' << balls[k][0] << ',' << balls[k][1];
    for (int u = 1; u <= 11; ++u) row << ',' << -50 + 5 * u + balls[k][0] / 2 << ',' << (u - 6) * 3;
    t += row.str() + "\n";
  }
  return t;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class FormationRoutes : public ::testing::Test {
 protected:
  void SetUp() override {
    outer_.write("web/index.html", "<!doctype html><title>player</title>");
    outer_.write("web/formation.html", "<!doctype html><title>editor</title>");
    outer_.write("secret.conf", small_csv());
    outer_.write("logs/game/formations/normal.conf", small_csv());
    outer_.write("logs/other.conf", "not a formation");
    outer_.write("team/normal.conf", small_csv());
    outer_.write("team/notes.txt", small_csv());
    fs::create_symlink(outer_.path() / "secret.conf", outer_.path() / "team/escape.conf");
    ServerOptions o;
    o.root = outer_.path() / "logs";
    o.web_dir = outer_.path() / "web";
    o.cache_dir = outer_.path() / "cache";
    o.formations_dir = outer_.path() / "team";
    o.port = 0;
    server_ = std::make_unique<Server>(o, [](const fs::path&, const fs::path&) -> Result<void> { return {}; });
    auto port = server_->bind();
    ASSERT_TRUE(port) << port.error().to_string();
    port_ = *port;
    thread_ = std::thread([this] { (void)server_->run(); });
  }
  void TearDown() override {
    server_->stop();
    if (thread_.joinable()) thread_.join();
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_connection_timeout(5);
    c.set_read_timeout(10);
    return c;
  }
  int status_of(const std::string& target) {
    auto r = client().Get(target);
    return r ? r->status : -1;
  }
  httplib::Result put(const std::string& target, const std::string& body) {
    return client().Put(target, body, "application/json");
  }
  std::vector<std::string> stray_files(const fs::path& dir) const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename().string()[0] == '.') out.push_back(e.path().filename().string());
    return out;
  }

  TempDir outer_;
  std::unique_ptr<Server> server_;
  std::thread thread_;
  int port_ = 0;
};

TEST_F(FormationRoutes, ServesTheEditorPage) {
  auto r = client().Get("/formation");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_NE(r->body.find("<title>editor</title>"), std::string::npos);
}

TEST_F(FormationRoutes, ListsFormationsOfBothRoots) {
  auto r = client().Get("/api/formations");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const json j = json::parse(r->body);
  std::vector<std::string> files;
  for (const auto& f : j["files"]) files.push_back(f["root"].get<std::string>() + ":" + f["path"].get<std::string>());
  // other.conf is no formation, notes.txt has the wrong name, escape.conf leaves the directory.
  EXPECT_EQ(files, (std::vector<std::string>{"served:game/formations/normal.conf", "team:normal.conf"}));
  EXPECT_EQ(j["files"][0]["format"], "csv");
  EXPECT_EQ(j["roots"].size(), 2u);
}

TEST_F(FormationRoutes, GivesTheDocumentAndCppPositions) {
  auto r = client().Get("/api/formation?root=team&path=normal.conf");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json d = json::parse(r->body);
  EXPECT_EQ(d["format"], "csv");
  EXPECT_EQ(d["roles"].size(), 11u);
  EXPECT_EQ(d["roles"][1]["pair"], 3);
  EXPECT_EQ(d["roles"][2]["pair"], 2);
  EXPECT_EQ(d["samples"].size(), 3u);
  EXPECT_EQ(d["triangles"].size(), 1u);
  auto p = client().Get("/api/formation/positions?root=team&path=normal.conf&ball=20,-10;0,0");
  ASSERT_TRUE(p);
  ASSERT_EQ(p->status, 200);
  const json pos = json::parse(p->body);
  ASSERT_EQ(pos.size(), 2u);
  EXPECT_DOUBLE_EQ(pos[0]["players"][10][0].get<double>(), -50 + 55 + 10);
  EXPECT_EQ(status_of("/api/formation/positions?root=team&path=normal.conf&ball=zz"), 400);
}

TEST_F(FormationRoutes, RefusesPathsOutsideTheRoots) {
  for (const std::string bad : {"../secret.conf", "/etc/passwd", "%2e%2e/secret.conf", "escape.conf", "..%2fsecret.conf",
                                "a\\..\\..\\secret.conf", "notes.txt"})
    EXPECT_EQ(status_of("/api/formation?root=team&path=" + httplib::detail::encode_query_param(bad)), 403) << bad;
  EXPECT_EQ(status_of("/api/formation?root=elsewhere&path=normal.conf"), 403);
  EXPECT_EQ(status_of("/api/formation?root=team&path=missing.conf"), 404);
  EXPECT_EQ(status_of("/api/formation?root=served&path=other.conf"), 422);  // not a formation
  EXPECT_EQ(status_of("/api/formation?path=normal.conf"), 400);
  const std::string before = slurp(outer_.path() / "secret.conf");
  auto doc = client().Get("/api/formation?root=team&path=normal.conf");
  ASSERT_TRUE(doc);
  for (const std::string bad : {"../secret.conf", "escape.conf", "%2e%2e/secret.conf"}) {
    auto r = put("/api/formation?root=team&path=" + httplib::detail::encode_query_param(bad), doc->body);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 403) << bad;
  }
  EXPECT_EQ(slurp(outer_.path() / "secret.conf"), before);
  EXPECT_FALSE(fs::exists(outer_.path() / "secret.conf.bak"));
}

TEST_F(FormationRoutes, SavesAtomicallyWithABackup) {
  const fs::path file = outer_.path() / "team/normal.conf";
  const std::string before = slurp(file);
  auto r = client().Get("/api/formation?root=team&path=normal.conf");
  ASSERT_TRUE(r);
  json d = json::parse(r->body);
  d["samples"][1]["players"][6] = {3.25, -4.5};
  d["samples"].push_back({{"ball", {40.0, 0.0}}, {"players", d["samples"][0]["players"]}});
  auto saved = put("/api/formation?root=team&path=normal.conf", d.dump());
  ASSERT_TRUE(saved);
  ASSERT_EQ(saved->status, 200) << saved->body;
  EXPECT_EQ(slurp(outer_.path() / "team/normal.conf.bak"), before);
  const json back = json::parse(saved->body);
  EXPECT_EQ(back["samples"].size(), 4u);
  EXPECT_EQ(back["samples"][1]["players"][6], json({3.25, -4.5}));
  // The file is the team's CSV, read by our own reader with the edit in it.
  auto f = agent::Formation::load(file.string());
  ASSERT_TRUE(f.has_value()) << f.error().to_string();
  EXPECT_EQ(f->samples()[1].players[6].x, 3.25);
  EXPECT_EQ(f->samples().size(), 4u);
  EXPECT_EQ(f->meta().format, agent::FormationFormat::Csv);
  EXPECT_TRUE(stray_files(outer_.path() / "team").empty());
  // A second save keeps the first save as the backup.
  const std::string first = slurp(file);
  d["samples"][1]["players"][6] = {1.0, 1.0};
  ASSERT_EQ(put("/api/formation?root=team&path=normal.conf", d.dump())->status, 200);
  EXPECT_EQ(slurp(outer_.path() / "team/normal.conf.bak"), first);
}

TEST_F(FormationRoutes, RefusesBadDocumentsAndLeavesTheFile) {
  const fs::path file = outer_.path() / "team/normal.conf";
  const std::string before = slurp(file);
  auto r = client().Get("/api/formation?root=team&path=normal.conf");
  ASSERT_TRUE(r);
  const json good = json::parse(r->body);
  std::vector<std::string> bodies = {"not json", "[]"};
  json d = good;
  d["roles"].erase(0);
  bodies.push_back(d.dump());
  d = good;
  d["roles"][3]["name"] = "two words";
  bodies.push_back(d.dump());
  d = good;
  d["samples"][0]["players"][2] = {"x", 1};
  bodies.push_back(d.dump());
  d = good;
  d["samples"] = json::array();
  bodies.push_back(d.dump());
  d = good;
  d["format"] = "xml";
  bodies.push_back(d.dump());
  for (const auto& body : bodies) {
    auto res = put("/api/formation?root=team&path=normal.conf", body);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400) << body.substr(0, 80);
  }
  EXPECT_EQ(slurp(file), before);
  EXPECT_FALSE(fs::exists(outer_.path() / "team/normal.conf.bak"));
  EXPECT_TRUE(stray_files(outer_.path() / "team").empty());
}

TEST_F(FormationRoutes, FindsTheFormationsALogWasPlayedWith) {
  outer_.write("logs/game.rcg", "ULG6");
  outer_.write("logs/game.formations.json",
               json{{"l", (outer_.path() / "logs/game/formations").string()}, {"r", (outer_.path() / "team").string()}}.dump());
  outer_.write("logs/old.rcg.gz", "x");
  outer_.write("logs/old.formations.json", json{{"l", "/nowhere/served"}, {"r", nullptr}}.dump());
  const auto source = [&](const std::string& q) {
    auto r = client().Get("/api/formation-source?" + q);
    EXPECT_TRUE(r);
    EXPECT_EQ(r->status, 200) << q;
    return json::parse(r->body);
  };
  const json l = source("replay=game.rcg&side=l");
  EXPECT_EQ(l["root"], "served");
  EXPECT_EQ(l["path"], "game/formations/normal.conf");
  const json r = source("replay=game.rcg&side=r");
  EXPECT_EQ(r["root"], "team");
  EXPECT_EQ(r["path"], "normal.conf");
  // A directory the editor does not serve, the built-in formations, no file: the team's own.
  for (const std::string q : {"replay=old.rcg.gz&side=l", "replay=old.rcg.gz&side=r"}) {
    const json d = source(q);
    EXPECT_EQ(d["root"], "team") << q;
    EXPECT_EQ(d["path"], "normal.conf") << q;
  }
  EXPECT_EQ(formation_source_file("/a/b/x.rcg.gz"), fs::path("/a/b/x.formations.json"));
  EXPECT_EQ(formation_source_file("x.glr"), fs::path("x.formations.json"));
  EXPECT_EQ(status_of("/api/formation-source?replay=missing.rcg"), 404);
  EXPECT_EQ(status_of("/api/formation-source?replay=" + httplib::detail::encode_query_param("../secret.conf")), 403);
  EXPECT_EQ(status_of("/api/formation-source?replay=game.rcg&side=x"), 400);
}

TEST(SaveAtomically, CreatesReplacesAndFailsCleanly) {
  TempDir dir;
  const fs::path target = dir.path() / "f.conf";
  ASSERT_TRUE(save_atomically(target, "one"));
  EXPECT_EQ(slurp(target), "one");
  EXPECT_FALSE(fs::exists(dir.path() / "f.conf.bak"));  // nothing to back up
  ASSERT_TRUE(save_atomically(target, "two"));
  EXPECT_EQ(slurp(target), "two");
  EXPECT_EQ(slurp(dir.path() / "f.conf.bak"), "one");
  // A target whose directory is missing: an error, and nothing written anywhere.
  auto bad = save_atomically(dir.path() / "missing" / "f.conf", "x");
  EXPECT_FALSE(bad);
  EXPECT_FALSE(fs::exists(dir.path() / "missing"));
  // Renaming over a directory fails: the directory stays, no temporary file is left.
  fs::create_directories(dir.path() / "d.conf" / "inner");
  EXPECT_FALSE(save_atomically(dir.path() / "d.conf", "x"));
  EXPECT_TRUE(fs::is_directory(dir.path() / "d.conf"));
  for (const auto& e : fs::directory_iterator(dir.path())) EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

TEST(DefaultFormationsDir, EnvironmentFirstThenBesideTheExecutable) {
  TempDir dir;
  fs::create_directories(dir.path() / "build" / "release");
  fs::create_directories(dir.path() / "team" / "formations");
  const fs::path exe = dir.path() / "build" / "release" / "gliders";
  unsetenv("GLIDERS_FORMATIONS_DIR");
  EXPECT_EQ(default_formations_dir(exe), fs::canonical(dir.path() / "team" / "formations"));
  setenv("GLIDERS_FORMATIONS_DIR", "/somewhere", 1);
  EXPECT_EQ(default_formations_dir(exe), fs::path("/somewhere"));
  unsetenv("GLIDERS_FORMATIONS_DIR");
}

}  // namespace
}  // namespace gliders::view
