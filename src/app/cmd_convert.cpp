// `gliders convert IN -o OUT`: a game log (rcg v1-v6 or JSON, plain or gzipped) to the compact
// replay of the HTML5 player (docs/replay-format.md), or, when OUT ends in .rcg / .rcg.gz, to
// rcg v6 text. `--text` writes a readable dump instead (of a replay, or of the replay of an rcg).
#include <fmt/core.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "commands.h"
#include "gliders/log/decision_log.h"
#include "gliders/log/rcg.h"
#include "gliders/log/rcg_writer.h"
#include "gliders/log/replay.h"

namespace gliders::app {
namespace {

struct ConvertArgs {
  std::string in;
  std::string out;
  bool text = false;
  bool stored = false;
  bool stats = false;
  std::string debug;  ///< decision debug stream to attach (default: the one next to the rcg)
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool write_all(const std::string& path, const std::string& data) {
  if (path.empty() || path == "-") return std::fwrite(data.data(), 1, data.size(), stdout) == data.size();
  return log::write_file(path, data).has_value();
}

// The decision debug stream (docs/debug-format.md) becomes replay section 0x41; bad lines are
// reported and skipped.
void attach_debug_stream(const ConvertArgs& a, log::Replay& replay) {
  const std::string source = a.debug.empty() ? log::decision_logs_next_to(a.in) : a.debug;
  if (source.empty()) return;
  const log::DecisionLogRead d = log::read_decision_logs(source);
  for (const Error& e : d.errors) fmt::print(stderr, "warning: {}\n", e.to_string());
  const std::size_t dropped = log::attach_decisions(replay, d.records);
  fmt::print(stderr, "debug stream {}: {} decisions attached, {} without a frame, {} errors\n", source,
             replay.decisions.size(), dropped, d.errors.size());
}

int run_convert(const ConvertArgs& a) {
  using clock = std::chrono::steady_clock;
  auto input_read = log::read_file(a.in);
  if (!input_read) {
    fmt::print(stderr, "gliders convert: {}\n", input_read.error().to_string());
    return 1;
  }
  const std::string& input = *input_read;
  if (a.out.empty() && !a.text) {
    fmt::print(stderr, "gliders convert: give -o OUT (or --text to print a dump)\n");
    return 2;
  }
  // A replay as input: only the text dump makes sense.
  if (input.size() >= 4 && input.compare(0, 4, "GLRP") == 0) {
    auto r = log::decode_replay(input);
    if (!r) {
      fmt::print(stderr, "gliders convert: {}\n", r.error().to_string());
      return 1;
    }
    if (!a.text) {
      fmt::print(stderr, "gliders convert: {} is already a replay; use --text to dump it\n", a.in);
      return 2;
    }
    return write_all(a.out, log::replay_to_text(*r)) ? 0 : 1;
  }
  const auto t0 = clock::now();
  auto g = log::read_rcg_partial(input, a.in);
  const auto t1 = clock::now();
  for (const std::string& w : g.game.warnings) fmt::print(stderr, "warning: {}\n", w);
  if (g.error) {
    fmt::print(stderr, "gliders convert: {}\n", g.error->to_string());
    return 1;
  }
  std::string output;
  if (!a.text && (ends_with(a.out, ".rcg") || ends_with(a.out, ".rcg.gz"))) {
    output = log::write_rcg_v6_text(g.game);
    if (ends_with(a.out, ".gz")) output = log::gzip_bytes(output);
  } else {
    const auto slash = a.in.find_last_of('/');
    log::Replay replay = log::make_replay(g.game, slash == std::string::npos ? a.in : a.in.substr(slash + 1));
    attach_debug_stream(a, replay);
    output = a.text ? log::replay_to_text(replay) : log::encode_replay(replay, {!a.stored, 9});
  }
  const auto t2 = clock::now();
  if (!write_all(a.out, output)) {
    fmt::print(stderr, "gliders convert: cannot write {}\n", a.out);
    return 1;
  }
  if (a.stats) {
    const auto ms = [](auto d) { return std::chrono::duration<double, std::milli>(d).count(); };
    fmt::print(stderr, "{}: {} ({}), {} bytes, {} frames ({} repeated), read {:.0f} ms; output {} bytes, {:.0f} ms\n",
               a.in, log::format_name(g.game.format), g.game.version, input.size(), g.game.frames.size(),
               g.game.repeated_shows(), ms(t1 - t0), output.size(), ms(t2 - t1));
  }
  return 0;
}

}  // namespace

Run add_convert(CLI::App& app) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* sub = app.add_subcommand(
      "convert", "Convert a game log (rcg v1-v6/JSON, plain or .gz) to a compact replay (.glr) or to rcg v6");
  sub->add_option("input", args->in, "input rcg (or a .glr replay with --text)")->required();
  sub->add_option("-o,--output", args->out,
                  "output file: a replay, or rcg v6 text when it ends in .rcg / .rcg.gz; '-' = stdout");
  sub->add_flag("--text", args->text, "write a readable text dump of the replay instead");
  sub->add_flag("--stored", args->stored, "do not gzip the replay body (debugging)");
  sub->add_flag("--stats", args->stats, "print sizes and times to stderr");
  sub->add_option("--debug", args->debug,
                  "decision debug stream to attach to the replay (a .jsonl file or a directory of them); "
                  "default: IN's <stem>.debug/ or <stem>.debug.jsonl when present");
  return [args] { return run_convert(*args); };
}

}  // namespace gliders::app
