// Formations: exact at the samples, convex blends inside, readers for agent2d's formats.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "gliders/agent/formation.h"

// The repository root, given by CMake (__FILE__ may be relative, e.g. under ccache's base_dir).
static std::string source_dir() { return GLIDERS_SOURCE_DIR; }

namespace gliders::agent {
namespace {

TEST(Formation, ExactAtSamples) {
  const FormationSet set = FormationSet::builtin();
  for (const Formation* f : {&set.normal, &set.offense, &set.defense, &set.setplay_ours, &set.setplay_theirs}) {
    ASSERT_GE(f->samples().size(), 3u);
    ASSERT_FALSE(f->triangles().empty());
    for (const auto& smp : f->samples())
      for (int u = 1; u <= 11; ++u) {
        const Vec2 p = f->position(u, smp.ball);
        EXPECT_NEAR(p.x, smp.players[static_cast<std::size_t>(u - 1)].x, 1e-6);
        EXPECT_NEAR(p.y, smp.players[static_cast<std::size_t>(u - 1)].y, 1e-6);
      }
  }
}

TEST(Formation, BlendInsideTriangleAndClampOutside) {
  std::vector<FormationSample> samples(3);
  samples[0].ball = {0, 0};
  samples[1].ball = {10, 0};
  samples[2].ball = {0, 10};
  for (std::size_t u = 0; u < 11; ++u) {
    samples[0].players[u] = {0.0, static_cast<double>(u)};
    samples[1].players[u] = {10.0, static_cast<double>(u)};
    samples[2].players[u] = {0.0, 10.0 + static_cast<double>(u)};
  }
  auto f = Formation::from_samples(samples);
  ASSERT_TRUE(f.has_value());
  const Vec2 mid = f->position(1, {5, 0});
  EXPECT_NEAR(mid.x, 5.0, 1e-9);
  EXPECT_NEAR(mid.y, 0.0, 1e-9);
  const Vec2 c = f->position(3, {2, 3});  // barycentric: 0.5, 0.2, 0.3
  EXPECT_NEAR(c.x, 2.0, 1e-9);
  EXPECT_NEAR(c.y, 2.0 + 3.0, 1e-9);
  // outside: moved onto the nearest point of the triangulation ((5,5) on the hypotenuse)
  const Vec2 o = f->position(1, {20, 20});
  EXPECT_NEAR(o.x, 5.0, 1e-9);
  EXPECT_NEAR(o.y, 5.0, 1e-9);
}

TEST(Formation, LostBallEstimateGivesFinitePositions) {
  const FormationSet set = FormationSet::builtin();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Vec2 ball : {Vec2{nan, 0.0}, Vec2{0.0, nan}, Vec2{std::numeric_limits<double>::infinity(), 1.0}})
    for (int u = 1; u <= 11; ++u) {
      const Vec2 p = set.normal.position(u, ball);
      EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << "unum " << u;
    }
}

constexpr const char* kTextV2 =
    "Formation DelaunayTriangulation 2\n"
    "Begin Roles\n1 Goalie 0\n2 CenterBack -1\n3 CenterBack 2\n4 SideBack -1\n5 SideBack 4\n"
    "6 DefensiveHalf 0\n7 OffensiveHalf -1\n8 OffensiveHalf 7\n9 SideForward -1\n10 SideForward 9\n"
    "11 CenterForward 0\nEnd Roles\nBegin Samples 2 3\n";

std::string sample_block(int k, double bx, double by) {
  std::ostringstream o;
  o << "----- " << k << " -----\nBall " << bx << ' ' << by << '\n';
  for (int u = 1; u <= 11; ++u) o << u << ' ' << (bx * 0.5 - 40 + u * 3) << ' ' << (by * 0.3 + u) << '\n';
  return o.str();
}

TEST(Formation, ReadsTextV2) {
  const std::string text = std::string(kTextV2) + sample_block(0, 0, 0) + sample_block(1, 30, -20) +
                           sample_block(2, 30, 20) + "End Samples\nEnd\n";
  auto f = Formation::parse(text, "v2");
  ASSERT_TRUE(f.has_value()) << f.error().to_string();
  EXPECT_EQ(f->samples().size(), 3u);
  EXPECT_EQ(f->role(3).name, "CenterBack");
  EXPECT_EQ(f->role(3).symmetry, 2);
  EXPECT_EQ(f->role(9).type, "FW");
  const Vec2 p = f->position(4, {30, -20});
  EXPECT_NEAR(p.x, 15 - 40 + 12, 1e-9);
  EXPECT_NEAR(p.y, -6 + 4, 1e-9);
}

TEST(Formation, CsvRoundTrip) {
  const Formation& f = FormationSet::builtin().normal;
  auto g = Formation::parse(f.to_csv(), "csv");
  ASSERT_TRUE(g.has_value()) << g.error().to_string();
  ASSERT_EQ(g->samples().size(), f.samples().size());
  for (double bx : {-40.0, -3.3, 12.0, 47.0})
    for (double by : {-30.0, 0.5, 21.0})
      EXPECT_LT(g->position(8, {bx, by}).dist(f.position(8, {bx, by})), 0.02);
  EXPECT_EQ(g->role(6).name, "DefensiveHalf");
}

TEST(Formation, ReadsStatic) {
  std::string text = "Formation Static\n# comment\n";
  for (int u = 1; u <= 11; ++u) text += std::to_string(u) + " Role" + std::to_string(u) + " " + std::to_string(-u) + " 1.5\n";
  auto f = Formation::parse(text, "static");
  ASSERT_TRUE(f.has_value()) << f.error().to_string();
  EXPECT_TRUE(f->is_static());
  EXPECT_EQ(f->position(5, {30, 30}).x, -5.0);
}

TEST(Formation, ErrorsNameTheLine) {
  const std::string text = std::string(kTextV2) + "----- 0 -----\nBall 0 zero\n";
  auto f = Formation::parse(text, "bad.conf");
  ASSERT_FALSE(f.has_value());
  EXPECT_EQ(f.error().where, "bad.conf");
  EXPECT_EQ(f.error().offset, text.find("Ball 0 zero"));
  EXPECT_FALSE(Formation::parse("", "empty").has_value());
  EXPECT_FALSE(Formation::parse("Method,Voronoi\n", "m").has_value());
  EXPECT_FALSE(Formation::parse("Method,DelaunayTriangulation\nSampleData\n0,1,2\n", "short").has_value());
  EXPECT_FALSE(Formation::parse("Formation Static\n1 Goalie -50 0\n", "missing").has_value());
}

// A hand-written file in librcsc's JSON form (formation_dt, 2023+): three samples.
std::string json_formation(double ball2_x = 30.0) {
  std::ostringstream o;
  o << "{\n \"method\" : \"DelaunayTriangulation\",\n \"role\" : [\n";
  const char* names[] = {"Goalie", "CenterBack", "CenterBack", "SideBack", "SideBack", "DefensiveHalf",
                         "OffensiveHalf", "OffensiveHalf", "SideForward", "SideForward", "CenterForward"};
  const char* types[] = {"G", "DF", "DF", "DF", "DF", "MF", "MF", "MF", "FW", "FW", "FW"};
  const int pairs[] = {0, -1, 2, -1, 4, 0, -1, 7, -1, 9, 0};
  for (int u = 1; u <= 11; ++u)
    o << "  { \"number\" : " << u << ", \"name\" : \"" << names[u - 1] << "\", \"type\" : \"" << types[u - 1]
      << "\", \"pair\" : " << pairs[u - 1] << " }" << (u < 11 ? ",\n" : "\n");
  o << " ],\n \"data\" : [\n";
  const double balls[3][2] = {{0.0, 0.0}, {ball2_x, 0.0}, {0.0, 20.0}};
  for (int k = 0; k < 3; ++k) {
    o << "  { \"index\" : " << k << ", \"ball\" : { \"x\" : " << balls[k][0] << ", \"y\" : " << balls[k][1] << " }";
    for (int u = 1; u <= 11; ++u)
      o << ", \"" << u << "\" : { \"x\" : " << -50.0 + 4.0 * u + balls[k][0] / 2 << ", \"y\" : " << u - 6.0 + balls[k][1] / 2 << " }";
    o << " }" << (k < 2 ? ",\n" : "\n");
  }
  o << " ]\n}\n";
  return o.str();
}

TEST(Formation, ReadsJson) {
  auto f = Formation::parse(json_formation(), "normal.conf");
  ASSERT_TRUE(f.has_value()) << f.error().to_string();
  EXPECT_FALSE(f->is_static());
  EXPECT_EQ(f->samples().size(), 3u);
  EXPECT_EQ(f->role(6).name, "DefensiveHalf");
  EXPECT_EQ(f->role(6).type, "MF");
  EXPECT_EQ(f->role(3).symmetry, 2);
  EXPECT_EQ(f->role(2).symmetry, -1);
  // exact at a sample, linear blend inside the triangle
  EXPECT_NEAR(f->position(11, {30, 0}).x, -50.0 + 44.0 + 15.0, 1e-9);
  EXPECT_NEAR(f->position(11, {10, 5}).x, -50.0 + 44.0 + 5.0, 1e-9);
  EXPECT_NEAR(f->position(11, {10, 5}).y, 5.0 + 2.5, 1e-9);
  // and the same positions as the CSV the formation writes
  auto g = Formation::parse(f->to_csv(), "csv");
  ASSERT_TRUE(g.has_value()) << g.error().to_string();
  EXPECT_NEAR(g->position(7, {12, 4}).dist(f->position(7, {12, 4})), 0.0, 1e-9);
}

// Written by hand in the layout of librcsc's formation writer (tabs, "index", spaces before ':').
constexpr const char* kHandWrittenJson = R"({
	"method" : "Static",
	"role" : [
		{ "number" :  1, "name" : "Goalie",        "type" : "G",  "pair" :  0 },
		{ "number" :  2, "name" : "CenterBack",    "type" : "DF", "pair" : -1 },
		{ "number" :  3, "name" : "CenterBack",    "type" : "DF", "pair" :  2 },
		{ "number" :  4, "name" : "SideBack",      "type" : "DF", "pair" : -1 },
		{ "number" :  5, "name" : "SideBack",      "type" : "DF", "pair" :  4 },
		{ "number" :  6, "name" : "DefensiveHalf", "type" : "MF", "pair" :  0 },
		{ "number" :  7, "name" : "OffensiveHalf", "type" : "MF", "pair" : -1 },
		{ "number" :  8, "name" : "OffensiveHalf", "type" : "MF", "pair" :  7 },
		{ "number" :  9, "name" : "SideForward",   "type" : "FW", "pair" : -1 },
		{ "number" : 10, "name" : "SideForward",   "type" : "FW", "pair" :  9 },
		{ "number" : 11, "name" : "CenterForward", "type" : "FW", "pair" :  0 }
	],
	"data" : [
		{
			"index" : 0,
			"ball" : { "x" : 0.0, "y" : 0.0 },
			"1" :  { "x" : -50.0, "y" :   0.0 },
			"2" :  { "x" : -18.0, "y" :  -5.0 },
			"3" :  { "x" : -18.0, "y" :   5.0 },
			"4" :  { "x" : -15.0, "y" : -20.0 },
			"5" :  { "x" : -15.0, "y" :  20.0 },
			"6" :  { "x" : -12.0, "y" :   0.0 },
			"7" :  { "x" :  -8.0, "y" :  -9.0 },
			"8" :  { "x" :  -8.0, "y" :   9.0 },
			"9" :  { "x" :  -1.5, "y" : -19.0 },
			"10" : { "x" :  -1.5, "y" :  19.0 },
			"11" : { "x" :  -1.0, "y" :   0.0 }
		}
	]
}
)";

