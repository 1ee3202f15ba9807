#pragma once
// Test helpers for the skills layer: hand-built Scenes and a small noise-free simulator of the
// player and ball physics, written from the spec (sections 3-5) independently of the skills.
#include <algorithm>
#include <cmath>

#include "gliders/agent/skills.h"
#include "gliders/core/angle.h"

namespace gliders::agent::testing {

inline Scene make_scene(Vec2 self, double body, Vec2 ball, Vec2 ball_vel = {}) {
  Scene s;
  s.self.unum = 7;
  s.self.pos = self;
  s.self.body = body;
  s.self.pos_count = s.self.vel_count = s.self.body_count = 0;
  s.self.stamina = 8000.0;
  s.ball.pos = ball;
  s.ball.vel = ball_vel;
  s.ball.pos_count = s.ball.vel_count = s.ball.seen_pos_count = 0;
  s.ball.dist_from_self = ball.dist(self);
  s.mode.type = PlayModeType::PlayOn;
  s.mode.raw = "play_on";
  s.offside_line_x = 0.0;
  return s;
}

inline PlayerObject player(Team team, int unum, Vec2 pos, double body = 0.0) {
  PlayerObject p;
  p.team = team;
  p.unum = unum;
  p.pos = pos;
  p.body = body;
  p.pos_count = p.vel_count = p.body_count = 0;
  return p;
}

/// Applies one body command to self and ball and moves both one step (no noise).
inline void simulate(Scene& s, const Act& a) {
  const PlayerType& t = s.self_type;
  const ServerParams& sp = s.sp;
  Vec2 self_acc, ball_acc;
  if (a.body == BodyCommand::Kick) {
    const Vec2 rel = s.ball.pos - s.self.pos;
    if (rel.r() <= t.player_size + sp.ball_size + t.kickable_margin) {
      const double power = std::clamp(a.a1, sp.minpower, sp.maxpower);
      const double dir_diff = std::fabs(normalize_deg(rel.th() - s.self.body));
      const double dist_ball = rel.r() - t.player_size - sp.ball_size;
      const double eff = power * t.kick_power_rate * (1.0 - 0.25 * dir_diff / 180.0 - 0.25 * dist_ball / t.kickable_margin);
      ball_acc = Vec2::polar(eff, s.self.body + std::clamp(a.a2, sp.minmoment, sp.maxmoment));
    }
  } else if (a.body == BodyCommand::Dash) {
    const double power = std::clamp(a.a1, sp.min_dash_power, sp.max_dash_power);
    const double dir = std::round(std::clamp(a.a2, sp.min_dash_angle, sp.max_dash_angle));
    const double ad = std::fabs(dir);
    const double rate = ad > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (ad - 90.0) / 90.0)
                                  : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - ad / 90.0);
    const double used = std::min(power, s.self.stamina + t.extra_stamina);
    self_acc = Vec2::polar(s.self.effort * used * rate * t.dash_power_rate, s.self.body + dir);
    s.self.stamina = std::max(0.0, s.self.stamina - used);
  } else if (a.body == BodyCommand::Turn) {
    const double m = std::clamp(a.a1, sp.minmoment, sp.maxmoment);
    s.self.body = normalize_deg(s.self.body + m / (1.0 + t.inertia_moment * s.self.vel.r()));
  } else if (a.body == BodyCommand::Move) {
    s.self.pos = {a.a1, a.a2};
  }
  const auto move = [](Vec2& p, Vec2& v, Vec2 acc, double amax, double vmax, double decay) {
    if (acc.r() > 0.0) {
      if (acc.r() > amax) acc = acc.with_length(amax);
      v += acc;
      if (v.r() > vmax) v = v.with_length(vmax);
    }
    p += v;
    v *= decay;
  };
  move(s.self.pos, s.self.vel, self_acc, sp.player_accel_max, t.player_speed_max, t.player_decay);
  move(s.ball.pos, s.ball.vel, ball_acc, sp.ball_accel_max, sp.ball_speed_max, sp.ball_decay);
  s.self.stamina = std::min(sp.stamina_max, s.self.stamina + s.self.recovery * t.stamina_inc_max);
  s.ball.dist_from_self = s.ball.pos.dist(s.self.pos);
  s.ball.rpos = s.ball.pos - s.self.pos;
  ++s.cycle;
}

}  // namespace gliders::agent::testing
