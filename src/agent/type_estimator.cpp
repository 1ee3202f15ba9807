// Opponent type estimation from exact global observations (see type_estimator.h).
#include "gliders/agent/type_estimator.h"

#include <algorithm>
#include <cmath>

namespace gliders::agent {

namespace {
// A step this short gives a ratio dominated by the 4-5 digit rounding of the coach data.
constexpr double kMinStep = 0.15;
// Larger than any type's speed: a move or a kick-off placement, not a step.
constexpr double kMaxStep = 1.6;
// The median must be this close to one type's decay, and clearly closer than to the next.
constexpr double kDecayTolerance = 0.004;

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}
}  // namespace

void TypeEstimator::observe(int cycle, int unum, Vec2 pos, Vec2 vel) {
  if (unum < 1 || unum > 11) return;
  Track& t = tracks_[static_cast<std::size_t>(unum)];
  if (t.last_cycle >= 0 && cycle == t.last_cycle + 1) {
    const double step = pos.dist(t.last_pos);
    if (step > kMinStep && step < kMaxStep) {
      const double ratio = vel.r() / step;
      if (ratio > 0.05 && ratio < 1.0) {
        t.decay_ratios.push_back(ratio);
        t.steps.push_back(step);
      }
    }
  }
  t.last_cycle = cycle;
  t.last_pos = pos;
}

void TypeEstimator::reset(int unum) {
  if (unum >= 1 && unum <= 11) tracks_[static_cast<std::size_t>(unum)] = Track{};
}

int TypeEstimator::samples(int unum) const {
  if (unum < 1 || unum > 11) return 0;
  return static_cast<int>(tracks_[static_cast<std::size_t>(unum)].decay_ratios.size());
}

double TypeEstimator::median_decay(int unum) const {
  if (unum < 1 || unum > 11 || tracks_[static_cast<std::size_t>(unum)].decay_ratios.empty()) return -1.0;
  return median(tracks_[static_cast<std::size_t>(unum)].decay_ratios);
}

int TypeEstimator::estimate(int unum, const std::vector<PlayerType>& types) const {
  if (unum < 1 || unum > 11 || types.empty()) return -1;
  const Track& t = tracks_[static_cast<std::size_t>(unum)];
  if (static_cast<int>(t.decay_ratios.size()) < kMinSamples) return -1;
  const double m = median(t.decay_ratios);
  // The 90th percentile of the steps: a collision can push a player further than it can run.
  std::vector<double> steps = t.steps;
  const auto p90 = steps.begin() + static_cast<std::ptrdiff_t>(steps.size() * 9 / 10);
  std::nth_element(steps.begin(), p90, steps.end());
  const double fast_step = *p90;
  int best = -1;
  double best_err = 1e9, second_err = 1e9;
  for (const auto& type : types) {
    // A type slower than what we saw cannot be it (small margin for the data's rounding).
    if (fast_step > type.player_speed_max + 0.01) continue;
    const double err = std::fabs(type.player_decay - m);
    if (err < best_err) {
      second_err = best_err;
      best_err = err;
      best = type.id;
    } else if (err < second_err) {
      second_err = err;
    }
  }
  if (best < 0 || best_err > kDecayTolerance || second_err < 2.0 * best_err + 1e-4) return -1;
  return best;
}

std::array<int, 12> TypeEstimator::estimates(const std::vector<PlayerType>& types) const {
  std::array<int, 12> out{};
  out.fill(-1);
  for (int u = 1; u <= 11; ++u) out[static_cast<std::size_t>(u)] = estimate(u, types);
  return out;
}

std::string encode_opponent_types(const std::array<int, 12>& types) {
  std::string s = "(pt ";
  for (int u = 1; u <= 11; ++u) {
    const int t = types[static_cast<std::size_t>(u)];
    s += t >= 0 && t < 26 ? static_cast<char>('A' + t) : '-';
  }
  return s + ")";
}

std::optional<std::array<int, 12>> decode_opponent_types(std::string_view message) {
  constexpr std::string_view kHead = "(pt ";
  const auto p = message.find(kHead);
  const std::size_t body = p + kHead.size();
  if (p == std::string_view::npos || body + 11 >= message.size() || message[body + 11] != ')') return std::nullopt;
  std::array<int, 12> out{};
  out.fill(-1);
  for (int u = 1; u <= 11; ++u) {
    const char c = message[body + static_cast<std::size_t>(u - 1)];
    if (c == '-') continue;
    if (c < 'A' || c > 'Z') return std::nullopt;
    out[static_cast<std::size_t>(u)] = c - 'A';
  }
  return out;
}

}  // namespace gliders::agent
