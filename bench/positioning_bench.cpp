// Cost of one off-ball positioning decision (agent/positioning.h): every player without the
// ball makes one per cycle, so up to 20 per team and cycle.
//   BM_PositionOurBall   -- a forward, our ball: home + open-space (Voronoi) + ring candidates
//   BM_PositionTheirBall -- a centre back, their ball: home + marker matching + mark/block
//   BM_PositionWithTable -- the first case plus the intercept table the caller builds for it
#include <benchmark/benchmark.h>

#include <array>
#include <vector>

#include "gliders/agent/formation.h"
#include "gliders/agent/intercept.h"
#include "gliders/agent/positioning.h"

namespace {

using namespace gliders;
using namespace gliders::agent;

PlayerObject seen(Team team, int unum, Vec2 pos) {
  PlayerObject p;
  p.team = team;
  p.unum = unum;
  p.pos = pos;
  p.pos_count = p.vel_count = p.body_count = 0;
  return p;
}

/// 22 players at their formation positions for `ball`, seen by `self_unum`.
Scene match_scene(const Formation& ours, int self_unum, Vec2 ball) {
  Scene s;
  const auto mine = ours.positions(ball);
  s.self.unum = self_unum;
  s.self.pos = mine[static_cast<std::size_t>(self_unum - 1)] + Vec2{1.5, -2.0};
  s.self.pos_count = s.self.vel_count = s.self.body_count = 0;
  s.ball.pos = ball;
  s.ball.vel = {0.8, 0.3};
  s.ball.pos_count = s.ball.vel_count = s.ball.seen_pos_count = 0;
  s.mode.type = PlayModeType::PlayOn;
  s.mode.raw = "play_on";
  for (int u = 1; u <= 11; ++u)
    if (u != self_unum) s.teammates.push_back(seen(Team::Ours, u, mine[static_cast<std::size_t>(u - 1)]));
  // the opponents: the mirrored formation, shifted a little so that nobody stands on a home
  const auto theirs = FormationSet::builtin().normal.positions({-ball.x, -ball.y});
  for (int u = 1; u <= 11; ++u) {
    const Vec2 p = theirs[static_cast<std::size_t>(u - 1)];
    s.opponents.push_back(seen(Team::Theirs, u, Vec2{-p.x, -p.y} + Vec2{0.7 * (u % 3), -0.9 * (u % 2)}));
  }
  s.offside_line_x = 20.0;
  return s;
}

InterceptTable possession(bool ours) {
  InterceptTable t;
  t.self.steps = 40;
  t.teammate.unum = ours ? 7 : 6;
  t.teammate.steps = ours ? 3 : 12;
  t.opponent.steps = ours ? 12 : 3;
  return t;
}

void BM_PositionOurBall(benchmark::State& state) {
  const FormationSet f = FormationSet::builtin();
  const Scene s = match_scene(f.offense, 11, {5.0, -8.0});
  const InterceptTable table = possession(true);
  for (auto _ : state) benchmark::DoNotOptimize(choose_position(s, f.offense, table));
}
BENCHMARK(BM_PositionOurBall);

void BM_PositionTheirBall(benchmark::State& state) {
  const FormationSet f = FormationSet::builtin();
  const Scene s = match_scene(f.defense, 2, {-25.0, 10.0});
  const InterceptTable table = possession(false);
  for (auto _ : state) benchmark::DoNotOptimize(choose_position(s, f.defense, table));
}
BENCHMARK(BM_PositionTheirBall);

void BM_PositionWithTable(benchmark::State& state) {
  const FormationSet f = FormationSet::builtin();
  const Scene s = match_scene(f.offense, 11, {5.0, -8.0});
  for (auto _ : state) {
    const InterceptTable table = intercept_table(s, 30);
    benchmark::DoNotOptimize(choose_position(s, f.offense, table));
  }
}
BENCHMARK(BM_PositionWithTable);

}  // namespace
