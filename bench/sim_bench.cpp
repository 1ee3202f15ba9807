// Cost of the simulation step: 22 players moving (dashes, turns, turn_necks, a kick now and
// then), collisions and the referees, with the per-cycle bookkeeping commands of two teams
// (attentionto, change_view, say) but no agents and no sensor messages.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <string>

#include "gliders/core/params.h"
#include "gliders/sim/referee.h"
#include "gliders/sim/simulator.h"
#include "gliders/sim/world.h"

namespace {

using namespace gliders;
using namespace gliders::sim;

World make_match() {
  World w;
  PlayerParams pp;
  pp.random_seed = 4242;
  init_world(w, ServerParams{}, pp, nullptr, 99);
  referee::init(w);
  w.teams[0].name = std::string(1, 'L');
  w.teams[1].name = std::string(1, 'R');
  for (int i = 0; i < kNumPlayers; ++i) {
    connect_player(w, i, unum_of_index(i) == 1, 18.0);
    w.player(i).pos = {(i < 11 ? -1.0 : 1.0) * (3.0 + 4.0 * (i % 11)), -15.0 + 3.0 * (i % 11)};
    w.player(i).type = i % 11;
  }
  w.mode = PlayMode::PlayOn;
  w.time = 1;
  return w;
}

// Prepared datagrams (helios-like): one per player and cycle phase.
std::array<std::array<std::string, 4>, kNumPlayers> make_datagrams() {
  std::array<std::array<std::string, 4>, kNumPlayers> d;
  char buf[160];
  for (int i = 0; i < kNumPlayers; ++i) {
    std::snprintf(buf, sizeof buf, "(dash %d %d)(turn_neck 30)(attentionto our %d)(done)", 60 + i, (i * 41) % 180 - 90,
                  (i % 11) + 1 == 11 ? 10 : (i % 11) + 2);
    d[static_cast<std::size_t>(i)][0] = std::string(buf, std::strlen(buf));
    std::snprintf(buf, sizeof buf, "(turn %d)(turn_neck -60)(change_view narrow)(done)(say \"ab%02d\")", 20 + i, i);
    d[static_cast<std::size_t>(i)][1] = std::string(buf, std::strlen(buf));
    std::snprintf(buf, sizeof buf, "(dash 100)(turn_neck 30)(change_view normal)(done)");
    d[static_cast<std::size_t>(i)][2] = std::string(buf, std::strlen(buf));
    std::snprintf(buf, sizeof buf, "(kick 80 %d)(turn_neck 0)(done)", (i * 17) % 90);
    d[static_cast<std::size_t>(i)][3] = std::string(buf, std::strlen(buf));
  }
  return d;
}

void BM_SimStep(benchmark::State& state) {
  const World start = make_match();
  const auto datagrams = make_datagrams();
  World w = start;
  Outbox out;
  int cycle = 0;
  for (auto _ : state) {
    // Keep the game flowing: restart from the initial state every 300 cycles.
    if (++cycle % 300 == 0) w = start;
    out.clear();
    for (int i = 0; i < kNumPlayers; ++i)
      apply_player_datagram(w, i, datagrams[static_cast<std::size_t>(i)][static_cast<std::size_t>(cycle % 4)], out);
    step(w, out);
    benchmark::DoNotOptimize(w.ball.pos);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["cycles/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimStep);

void BM_SimStepOnly(benchmark::State& state) {
  // step() alone: 22 players with stored dashes every cycle, no parsing.
  World w = make_match();
  Outbox out;
  int cycle = 0;
  const World start = w;
  for (auto _ : state) {
    if (++cycle % 300 == 0) w = start;
    out.clear();
    for (int i = 0; i < kNumPlayers; ++i) {
      LegDash d{true, 80.0, static_cast<double>((i * 41 + cycle) % 360 - 180)};
      w.player(i).leg_dash = {d, d};
    }
    step(w, out);
    benchmark::DoNotOptimize(w.ball.pos);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SimStepOnly);

}  // namespace
