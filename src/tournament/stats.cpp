#include "gliders/tournament/stats.h"

#include <boost/math/distributions/students_t.hpp>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gliders::tournament {

double student_t_quantile(double p, double df) {
  if (!(df >= 1) || !(p > 0 && p < 1)) throw std::invalid_argument("student_t_quantile: bad argument");
  return boost::math::quantile(boost::math::students_t_distribution<double>(df), p);
}

MeanCi mean_ci(const std::vector<double>& xs, double level) {
  MeanCi r;
  r.n = static_cast<int>(xs.size());
  if (xs.empty()) return r;
  double sum = 0;
  for (double x : xs) sum += x;
  r.mean = sum / r.n;
  r.low = r.high = r.mean;
  if (r.n < 2) return r;
  double ss = 0;
  for (double x : xs) ss += (x - r.mean) * (x - r.mean);
  r.stddev = std::sqrt(ss / (r.n - 1));
  const double t = student_t_quantile(0.5 + level / 2, r.n - 1);
  const double half = t * r.stddev / std::sqrt(static_cast<double>(r.n));
  r.low = r.mean - half;
  r.high = r.mean + half;
  return r;
}

Summary summarize(const std::vector<int>& goals_for, const std::vector<int>& goals_against, int failed) {
  Summary s;
  s.failed = failed;
  std::vector<double> gd;
  const std::size_t n = std::min(goals_for.size(), goals_against.size());
  for (std::size_t i = 0; i < n; ++i) {
    const int d = goals_for[i] - goals_against[i];
    gd.push_back(d);
    s.goals_for += goals_for[i];
    s.goals_against += goals_against[i];
    if (d > 0) ++s.wins;
    else if (d == 0) ++s.draws;
    else ++s.losses;
  }
  s.games = static_cast<int>(n);
  s.points = 3 * s.wins + s.draws;
  s.gd = mean_ci(gd, 0.95);
  return s;
}

double elo_to_score(double elo) { return 1.0 / (1.0 + std::pow(10.0, -elo / 400.0)); }

SprtResult sprt(int wins, int draws, int losses, const SprtParams& p) {
  SprtResult r;
  r.lower = std::log(p.beta / (1 - p.alpha));
  r.upper = std::log((1 - p.beta) / p.alpha);
  const double n = wins + draws + losses;
  if (n <= 0) return r;
  const double w = wins / n, d = draws / n;
  const double s = w + d / 2;
  const double var = w + d / 4 - s * s;
  if (var <= 0) return r;  // all games alike: no information on the spread yet
  const double s0 = elo_to_score(p.elo0), s1 = elo_to_score(p.elo1);
  r.llr = n * (s1 - s0) * (2 * s - s0 - s1) / (2 * var);
  if (r.llr >= r.upper) r.decision = SprtDecision::AcceptH1;
  else if (r.llr <= r.lower) r.decision = SprtDecision::AcceptH0;
  return r;
}

const char* to_string(SprtDecision d) {
  switch (d) {
    case SprtDecision::AcceptH0: return "H0";
    case SprtDecision::AcceptH1: return "H1";
    default: return "continue";
  }
}

}  // namespace gliders::tournament
