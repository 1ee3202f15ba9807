// A short base-vs-base match in the simulator's in-process fast mode: every player and coach
// must connect, think every cycle and never get an (error ...) reply.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <type_traits>
#include <algorithm>

#include "gliders/agent/coach_agent.h"
#include "gliders/agent/decision.h"
#include "gliders/agent/player_agent.h"
#include "gliders/agent/teams.h"
#include "gliders/server/match.h"

using namespace gliders;
using namespace gliders::agent;

namespace {
// Keeps the agent alive after run_match() has destroyed its clients.
template <class T>
class Forward : public Client {
 public:
  explicit Forward(std::shared_ptr<T> c) : c_(std::move(c)) {}
  ServerPort port() const override { return c_->port(); }
  std::string init_message() override { return c_->init_message(); }
  void on_datagram(std::string_view t, std::vector<std::string>& out) override {
    c_->on_datagram(t, out);
    if constexpr (std::is_same_v<T, PlayerAgent>) {
      // fullstate (right team only, for measuring): compare the self estimate, mirrored into
      // the global frame, with the truth. Fullstate follows sense_body, so this is the
      // predicted position of the cycle (before its see).
      if (t.starts_with("(fullstate")) {
        auto g = parse_fullstate(t);
        if (!g) return;
        const auto& w = c_->world();
        if (!w.game_mode().is_play_on()) return;
        for (const auto& p : g->players)
          if (p.side == Side::Right && p.unum == w.self().unum)
            self_errors->push_back(p.pos.dist(w.self().pos * -1.0));
      }
    }
  }
  std::vector<double>* self_errors = nullptr;
  bool finished() const override { return c_->finished(); }

 private:
  std::shared_ptr<T> c_;
};
}  // namespace

TEST(AgentMatch, BaseVsBaseShortMatchWithoutErrors) {
  server::MatchConfig cfg = server::MatchConfig::defaults();
  cfg.sp.half_time = 15;  // 150 cycles per half, no extra time, no penalties
  cfg.sp.nr_extra_halfs = 0;
  cfg.sp.penalty_shoot_outs = false;
  cfg.write_logs = false;
  cfg.seed = 7;
  cfg.sp.fullstate_r = true;  // measuring only: the agents ignore fullstate
  std::vector<double> right_self_errors;
  std::vector<std::shared_ptr<PlayerAgent>> players;
  std::vector<std::shared_ptr<CoachAgent>> coaches;
  std::vector<std::unique_ptr<Client>> clients;
  for (int side = 0; side < 2; ++side) {
    const std::string team = side == 0 ? "base" : "base_2";
    for (int u = 1; u <= 11; ++u) {
      PlayerConfig pc;
      pc.team = team;
      pc.goalie = u == 1;
      players.push_back(std::make_shared<PlayerAgent>(pc, make_base_brain()));
      auto f = std::make_unique<Forward<PlayerAgent>>(players.back());
      f->self_errors = &right_self_errors;
      clients.push_back(std::move(f));
    }
    CoachConfig cc;
    cc.team = team;
    coaches.push_back(std::make_shared<CoachAgent>(cc));
    clients.push_back(std::make_unique<Forward<CoachAgent>>(coaches.back()));
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto r = server::run_match(cfg, std::move(clients));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(r.has_value()) << r.error().to_string();
  std::printf("match %s %d - %d %s, %d cycles, %.1f s wall\n", r->team_l.c_str(), r->score_l,
              r->score_r, r->team_r.c_str(), r->cycles, secs);
  EXPECT_EQ(r->team_l, "base");
  EXPECT_EQ(r->team_r, "base_2");
  EXPECT_EQ(r->cycles, 300);
  std::int64_t thinks = 0, ns = 0, ns_max = 0;
  for (const auto& p : players) {
    EXPECT_TRUE(p->connected());
    EXPECT_TRUE(p->synch_mode());
    EXPECT_EQ(p->stats().errors, 0) << p->world().self().unum << " "
                                    << (p->stats().first_errors.empty() ? "" : p->stats().first_errors[0]);
    EXPECT_EQ(p->stats().parse_failures, 0);
    EXPECT_GE(p->stats().thinks, 300);
    thinks += p->stats().thinks;
    ns += p->stats().think_ns_total;
    ns_max = std::max(ns_max, p->stats().think_ns_max);
  }
  // The right team plays in the mirrored team frame: its self-localisation must hold too.
  ASSERT_GT(right_self_errors.size(), 1000u);
  std::sort(right_self_errors.begin(), right_self_errors.end());
  const double med = right_self_errors[right_self_errors.size() / 2];
  const double p95 = right_self_errors[right_self_errors.size() * 95 / 100];
  std::printf("right team self position (predicted, before see): median %.3f p95 %.3f m (n=%zu)\n", med, p95,
              right_self_errors.size());
  EXPECT_LT(med, 0.5);
  EXPECT_LT(p95, 2.0);
  for (const auto& c : coaches) {
    EXPECT_EQ(c->errors(), 0) << (c->error_texts().empty() ? "" : c->error_texts()[0]);
    EXPECT_TRUE(c->types_assigned());
  }
  std::printf("think time per player-cycle: mean %.3f ms, max %.3f ms (%lld thinks)\n",
              static_cast<double>(ns) / static_cast<double>(thinks) / 1e6, static_cast<double>(ns_max) / 1e6,
              static_cast<long long>(thinks));
}

TEST(AgentMatch, RegistryHasBase) {
  server::TeamRegistry reg;
  register_teams(reg);
  const auto* e = reg.find("base");
  ASSERT_NE(e, nullptr);
  server::MemberSpec m;
  m.team_name = "abc";
  m.unum = 1;
  m.goalie = true;
  auto p = e->make_player(m);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->init_message(), "(init abc (version 19) (goalie))");
  m.unum = 0;
  auto c = e->make_coach(m);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->port(), ServerPort::OnlineCoach);
  EXPECT_EQ(c->init_message(), "(init abc (version 19))");
}