TEST(Formation, ReadsHandWrittenJson) {
  auto f = Formation::parse(kHandWrittenJson, "before-kick-off.conf");
  ASSERT_TRUE(f.has_value()) << f.error().to_string();
  EXPECT_TRUE(f->is_static());
  EXPECT_EQ(f->role(9).name, "SideForward");
  EXPECT_EQ(f->role(10).symmetry, 9);
  EXPECT_EQ(f->position(4, {20, 10}), (Vec2{-15.0, -20.0}));
  EXPECT_EQ(f->position(11, {-30, 0}), (Vec2{-1.0, 0.0}));
}

TEST(Formation, ReadsJsonStatic) {
  std::string text = json_formation();
  text.replace(text.find("DelaunayTriangulation"), 21, "Static");
  auto f = Formation::parse(text, "static.conf");
  ASSERT_TRUE(f.has_value()) << f.error().to_string();
  EXPECT_TRUE(f->is_static());
  EXPECT_EQ(f->position(1, {30, 30}).x, -46.0);
}

TEST(Formation, JsonErrorsNameFileAndPosition) {
  auto expect_error = [](std::string text, const std::string& where_part, const std::string& what_part) {
    auto f = Formation::parse(text, "f.conf");
    ASSERT_FALSE(f.has_value()) << where_part;
    EXPECT_NE(f.error().where.find("f.conf"), std::string::npos) << f.error().to_string();
    EXPECT_NE(f.error().to_string().find(where_part), std::string::npos) << f.error().to_string();
    EXPECT_NE(f.error().what.find(what_part), std::string::npos) << f.error().to_string();
  };
  const std::string good = json_formation();
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  // syntax error: the byte offset of the problem
  {
    std::string t = good.substr(0, good.size() / 2);
    auto f = Formation::parse(t, "f.conf");
    ASSERT_FALSE(f.has_value());
    EXPECT_EQ(f.error().where, "f.conf");
    EXPECT_GT(f.error().offset, 0u);
    EXPECT_NE(f.error().what.find("bad JSON"), std::string::npos);
  }
  expect_error(replaced("DelaunayTriangulation", "Voronoi"), "/method", "unsupported method");
  expect_error(replaced("\"number\" : 5,", "\"number\" : 12,"), "/role/4/number", "1..11");
  expect_error(replaced("\"number\" : 5,", "\"number\" : 4,"), "/role/4/number", "twice");
  expect_error(replaced("\"type\" : \"MF\"", "\"type\" : \"XX\""), "/role/5/type", "G, DF, MF or FW");
  expect_error(replaced("\"10\" : { \"x\" : ", "\"10\" : { \"xx\" : "), "/data/0/10/x", "missing number");
  expect_error(replaced("\"ball\"", "\"bal\""), "/data/0/ball", "missing position");
  expect_error(replaced("\"data\"", "\"samples\""), "/data", "missing");
  expect_error("{ \"method\" : \"DelaunayTriangulation\" }", "/role", "missing role");
  expect_error("[1, 2]", "/", "object");
}

TEST(Formation, TeamFilesLoad) {
  const std::string dir = source_dir() + "/team/formations";
  std::ifstream probe(dir + "/normal.conf");
  ASSERT_TRUE(probe.good()) << dir;
  auto set = FormationSet::load(dir);
  ASSERT_TRUE(set.has_value()) << set.error().to_string();
  EXPECT_TRUE(set->before_kick_off.is_static());
  for (int u = 1; u <= 11; ++u) EXPECT_LT(set->before_kick_off.position(u, {0, 0}).x, 0.0);
  const FormationSet builtin = FormationSet::builtin();
  EXPECT_LT(set->normal.position(10, {10, 10}).dist(builtin.normal.position(10, {10, 10})), 0.02);
}

}  // namespace
}  // namespace gliders::agent
