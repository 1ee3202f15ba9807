// World-model accuracy on the recorded game: each HELIOS_A player's own sensor messages are
// replayed into a WorldModel and compared with the game log at the same cycle (play_on only).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <vector>

#include "gliders/core/angle.h"
#include "gliders/log/rcg.h"
#include "replay_feed.h"

using namespace gliders;
using namespace gliders::agent;
using namespace gliders::agent::fixtures;

namespace {

struct Stats {
  std::vector<double> v;
  double q(double p) const {
    if (v.empty()) return -1;
    auto c = v;
    std::sort(c.begin(), c.end());
    return c[std::min(c.size() - 1, static_cast<std::size_t>(p * static_cast<double>(c.size())))];
  }
};

struct Errors {
  Stats self_pos, self_body, ball_pos, ball_vel, ball_vel_seen, mates, opps, ball_seen, ball_near;
  int players_near = 0, players_tracked = 0;
};

const log::Game& game() {
  static const log::Game g = [] {
    auto r = log::read_rcg(fixture("transcripts/20261214033839-HELIOS_A_0-vs-HELIOS_B_0.rcg.gz"));
    return r ? *r : log::Game{};
  }();
  return g;
}

Errors measure() {
  Errors e;
  std::map<int, const log::Frame*> frames;
  for (const auto& f : game().frames)
    if (f.stoppage == 0) frames[f.cycle] = &f;
  for (int unum = 1; unum <= 11; ++unum) {
    const std::string file = unum == 1 ? "player01-goalie.txt.gz"
                                       : (unum < 10 ? "player0" : "player") + std::to_string(unum) + ".txt.gz";
    WorldModel wm;
    replay_player(file, wm, [&](const WorldModel& w) {
      if (!w.game_mode().is_play_on()) return;
      auto it = frames.find(w.cycle());
      if (it == frames.end()) return;
      const log::Frame& f = *it->second;
      const auto& me = f.player('l', w.self().unum);
      const Vec2 true_pos{me.x, me.y};
      e.self_pos.v.push_back(w.self().pos.dist(true_pos));
      e.self_body.v.push_back(std::fabs(normalize_deg(w.self().body - me.body)));
      const Vec2 bp{f.ball.x, f.ball.y}, bv{f.ball.vx, f.ball.vy};
      if (w.ball().pos_count < 10) {
        e.ball_pos.v.push_back(w.ball().pos.dist(bp));
        if (w.ball().pos_count == 0) e.ball_seen.v.push_back(w.ball().pos.dist(bp));
        if (bp.dist(true_pos) < 20.0) e.ball_near.v.push_back(w.ball().pos.dist(bp));
        if (w.ball().vel_count < 10) e.ball_vel.v.push_back(w.ball().vel.dist(bv));
        if (w.ball().vel_count == 0) e.ball_vel_seen.v.push_back(w.ball().vel.dist(bv));
      }
      for (int s = 0; s < 2; ++s)
        for (int u = 1; u <= 11; ++u) {
          const char side = s == 0 ? 'l' : 'r';
          if (side == 'l' && u == w.self().unum) continue;
          const auto& p = f.player(side, u);
          if (!p.connected()) continue;
          const Vec2 tp{p.x, p.y};
          if (tp.dist(true_pos) > 20.0) continue;
          ++e.players_near;
          const PlayerObject* o = side == 'l' ? w.teammate(u) : w.opponent(u);
          if (!o || o->pos_count >= 10) continue;
          ++e.players_tracked;
          (side == 'l' ? e.mates : e.opps).v.push_back(o->pos.dist(tp));
        }
    });
  }
  return e;
}

}  // namespace

TEST(WorldModelAccuracy, AgainstTheGameLog) {
  ASSERT_FALSE(game().frames.empty());
  const Errors e = measure();
  ASSERT_GT(e.self_pos.v.size(), 2000u);
  std::printf("self pos   median %.3f p95 %.3f m (n=%zu)\n", e.self_pos.q(0.5), e.self_pos.q(0.95), e.self_pos.v.size());
  std::printf("self body  median %.3f p95 %.3f deg\n", e.self_body.q(0.5), e.self_body.q(0.95));
  std::printf("ball pos   median %.3f p95 %.3f m (n=%zu)\n", e.ball_pos.q(0.5), e.ball_pos.q(0.95), e.ball_pos.v.size());
  std::printf("ball pos, seen this cycle: median %.3f p95 %.3f m (n=%zu)\n", e.ball_seen.q(0.5), e.ball_seen.q(0.95), e.ball_seen.v.size());
  std::printf("ball pos, ball within 20 m: median %.3f p95 %.3f m (n=%zu)\n", e.ball_near.q(0.5), e.ball_near.q(0.95), e.ball_near.v.size());
  std::printf("ball vel   median %.3f p95 %.3f m/cycle (n=%zu)\n", e.ball_vel.q(0.5), e.ball_vel.q(0.95), e.ball_vel.v.size());
  std::printf("ball vel, seen this cycle: median %.3f p95 %.3f m/cycle (n=%zu)\n", e.ball_vel_seen.q(0.5),
              e.ball_vel_seen.q(0.95), e.ball_vel_seen.v.size());
  std::printf("teammates  median %.3f p95 %.3f m (n=%zu, within 20 m)\n", e.mates.q(0.5), e.mates.q(0.95), e.mates.v.size());
  std::printf("opponents  median %.3f p95 %.3f m (n=%zu, within 20 m)\n", e.opps.q(0.5), e.opps.q(0.95), e.opps.v.size());
  std::printf("players within 20 m tracked (count < 10): %d of %d\n", e.players_tracked, e.players_near);
  // Generous bounds: a regression guard, not the figures themselves.
  EXPECT_LT(e.self_pos.q(0.5), 0.5);
  EXPECT_LT(e.self_pos.q(0.95), 2.0);
  EXPECT_LT(e.self_body.q(0.95), 5.0);
  EXPECT_LT(e.ball_pos.q(0.5), 1.0);
  EXPECT_LT(e.ball_pos.q(0.95), 4.0);
  EXPECT_LT(e.ball_vel.q(0.5), 0.3);
  EXPECT_LT(e.ball_vel.q(0.95), 2.5);
  EXPECT_LT(e.ball_vel_seen.q(0.5), 0.15);
  EXPECT_LT(e.ball_vel_seen.q(0.95), 0.5);
  EXPECT_LT(e.mates.q(0.95), 5.0);
  EXPECT_LT(e.opps.q(0.95), 5.0);
  EXPECT_LT(e.mates.q(0.5), 1.5);
  EXPECT_LT(e.opps.q(0.5), 1.5);
  EXPECT_GT(e.players_tracked, e.players_near / 2);
}
