// The done-when test: shortened matches (3000 cycles) on our simulator, all 22 players
// and both coaches, in the in-process fast mode: base vs base (seed 1), gliders vs base (2)
// and base vs gliders (3), all at once (the first seeds, not picked because they pass;
// scripts/setplay_scan plays seeds 1-12 and more). The test checks each match's outcome and
// its rcl log:
//  - no crash, every client connected to the end, no (error ...) / (warning ...) reply to any
//    player or coach command, no unparsable server message;
//  - goals are scored (in one of the three matches at least);
//  - every set play is restarted in time: no free-kick fault, no restart that ends in a drop
//    ball, none that lasts drop_ball_time cycles.
// The matches also measure the world model against the simulator's own state (through the
// fast mode's measurement hook; the agents never see it) and the think time per cycle.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "gliders/agent/coach_agent.h"
#include "gliders/agent/player_agent.h"
#include "gliders/agent/teams.h"
#include "gliders/agent/think_time.h"
#include "gliders/server/match.h"
#include "gliders/sim/world.h"
#include "match_test_support.h"

namespace gliders::agent {
namespace {

constexpr int kCycles = 3000;
constexpr std::uint64_t kBaseSeed = 1;  // gliders vs base 2, base vs gliders 3

// For exploring other seeds by hand (GLIDERS_E2E_SEED=5); the test's seed otherwise.
std::uint64_t match_seed(std::uint64_t fallback) {
  const char* s = std::getenv("GLIDERS_E2E_SEED");
  return s ? std::strtoull(s, nullptr, 10) : fallback;
}

using testing::ModeChange;

struct Quantiles {
  std::vector<double> v;
  double q(double p) const {
    if (v.empty()) return -1.0;
    auto c = v;
    std::sort(c.begin(), c.end());
    return c[std::min(c.size() - 1, static_cast<std::size_t>(p * static_cast<double>(c.size())))];
  }
};

/// World-model errors against the simulator's state, measured while play is on.
struct WorldModelErrors {
  Quantiles self_pos, ball_pos, ball_vel, ball_vel_seen, mates, opps;
  int players_near = 0, players_tracked = 0;
};

void measure_world_models(const sim::World& w, std::span<const std::unique_ptr<Client>> clients, WorldModelErrors& e) {
  if (w.mode != sim::PlayMode::PlayOn) return;
  for (const auto& c : clients) {
    const auto* agent = dynamic_cast<const PlayerAgent*>(c.get());
    if (!agent || !agent->connected()) continue;
    const WorldModel& wm = agent->world();
    if (!wm.game_mode().is_play_on() || wm.cycle() != w.time) continue;
    const sim::Side side = wm.our_side() == Side::Left ? sim::kLeft : sim::kRight;
    const double to_global = side == sim::kLeft ? 1.0 : -1.0;  // team frame -> field frame
    const sim::Player& me = w.player(sim::player_index(side, wm.self().unum));
    e.self_pos.v.push_back((wm.self().pos * to_global).dist(me.pos));
    if (wm.ball().pos_count < 10) e.ball_pos.v.push_back((wm.ball().pos * to_global).dist(w.ball.pos));
    if (wm.ball().vel_count < 10) e.ball_vel.v.push_back((wm.ball().vel * to_global).dist(w.ball.vel));
    if (wm.ball().vel_count == 0) e.ball_vel_seen.v.push_back((wm.ball().vel * to_global).dist(w.ball.vel));
    for (int i = 0; i < sim::kNumPlayers; ++i) {
      const sim::Player& p = w.player(i);
      if (!p.connected || &p == &me || p.pos.dist(me.pos) > 20.0) continue;
      ++e.players_near;
      const bool mate = p.side == side;
      const PlayerObject* o = mate ? wm.teammate(p.unum) : wm.opponent(p.unum);
      if (!o || o->pos_count >= 10) continue;
      ++e.players_tracked;
      (mate ? e.mates : e.opps).v.push_back((o->pos * to_global).dist(p.pos));
    }
  }
}

struct MatchOutcome {
  std::optional<server::MatchResult> result;
  std::string error;
  double seconds = 0.0;
  std::uint64_t seed = 0;
  std::vector<ModeChange> modes;
  std::vector<TeamAgentStats> teams;
  int connected_at_end = 0;
  WorldModelErrors wm;
  // opponent types as the coaches estimated them, against the simulator's
  int types_right = 0, types_wrong = 0, types_unknown = 0;
  int players_told_types = 0;  ///< players whose world model holds a coach estimate
};

void check_type_estimates(const sim::World& w, std::span<const std::unique_ptr<Client>> clients, MatchOutcome& o) {
  for (const auto& c : clients) {
    if (const auto* coach = dynamic_cast<const CoachAgent*>(c.get())) {
      const sim::Side theirs = coach->side() == Side::Left ? sim::kRight : sim::kLeft;
      const auto est = coach->opponent_types();
      for (int u = 1; u <= 11; ++u) {
        const int truth = w.player(sim::player_index(theirs, u)).type;
        const int e = est[static_cast<std::size_t>(u)];
        (e < 0 ? o.types_unknown : e == truth ? o.types_right : o.types_wrong)++;
        if (e != truth)
          std::printf("  type of %s %d: truth %d (decay %.4f) estimate %d, %d samples, median decay %.4f\n",
                      coach->side() == Side::Left ? "right" : "left", u, truth,
                      w.types[static_cast<std::size_t>(truth)].player_decay, e,
                      coach->opponent_estimator().samples(u), coach->opponent_estimator().median_decay(u));
      }
    } else if (const auto* p = dynamic_cast<const PlayerAgent*>(c.get())) {
      const auto& t = p->world().opponent_types();
      if (std::any_of(t.begin() + 1, t.end(), [](int x) { return x >= 0; })) ++o.players_told_types;
    }
  }
}

MatchOutcome play(const std::string& left, const std::string& right, std::uint64_t seed) {
  MatchOutcome o;
  o.seed = seed;
  const std::string dir = testing::match_log_dir("full-match-" + left + "-" + right + "-" + std::to_string(seed));
  server::MatchConfig cfg = testing::short_match_config(kCycles, dir, seed);
  cfg.observe = [&o](const sim::World& w, std::span<const std::unique_ptr<Client>> clients, bool finished) {
    measure_world_models(w, clients, o.wm);
    if (!finished) {
      if (w.mode == sim::PlayMode::TimeOver) return;  // the players say bye now
      o.connected_at_end = 0;
      for (const auto& p : w.players) o.connected_at_end += p.connected ? 1 : 0;
      return;
    }
    o.teams = team_agent_stats(clients);
    check_type_estimates(w, clients, o);
  };
  server::TeamRegistry reg;
  register_teams(reg);
  const auto t0 = std::chrono::steady_clock::now();
  auto r = server::run_team_match(cfg, reg, left, right);
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!r) {
    o.error = r.error().to_string();
    return o;
  }
  o.result = *r;
  o.modes = testing::referee_modes(testing::read_maybe_gz(r->logs.rcl));
  std::filesystem::remove_all(dir);

