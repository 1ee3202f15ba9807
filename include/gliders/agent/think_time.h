#pragma once
// A compact histogram of durations (think time per cycle): log-linear buckets, 16 per power of
// two, so a quantile is within ~6% of the true value, in 2.5 KB whatever the match length.
// Measurement only: wall-clock figures never feed back into decisions.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "gliders/core/client.h"

namespace gliders::agent {

class DurationHistogram {
 public:
  void add(std::int64_t ns);
  void merge(const DurationHistogram& other);
  std::int64_t count() const { return count_; }
  std::int64_t max_ns() const { return max_ns_; }
  /// The q-quantile (0..1) in ns: the middle of the bucket holding it (the exact maximum for q = 1);
  /// 0 when empty.
  std::int64_t quantile_ns(double q) const;

  static constexpr int kSubBuckets = 16;  ///< per power of two
  static constexpr int kBuckets = kSubBuckets * 40;
  /// Bucket of a duration, and the bucket's [lower, upper) range; exposed for tests.
  static int bucket_of(std::int64_t ns);
  static std::int64_t bucket_lower(int bucket);
  static std::int64_t bucket_upper(int bucket);

 private:
  std::array<std::uint32_t, kBuckets> counts_{};
  std::int64_t count_ = 0, max_ns_ = 0;
};

/// One team's agent figures after a match (measurement, tests, bench).
struct TeamAgentStats {
  std::string team;
  int players = 0, coaches = 0;
  DurationHistogram think_ns;         ///< every player's per-cycle Brain::think time (wall)
  DurationHistogram think_cpu_ns;     ///< the same in CPU time of the thinking thread
  std::int64_t errors = 0, warnings = 0, parse_failures = 0;  ///< players' server replies
  std::int64_t coach_errors = 0;
  std::vector<std::string> first_errors;  ///< up to 10, "team unum: text"
};

/// Adds up the stats of the clients that are PlayerAgents or CoachAgents, per team name, in
/// the order the teams first appear (other clients are skipped).
std::vector<TeamAgentStats> team_agent_stats(std::span<const std::unique_ptr<Client>> clients);

}  // namespace gliders::agent
