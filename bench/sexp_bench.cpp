// S-expression parsing speed on real recorded traffic: the players' see messages, their
// sense_body messages, the clients' command datagrams, and rcg show records.
// Reports bytes_per_second (input text) and items_per_second (messages or lines).
#include <benchmark/benchmark.h>
#include <zlib.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/sexp.h"

namespace {

namespace fs = std::filesystem;
using gliders::sexp::Document;
using gliders::sexp::View;

const fs::path kFixtures = GLIDERS_FIXTURES;

std::string read_gz(const fs::path& p) {
  std::string out;
  gzFile f = gzopen(p.c_str(), "rb");
  if (f == nullptr) return out;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return out;
}

template <class F>
void for_each_line(std::string_view text, F&& fn) {
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    fn(text.substr(0, nl));
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
}

// Messages of the HELIOS_A players' transcripts whose third field starts with `prefix`.
struct Corpus {
  std::vector<std::string> items;
  std::size_t bytes = 0;
};

Corpus transcript_messages(std::string_view dir, std::string_view prefix) {
  Corpus c;
  for (int unum = 1; unum <= 11; ++unum) {
    const std::string name = unum == 1 ? "player01-goalie.txt.gz"
                                       : (unum < 10 ? "player0" : "player") + std::to_string(unum) +
                                             ".txt.gz";
    const std::string text = read_gz(kFixtures / "transcripts" / name);
    for_each_line(text, [&](std::string_view line) {
      const std::size_t t1 = line.find('\t');
      if (t1 == std::string_view::npos) return;
      const std::size_t t2 = line.find('\t', t1 + 1);
      if (t2 == std::string_view::npos || line.substr(t1 + 1, t2 - t1 - 1) != dir) return;
      const std::string_view msg = line.substr(t2 + 1);
      if (!msg.starts_with(prefix)) return;
      c.items.emplace_back(msg);
      c.bytes += msg.size();
    });
  }
  return c;
}

Corpus rcg_lines(const fs::path& file, std::string_view prefix) {
  Corpus c;
  const std::string text = read_gz(file);
  for_each_line(text, [&](std::string_view line) {
    if (!line.starts_with(prefix)) return;
    c.items.emplace_back(line);
    c.bytes += line.size();
  });
  return c;
}

const Corpus& see_messages() {
  static const Corpus c = transcript_messages("S2C", "(see ");
  return c;
}
const Corpus& sense_body_messages() {
  static const Corpus c = transcript_messages("S2C", "(sense_body ");
  return c;
}
const Corpus& command_datagrams() {
  static const Corpus c = transcript_messages("C2S", "(");
  return c;
}
const Corpus& show_lines() {
  static const Corpus c = rcg_lines(kFixtures / "rcg" / "v6-text-short.rcg.gz", "(show ");
  return c;
}

// Parses every item of the corpus once per iteration into a reused Document (the hot-path form).
void run_parse_into(benchmark::State& state, const Corpus& c) {
  if (c.items.empty()) {
    state.SkipWithError("fixture corpus not found");
    return;
  }
  Document doc;
  std::size_t nodes = 0;
  for (auto _ : state) {
    for (const auto& m : c.items) {
      auto r = gliders::sexp::parse_into(doc, m);
      if (!r) {
        state.SkipWithError(r.error().to_string().c_str());
        return;
      }
      nodes += doc.node_count();
      benchmark::DoNotOptimize(doc.top().data());
    }
  }
  benchmark::DoNotOptimize(nodes);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * c.bytes));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.items.size()));
  state.counters["avg_bytes"] = static_cast<double>(c.bytes) / static_cast<double>(c.items.size());
}

void BM_SexpParseInto_See(benchmark::State& state) { run_parse_into(state, see_messages()); }
void BM_SexpParseInto_SenseBody(benchmark::State& state) {
  run_parse_into(state, sense_body_messages());
}
void BM_SexpParseInto_Commands(benchmark::State& state) {
  run_parse_into(state, command_datagrams());
}
void BM_SexpParseInto_RcgShow(benchmark::State& state) { run_parse_into(state, show_lines()); }

// parse() with a fresh Document per message: includes the arena allocation.
void BM_SexpParseFresh_See(benchmark::State& state) {
  const Corpus& c = see_messages();
  if (c.items.empty()) {
    state.SkipWithError("fixture corpus not found");
    return;
  }
  for (auto _ : state) {
    for (const auto& m : c.items) {
      auto r = gliders::sexp::parse(m);
      benchmark::DoNotOptimize(r);
    }
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * c.bytes));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.items.size()));
}

// Parse plus what a world model does with a see message: walk every object and convert its
// numbers.
void BM_SexpParseAndReadNumbers_See(benchmark::State& state) {
  const Corpus& c = see_messages();
  if (c.items.empty()) {
    state.SkipWithError("fixture corpus not found");
    return;
  }
  Document doc;
  for (auto _ : state) {
    double sum = 0;
    for (const auto& m : c.items) {
      if (!gliders::sexp::parse_into(doc, m)) continue;
      const View see = doc[0];
      for (View obj = see[2]; obj; obj = obj.next()) {
        for (View v = obj[1]; v; v = v.next()) {
          if (auto d = v.as_double()) sum += *d;
        }
      }
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * c.bytes));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.items.size()));
}

BENCHMARK(BM_SexpParseInto_See)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SexpParseInto_SenseBody)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SexpParseInto_Commands)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SexpParseInto_RcgShow)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SexpParseFresh_See)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SexpParseAndReadNumbers_See)->Unit(benchmark::kMillisecond);

}  // namespace
