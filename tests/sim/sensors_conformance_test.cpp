// Sensor conformance on the recorded transcript game: no regression below the measured
// figures, and the check detects wrong messages.
#include <gtest/gtest.h>

#include <memory>
#include <regex>

#include "gliders/sim/sensor_conformance.h"
#include "sensors_test_util.h"

namespace gliders::sim {
namespace {

const log::Game& game() {
  static const std::unique_ptr<log::Game> g = [] {
    auto r = log::read_rcg(test::game_rcg());
    return r ? std::make_unique<log::Game>(std::move(*r)) : std::make_unique<log::Game>();
  }();
  return *g;
}

TranscriptText transcript(const std::string& name) {
  return {name, test::read_gz(test::transcripts_dir() + "/" + name)};
}

TEST(SensorsConformance, TranscriptGameMatchesAsMeasured) {
  auto r = check_sensor_conformance_dir(test::transcripts_dir());
  ASSERT_TRUE(r.has_value()) << r.error().to_string();
  std::fputs(format_sensor_conformance(*r).c_str(), stdout);
  EXPECT_EQ(r->players, 11);
  // Measured (gliders sensor-conformance ../shared/fixtures/transcripts): everything within the
  // bounds of the logged state.
  EXPECT_GE(r->sense_body.total, 6000);
  EXPECT_EQ(r->sense_body.match, r->sense_body.total);
  EXPECT_GE(r->see.total, 4000);
  EXPECT_EQ(r->see.match, r->see.total);
  EXPECT_EQ(r->see_structure.match, r->see_structure.total);
  const ConformanceCount objects = r->objects_total();
  EXPECT_GE(objects.total, 100000);
  EXPECT_EQ(objects.match, objects.total);
  for (const char* kind : {"flag", "goal", "line", "ball", "player", "close"}) {
    EXPECT_GT(r->see_objects[kind].total, 500) << kind;
    EXPECT_EQ(r->see_objects[kind].match, r->see_objects[kind].total) << kind;
  }
  // Byte-identical objects at deterministic information levels (the rest differ only inside
  // the log's rounding box: -0 vs 0 of tiny velocities, .5 boundaries): measured 99.46% flags,
  // 97.17% players, 92.03% ball, 99.81% lines; sense_body texts 58.8% (speed direction of
  // near-zero velocities, truncated necks logged as whole degrees).
  EXPECT_GE(r->see_objects_exact["flag"].fraction(), 0.994);
  EXPECT_GE(r->see_objects_exact["player"].fraction(), 0.97);
  EXPECT_GE(r->see_objects_exact["ball"].fraction(), 0.92);
  EXPECT_GE(r->see_objects_exact["line"].fraction(), 0.998);
  EXPECT_GE(r->sense_body_exact.fraction(), 0.58);
}

TEST(SensorsConformance, DetectsWrongMessages) {
  ASSERT_FALSE(game().frames.empty());
  const TranscriptText original = transcript("player05.txt.gz");
  const SensorConformanceReport base = check_sensor_conformance(game(), {original});
  ASSERT_GT(base.see.total, 100);
  ASSERT_EQ(base.see.match, base.see.total);
  ASSERT_EQ(base.sense_body.match, base.sense_body.total);

  // A direction off by 3 degrees in the first object of every see.
  {
    TranscriptText t = original;
    t.text = std::regex_replace(t.text, std::regex(R"(\(see (\d+) (\(\([^)]*\) [0-9.]+ )(-?\d+))"), "(see $1 $2$3x");
    std::string fixed;
    fixed.reserve(t.text.size());
    for (std::size_t i = 0; i < t.text.size(); ++i) {
      if (t.text[i] == 'x' && i > 0 && std::isdigit(static_cast<unsigned char>(t.text[i - 1]))) {
        fixed += "3";  // "12x" -> "123": a different direction
      } else {
        fixed += t.text[i];
      }
    }
    t.text = fixed;
    const SensorConformanceReport r = check_sensor_conformance(game(), {t});
    EXPECT_LT(r.see.match, base.see.match / 2);
  }
  // A counter changed in every sense_body.
  {
    TranscriptText t = original;
    t.text = std::regex_replace(t.text, std::regex(R"(\(kick 0\) \(dash)"), "(kick 1) (dash");
    const SensorConformanceReport r = check_sensor_conformance(game(), {t});
    EXPECT_EQ(r.sense_body.match, 0);
    EXPECT_EQ(r.sense_fields.at("kick").match, 0);
  }
  // Lines removed from every see: the structure check fails.
  {
    TranscriptText t = original;
    t.text = std::regex_replace(t.text, std::regex(R"( \(\(l [lrtb]\) [-0-9.]+ [-0-9]+\))"), "");
    const SensorConformanceReport r = check_sensor_conformance(game(), {t});
    EXPECT_LT(r.see_structure.match, base.see_structure.total / 10);
  }
}

}  // namespace
}  // namespace gliders::sim
