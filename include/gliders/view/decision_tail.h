#pragma once
// `gliders view --live-debug DIR`: the decision streams our players write while they play
// (`gliders player --debug DIR`, docs/debug-format.md: DIR/<team>-<side>-<unum>.jsonl) followed
// as they grow and handed to the browsers line by line (server-sent events on
// /api/live/decisions), so that the live page draws the decision overlay as a replay does.
//
// The files are polled (a player opens its file at its first traced decision, and truncates it
// when it plays again); only whole lines go out. A new browser first gets the last lines kept
// (`backlog`); a browser that reads too slowly loses lines, never holds up the others.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gliders/core/error.h"

namespace gliders::view {

struct DecisionTailOptions {
  std::filesystem::path dir;
  std::chrono::milliseconds poll{50};
  std::size_t backlog = 2000;          ///< lines kept for a browser that connects later
  std::size_t max_queued = 20000;      ///< lines waiting per browser before new ones are dropped
  std::uintmax_t first_read_max = 1 << 20;  ///< of a file already long: only its last bytes
};

/// Reads what was appended to DIR/*.jsonl since the last call; whole lines only (the partial
/// last line waits). Truncated or replaced files are read from their start again. Not
/// thread-safe: one poller.
class JsonlFollower {
 public:
  explicit JsonlFollower(std::filesystem::path dir, std::uintmax_t first_read_max = 1 << 20);
  std::vector<std::string> poll();

 private:
  struct File {
    std::uintmax_t offset = 0;
    std::string partial;
  };
  std::filesystem::path dir_;
  std::uintmax_t first_read_max_;
  std::vector<std::pair<std::string, File>> files_;
};

class DecisionTail {
 public:
  explicit DecisionTail(DecisionTailOptions options);
  ~DecisionTail();
  DecisionTail(const DecisionTail&) = delete;
  DecisionTail& operator=(const DecisionTail&) = delete;

  /// Starts the polling thread (the directory need not exist yet).
  Result<void> start();
  void stop();
  bool stopped() const;

  struct Subscriber;
  std::shared_ptr<Subscriber> subscribe();
  /// The lines queued for `s` (waits up to `wait` for the first); empty on timeout or stop.
  std::vector<std::string> next(Subscriber& s, std::chrono::milliseconds wait);

  struct Counts {
    std::uint64_t lines = 0;    ///< lines read from the files
    std::uint64_t dropped = 0;  ///< lines not queued for slow browsers
  };
  Counts counts() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace gliders::view
