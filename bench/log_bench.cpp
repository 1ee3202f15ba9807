// Game-log benchmarks on the full noise-free match (physics fixture, 6629 shows, 4.8 MB gzipped
// rcg): reading (gzip + parse), writing v6 text back, and converting to the compact replay.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "gliders/log/rcg.h"
#include "gliders/log/rcg_writer.h"
#include "gliders/log/replay.h"

namespace {

const std::string kPhysics =
    std::string(GLIDERS_FIXTURES) + "/physics/20261214033454-HELIOS_L_0-vs-HELIOS_R_6.rcg.gz";

const std::string& gz_bytes() {
  static const std::string data = [] {
    std::string d;
    if (std::FILE* f = std::fopen(kPhysics.c_str(), "rb")) {
      char buf[1 << 16];
      std::size_t n = 0;
      while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) d.append(buf, n);
      std::fclose(f);
    }
    return d;
  }();
  return data;
}

const std::string& plain_bytes() {
  static const std::string data = gliders::log::gunzip_bytes(gz_bytes()).value_or(std::string());
  return data;
}

const gliders::log::Game& game() {
  static const gliders::log::Game g = gliders::log::read_rcg_memory(gz_bytes()).value_or(gliders::log::Game{});
  return g;
}

void BM_LogGunzipFullMatch(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(gliders::log::gunzip_bytes(gz_bytes()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * plain_bytes().size()));
}
BENCHMARK(BM_LogGunzipFullMatch)->Unit(benchmark::kMillisecond);

void BM_LogReadFullMatchGz(benchmark::State& state) {
  if (gz_bytes().empty()) state.SkipWithError("fixture missing");
  for (auto _ : state) {
    auto g = gliders::log::read_rcg_memory(gz_bytes());
    if (!g || g->frames.size() != 6629) state.SkipWithError("read failed");
    benchmark::DoNotOptimize(g);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * plain_bytes().size()));
}
BENCHMARK(BM_LogReadFullMatchGz)->Unit(benchmark::kMillisecond);

void BM_LogReadFullMatchPlain(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(gliders::log::read_rcg_memory(plain_bytes()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * plain_bytes().size()));
}
BENCHMARK(BM_LogReadFullMatchPlain)->Unit(benchmark::kMillisecond);

void BM_LogWriteV6FullMatch(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(gliders::log::write_rcg_v6_text(game()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * plain_bytes().size()));
}
BENCHMARK(BM_LogWriteV6FullMatch)->Unit(benchmark::kMillisecond);

void BM_LogEncodeReplayFullMatch(benchmark::State& state) {
  std::size_t size = 0;
  for (auto _ : state) {
    const std::string bytes = gliders::log::encode_replay(gliders::log::make_replay(game()));
    size = bytes.size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["replay_bytes"] = static_cast<double>(size);
}
BENCHMARK(BM_LogEncodeReplayFullMatch)->Unit(benchmark::kMillisecond);

// The whole `gliders convert`: gzipped rcg bytes in, replay bytes out.
void BM_LogConvertFullMatch(benchmark::State& state) {
  for (auto _ : state) {
    auto g = gliders::log::read_rcg_memory(gz_bytes());
    if (!g) state.SkipWithError("read failed");
    benchmark::DoNotOptimize(gliders::log::encode_replay(gliders::log::make_replay(*g)));
  }
}
BENCHMARK(BM_LogConvertFullMatch)->Unit(benchmark::kMillisecond);

void BM_LogDecodeReplayFullMatch(benchmark::State& state) {
  const std::string bytes = gliders::log::encode_replay(gliders::log::make_replay(game()));
  for (auto _ : state) benchmark::DoNotOptimize(gliders::log::decode_replay(bytes));
}
BENCHMARK(BM_LogDecodeReplayFullMatch)->Unit(benchmark::kMillisecond);

}  // namespace
