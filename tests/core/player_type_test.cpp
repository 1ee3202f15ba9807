// Heterogeneous player types: generation from the recorded seeds reproduces every recorded
// player_type record byte for byte; parsing; derived quantities.
#include "gliders/core/player_type.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "param_fixtures.h"

namespace gliders {
namespace {

using testing::recorded_games;

TEST(PlayerType, GeneratedTypesEqualEveryRecordedGame) {
  const auto& games = recorded_games();
  ASSERT_EQ(games.size(), 19u);
  std::set<int> seeds;
  for (const auto& g : games) {
    SCOPED_TRACE(g.source);
    auto sp = parse_server_param_message(g.server_param);
    auto pp = parse_player_param_message(g.player_param);
    ASSERT_TRUE(sp && pp);
    ASSERT_GE(pp->random_seed, 0);
    seeds.insert(pp->random_seed);
    const auto types = generate_player_types(*sp, *pp);
    ASSERT_EQ(types.size(), 18u);
    ASSERT_EQ(g.player_types.size(), 18u);
    for (std::size_t i = 0; i < types.size(); ++i)
      EXPECT_EQ(player_type_message(types[i], g.protocol), g.player_types[i]) << "type " << i;
  }
  // 1003 (transcripts and their rcg), 4242 (physics) and the five simulator seeds of rcg/.
  EXPECT_EQ(seeds.size(), 7u);
  EXPECT_TRUE(seeds.count(1003) && seeds.count(4242));
}

TEST(PlayerType, JsonLogTypesEqualGenerated) {
  const std::string text = testing::read_gz(testing::kFixtures / "rcg/json-short.rcg.gz", 1 << 16);
  ServerParams sp;
  PlayerParams pp;
  std::vector<std::map<std::string, std::string>> recorded;
  for (const auto& line : testing::split_lines(text, 40)) {
    for (const auto& [k, v] : testing::json_members(line, "server_param")) ASSERT_TRUE(sp.set_text(k, v));
    for (const auto& [k, v] : testing::json_members(line, "player_param")) ASSERT_TRUE(pp.set_text(k, v));
    auto t = testing::json_members(line, "player_type");
    if (!t.empty()) recorded.push_back(t);
  }
  ASSERT_EQ(recorded.size(), 18u);
  const auto types = generate_player_types(sp, pp);
  for (std::size_t i = 0; i < 18; ++i) {
    const PlayerType& t = types[i];
    EXPECT_EQ(recorded[i].at("id"), std::to_string(t.id));
    EXPECT_EQ(recorded[i].size(), 30u);
#define CHECK_FIELD(name, ver) EXPECT_EQ(recorded[i].at(#name), testing::g6(t.name)) << "type " << i << " " #name;
    GLIDERS_PLAYER_TYPE_FIELDS(CHECK_FIELD)
#undef CHECK_FIELD
  }
}

TEST(PlayerType, RecordedMessagesParseAndRoundTrip) {
  int n = 0;
  for (const auto& g : recorded_games()) {
    auto sp = parse_server_param_message(g.server_param);
    ASSERT_TRUE(sp);
    for (std::size_t i = 0; i < g.player_types.size(); ++i) {
      Warnings w;
      auto t = parse_player_type_message(g.player_types[i], *sp, &w);
      ASSERT_TRUE(t) << t.error().to_string();
      EXPECT_TRUE(w.empty());
      EXPECT_EQ(t->id, static_cast<int>(i));
      EXPECT_EQ(player_type_message(*t, g.protocol), g.player_types[i]);
      ++n;
    }
  }
  EXPECT_EQ(n, 19 * 18);
}

TEST(PlayerType, ParseErrorsAndWarnings) {
  const ServerParams sp;
  Warnings w;
  auto t = parse_player_type_message("(player_type (id 3)(player_decay 0.45)(wobble 2))", sp, &w);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->id, 3);
  EXPECT_DOUBLE_EQ(t->player_decay, 0.45);
  EXPECT_DOUBLE_EQ(t->player_speed_max, sp.player_speed_max);  // missing items: type 0 values
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("wobble"), std::string::npos);
  auto bad = parse_player_type_message("(player_type (id 3)(player_decay fast))", sp);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().what.find("player_decay"), std::string::npos);
  EXPECT_NE(bad.error().what.find("fast"), std::string::npos);
  EXPECT_FALSE(parse_player_type_message("(player_type (player_decay 0.4))", sp));
  EXPECT_FALSE(parse_player_type_message("(player_type (id -1))", sp));
  EXPECT_FALSE(parse_player_type_message("(player_param (id 1))", sp));
  EXPECT_FALSE(parse_player_type_message("(player_type (id 1)", sp));
}

