#include "gliders/log/game_figures.h"

#include <cmath>
#include <limits>
#include <string_view>

namespace gliders::log {

double GameFigures::get(const std::string& name) const {
  for (const auto& [n, v] : values)
    if (n == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

namespace {

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

// The restart a play-mode name calls, "" for the others (play_on, kick_off, goal, time_over...).
std::string_view restart_of(std::string_view mode) {
  // Longer prefixes first: "free_kick_fault_l" is a fault, not a free kick.
  static constexpr std::pair<std::string_view, std::string_view> kinds[] = {
      {"kick_in_", "kick_in"},
      {"corner_kick_", "corner_kick"},
      {"goal_kick_", "goal_kick"},
      {"free_kick_fault_", "free_kick_fault"},
      {"free_kick_", "free_kick"},
      {"indirect_free_kick_", "indirect_free_kick"},
      {"foul_charge_", "foul"},
      {"foul_push_", "foul"},
      {"offside_", "offside"},
      {"back_pass_", "back_pass"},
      {"catch_fault_", "catch_fault"},
      {"drop_ball", "drop_ball"},
  };
  for (const auto& [prefix, kind] : kinds)
    if (starts_with(mode, prefix)) return kind;
  return {};
}

}  // namespace

GameFigures game_figures(const Game& g) {
  GameFigures f;
  const auto [score_l, score_r] = g.final_score();
  f.values.emplace_back("goals", score_l + score_r);

  static constexpr std::string_view restarts[] = {"kick_in",   "corner_kick", "goal_kick",       "free_kick",
                                                  "indirect_free_kick", "foul", "offside", "back_pass",
                                                  "free_kick_fault", "catch_fault", "drop_ball"};
  for (std::string_view kind : restarts) {
    int n = 0;
    for (const auto& pm : g.playmodes) {
      const std::string_view name = pm.name.empty() ? playmode_name(pm.mode) : std::string_view(pm.name);
      if (restart_of(name) == kind) ++n;
    }
    f.values.emplace_back(std::string(kind), n);
  }

  double kicks = 0, tackles = 0;
  if (!g.frames.empty())
    for (const auto& p : g.frames.back().players) {
      kicks += p.counters.kick;
      tackles += p.counters.tackle;
    }
  f.values.emplace_back("kicks", kicks);
  f.values.emplace_back("tackles", tackles);

  // One show per cycle: the repeated shows of a stoppage (same cycle) are not time in play.
  const int play_on = playmode_id("play_on");
  constexpr double kThird = 52.5 / 3.0;
  double speed = 0, left = 0, middle = 0, right = 0, shows = 0, play_on_shows = 0;
  double stamina_sum = 0, stamina_n = 0;
  int last_cycle = -1;
  for (const auto& fr : g.frames) {
    for (const auto& p : fr.players)
      if (p.connected()) {
        stamina_sum += p.stamina;
        ++stamina_n;
      }
    if (fr.cycle == last_cycle) continue;
    last_cycle = fr.cycle;
    ++shows;
    if (fr.playmode != play_on) continue;
    ++play_on_shows;
    speed += std::hypot(fr.ball.vx, fr.ball.vy);
    if (fr.ball.x < -kThird) ++left;
    else if (fr.ball.x > kThird) ++right;
    else ++middle;
  }
  const double n = play_on_shows > 0 ? play_on_shows : 1;
  f.values.emplace_back("ball_speed", speed / n);
  f.values.emplace_back("ball_left_third", left / n);
  f.values.emplace_back("ball_middle_third", middle / n);
  f.values.emplace_back("ball_right_third", right / n);
  f.values.emplace_back("play_on_share", shows > 0 ? play_on_shows / shows : 0.0);

  double end_sum = 0, end_n = 0;
  if (!g.frames.empty())
    for (const auto& p : g.frames.back().players)
      if (p.connected()) {
        end_sum += p.stamina;
        ++end_n;
      }
  f.values.emplace_back("stamina_end", end_n > 0 ? end_sum / end_n : 0.0);
  f.values.emplace_back("stamina_mean", stamina_n > 0 ? stamina_sum / stamina_n : 0.0);
  return f;
}

}  // namespace gliders::log
