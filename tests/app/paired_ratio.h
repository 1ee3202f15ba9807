#pragma once
// The ratio of two paired measurements over several rounds (issue 17: LOSSY's kicks at p = 0.2
// against its kicks at p = 0, one pair of games per round), with 95% intervals:
//  - pooled: sum(b) / sum(a), the ratio of the totals. Rounds with more kicks weigh more, and one
//    round with few kicks at p = 0 cannot blow it up, as it can the mean of the ratios;
//  - its interval by the bootstrap over rounds (pairs resampled together, percentile interval)
//    and by the delta method (normal approximation of the ratio of two means);
//  - the mean of the per-round ratios b/a with its bootstrap interval, for comparison.
// Rounds whose `a` is 0 have no ratio of their own and are left out of the mean of the ratios.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "gliders/core/rng.h"

namespace netem_stats {

struct PairedRatio {
  int rounds = 0;
  double pooled = 0, pooled_lo = 0, pooled_hi = 0;  ///< bootstrap percentile interval
  double delta_lo = 0, delta_hi = 0;                ///< delta-method interval of the pooled ratio
  double mean_ratio = 0, mean_ratio_lo = 0, mean_ratio_hi = 0;
  double sd_ratio = 0, min_ratio = 0, max_ratio = 0;
};

namespace detail {
inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}
inline double mean_of_ratios(const std::vector<double>& a, const std::vector<double>& b, const std::vector<std::size_t>& idx) {
  double s = 0;
  int n = 0;
  for (std::size_t i : idx)
    if (a[i] > 0) {
      s += b[i] / a[i];
      ++n;
    }
  return n ? s / n : 0;
}
}  // namespace detail

/// `a` and `b` of the same length (round i: a[i], b[i]); `resamples` bootstrap draws from a
/// gliders::Rng seeded with `seed` (the same inputs give the same intervals).
inline PairedRatio paired_ratio(const std::vector<double>& a, const std::vector<double>& b, std::uint32_t seed = 17,
                                int resamples = 10000) {
  PairedRatio r;
  const std::size_t n = std::min(a.size(), b.size());
  r.rounds = static_cast<int>(n);
  if (n == 0) return r;
  double sa = 0, sb = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sa += a[i];
    sb += b[i];
  }
  if (sa <= 0) return r;
  r.pooled = sb / sa;
  // Delta method: var(mean b / mean a) ~ (s_b^2 - 2 R s_ab + R^2 s_a^2) / (n mean_a^2).
  const double ma = sa / static_cast<double>(n), mb = sb / static_cast<double>(n);
  double vaa = 0, vbb = 0, vab = 0;
  for (std::size_t i = 0; i < n; ++i) {
    vaa += (a[i] - ma) * (a[i] - ma);
    vbb += (b[i] - mb) * (b[i] - mb);
    vab += (a[i] - ma) * (b[i] - mb);
  }
  const double d = n > 1 ? static_cast<double>(n - 1) : 1.0;
  vaa /= d;
  vbb /= d;
  vab /= d;
  const double var = std::max(0.0, vbb - 2 * r.pooled * vab + r.pooled * r.pooled * vaa) / (static_cast<double>(n) * ma * ma);
  r.delta_lo = r.pooled - 1.96 * std::sqrt(var);
  r.delta_hi = r.pooled + 1.96 * std::sqrt(var);
  // Per-round ratios.
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  r.mean_ratio = detail::mean_of_ratios(a, b, all);
  double ss = 0;
  int m = 0;
  r.min_ratio = 1e300;
  r.max_ratio = -1e300;
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] <= 0) continue;
    const double q = b[i] / a[i];
    ss += (q - r.mean_ratio) * (q - r.mean_ratio);
    r.min_ratio = std::min(r.min_ratio, q);
    r.max_ratio = std::max(r.max_ratio, q);
    ++m;
  }
  r.sd_ratio = m > 1 ? std::sqrt(ss / (m - 1)) : 0;
  if (m == 0) r.min_ratio = r.max_ratio = 0;
  // Bootstrap over rounds: a round's pair stays together.
  gliders::Rng rng(seed);
  std::vector<double> pooled, means;
  pooled.reserve(static_cast<std::size_t>(resamples));
  means.reserve(static_cast<std::size_t>(resamples));
  std::vector<std::size_t> idx(n);
  for (int k = 0; k < resamples; ++k) {
    double xa = 0, xb = 0;
    for (std::size_t i = 0; i < n; ++i) {
      idx[i] = static_cast<std::size_t>(rng.irand(static_cast<int>(n)));
      xa += a[idx[i]];
      xb += b[idx[i]];
    }
    if (xa > 0) pooled.push_back(xb / xa);
    means.push_back(detail::mean_of_ratios(a, b, idx));
  }
  r.pooled_lo = detail::percentile(pooled, 0.025);
  r.pooled_hi = detail::percentile(pooled, 0.975);
  r.mean_ratio_lo = detail::percentile(means, 0.025);
  r.mean_ratio_hi = detail::percentile(means, 0.975);
  return r;
}

}  // namespace netem_stats