TEST(PlayerType, ItemCountsPerProtocol) {
  const PlayerType t = PlayerType::default_type(ServerParams{});
  auto items = [](const std::string& m) { return std::count(m.begin(), m.end(), '(') - 1; };
  EXPECT_EQ(items(player_type_message(t, 8)), 12);    // id + 11
  EXPECT_EQ(items(player_type_message(t, 14)), 15);   // + kick_power_rate, foul, stretch
  EXPECT_EQ(items(player_type_message(t, 18)), 26);   // + 11 observation lengths
  EXPECT_EQ(items(player_type_message(t, 19)), 30);   // + 4 noise rates
  EXPECT_EQ(player_type_message(t, 19), player_type_message(t));
}

RC_GTEST_PROP(PlayerType, EveryGeneratedTypeSatisfiesTheTradeOffs, (std::uint32_t seed)) {
  const ServerParams sp;
  const PlayerParams pp;
  const auto types = generate_player_types(sp, pp, seed);
  RC_ASSERT(types.size() == 18u);
  RC_ASSERT(types[0] == PlayerType::default_type(sp));
  for (std::size_t i = 1; i < types.size(); ++i) {
    const PlayerType& t = types[i];
    RC_ASSERT(t.id == static_cast<int>(i));
    RC_ASSERT(t.player_decay >= 0.3 && t.player_decay <= 0.5);
    RC_ASSERT(std::fabs(t.inertia_moment - (5.0 + 25.0 * (t.player_decay - 0.4))) < 1e-9);
    RC_ASSERT(t.dash_power_rate >= 0.006 - 0.0012 && t.dash_power_rate <= 0.006 + 0.0008);
    RC_ASSERT(std::fabs(t.stamina_inc_max - (45.0 - 6000.0 * (t.dash_power_rate - 0.006))) < 1e-9);
    RC_ASSERT(std::fabs(t.kick_rand - (0.1 + (t.kickable_margin - 0.7))) < 1e-9);
    RC_ASSERT(t.extra_stamina >= 50.0 && t.extra_stamina <= 100.0);
    RC_ASSERT(std::fabs(t.effort_max - (1.0 - 0.004 * (t.extra_stamina - 50.0))) < 1e-9);
    RC_ASSERT(t.catchable_area_l_stretch >= 1.0 && t.catchable_area_l_stretch <= 1.3);
    const double terminal = 100.0 * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
    RC_ASSERT(terminal > 0.75 - 1e-10 && terminal < 1.05 + 1e-10);
    RC_ASSERT(t.player_size == 0.3 && t.player_speed_max == 1.05);
  }
  // Same seed, same types.
  RC_ASSERT(generate_player_types(sp, pp, seed) == types);
}

TEST(PlayerType, SeedsMatterAndImpossibleRangesFallBackToDefaults) {
  const ServerParams sp;
  PlayerParams pp;
  EXPECT_NE(generate_player_types(sp, pp, 1)[1], generate_player_types(sp, pp, 2)[1]);
  pp.player_types = 1;
  EXPECT_EQ(generate_player_types(sp, pp, 1).size(), 1u);
  pp.player_types = 4;
  ServerParams slow = sp;
  slow.player_speed_max_min = 5.0;  // no type can reach it: 1000 trials, then the defaults
  const auto types = generate_player_types(slow, pp, 7);
  ASSERT_EQ(types.size(), 4u);
  for (int i = 1; i < 4; ++i) {
    PlayerType expected = PlayerType::default_type(slow);
    expected.id = i;
    EXPECT_EQ(types[static_cast<std::size_t>(i)], expected);
  }
}

