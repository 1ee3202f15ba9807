// Our own team's command mix on the real server (tests/data/own-team-conformance, recorded by
// scripts/record_conformance): both conformance checks, `gliders conformance` (physics, by
// command group) and `gliders sensor-conformance` (sense_body and see, by field and object
// kind), must reach 99.9% in every group that occurs.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "gliders/sim/conformance.h"
#include "gliders/sim/sensor_conformance.h"

namespace {

namespace fs = std::filesystem;
using namespace gliders::sim;

constexpr double kMin = 0.999;
const fs::path kDir = fs::path(GLIDERS_TEST_DATA) / "own-team-conformance";

fs::path only(const std::string& suffix) {
  fs::path found;
  for (const auto& e : fs::directory_iterator(kDir)) {
    const std::string n = e.path().filename().string();
    if (n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0) found = e.path();
  }
  return found;
}

TEST(OwnTeamConformance, PhysicsReachesTheTargetInEveryCommandGroup) {
  const fs::path rcg = only(".rcg.gz"), rcl = only(".rcl.gz");
  ASSERT_FALSE(rcg.empty() || rcl.empty()) << "no rcg/rcl in " << kDir;
  auto rep = conformance::run_files(rcg.string(), rcl.string());
  ASSERT_TRUE(rep) << rep.error().to_string();
  std::printf("%s\n", rep->text().c_str());
  EXPECT_GT(rep->steps, 350);  // 400 cycles, less the half-time gap
  EXPECT_EQ(rep->unmatched_random, 0);
  for (const auto* groups : {&rep->ball_groups, &rep->player_groups}) {
    for (const auto& g : *groups) {
      if (g.transitions > 0) {
        EXPECT_GE(g.fraction(), kMin) << g.name << ": " << g.within << " of " << g.transitions;
      }
    }
  }
  EXPECT_GE(rep->ball.fraction(), kMin);
  EXPECT_GE(rep->players.fraction(), kMin);
  // The groups our team's mix brings in: tackles, kicks, dashes, turns, restarts.
  for (const char* name : {"dash", "turn", "kick", "tackle", "play-mode change"}) {
    bool found = false;
    for (const auto& g : rep->player_groups) found = found || (g.name == name && g.transitions > 0);
    EXPECT_TRUE(found) << "no player transitions in group " << name;
  }
}

TEST(OwnTeamConformance, SensorsReachTheTargetInEveryGroup) {
  auto rep = check_sensor_conformance_dir(kDir.string(), 10);
  ASSERT_TRUE(rep) << rep.error().to_string();
  std::printf("%s\n", format_sensor_conformance(*rep).c_str());
  EXPECT_EQ(rep->players, 11);
  EXPECT_GT(rep->sense_body.total, 5000);
  EXPECT_GT(rep->see.total, 3000);
  EXPECT_GE(rep->sense_body.fraction(), kMin);
  EXPECT_GE(rep->see.fraction(), kMin);
  EXPECT_GE(rep->see_structure.fraction(), kMin);
  for (const auto& [field, c] : rep->sense_fields) EXPECT_GE(c.fraction(), kMin) << "sense_body " << field;
  for (const auto& [kind, c] : rep->see_objects) EXPECT_GE(c.fraction(), kMin) << "see " << kind;
}

}  // namespace
