// Decision time of the ball holder: BaseBrain::decide (chain search + kick) on seeded
// match-like scenes -- both teams at their formation positions for a random ball, with noise,
// self at the ball. Reports the per-decision p50 / p99 / max (wall and this thread's CPU time)
// besides the mean.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "gliders/agent/decision.h"
#include "gliders/agent/teams.h"
#include "gliders/core/rng.h"

namespace {

using namespace gliders;
using namespace gliders::agent;

PlayerObject seen(Team team, int unum, Vec2 pos, double body) {
  PlayerObject p;
  p.team = team;
  p.unum = unum;
  p.goalie = unum == 1;
  p.pos = pos;
  p.body = body;
  p.pos_count = p.vel_count = p.body_count = 0;
  return p;
}

/// This thread's CPU time: the per-decision cost without the other processes of a loaded machine.
double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) / 1e3;
}

Vec2 clamp_to_pitch(Vec2 p) { return {std::clamp(p.x, -51.0, 51.0), std::clamp(p.y, -33.0, 33.0)}; }

/// A holder scene: the ball somewhere, both teams at their formation homes plus noise.
Scene holder_scene(Rng& rng, const FormationSet& f) {
  Scene s;
  s.mode.type = PlayModeType::PlayOn;
  s.mode.raw = "play_on";
  const Vec2 ball{rng.drand(-40.0, 45.0), rng.drand(-30.0, 30.0)};
  int holder = 2;
  double nearest = 1e9;
  std::vector<Vec2> ours(12);
  for (int u = 1; u <= 11; ++u) {
    ours[u] = clamp_to_pitch(f.offense.position(u, ball) + Vec2{rng.ndrand(0.0, 3.0), rng.ndrand(0.0, 3.0)});
    if (u > 1 && ours[u].dist(ball) < nearest) {
      nearest = ours[u].dist(ball);
      holder = u;
    }
  }
  for (int u = 1; u <= 11; ++u) {
    const Vec2 theirs = -f.defense.position(u, -ball);
    s.opponents.push_back(seen(Team::Theirs, u, clamp_to_pitch(theirs + Vec2{rng.ndrand(0.0, 3.0), rng.ndrand(0.0, 3.0)}), 180.0));
  }
  const double dir = rng.drand(-180.0, 180.0);
  s.self.unum = holder;
  s.self.pos = ball - Vec2::polar(0.6, dir);
  s.self.body = rng.drand(-180.0, 180.0);
  s.self.pos_count = s.self.vel_count = s.self.body_count = 0;
  s.self.stamina = 8000.0;
  s.ball.pos = ball;
  s.ball.pos_count = s.ball.vel_count = s.ball.seen_pos_count = 0;
  s.ball.rpos = ball - s.self.pos;
  s.ball.dist_from_self = 0.6;
  for (int u = 1; u <= 11; ++u)
    if (u != holder) s.teammates.push_back(seen(Team::Ours, u, ours[u], 0.0));
  // our offside line: their second-last player, at least the ball, only in their half
  std::vector<double> xs;
  for (const auto& o : s.opponents) xs.push_back(o.pos.x);
  std::sort(xs.rbegin(), xs.rend());
  const double second_last = xs.size() > 1 ? xs[1] : 0.0;
  s.offside_line_x = std::max({second_last, ball.x, 0.0});
  return s;
}

void holder_decision(benchmark::State& state, const char* team, int depth) {
  BaseConfig cfg = *team_config(team);
  cfg.search.max_depth = depth;
  cfg.search.time_budget_ms = 0.0;  // the whole search (as in fast mode), whatever the load
  const FormationSet f = FormationSet::builtin();
  Rng rng = Rng::derive(7, "decision_bench");
  std::vector<Scene> scenes;
  for (int i = 0; i < 256; ++i) scenes.push_back(holder_scene(rng, f));
  std::vector<double> us, cpu;
  std::size_t i = 0;
  double nodes = 0.0;
  for (auto _ : state) {
    BaseBrain brain(cfg);
    const double c0 = thread_cpu_us();
    const auto t0 = std::chrono::steady_clock::now();
    Act a = brain.decide(scenes[i % scenes.size()]);
    const auto t1 = std::chrono::steady_clock::now();
    cpu.push_back(thread_cpu_us() - c0);
    benchmark::DoNotOptimize(a);
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    nodes += brain.trace() ? brain.trace()->nodes : 0;
    ++i;
  }
  std::sort(us.begin(), us.end());
  std::sort(cpu.begin(), cpu.end());
  const auto pct = [](const std::vector<double>& v, double p) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
  };
  state.counters["p50_us"] = pct(us, 0.50);
  state.counters["p99_us"] = pct(us, 0.99);
  state.counters["max_us"] = us.back();
  state.counters["cpu_p50_us"] = pct(cpu, 0.50);
  state.counters["cpu_p99_us"] = pct(cpu, 0.99);
  state.counters["cpu_max_us"] = cpu.back();
  state.counters["nodes"] = nodes / static_cast<double>(us.size());
}

void BM_HolderDecisionTropism(benchmark::State& s) { holder_decision(s, "base", static_cast<int>(s.range(0))); }
void BM_HolderDecisionTactics(benchmark::State& s) { holder_decision(s, "gliders", static_cast<int>(s.range(0))); }

}  // namespace

BENCHMARK(BM_HolderDecisionTropism)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Unit(benchmark::kMicrosecond)->Iterations(1024);
BENCHMARK(BM_HolderDecisionTactics)->Arg(1)->Arg(2)->Arg(3)->Arg(4)->Unit(benchmark::kMicrosecond)->Iterations(1024);