TEST(PlayerType, DerivedQuantities) {
  const ServerParams sp;
  const PlayerParams pp;
  const auto types = generate_player_types(sp, pp, 1003);
  for (const PlayerType& t : types) {
    SCOPED_TRACE(t.id);
    EXPECT_DOUBLE_EQ(t.kickable_area(sp), t.player_size + t.kickable_margin + sp.ball_size);
    EXPECT_DOUBLE_EQ(t.max_catchable_length(sp), 1.2 * t.catchable_area_l_stretch);
    EXPECT_LE(t.reliable_catchable_length(sp), sp.catchable_area_l);
    const double vmax = t.real_speed_max(sp);
    EXPECT_LE(vmax, t.player_speed_max);
    EXPECT_GT(vmax, sp.player_speed_max_min - 1e-9);
    // Steady state: at vmax a full-power dash exactly compensates the decay (or vmax is capped).
    const double accel = sp.max_dash_power * t.dash_power_rate * t.effort_max;
    if (vmax < t.player_speed_max) {
      EXPECT_NEAR(vmax * t.player_decay + accel, vmax, 1e-12);
    }
    EXPECT_LE(t.sustainable_speed(sp), vmax);
    // At the power that keeps player_speed_max the stamina drains (stamina_inc_max < power).
    const double keep = t.dash_power_to_keep_max_speed(sp, t.effort_max);
    EXPECT_LE(keep, sp.max_dash_power);
    EXPECT_DOUBLE_EQ(t.stamina_drain_at_max_speed(sp), keep - t.stamina_inc_max);

    const auto table = t.dash_distance_table(sp, 50);
    ASSERT_EQ(table.size(), 50u);
    EXPECT_DOUBLE_EQ(table[0], std::min(accel, t.player_speed_max));
    for (std::size_t k = 1; k < table.size(); ++k) {
      const double step = table[k] - table[k - 1];
      EXPECT_GE(step, table[k - 1] - (k >= 2 ? table[k - 2] : 0.0) - 1e-12);  // never slower
      EXPECT_LE(step, t.player_speed_max + 1e-12);
    }
    EXPECT_NEAR(table[49] - table[48], vmax, 1e-6);
    // The cycle count to reach max speed agrees with the speeds of the table.
    const int n = t.cycles_to_reach_max_speed(sp);
    ASSERT_GE(n, 1);
    ASSERT_LT(n, 50);
    const double speed_n = table[static_cast<std::size_t>(n - 1)] - (n >= 2 ? table[static_cast<std::size_t>(n - 2)] : 0.0);
    EXPECT_GE(speed_n, vmax - 0.01 - 1e-9);
    if (n >= 2) {
      const double speed_prev = table[static_cast<std::size_t>(n - 2)] - (n >= 3 ? table[static_cast<std::size_t>(n - 3)] : 0.0);
      EXPECT_LT(speed_prev, vmax - 0.01);
    }
    EXPECT_EQ(t.cycles_to_cover_distance(sp, 0.0), 0);
    EXPECT_EQ(t.cycles_to_cover_distance(sp, table[9]), 10);
    EXPECT_EQ(t.cycles_to_cover_distance(sp, table[9] + 0.01), 11);
    EXPECT_EQ(t.cycles_to_cover_distance(sp, table[49] + 2.5 * vmax), 53);
  }
}

RC_GTEST_PROP(PlayerType, ArbitraryMessagesNeverCrash, (const std::string& text)) {
  const ServerParams sp;
  (void)parse_player_type_message(text, sp);
  (void)parse_player_type_message("(player_type (id 1)" + text + ")", sp);
  (void)parse_player_type_message("(player_type (id 1)(player_decay " + text + "))", sp);
}

TEST(PlayerType, DegenerateTypesStayFinite) {
  const ServerParams sp;
  PlayerType t = PlayerType::default_type(sp);
  for (double decay : {0.0, 0.999, 1.0, 1.5}) {
    t.player_decay = decay;
    EXPECT_GE(t.cycles_to_reach_max_speed(sp), 1) << decay;
    EXPECT_LE(t.real_speed_max(sp), t.player_speed_max) << decay;
    EXPECT_EQ(t.dash_distance_table(sp, 5).size(), 5u);
  }
}

TEST(PlayerType, TypeZeroIsTheServerParameters) {
  ServerParams sp;
  sp.player_decay = 0.5;
  sp.effort_init = 0.9;
  sp.dist_noise_rate = 0.02;
  const PlayerType t = PlayerType::default_type(sp);
  EXPECT_EQ(t.id, 0);
  EXPECT_DOUBLE_EQ(t.player_decay, 0.5);
  EXPECT_DOUBLE_EQ(t.effort_max, 0.9);
  EXPECT_DOUBLE_EQ(t.dist_noise_rate, 0.02);
  EXPECT_DOUBLE_EQ(t.catchable_area_l_stretch, 1.0);
  EXPECT_EQ(testing::g6(t.team_far_length), "125.096");
}

}  // namespace
}  // namespace gliders