  std::printf("seed %llu: %s %d - %d %s, %d cycles in %.1f s wall\n", static_cast<unsigned long long>(seed),
              r->team_l.c_str(), r->score_l, r->score_r, r->team_r.c_str(), r->cycles, o.seconds);
  for (const auto& t : o.teams)
    std::printf("  %s: think time per cycle median %.3f p99 %.3f max %.3f ms wall, %.3f / %.3f / %.3f ms CPU (%lld thinks); "
                "%lld errors %lld warnings\n",
                t.team.c_str(), t.think_ns.quantile_ns(0.5) / 1e6, t.think_ns.quantile_ns(0.99) / 1e6,
                t.think_ns.max_ns() / 1e6, t.think_cpu_ns.quantile_ns(0.5) / 1e6, t.think_cpu_ns.quantile_ns(0.99) / 1e6,
                t.think_cpu_ns.max_ns() / 1e6, static_cast<long long>(t.think_ns.count()),
                static_cast<long long>(t.errors), static_cast<long long>(t.warnings));
  const auto& e = o.wm;
  std::printf("  opponent types estimated by the coaches: %d right, %d wrong, %d unknown; %d players told\n",
              o.types_right, o.types_wrong, o.types_unknown, o.players_told_types);
  std::printf("  world model vs simulator (play_on; median / p95):\n");
  std::printf("    self pos  %.3f / %.3f m (n=%zu)\n", e.self_pos.q(0.5), e.self_pos.q(0.95), e.self_pos.v.size());
  std::printf("    ball pos  %.3f / %.3f m (n=%zu)\n", e.ball_pos.q(0.5), e.ball_pos.q(0.95), e.ball_pos.v.size());
  std::printf("    ball vel  %.3f / %.3f m/cycle (n=%zu)\n", e.ball_vel.q(0.5), e.ball_vel.q(0.95), e.ball_vel.v.size());
  std::printf("    ball vel, seen this cycle %.3f / %.3f m/cycle (n=%zu)\n", e.ball_vel_seen.q(0.5), e.ball_vel_seen.q(0.95),
              e.ball_vel_seen.v.size());
  std::printf("    teammates within 20 m %.3f / %.3f m (n=%zu)\n", e.mates.q(0.5), e.mates.q(0.95), e.mates.v.size());
  std::printf("    opponents within 20 m %.3f / %.3f m (n=%zu)\n", e.opps.q(0.5), e.opps.q(0.95), e.opps.v.size());
  std::printf("    players within 20 m tracked: %d of %d\n", e.players_tracked, e.players_near);
  return o;
}

void expect_complete_and_legal(const MatchOutcome& o) {
  ASSERT_TRUE(o.result.has_value()) << o.error;
  EXPECT_EQ(o.result->cycles, kCycles);
  EXPECT_EQ(o.connected_at_end, 22);
  ASSERT_EQ(o.teams.size(), 2u);
  for (const auto& t : o.teams) {
    EXPECT_EQ(t.players, 11) << t.team;
    EXPECT_EQ(t.coaches, 1) << t.team;
    EXPECT_EQ(t.errors, 0) << t.team << " " << (t.first_errors.empty() ? "" : t.first_errors[0]);
    EXPECT_EQ(t.warnings, 0) << t.team << " " << (t.first_errors.empty() ? "" : t.first_errors[0]);
    EXPECT_EQ(t.coach_errors, 0) << t.team;
    EXPECT_TRUE(t.first_errors.empty()) << t.team << " " << (t.first_errors.empty() ? "" : t.first_errors[0]);
    EXPECT_EQ(t.parse_failures, 0) << t.team;
    EXPECT_GE(t.think_ns.count(), 11 * kCycles) << t.team;  // every player thought every cycle
  }
}

void expect_restarts_in_time(const MatchOutcome& o) {
  ASSERT_TRUE(o.result.has_value()) << o.error;
  ASSERT_FALSE(o.modes.empty());
  const testing::RestartSummary r = testing::summarise_restarts(o.modes);
  EXPECT_GT(r.restarts, 2);
  testing::expect_restarts_in_time(r, server::MatchConfig::defaults().sp.drop_ball_time);
}

int goals_in_log(const MatchOutcome& o) {
  int n = 0;
  for (const auto& m : o.modes) n += m.mode.rfind("goal_l", 0) == 0 || m.mode.rfind("goal_r", 0) == 0 ? 1 : 0;
  return n;
}

/// The checks every match passes: complete, legal, restarted in time, goals as in the log.
void expect_sound_match(const MatchOutcome& o) {
  ASSERT_TRUE(o.result.has_value()) << o.error;
  {
    SCOPED_TRACE("complete, no rejected commands");
    expect_complete_and_legal(o);
  }
  {
    SCOPED_TRACE("set plays restarted in time");
    std::printf("seed %llu, %s vs %s:\n", static_cast<unsigned long long>(o.seed), o.result->team_l.c_str(),
                o.result->team_r.c_str());
    expect_restarts_in_time(o);
  }
  EXPECT_EQ(goals_in_log(o), o.result->score_l + o.result->score_r);
}

struct Pairing {
  std::string left, right;
  std::uint64_t seed;
};

/// The matches at once, each on its own thread (a match's clients think on its thread).
std::vector<MatchOutcome> play_all(const std::vector<Pairing>& games) {
  std::vector<MatchOutcome> out(games.size());
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < games.size(); ++i)
    threads.emplace_back([&, i] { out[i] = play(games[i].left, games[i].right, games[i].seed); });
  for (auto& t : threads) t.join();
  return out;
}

