// Match statistics (log/stats.h) of a full gzipped match: the figures alone on a Game already
// read, and the whole of `gliders stats` (gunzip + parse + figures). Issue #13 asks ≤ 0.5 s.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "gliders/log/rcg.h"
#include "gliders/log/stats.h"

namespace {

// helios-base against itself, 6000 cycles with noise (7:1), 6699 shows, gzipped.
const std::string kFullMatch = std::string(GLIDERS_FIXTURES) + "/rcg/full-v6-match.rcg.gz";

const std::string& gz() {
  static const std::string data = [] {
    std::string d;
    if (std::FILE* f = std::fopen(kFullMatch.c_str(), "rb")) {
      char buf[1 << 16];
      std::size_t n = 0;
      while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) d.append(buf, n);
      std::fclose(f);
    }
    return d;
  }();
  return data;
}

void BM_StatsFullMatchFigures(benchmark::State& state) {
  const auto game = gliders::log::read_rcg_memory(gz());
  if (!game) {
    state.SkipWithError("fixture missing or unreadable");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(gliders::log::compute_stats(*game));
}
BENCHMARK(BM_StatsFullMatchFigures)->Unit(benchmark::kMillisecond);

void BM_StatsFullMatchGz(benchmark::State& state) {
  if (gz().empty()) {
    state.SkipWithError("fixture missing");
    return;
  }
  for (auto _ : state) {
    auto game = gliders::log::read_rcg_memory(gz());
    if (!game) {
      state.SkipWithError("unreadable");
      return;
    }
    benchmark::DoNotOptimize(gliders::log::stats_json(gliders::log::compute_stats(*game)));
  }
}
BENCHMARK(BM_StatsFullMatchGz)->Unit(benchmark::kMillisecond);

}  // namespace
