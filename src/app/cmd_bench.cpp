// `gliders bench`: the figures the project promises, measured in one run so that ratios are
// comparable on a noisy machine, printed next to the reference figures of the real server and
// of the paper's replay format. Like Stockfish's bench, it ends with a signature (a hash of the
// fast-mode match's rcg and rcl): a change that alters behaviour changes the signature.
#include <fmt/core.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "gliders/agent/think_time.h"
#include "gliders/log/rcg.h"
#include "gliders/log/rcg_writer.h"
#include "gliders/log/replay.h"
#include "gliders/server/match.h"
#include "team_registry.h"

namespace gliders::app {

namespace {

// Reference figures on this kind of machine (2 cores), from the developers' guide.
constexpr double kRealServerSynchMatchSeconds = 85.0;  // rcssserver 19, synch mode, agent2d vs agent2d
constexpr double kPaperReplayBytes = 4.8e6;            // Gliders2012 text replay, one full match
constexpr double kPaperReplayGzBytes = 1.3e6;

struct BenchArgs {
  std::string team = "base";
  std::uint64_t seed = 1;
  int games = 1;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string fixture;
  std::string markdown;
  std::string out;
};

std::uint64_t fnv1a(std::uint64_t h, std::string_view bytes) {
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

// The rcg's server_param line names the log directory (a fresh temporary one by default):
// hash everything else, so that the signature depends on the play only.
std::uint64_t fnv1a_without_server_param(std::uint64_t h, std::string_view log) {
  const std::size_t at = log.find("\n(server_param ");
  if (at == std::string_view::npos) return fnv1a(h, log);
  const std::size_t end = log.find('\n', at + 1);
  h = fnv1a(h, log.substr(0, at));
  return end == std::string_view::npos ? h : fnv1a(h, log.substr(end));
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e6;
}

long peak_rss_kib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_maxrss;
}

std::string default_fixture() {
  const std::filesystem::path dir = std::filesystem::path(GLIDERS_FIXTURES_DIR) / "physics";
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().string().ends_with(".rcg.gz")) return e.path().string();
  return {};
}

// Think-time figures of several games: the same team names add up.
void merge_team_stats(std::vector<agent::TeamAgentStats>& into, const std::vector<agent::TeamAgentStats>& game) {
  for (const auto& t : game) {
    auto it = std::find_if(into.begin(), into.end(), [&](const auto& x) { return x.team == t.team; });
    if (it == into.end()) into.push_back(t);
    else {
      it->think_ns.merge(t.think_ns);
      it->think_cpu_ns.merge(t.think_cpu_ns);
    }
  }
}

}  // namespace