// One test for the three matches: whether a 3000-cycle match has a goal depends on the seed
// (about a third of the base vs base games end 0-0), so goals are asked of the three together.
TEST(FullMatch, BaseVsBaseAndGlidersOnEitherSide) {
  server::TeamRegistry reg;
  register_teams(reg);
  std::vector<Pairing> games = {{"base", "base", match_seed(kBaseSeed)}};
  if (reg.find("gliders")) {
    games.push_back({"gliders", "base", match_seed(kBaseSeed) + 1});
    games.push_back({"base", "gliders", match_seed(kBaseSeed) + 2});  // the right team's frame is turned round
  }
  const std::vector<MatchOutcome> all = play_all(games);
  int goals = 0;
  for (const MatchOutcome& o : all) {
    SCOPED_TRACE("seed " + std::to_string(o.seed));
    expect_sound_match(o);
    if (o.result) goals += o.result->score_l + o.result->score_r;
  }
  {
    SCOPED_TRACE("goals are scored");
    EXPECT_GE(goals, 1);
  }
  {
    const MatchOutcome& o = all.front();
    ASSERT_TRUE(o.result.has_value()) << o.error;
    // Generous bounds: a regression guard; the figures go to docs/benchmarks.md.
    SCOPED_TRACE("world model against the simulator, base vs base, seed " + std::to_string(o.seed));
    const auto& e = o.wm;
    ASSERT_GT(e.self_pos.v.size(), 10000u);
    EXPECT_LT(e.self_pos.q(0.5), 0.5);
    EXPECT_LT(e.self_pos.q(0.95), 2.0);
    EXPECT_LT(e.ball_pos.q(0.5), 1.0);
    EXPECT_LT(e.ball_pos.q(0.95), 4.0);
    EXPECT_LT(e.ball_vel.q(0.5), 0.3);
    EXPECT_LT(e.ball_vel.q(0.95), 3.0);
    EXPECT_LT(e.ball_vel_seen.q(0.5), 0.15);
    EXPECT_LT(e.ball_vel_seen.q(0.95), 0.5);
    EXPECT_LT(e.mates.q(0.5), 1.5);
    EXPECT_LT(e.opps.q(0.5), 1.5);
    EXPECT_LT(e.mates.q(0.95), 5.0);
    EXPECT_LT(e.opps.q(0.95), 5.0);
    EXPECT_GT(e.players_tracked, e.players_near / 2);
  }
  for (const MatchOutcome& o : all) {
    // The coaches estimate the opponents' types from see_global and tell their players.
    SCOPED_TRACE("opponent types estimated, seed " + std::to_string(o.seed));
    EXPECT_EQ(o.types_wrong, 0);
    EXPECT_GE(o.types_right, 16);  // of 22 (a goalie may hardly move)
    EXPECT_GE(o.players_told_types, 20);
  }
}

}  // namespace
}  // namespace gliders::agent
