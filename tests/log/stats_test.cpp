// The match statistics (docs/stats.md): hand-made show sequences where each figure is known
// exactly, and consistency on the recorded fixture logs of every format.
#include "gliders/log/stats.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "test_util.h"

namespace gliders::log {
namespace {

constexpr int L = 0;   // slot of left unum 1; slot L + u - 1 is left unum u
constexpr int R = 11;  // slot of right unum 1

// A show sequence: `cur` is edited, then `next()` appends it and starts the next cycle.
struct Seq {
  Game g;
  Frame cur;

  explicit Seq(int half_time_s = 10) {
    ParamRecord sp;
    sp.values = {{"half_time", std::to_string(half_time_s)}, {"simulator_step", "100"}, {"ball_decay", "0.94"},
                 {"goal_width", "14.02"}, {"recover_dec_thr", "0.3"}, {"stamina_max", "8000"}};
    g.server_param = sp;
    TeamRecord t;
    t.name_l = "LEFT";
    t.name_r = "RIGHT";
    g.teams.push_back(t);
    cur.cycle = 1;
    cur.playmode = playmode_id("play_on");
    for (int k = 0; k < 22; ++k) {
      Player& p = cur.players[static_cast<std::size_t>(k)];
      p.side = k < 11 ? 'l' : 'r';
      p.unum = k % 11 + 1;
      p.state = state::kStand | (p.unum == 1 ? state::kGoalie : 0);
      // Left players spread over x in [-50, -5], right ones in [5, 50], on distinct rows.
      p.x = (k < 11 ? -1 : 1) * (5.0 + 4.5 * (k % 11));
      p.y = -30 + 3.0 * k;
      p.stamina = 8000;
    }
    cur.ball = {0, 0, 0, 0};
  }
  Player& pl(int slot) { return cur.players[static_cast<std::size_t>(slot)]; }
  void next() {
    g.frames.push_back(cur);
    ++cur.cycle;
    // Transient bits last one show (the tackle bit is kept by the tests that need it).
    for (Player& p : cur.players) p.state &= ~(state::kKick | state::kCatch | state::kCatchFault);
  }
  void kick(int slot) {
    ++pl(slot).counters.kick;
    pl(slot).state |= state::kKick;
  }
  void mode(const char* name) { cur.playmode = playmode_id(name); }
  // The ball at `x, y` with the player at it, then a kick giving it velocity (vx, vy).
  void kick_from(int slot, double x, double y, double vx, double vy) {
    cur.ball = {x, y, 0, 0};
    pl(slot).x = x - 0.5;
    pl(slot).y = y;
    next();
    kick(slot);
    cur.ball = {x + vx / 0.94, y + vy / 0.94, vx, vy};
  }
  MatchStats stats() {
    g.frames.push_back(cur);
    return compute_stats(g);
  }
};

TEST(Stats, CompletedPassHasItsLength) {
  Seq s;
  s.kick_from(L + 6, 0, 0, 1.5, 0);  // l7 passes from (0, 0)
  s.next();
  s.kick_from(L + 8, 10, 0, 0.5, 0);  // l9 receives at (10, 0)
  const MatchStats m = s.stats();
  const SideStats& l = m.side('l');
  EXPECT_EQ(l.kicks, 2);
  EXPECT_EQ(l.passes, 1);
  EXPECT_EQ(l.passes_completed, 1);
  EXPECT_EQ(l.passes_intercepted, 0);
  EXPECT_NEAR(l.pass_length_sum, 10.0, 1e-9);
  ASSERT_EQ(m.passes.size(), 1u);
  EXPECT_EQ(m.passes[0].from, 7);
  EXPECT_EQ(m.passes[0].to, 9);
  EXPECT_EQ(m.side('r').interceptions, 0);
  // The left side touched last from the first kick on: every play_on cycle after it is theirs.
  EXPECT_EQ(l.possession_cycles, m.play_on_cycles - 1);
  EXPECT_DOUBLE_EQ(l.possession_share, 1.0);
}

TEST(Stats, InterceptionEndsThePass) {
  Seq s;
  s.kick_from(L + 6, 0, 0, 1.5, 0);
  s.next();
  s.kick_from(R + 4, 6, 0, -1.0, 0);  // r5 touches it first
  const MatchStats m = s.stats();
  EXPECT_EQ(m.side('l').passes, 1);
  EXPECT_EQ(m.side('l').passes_completed, 0);
  EXPECT_EQ(m.side('l').passes_intercepted, 1);
  EXPECT_EQ(m.side('r').interceptions, 1);
  // The right side's kick is still open at the end: it is no pass.
  EXPECT_EQ(m.side('r').passes, 0);
  EXPECT_GT(m.side('r').possession_cycles, 0);
}

TEST(Stats, ShotInsideThePostsThatScores) {
  Seq s;
  s.kick_from(L + 8, 40, 3, 2.5, 0.2);  // l9 from (40, 3): crosses x = 52.5 at y ~ 4.2
  s.next();
  s.cur.ball = {53, 4, 0, 0};
  s.mode("goal_l");
  s.cur.score_l = 1;
  s.g.teams.back().score_l = 1;
  const MatchStats m = s.stats();
  const SideStats& l = m.side('l');
  EXPECT_EQ(l.shots, 1);
  EXPECT_EQ(l.shots_on_target, 1);
  EXPECT_EQ(l.goals, 1);
  EXPECT_EQ(l.passes, 0);  // a shot is not a pass
  ASSERT_EQ(m.goals.size(), 1u);
  EXPECT_EQ(m.goals[0].scorer_side, 'l');
  EXPECT_EQ(m.goals[0].scorer_unum, 9);
  EXPECT_EQ(m.goals[0].cycle, 3);
  EXPECT_FALSE(m.goals[0].own_goal());
  ASSERT_EQ(m.shots.size(), 1u);
  EXPECT_EQ(m.shots[0].outcome, ShotOutcome::Goal);
}

TEST(Stats, WideOrSlowKicksAreNoShots) {
  Seq s;
  s.kick_from(L + 8, 40, 0, 2.5, 2.0);  // crosses the line at y = 10.5: wide of the post (7.01)
  s.next();
  s.mode("goal_kick_r");
  s.next();
  s.mode("play_on");
  s.kick_from(L + 7, 0, 0, 1.0, 0);  // on the goal's axis but it stops after 16.7 m
  s.next();
  s.mode("kick_in_r");
  const MatchStats m = s.stats();
  EXPECT_EQ(m.side('l').shots, 0);
  EXPECT_EQ(m.side('l').passes, 2);  // both ended in a stoppage: tried, not completed
  EXPECT_EQ(m.side('l').passes_completed, 0);
  EXPECT_EQ(m.side('r').goal_kicks.taken, 1);
  EXPECT_EQ(m.side('r').kick_ins.taken, 1);
}

TEST(Stats, BlockedAndSavedShots) {
  Seq s;
  s.kick_from(L + 8, 40, 0, 2.5, 0);
  s.next();
  s.kick_from(R + 3, 45, 0, -2.0, 0);  // r4, a field player, touches it first: blocked
  s.next();
  s.kick_from(L + 9, 40, -2, 2.5, 0);
  s.next();
  // r1, the goalie, catches it: saved; the free kick that follows is no set piece won.
  ++s.pl(R).counters.catch_;
  s.pl(R).state |= state::kCatch;
  s.mode("free_kick_r");
  const MatchStats m = s.stats();
  const SideStats& l = m.side('l');
  EXPECT_EQ(l.shots, 2);
  EXPECT_EQ(l.shots_blocked, 1);
  EXPECT_EQ(l.shots_saved, 1);
  EXPECT_EQ(l.shots_on_target, 1);
  EXPECT_EQ(m.side('r').catches, 1);
  EXPECT_EQ(m.side('r').free_kicks.taken, 0);
  EXPECT_EQ(l.goals, 0);
}

TEST(Stats, ATackleAtTheGoalMouthIsAShot) {
  Seq s;
  s.cur.ball = {38, 0, 0, 0};
  s.next();
  ++s.pl(L + 6).counters.tackle;
  s.pl(L + 6).state |= state::kTackle;
  s.cur.ball = {40.6, 0, 2.5, 0};  // tackled toward the goal, like helios shoots
  s.next();
  s.pl(L + 6).state &= ~state::kTackle;
  s.mode("goal_l");
  const MatchStats m = s.stats();
  EXPECT_EQ(m.side('l').shots, 1);
  EXPECT_EQ(m.side('l').shots_on_target, 1);
  EXPECT_EQ(m.side('l').tackles_won, 1);
  EXPECT_EQ(m.side('l').passes, 0);
  ASSERT_EQ(m.goals.size(), 1u);
  EXPECT_EQ(m.goals[0].scorer_unum, 7);
}

TEST(Stats, ATackleIsOneEventWhateverTheCyclesOfItsBit) {
  Seq s;
  s.next();
  ++s.pl(R + 4).counters.tackle;
  s.pl(R + 4).state |= state::kTackle;  // succeeded, and the bit stays for the 10 frozen cycles
  for (int i = 0; i < 10; ++i) s.next();
  s.pl(R + 4).state &= ~state::kTackle;
  s.next();
  ++s.pl(L + 3).counters.tackle;
  s.pl(L + 3).state |= state::kTackle | state::kTackleFault;  // failed
  for (int i = 0; i < 10; ++i) s.next();
  const MatchStats m = s.stats();
  EXPECT_EQ(m.side('r').tackles, 1);
  EXPECT_EQ(m.side('r').tackles_won, 1);
  EXPECT_EQ(m.side('r').tackles_lost, 0);
  EXPECT_EQ(m.side('r').tackle_bit_cycles, 10);
  EXPECT_EQ(m.side('l').tackles, 1);
  EXPECT_EQ(m.side('l').tackles_won, 0);
  EXPECT_EQ(m.side('l').tackles_lost, 1);
  ASSERT_EQ(m.tackles.size(), 2u);
  EXPECT_EQ(m.tackles[0].cycle, 2);
}

TEST(Stats, SetPiecesKeptAndLost) {
  Seq s;
  s.mode("kick_in_l");
  s.next();
  s.kick_from(L + 6, 0, -34, 1.0, 1.0);  // the taker
  s.mode("play_on");
  s.next();
  s.kick_from(L + 7, 3, -31, 1.0, 0);  // a teammate next: kept
  s.next();
  s.mode("corner_kick_r");
  s.next();
  s.kick_from(R + 8, -52, 34, 1.0, -1.0);
  s.mode("play_on");
  s.next();
  s.kick_from(L + 1, -45, 25, 2.0, 0);  // the other side next: lost
  s.next();
  s.mode("free_kick_l");  // awarded; then the half ends before anyone kicks
  s.next();
  s.mode("time_over");
  const MatchStats m = s.stats();
  EXPECT_EQ(m.side('l').kick_ins.taken, 1);
  EXPECT_EQ(m.side('l').kick_ins.kept, 1);
  EXPECT_EQ(m.side('r').corners.taken, 1);
  EXPECT_EQ(m.side('r').corners.kept, 0);
  EXPECT_EQ(m.side('l').free_kicks.taken, 1);
  EXPECT_EQ(m.side('l').free_kicks.kept, 0);
  // The corner taker's kick was intercepted.
  EXPECT_EQ(m.side('r').passes_intercepted, 1);
  EXPECT_EQ(m.side('l').interceptions, 1);
}

TEST(Stats, FoulsOffsidesAndCards) {
  Seq s;
  s.next();
  s.mode("foul_charge_l");
  s.pl(L + 4).state |= state::kYellowCard;
  s.next();
  s.mode("free_kick_r");
  s.next();
  s.next();  // the card bit stays: still one card
  s.mode("offside_r");
  s.next();
  s.mode("free_kick_l");
  const MatchStats m = s.stats();
  EXPECT_EQ(m.side('l').fouls, 1);
  EXPECT_EQ(m.side('l').yellow_cards, 1);
  EXPECT_EQ(m.side('r').fouls, 0);
  EXPECT_EQ(m.side('r').offsides, 1);
  EXPECT_EQ(m.side('l').offsides, 0);
  EXPECT_EQ(m.side('r').free_kicks.taken, 1);
  EXPECT_EQ(m.side('l').free_kicks.taken, 1);
}

TEST(Stats, StaminaSlicesAndRecoveryThreshold) {
  Seq s(10);  // 100 cycles a half: slices of 10 cycles
  for (int c = 1; c <= 200; ++c) {
    for (int k = 0; k < 11; ++k) s.pl(L + k).stamina = 8000 - 10.0 * c;
    s.pl(R + 2).stamina = c <= 5 ? 2000 : 8000;  // below 0.3 × 8000 for cycles 1..5
    if (c < 200) s.next();
  }
  const MatchStats m = s.stats();
  const SideStats& l = m.side('l');
  // Slice 0 holds cycles 1..10: mean stamina 8000 - 10 × 5.5.
  EXPECT_NEAR(l.stamina_mean[0], 8000 - 55.0, 1e-9);
  EXPECT_NEAR(l.stamina_min[0], 8000 - 100.0, 1e-9);
  EXPECT_NEAR(l.stamina_mean[19], 8000 - 10 * 195.5, 1e-9);
  EXPECT_NEAR(l.stamina_end_mean, 8000 - 2000.0, 1e-9);
  EXPECT_EQ(l.below_recovery_cycles, 0);
  EXPECT_EQ(m.side('r').below_recovery_cycles, 5);
  EXPECT_NEAR(m.side('r').stamina_min[0], 2000, 1e-9);
  EXPECT_NEAR(m.side('r').stamina_mean[0], (10 * 8000.0 * 10 + 5 * 2000 + 5 * 8000) / 110, 1e-9);
}

TEST(Stats, DistanceRunLeavesOutTeleports) {
  Seq s;
  for (int c = 0; c < 10; ++c) {
    s.next();
    s.pl(L + 5).x += 0.5;
  }
  s.next();
  s.pl(L + 5).x += 10;  // a move command or the referee: not run
  const MatchStats m = s.stats();
  EXPECT_NEAR(m.side('l').distance[5], 5.0, 1e-9);
  EXPECT_NEAR(m.side('l').distance_total(), 5.0, 1e-9);
}

TEST(Stats, DribbleIsARunOfKicksForward) {
  Seq s;
  s.kick_from(L + 6, 0, 0, 0.5, 0);
  s.kick_from(L + 6, 2, 0, 0.5, 0);
  s.kick_from(L + 6, 4, 0, 1.5, 0);  // 4 m forward over three kicks
  s.next();
  s.kick_from(L + 7, 10, 0, 0.5, 0);
  s.kick_from(L + 7, 10.5, 0, 0.5, 0);  // two kicks but 0.5 m: no dribble
  const MatchStats m = s.stats();
  EXPECT_EQ(m.side('l').dribbles, 1);
  EXPECT_NEAR(m.side('l').dribble_distance, 4.0, 1e-9);
  // The last kick of the run went to l8: one pass, not three.
  EXPECT_EQ(m.side('l').passes, 1);
  EXPECT_EQ(m.side('l').passes_completed, 1);
}

TEST(Stats, ThroughPassIsReceivedBehindTheLine) {
  Seq s;
  // The right side's two deepest players (in the left side's frame) at x = 20 and 25.
  for (int k = 0; k < 11; ++k) s.pl(R + k).x = 10;
  s.pl(R).x = 25;        // the goalie
  s.pl(R + 1).x = 20;    // the last defender: the offside line
  s.kick_from(L + 8, 0, 0, 2.0, 0);
  s.next();
  s.kick_from(L + 9, 22, 0, 0.5, 0);  // received at x = 22, beyond 20
  const MatchStats m = s.stats();
  EXPECT_EQ(m.side('l').through_passes, 1);
  ASSERT_EQ(m.passes.size(), 1u);
  EXPECT_TRUE(m.passes[0].through);
}

TEST(Stats, PossessionPerThird) {
  Seq s;
  s.kick_from(L + 8, 30, 0, 0.1, 0);  // the left side owns the ball in its attacking third
  for (int c = 0; c < 5; ++c) s.next();
  const MatchStats m = s.stats();
  const SideStats& l = m.side('l');
  EXPECT_EQ(l.possession_cycles_by_third[kAttackingThird], l.possession_cycles);
  EXPECT_EQ(l.ball_cycles_by_third[kAttackingThird] + l.ball_cycles_by_third[kMiddleThird], m.play_on_cycles);
  const auto figs = side_figures(m, 'l');
  for (const auto& [name, v] : figs) {
    if (name == "possession_att_third") {
      EXPECT_DOUBLE_EQ(v, 1.0);
    }
  }
  // The right side sees the same cycles in its defensive third.
  EXPECT_EQ(m.side('r').ball_cycles_by_third[kDefensiveThird], l.ball_cycles_by_third[kAttackingThird]);
}

TEST(Stats, JsonHoldsEveryFigureAndTheTimeline) {
  Seq s;
  s.kick_from(L + 6, 0, 0, 1.5, 0);
  for (int c = 0; c < 30; ++c) s.next();
  const MatchStats m = s.stats();
  const auto j = nlohmann::json::parse(stats_json(m, "x.rcg"));
  EXPECT_EQ(j["file"], "x.rcg");
  for (const auto& [name, v] : side_figures(m, 'l')) EXPECT_EQ(j["sides"]["l"][name].get<double>(), v) << name;
  EXPECT_EQ(j["sides"]["r"]["stamina_mean_slices"].size(), static_cast<std::size_t>(kSlices));
  // Sampled every 10 cycles and at the last show.
  EXPECT_EQ(j["timeline"]["cycles"].back(), m.cycles);
  EXPECT_EQ(j["timeline"]["possession_l"].back(), m.side('l').possession_cycles);
  const std::string csv = stats_csv(m, "x.rcg", true);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
}

// ------------------------------------------------------------------ the recorded fixture logs

struct FixtureCase {
  const char* file;
};

class StatsFixture : public ::testing::TestWithParam<const char*> {};

TEST_P(StatsFixture, FiguresAreConsistent) {
  const std::string path = fixture(GetParam());
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "fixture missing: " << path;
  auto g = read_rcg(path);
  ASSERT_TRUE(g) << g.error().to_string();
  const MatchStats m = compute_stats(*g);
  const auto [sl, sr] = g->final_score();
  EXPECT_EQ(m.side('l').goals, sl);
  EXPECT_EQ(m.side('r').goals, sr);
  EXPECT_EQ(m.goals.size(), static_cast<std::size_t>(sl + sr));
  for (char side : {'l', 'r'}) {
    const SideStats& s = m.side(side);
    for (const auto& [name, v] : side_figures(m, side)) EXPECT_GE(v, 0) << side << " " << name;
    EXPECT_LE(s.shots_on_target, s.shots);
    EXPECT_LE(s.shots_saved + s.shots_blocked, s.shots);
    EXPECT_LE(s.passes_completed + s.passes_intercepted, s.passes);
    EXPECT_EQ(s.tackles_won + s.tackles_lost, s.tackles);
    EXPECT_LE(s.kick_ins.kept, s.kick_ins.taken);
    EXPECT_LE(s.through_passes, s.passes_completed);
    EXPECT_GT(s.kicks, 0);
    EXPECT_GT(s.distance_total(), 0);
    if (m.counters) {
      EXPECT_GT(s.stamina_mean[0], 0);  // v1/v2 shows hold no stamina
    }
    const int thirds = s.ball_cycles_by_third[0] + s.ball_cycles_by_third[1] + s.ball_cycles_by_third[2];
    EXPECT_EQ(thirds, m.play_on_cycles);
  }
  EXPECT_EQ(m.side('l').interceptions, m.side('r').passes_intercepted);
  EXPECT_EQ(m.side('r').interceptions, m.side('l').passes_intercepted);
  if (m.side('l').possession_cycles + m.side('r').possession_cycles > 0) {
    EXPECT_NEAR(m.side('l').possession_share + m.side('r').possession_share, 1.0, 1e-12);
  }
  for (const GoalEvent& e : m.goals) EXPECT_GT(e.scorer_unum, 0);
}

INSTANTIATE_TEST_SUITE_P(AllFormats, StatsFixture,
                         ::testing::Values("rcg/full-v6-match.rcg.gz", "rcg/json-short.rcg.gz",
                                           "rcg/v1-binary-short.rcg.gz", "rcg/v2-binary-short.rcg.gz",
                                           "rcg/v3-binary-short.rcg.gz", "rcg/v4-text-short.rcg.gz",
                                           "rcg/v5-text-short.rcg.gz", "rcg/v6-text-short.rcg.gz",
                                           "rcg/v6-servergzip-short.rcg.gz"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           std::string n = std::filesystem::path(p.param).filename().string();
                           n = n.substr(0, n.find('.'));
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// helios-base against itself, 7:1 over a full match: a real team shoots, passes and tackles.
TEST(Stats, HeliosFullMatchLooksLikeFootball) {
  const std::string path = fixture("rcg/full-v6-match.rcg.gz");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "fixture missing: " << path;
  auto g = read_rcg(path);
  ASSERT_TRUE(g) << g.error().to_string();
  const MatchStats m = compute_stats(*g);
  EXPECT_TRUE(m.counters);
  EXPECT_EQ(m.half_cycles, 3000);
  EXPECT_GE(m.side('l').shots, 7);  // at least the 7 goals
  EXPECT_GE(m.side('l').shots_on_target, m.side('l').goals - m.side('r').own_goals);
  for (char side : {'l', 'r'}) {
    const SideStats& s = m.side(side);
    EXPECT_GT(s.passes, 100) << side;
    EXPECT_GT(s.pass_completion(), 0.4) << side;
    EXPECT_GT(s.possession_share, 0.2) << side;
    EXPECT_GT(s.tackles, 0) << side;
    // Every player runs kilometres in a full match.
    EXPECT_GT(s.distance_total(), 11 * 1000.0) << side;
    EXPECT_LT(s.distance_total(), 11 * 8000.0) << side;
    EXPECT_LT(s.stamina_end_mean, 8000) << side;
  }
}

}  // namespace
}  // namespace gliders::log
