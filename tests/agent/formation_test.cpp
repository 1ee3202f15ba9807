// Formations: exact at the samples, convex blends inside, readers for agent2d's formats.
#include <gtest/gtest.h>

#include <fstream>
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
