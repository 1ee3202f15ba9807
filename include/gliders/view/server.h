#pragma once
// gliders_view: the HTTP server behind `gliders view`. It serves the HTML5 player (web/), lists
// the replays and rcg logs below one directory and hands out replays, converting rcg logs on
// demand into a cache directory. Nothing outside that directory is ever read on a client's
// behalf: every requested path is resolved and checked (see resolve_inside).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "gliders/core/error.h"

namespace gliders::view {

namespace fs = std::filesystem;

class LiveRelay;  // live.h
class DecisionTail;  // decision_tail.h

/// What a file under the served directory is, judged by its name.
enum class FileKind { Other, Replay, Rcg };

/// `*.rcg`, `*.rcg.gz` → Rcg; the replay extensions (kReplayExtensions) → Replay.
FileKind classify(const fs::path& name);

/// File-name endings of compact replays (docs/replay-format.md).
extern const std::vector<std::string> kReplayExtensions;

struct LogEntry {
  std::string path;  ///< relative to the root, '/'-separated, never starts with '/' or holds ".."
  FileKind kind = FileKind::Other;
  std::uintmax_t bytes = 0;
};

/// Every replay and rcg file below `root`, at most `max_depth` directory levels deep, sorted by
/// path. Symbolic links are followed only when their target stays inside `root`; `skip` (e.g.
/// the cache directory) is left out. Unreadable subdirectories are skipped, not fatal.
Result<std::vector<LogEntry>> list_logs(const fs::path& root, int max_depth,
                                        const fs::path& skip = {});

/// Resolves a client-supplied relative path (already percent-decoded once by the HTTP layer)
/// against `root`. Fails with Error::what starting "forbidden" for absolute paths, "..", NUL
/// bytes, backslashes, a second layer of percent-encoding, or anything whose canonical form
/// (symbolic links resolved) lies outside canonical(root); with "not found" when the file does
/// not exist or is not a regular file.
Result<fs::path> resolve_inside(const fs::path& root, const std::string& relative);

/// Writes the replay of rcg log `rcg` (plain or gzip) to the file `out`.
using Converter = std::function<Result<void>(const fs::path& rcg, const fs::path& out)>;

/// The other files a conversion of `rcg` reads (the decision debug stream next to it: a
/// `.jsonl` file or a directory of them); empty when there are none.
using ConversionInputs = std::function<std::vector<fs::path>(const fs::path& rcg)>;

/// Where the converted replay of `rcg` is cached: `cache_dir`/<hash of the canonical path, size
/// and mtime of the rcg and of each input (a directory: of each file in it)><first replay
/// extension>. A changed log, or a stream added, removed or rewritten, gets a new cache entry.
fs::path cache_path(const fs::path& cache_dir, const fs::path& rcg, const std::vector<fs::path>& inputs = {});

struct ServerOptions {
  fs::path root;        ///< directory whose logs are served
  fs::path web_dir;     ///< the player's static files (index.html, src/, css/)
  fs::path cache_dir;   ///< converted replays are written here (created when missing)
  std::string host = "127.0.0.1";
  int port = 8080;      ///< 0 picks a free port
  int max_depth = 6;    ///< directory levels searched below root
  ConversionInputs conversion_inputs;  ///< part of the cache key of each rcg (none when unset)
  /// The match statistics of an rcg log as JSON text (docs/stats.md), behind /api/stats;
  /// computed once per log version and kept in memory. Unset: /api/stats answers 404.
  std::function<Result<std::string>(const fs::path& rcg)> stats;
  fs::path formations_dir;  ///< the team's formation files (root "team" of the editor; none when empty)
  /// When set (a path below root), GET / without a query redirects to the player on it
  /// (/?replay=REL): scripts/main opens the page on the match it has just played.
  std::string open_replay;
  /// `gliders view --live`: the relay behind /api/live/events (server-sent events, one JSON
  /// monitor message each) and POST /api/live/command (a monitor command); null = no live routes.
  LiveRelay* live = nullptr;
  /// `gliders view --live-debug DIR`: our running players' decision streams behind
  /// /api/live/decisions (server-sent events, one stream line each); null = 404 there.
  DecisionTail* decisions = nullptr;
};

/// The HTTP server. Routes:
///   GET /                    → web_dir/index.html (or a redirect to /?replay=open_replay)
///   GET /src/*, /css/*       → the player's modules and style sheets
///   GET /api/list            → {"root": name, "logs": [{"path","kind":"replay"|"rcg","bytes"}]}
///   GET /api/replay?path=REL → the replay bytes (rcg converted and cached first)
///   GET /api/stats?path=REL  → the match statistics JSON of an rcg log (404 for a replay)
///   GET /reports, /report/REL → tournament reports and their replay links (reports.h)
///   GET /formation           → web_dir/formation.html, the formation editor
///   GET /api/formations, GET|PUT /api/formation?root=served|team&path=REL,
///   GET /api/formation/positions → the editor's files, documents and saves (formations.h)
///   GET /api/live/events, POST /api/live/command → the live relay (live.h), when set
/// Bad paths get 403, missing files 404, failed conversions 500 with a text body.
class Server {
 public:
  Server(ServerOptions options, Converter converter);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds the socket; returns the port actually bound.
  Result<int> bind();
  /// Serves until stop() is called (from any thread). Call bind() first.
  Result<void> run();
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The player's directory: `GLIDERS_WEB_DIR` from the environment when set, otherwise
/// `<exe dir>/web` when it holds index.html (installed layout), otherwise the source tree's
/// web/ that was compiled in.
fs::path default_web_dir(const fs::path& executable);

/// Default cache: $XDG_CACHE_HOME/gliders/view, else $HOME/.cache/gliders/view, else
/// <temp dir>/gliders-view-cache.
fs::path default_cache_dir();

}  // namespace gliders::view
