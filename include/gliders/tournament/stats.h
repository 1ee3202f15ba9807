#pragma once
// Tournament statistics: goal-difference mean with a Student-t confidence interval, W/D/L and
// points, and a sequential probability ratio test (SPRT) on W/D/L as chess-engine testing uses it
// (the trinomial "GSPRT" normal approximation of the log-likelihood ratio).
#include <vector>

namespace gliders::tournament {

/// Two-sided Student-t quantile: the t with P(T <= t) = p for `df` degrees of freedom (df >= 1).
double student_t_quantile(double p, double df);

struct MeanCi {
  int n = 0;
  double mean = 0, stddev = 0;  ///< sample standard deviation (n-1)
  double low = 0, high = 0;     ///< confidence interval; equal to mean when n < 2
};
/// Mean of `xs` with its two-sided `level` (e.g. 0.95) Student-t confidence interval.
MeanCi mean_ci(const std::vector<double>& xs, double level = 0.95);

struct Summary {
  int games = 0, failed = 0;
  int wins = 0, draws = 0, losses = 0;
  int points = 0;  ///< 3 per win, 1 per draw
  int goals_for = 0, goals_against = 0;
  MeanCi gd;  ///< goal difference of team A (95%)
};
/// Goal differences of the finished (ok) games, from team A's view, plus the count of failed ones.
Summary summarize(const std::vector<int>& goals_for, const std::vector<int>& goals_against, int failed);

enum class SprtDecision { Continue, AcceptH0, AcceptH1 };
struct SprtParams {
  double elo0 = 0, elo1 = 5, alpha = 0.05, beta = 0.05;
};
struct SprtResult {
  double llr = 0, lower = 0, upper = 0;
  SprtDecision decision = SprtDecision::Continue;
};
/// Expected score of an Elo difference: 1 / (1 + 10^(-elo/400)).
double elo_to_score(double elo);
/// GSPRT on W/D/L: LLR ~= N (s1 - s0)(2 s - s0 - s1) / (2 var) with s the mean score and var its
/// per-game variance; H0 accepted at LLR <= ln(beta/(1-alpha)), H1 at LLR >= ln((1-beta)/alpha).
SprtResult sprt(int wins, int draws, int losses, const SprtParams& p);
const char* to_string(SprtDecision d);

}  // namespace gliders::tournament
