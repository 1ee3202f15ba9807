// Open-space points: Voronoi vertices of the opponents and offside-line crossings, rated by
// dist(nearest opponent) - dist(nearest teammate).
#include "gliders/agent/open_space.h"

#include <gtest/gtest.h>

#include <vector>

namespace gliders::agent {
namespace {

TEST(OpenSpace, NoOpponentsNoPoints) {
  const std::vector<Vec2> none, mates{{0, 0}};
  EXPECT_TRUE(open_space_points(none, mates).empty());
}

TEST(OpenSpace, SquareOfOpponentsHasItsCentre) {
  const std::vector<Vec2> opp{{0, 0}, {10, 0}, {0, 10}, {10, 10}};
  const std::vector<Vec2> mates{{5, 5}};
  const auto pts = open_space_points(opp, mates);
  ASSERT_FALSE(pts.empty());
  EXPECT_NEAR(pts[0].pos.x, 5.0, 1e-3);
  EXPECT_NEAR(pts[0].pos.y, 5.0, 1e-3);
  EXPECT_NEAR(pts[0].opponent_dist, std::sqrt(50.0), 1e-3);
  EXPECT_NEAR(pts[0].rating, std::sqrt(50.0), 1e-3);  // the teammate stands on it
  for (std::size_t i = 1; i < pts.size(); ++i) EXPECT_LE(pts[i].rating, pts[i - 1].rating);
}

TEST(OpenSpace, OffsideLineCrossingsAndCut) {
  const std::vector<Vec2> opp{{20, -10}, {20, 10}, {30, 0}};
  const std::vector<Vec2> mates{{10, 0}};
  OpenSpaceDef def = DefaultOpenSpaceDef();
  def.offside_x = 20.0;
  const auto pts = open_space_points(opp, mates, def);
  bool crossing = false;
  for (const auto& p : pts) {
    EXPECT_LE(p.pos.x, 20.0 + 1e-9);
    if (p.on_offside_line) {
      crossing = true;
      EXPECT_NEAR(p.pos.x, 20.0, 1e-6);
      EXPECT_NEAR(p.pos.y, 0.0, 1e-3);  // the bisector of the two defenders
    }
  }
  EXPECT_TRUE(crossing);
}

TEST(OpenSpace, KeepsAtMostMaxPointsInsideTheArea) {
  std::vector<Vec2> opp;
  for (int i = 0; i < 11; ++i) opp.push_back({-40.0 + 8.0 * i, (i % 3 - 1) * 15.0});
  OpenSpaceDef def = DefaultOpenSpaceDef();
  def.max_points = 5;
  const auto pts = open_space_points(opp, {}, def);
  EXPECT_LE(pts.size(), 5u);
  for (const auto& p : pts) EXPECT_TRUE(def.area.contains(p.pos));
}

}  // namespace
}  // namespace gliders::agent
