// Log-linear duration histogram (see think_time.h).
#include "gliders/agent/think_time.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "gliders/agent/coach_agent.h"
#include "gliders/agent/player_agent.h"

namespace gliders::agent {

namespace {
constexpr int kLinearBits = 4;  // 2^4 = kSubBuckets
}

int DurationHistogram::bucket_of(std::int64_t ns) {
  const auto v = static_cast<std::uint64_t>(std::max<std::int64_t>(ns, 0));
  if (v < static_cast<std::uint64_t>(kSubBuckets)) return static_cast<int>(v);
  // v in [2^e, 2^(e+1)), e >= 4: the top kLinearBits bits below the leading one pick the sub-bucket.
  const int e = std::bit_width(v) - 1;
  const int sub = static_cast<int>((v >> (e - kLinearBits)) & (kSubBuckets - 1));
  return std::min(kBuckets - 1, kSubBuckets * (e - kLinearBits + 1) + sub);
}

std::int64_t DurationHistogram::bucket_lower(int b) {
  if (b < kSubBuckets) return b;
  const int e = b / kSubBuckets + kLinearBits - 1;
  const int sub = b % kSubBuckets;
  return (std::int64_t{1} << e) + (static_cast<std::int64_t>(sub) << (e - kLinearBits));
}

std::int64_t DurationHistogram::bucket_upper(int b) {
  if (b < kSubBuckets) return b + 1;
  const int e = b / kSubBuckets + kLinearBits - 1;
  return bucket_lower(b) + (std::int64_t{1} << (e - kLinearBits));
}

void DurationHistogram::add(std::int64_t ns) {
  ++counts_[static_cast<std::size_t>(bucket_of(ns))];
  ++count_;
  max_ns_ = std::max(max_ns_, ns);
}

void DurationHistogram::merge(const DurationHistogram& o) {
  for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += o.counts_[i];
  count_ += o.count_;
  max_ns_ = std::max(max_ns_, o.max_ns_);
}

std::int64_t DurationHistogram::quantile_ns(double q) const {
  if (count_ == 0) return 0;
  if (q >= 1.0) return max_ns_;
  // rank of the quantile among 1..count (nearest-rank definition)
  const auto rank = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(q * static_cast<double>(count_))));
  std::int64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += counts_[static_cast<std::size_t>(b)];
    if (seen >= rank) return std::min(max_ns_, (bucket_lower(b) + bucket_upper(b)) / 2);
  }
  return max_ns_;
}

std::vector<TeamAgentStats> team_agent_stats(std::span<const std::unique_ptr<Client>> clients) {
  std::vector<TeamAgentStats> out;
  auto of_team = [&](const std::string& name) -> TeamAgentStats& {
    for (auto& t : out)
      if (t.team == name) return t;
    out.push_back({});
    out.back().team = name;
    return out.back();
  };
  for (const auto& c : clients) {
    if (const auto* p = dynamic_cast<const PlayerAgent*>(c.get())) {
      TeamAgentStats& t = of_team(p->team_name());
      const AgentStats& s = p->stats();
      ++t.players;
      t.think_ns.merge(s.think_ns);
      t.think_cpu_ns.merge(s.think_cpu_ns);
      t.errors += s.errors;
      t.warnings += s.warnings;
      t.parse_failures += s.parse_failures;
      for (const auto& e : s.first_errors)
        if (t.first_errors.size() < 10) t.first_errors.push_back(std::to_string(p->world().self().unum) + ": " + e);
    } else if (const auto* k = dynamic_cast<const CoachAgent*>(c.get())) {
      TeamAgentStats& t = of_team(k->team_name());
      ++t.coaches;
      t.coach_errors += k->errors();
      for (const auto& e : k->error_texts())
        if (t.first_errors.size() < 10) t.first_errors.push_back("coach: " + e);
    }
  }
  return out;
}

}  // namespace gliders::agent
