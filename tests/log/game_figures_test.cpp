// Game-level figures (log/game_figures.h) of a hand-made game whose every figure is known, and of
// the recorded full real-server match (figures consistent with its own records).
#include <gtest/gtest.h>

#include <cmath>

#include "gliders/log/game_figures.h"
#include "gliders/log/rcg.h"

using namespace gliders::log;

namespace {

Frame frame(int cycle, const char* mode, double bx, double bvx, double stamina) {
  Frame f;
  f.cycle = cycle;
  f.playmode = playmode_id(mode);
  f.ball.x = bx;
  f.ball.vx = bvx;
  for (auto& p : f.players) {
    p.state = 1;
    p.stamina = stamina;
  }
  return f;
}

void mode(Game& g, int cycle, const char* name) {
  PlayModeRecord r;
  r.cycle = cycle;
  r.name = name;
  r.mode = playmode_id(name);
  g.playmodes.push_back(r);
}

}  // namespace

TEST(GameFigures, CountsRestartsAndMeasuresTheBallOfAHandMadeGame) {
  Game g;
  for (const char* m : {"kick_off_l", "play_on", "kick_in_r", "play_on", "kick_in_l", "play_on", "corner_kick_l",
                        "play_on", "free_kick_fault_l", "free_kick_r", "play_on", "foul_charge_l", "free_kick_r",
                        "play_on", "foul_push_r", "indirect_free_kick_l", "offside_r", "goal_kick_l", "drop_ball",
                        "play_on", "back_pass_l", "catch_fault_r", "goal_l", "time_over"})
    mode(g, 1, m);
  TeamRecord t;
  t.name_l = "A";
  t.name_r = "B";
  t.score_l = 2;
  t.score_r = 1;
  g.teams.push_back(t);
  // Four cycles in play (one show repeated in a stoppage, not counted twice) and one stopped.
  g.frames = {frame(1, "play_on", -30, 1.0, 8000), frame(2, "play_on", 0, 2.0, 7000),
              frame(2, "play_on", 0, 2.0, 7000),   frame(3, "play_on", 30, 0.0, 6000),
              frame(4, "play_on", 40, 1.0, 5000),  frame(5, "kick_in_l", 40, 0.0, 4000)};
  g.frames.back().players[0].counters.kick = 7;
  g.frames.back().players[21].counters.kick = 5;
  g.frames.back().players[3].counters.tackle = 2;
  g.frames.back().players[5].state = 0;  // not connected: not in the stamina means
  g.frames.back().players[5].stamina = 0;

  const GameFigures f = game_figures(g);
  EXPECT_EQ(f.get("goals"), 3);
  EXPECT_EQ(f.get("kick_in"), 2);
  EXPECT_EQ(f.get("corner_kick"), 1);
  EXPECT_EQ(f.get("goal_kick"), 1);
  EXPECT_EQ(f.get("free_kick"), 2);  // the fault is counted apart
  EXPECT_EQ(f.get("free_kick_fault"), 1);
  EXPECT_EQ(f.get("indirect_free_kick"), 1);
  EXPECT_EQ(f.get("foul"), 2);
  EXPECT_EQ(f.get("offside"), 1);
  EXPECT_EQ(f.get("back_pass"), 1);
  EXPECT_EQ(f.get("catch_fault"), 1);
  EXPECT_EQ(f.get("drop_ball"), 1);
  EXPECT_EQ(f.get("kicks"), 12);
  EXPECT_EQ(f.get("tackles"), 2);
  EXPECT_DOUBLE_EQ(f.get("ball_speed"), (1.0 + 2.0 + 0.0 + 1.0) / 4);
  EXPECT_DOUBLE_EQ(f.get("ball_left_third"), 0.25);
  EXPECT_DOUBLE_EQ(f.get("ball_middle_third"), 0.25);
  EXPECT_DOUBLE_EQ(f.get("ball_right_third"), 0.5);
  EXPECT_DOUBLE_EQ(f.get("play_on_share"), 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(f.get("stamina_end"), 4000);
  EXPECT_DOUBLE_EQ(f.get("stamina_mean"), (22.0 * (8000 + 7000 + 7000 + 6000 + 5000) + 21.0 * 4000) / (22 * 5 + 21));
  EXPECT_TRUE(std::isnan(f.get("no_such_figure")));
}

TEST(GameFigures, RecordedRealServerMatchIsConsistentWithItsRecords) {
  auto g = read_rcg(GLIDERS_FIXTURES "/rcg/full-v6-match.rcg.gz");
  if (!g) GTEST_SKIP() << g.error().to_string();
  const GameFigures f = game_figures(*g);
  const auto [l, r] = g->final_score();
  EXPECT_EQ(f.get("goals"), l + r);
  int kick_ins = 0;
  for (const auto& pm : g->playmodes) kick_ins += pm.name.rfind("kick_in_", 0) == 0;
  EXPECT_EQ(f.get("kick_in"), kick_ins);
  EXPECT_GT(f.get("kicks"), 100);
  EXPECT_NEAR(f.get("ball_left_third") + f.get("ball_middle_third") + f.get("ball_right_third"), 1.0, 1e-12);
  EXPECT_GT(f.get("ball_speed"), 0.1);
  EXPECT_LT(f.get("ball_speed"), 3.0);
  EXPECT_GT(f.get("stamina_end"), 0);
  EXPECT_LE(f.get("stamina_end"), 8000);
}