Run add_bench(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* sub = app.add_subcommand(
      "bench",
      "Measure a full fast-mode match and the replay conversion of a full recorded match, side by side "
      "with the reference figures; print a behaviour signature of the match logs.");
  sub->add_option("--team", args->team, "registered team playing both sides")->capture_default_str();
  sub->add_option("--seed", args->seed, "seed of the first match")->capture_default_str();
  sub->add_option("--games", args->games, "fast-mode matches to play (seeds seed, seed+1, ...)")
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "threads the clients think on within a phase (default: the cores)")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  sub->add_option("--fixture", args->fixture, "full-match rcg[.gz] to convert (default: the noise-free fixture)");
  sub->add_option("--markdown", args->markdown, "also write the table as Markdown to this file");
  sub->add_option("--out", args->out, "directory for the match logs (default: a temporary directory)");
  return [args]() -> int {
    namespace fs = std::filesystem;
    const server::TeamRegistry registry = build_team_registry();
    if (!registry.find(args->team)) {
      fmt::print(stderr, "gliders bench: team '{}' is not registered\n", args->team);
      return 2;
    }
    const fs::path out = args->out.empty() ? fs::temp_directory_path() / fmt::format("gliders-bench-{}", ::getpid())
                                           : fs::path(args->out);
    fs::create_directories(out);

    // 1. Fast-mode matches.
    double match_seconds = 0.0;
    const double cpu0 = cpu_seconds();
    std::int64_t steps = 0;
    std::uint64_t signature = 0xcbf29ce484222325ULL;
    std::vector<std::string> scores;
    std::vector<agent::TeamAgentStats> think_stats;  // per team name, over all games
    for (int g = 0; g < args->games; ++g) {
      server::MatchConfig cfg = server::MatchConfig::defaults();
      cfg.seed = args->seed + static_cast<std::uint64_t>(g);
      cfg.threads = args->threads;
      // As the reference match (and the fixtures): regular time only, no extra halves or
      // penalty shoot-out after a draw.
      cfg.sp.nr_extra_halfs = 0;
      cfg.sp.penalty_shoot_outs = false;
      cfg.sp.game_log_dir = out.string();
      cfg.sp.text_log_dir = out.string();
      cfg.observe = [&think_stats](const sim::World&, std::span<const std::unique_ptr<Client>> clients, bool finished) {
        if (finished) merge_team_stats(think_stats, agent::team_agent_stats(clients));
      };
      const auto t0 = std::chrono::steady_clock::now();
      auto r = server::run_team_match(cfg, registry, args->team, args->team);
      match_seconds += seconds_since(t0);
      if (!r) {
        fmt::print(stderr, "gliders bench: match {}: {}\n", g, r.error().to_string());
        return 1;
      }
      steps += r->steps;
      scores.push_back(fmt::format("{} {}-{} {}", r->team_l, r->score_l, r->score_r, r->team_r));
      for (const std::string& path : {r->logs.rcg, r->logs.rcl}) {
        auto bytes = log::read_file(path);
        if (!bytes) {
          fmt::print(stderr, "gliders bench: {}\n", bytes.error().to_string());
          return 1;
        }
        signature = fnv1a_without_server_param(signature, *bytes);
      }
      if (args->out.empty()) {
        fs::remove(r->logs.rcg);
        fs::remove(r->logs.rcl);
      }
    }
    const double per_match = match_seconds / args->games;
    const double cpu_per_match = (cpu_seconds() - cpu0) / args->games;
    const long rss_after_matches = peak_rss_kib();

    // 2. Replay conversion of a full recorded match.
    const std::string fixture = args->fixture.empty() ? default_fixture() : args->fixture;
    if (fixture.empty()) {
      fmt::print(stderr, "gliders bench: no fixture match found; give --fixture\n");
      return 2;
    }
    auto input_read = log::read_file(fixture);
    if (!input_read) {
      fmt::print(stderr, "gliders bench: {}\n", input_read.error().to_string());
      return 1;
    }
    const std::string& input = *input_read;
    const auto t1 = std::chrono::steady_clock::now();
    auto game = log::read_rcg_memory(input, fixture);
    if (!game) {
      fmt::print(stderr, "gliders bench: {}\n", game.error().to_string());
      return 1;
    }
    const std::string replay = log::encode_replay(log::make_replay(*game, fs::path(fixture).filename().string()));
    const double convert_seconds = seconds_since(t1);
    const auto plain = log::gunzip_bytes(input);
    const std::size_t plain_bytes = plain ? plain->size() : input.size();

    std::string md;
    md += fmt::format("| figure | Gliders | reference | ratio |\n|---|---|---|---|\n");
    md += fmt::format("| full match, fast mode ({} vs {}, {} game(s), {} steps each, {} thread(s)) | {:.2f} s | {:.0f} s (rcssserver 19 synch mode, agent2d vs agent2d) | {:.1f}x faster |\n",
                      args->team, args->team, args->games, steps / args->games, args->threads, per_match,
                      kRealServerSynchMatchSeconds, kRealServerSynchMatchSeconds / per_match);
    md += fmt::format("| the same, CPU time of this process, all threads (one thread on a quiet machine would take this) | {:.2f} s | {:.0f} s | {:.1f}x |\n",
                      cpu_per_match, kRealServerSynchMatchSeconds, kRealServerSynchMatchSeconds / cpu_per_match);
    md += fmt::format("| full-match replay ({} frames) | {:.0f} KB | {:.1f} MB text, {:.1f} MB gzipped (Gliders2012 replay) | {:.1f}x / {:.1f}x smaller |\n",
                      game->frames.size(), replay.size() / 1000.0, kPaperReplayBytes / 1e6, kPaperReplayGzBytes / 1e6,
                      kPaperReplayBytes / static_cast<double>(replay.size()),
                      kPaperReplayGzBytes / static_cast<double>(replay.size()));
    md += fmt::format("| its rcg input | {:.1f} MB plain, {:.1f} MB gzipped | | |\n", plain_bytes / 1e6, input.size() / 1e6);
    md += fmt::format("| conversion time (read gzipped rcg + encode) | {:.2f} s | | |\n", convert_seconds);
    md += fmt::format("| peak memory after the match(es) | {:.0f} MB | | |\n", rss_after_matches / 1024.0);
    for (const auto& t : think_stats) {
      md += fmt::format("| think time per player-cycle, {} ({} thinks): median / p99 / max, wall | {:.3f} / {:.3f} / {:.3f} ms | 100 ms cycle | |\n",
                        t.team, t.think_ns.count(), t.think_ns.quantile_ns(0.5) / 1e6, t.think_ns.quantile_ns(0.99) / 1e6,
                        t.think_ns.max_ns() / 1e6);
      md += fmt::format("| the same, CPU time of the thinking thread | {:.3f} / {:.3f} / {:.3f} ms | | |\n",
                        t.think_cpu_ns.quantile_ns(0.5) / 1e6, t.think_cpu_ns.quantile_ns(0.99) / 1e6, t.think_cpu_ns.max_ns() / 1e6);
    }

    fmt::print("{}", md);
    for (const auto& s : scores) fmt::print("match: {}\n", s);
    fmt::print("signature: {:016x}\n", signature);
    if (!args->markdown.empty()) {
      std::ofstream f(args->markdown);
      f << md << fmt::format("\nSignature of the match logs: `{:016x}`\n", signature);
    }
    return 0;
  };
}

}  // namespace gliders::app
