// Object physics and player commands of rcssserver 19 (spec §3, §4, §5). Written from the
// spec's description; angles are kept in degrees, converted where the server works in radians.
#include "gliders/sim/physics.h"

#include <algorithm>
#include <cmath>

#include "gliders/sim/referee.h"

namespace gliders::sim {

namespace {

constexpr double kGoalPostRadius = 0.06;
constexpr double kPitchHalfLength = 52.5;
constexpr double kWindWeight = 10000.0;

/// The server's normalize_angle in degrees: keeps ±180.
double norm_deg(double a) {
  if (std::fabs(a) > 360.0) a = std::fmod(a, 360.0);
  if (a < -180.0) a += 360.0;
  if (a > 180.0) a -= 360.0;
  return a;
}

double slowness(const World& w, Side side) {
  return side == kLeft ? w.sp.slowness_on_top_for_left_team : w.sp.slowness_on_top_for_right_team;
}

// Noise vector of §3.2.3; the angle is drawn first (GCC evaluates polar(drand, drand)'s
// arguments right to left).
Vec2 movement_noise(Rng& rng, double randp, Vec2 vel) {
  const double dir = rng.drand(-kPi, kPi);
  const double r = rng.drand(0.0, randp * vel.r());
  return {r * std::cos(dir), r * std::sin(dir)};
}

struct Post {
  Vec2 center;
  double radius;
};

Post nearest_post(const World& w, Vec2 p, double size) {
  const double x = kPitchHalfLength - kGoalPostRadius;
  const double y = w.sp.goal_width * 0.5 + kGoalPostRadius;
  return {{p.x > 0 ? x : -x, p.y > 0 ? y : -y}, kGoalPostRadius + size};
}

// First point where the segment a→b enters the circle (a outside); false if none.
bool segment_enters(Vec2 a, Vec2 b, const Post& c, Vec2& hit) {
  const Vec2 d = b - a;
  const Vec2 f = a - c.center;
  const double A = d.r2();
  if (A <= 0.0) return false;
  const double C = f.r2() - c.radius * c.radius;
  if (C < 0.0) return false;  // starts inside: handled by the overlap repair
  const double B = 2.0 * f.dot(d);
  const double disc = B * B - 4.0 * A * C;
  if (disc <= 0.0) return false;  // miss or tangent
  const double t = (-B - std::sqrt(disc)) / (2.0 * A);
  if (t < 0.0 || t > 1.0) return false;
  if (t == 0.0 && B >= 0.0) return false;  // touching and moving away
  hit = a + d * t;
  return true;
}

// Mirror `v` about the tangent of a circle at a point whose outward normal is `n` (unit).
Vec2 reflect(Vec2 v, Vec2 n) { return v - n * (2.0 * v.dot(n)); }

struct MoveParams {
  double size, decay, randp, weight, max_speed, max_accel;
};

/// `_inc` for one object; returns true if it touched a goal post.
bool inc_object(World& w, Vec2& pos, Vec2& vel, Vec2& acc, const MoveParams& mp) {
  if (acc.x != 0.0 || acc.y != 0.0) {
    const double a = acc.r();
    if (a > mp.max_accel) acc *= mp.max_accel / a;
    vel += acc;
    const double s = vel.r();
    if (s > mp.max_speed) vel *= mp.max_speed / s;
  }
  vel += movement_noise(w.rng_physics, mp.randp, vel);
  if (w.wind_rand >= kEps) {
    const double speed = vel.r();
    const double wx = speed * (w.wind.x + w.rng_physics.drand(-w.wind_rand, w.wind_rand)) / (mp.weight * kWindWeight);
    const double wy = speed * (w.wind.y + w.rng_physics.drand(-w.wind_rand, w.wind_rand)) / (mp.weight * kWindWeight);
    vel += Vec2{wx, wy};
  }

  bool post_hit = false;
  // Overlap repair (§3.2.5).
  Post post = nearest_post(w, pos, mp.size);
  for (int guard = 0; guard < 8 && (pos - post.center).r() < post.radius; ++guard) {
    Vec2 diff = pos - post.center;
    if (diff.x == 0.0 && diff.y == 0.0) {
      const double dir = w.rng_physics.drand(-kPi, kPi);
      diff = {post.radius * std::cos(dir), post.radius * std::sin(dir)};
    } else {
      diff = diff.with_length(post.radius);
    }
    pos = post.center + diff;
    for (int k = 0; k < 100 && (pos - post.center).r() < post.radius; ++k) {
      diff = diff.with_length(diff.r() * 1.01);
      pos = post.center + diff;
    }
    if (vel.x != 0.0 || vel.y != 0.0) vel = reflect(vel, (pos - post.center).with_length(1.0));
    post = nearest_post(w, pos, mp.size);
    post_hit = true;
  }
  // Bounces while moving (§3.2.6).
  Vec2 target = pos + vel;
  for (int guard = 0; guard < 8 && !(pos == target); ++guard) {
    const Post p1 = nearest_post(w, pos, mp.size);
    const Post p2 = nearest_post(w, target, mp.size);
    Vec2 hit;
    const Post* used = nullptr;
    if (segment_enters(pos, target, p1, hit)) used = &p1;
    else if (!(p2.center == p1.center) && segment_enters(pos, target, p2, hit)) used = &p2;
    if (!used) break;
    pos = hit;
    const Vec2 n = (pos - used->center).with_length(1.0);
    const Vec2 rem = reflect(target - pos, n);
    target = pos + rem;
    vel = rem.with_length(vel.r());
    post_hit = true;
  }
  pos = target;
  vel *= mp.decay;
  acc = {};
  return post_hit;
}

void add_ball_proposal(std::array<Vec2, kNumPlayers + 1>& sum, std::array<int, kNumPlayers + 1>& n,
                       int slot, Vec2 p) {
  sum[static_cast<std::size_t>(slot)] += p;
  ++n[static_cast<std::size_t>(slot)];
}

}  // namespace

// ---------------------------------------------------------------------------------------------
double player_rand(const World& w, int index) {
  double r = w.sp.player_rand;
  if (w.sp.team_actuator_noise) r *= w.player(index).side == kLeft ? w.sp.prand_factor_l : w.sp.prand_factor_r;
  return r;
}

double kick_rand(const World& w, int index) {
  double r = w.ptype(index).kick_rand;
  if (w.sp.team_actuator_noise) r *= w.player(index).side == kLeft ? w.sp.kick_rand_factor_l : w.sp.kick_rand_factor_r;
  return r;
}

double player_max_accel(const World& w, int index) {
  const Player& p = w.player(index);
  return p.pos.y < 0.0 ? w.sp.player_accel_max * slowness(w, p.side) : w.sp.player_accel_max;
}

double player_max_speed(const World& w, int index) {
  const Player& p = w.player(index);
  const double m = w.ptype(index).player_speed_max;
  return p.pos.y < 0.0 ? m * slowness(w, p.side) : m;
}

bool ball_kickable(const World& w, int index) {
  const Player& p = w.player(index);
  const PlayerType& t = w.ptype(index);
  const double area = t.player_size + w.sp.ball_size + t.kickable_margin;
  return p.pos.dist2(w.ball.pos) <= area * area;
}

double dash_dir_rate(const ServerParams& sp, double dir) {
  const double a = std::fabs(dir);
  const double r = a > 90.0
                       ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
                       : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
  return std::clamp(r, 0.0, 1.0);
}

double kick_power_factor(const PlayerType& t, double dir_diff_deg, double dist_ball) {
  return t.kick_power_rate * (1.0 - 0.25 * (dir_diff_deg * kDeg2Rad) / kPi - 0.25 * dist_ball / t.kickable_margin);
}

// ---------------------------------------------------------------------------------------------
void inc_ball(World& w) {
  const MoveParams mp{w.sp.ball_size, w.sp.ball_decay, w.sp.ball_rand, w.sp.ball_weight,
                      w.sp.ball_speed_max, w.sp.ball_accel_max};
  inc_object(w, w.ball.pos, w.ball.vel, w.ball.acc, mp);
}

void inc_player(World& w, int index) {
  Player& p = w.player(index);
  const PlayerType& t = w.ptype(index);
  const MoveParams mp{t.player_size, t.player_decay, player_rand(w, index), w.sp.player_weight,
                      player_max_speed(w, index), player_max_accel(w, index)};
  // The speed limits use the position before the move (maxAccel/maxSpeed read pos()).
  p.body = p.pending_body;
  p.neck = p.pending_neck;
  if (inc_object(w, p.pos, p.vel, p.acc, mp)) {
    p.state |= state::kPostCollide;
    p.collided_post = true;
  }
}

void turn_player_in_place(World& w, int index) {
  Player& p = w.player(index);
  p.body = p.pending_body;
  p.neck = p.pending_neck;
  p.vel = p.acc = {};
}

void place_held_ball(World& w) {
  if (w.ball_catcher < 0) return;
  const Player& g = w.player(w.ball_catcher);
  w.ball.pos = g.pos + Vec2::polar(w.ptype(w.ball_catcher).player_size + w.sp.ball_size, g.body);
}

void move_objects(World& w, Outbox& out) {
  // The movable list: the ball (slot kNumPlayers) and every enabled player, shuffled.
  std::array<int, kNumPlayers + 1> order{};
  int n = 0;
  order[static_cast<std::size_t>(n++)] = kNumPlayers;
  for (int i = 0; i < kNumPlayers; ++i)
    if (w.player(i).enabled) order[static_cast<std::size_t>(n++)] = i;
  std::shuffle(order.begin(), order.begin() + n, w.rng_shuffle.engine());
  for (int k = 0; k < n; ++k) {
    const int i = order[static_cast<std::size_t>(k)];
    if (i == kNumPlayers) inc_ball(w);
    else inc_player(w, i);
  }
  resolve_collisions(w, out);
  place_held_ball(w);
}

void resolve_collisions(World& w, Outbox& out) {
  // Slot kNumPlayers is the ball.
  constexpr int kBall = kNumPlayers;
  std::array<bool, kNumPlayers + 1> collided{};
  const double bs = w.sp.ball_size;
  for (int round = 0; round < 10; ++round) {
    std::array<Vec2, kNumPlayers + 1> sum{};
    std::array<int, kNumPlayers + 1> cnt{};
    bool found = false;
    auto pos_of = [&](int s) -> Vec2& { return s == kBall ? w.ball.pos : w.player(s).pos; };
    auto separate = [&](int a, int b, double sa, double sb) {
      const Vec2 pa = pos_of(a), pb = pos_of(b);
      const Vec2 mid = (pa + pb) / 2.0;
      Vec2 ma = pa - mid, mb = pb - mid;
      const double half = (sa + sb) / 2.0 + kEps;
      if (pa == pb || (ma.r() < kEps && mb.r() < kEps)) {
        const double ang = w.rng_physics.drand(-kPi, kPi);
        ma = {half * std::cos(ang), half * std::sin(ang)};
        mb = -ma;
      } else {
        ma = ma.with_length(half);
        mb = mb.with_length(half);
      }
      Vec2 qa = mid + ma, qb = mid + mb;
      const double d2 = (sa + sb) * (sa + sb);
      for (int k = 0; k < 10 && qa.dist2(qb) < d2; ++k) {
        ma = ma.with_length(ma.r() * 1.0001);
        mb = mb.with_length(mb.r() * 1.0001);
        qa = mid + ma;
        qb = mid + mb;
      }
      add_ball_proposal(sum, cnt, a, qa);
      add_ball_proposal(sum, cnt, b, qb);
      collided[static_cast<std::size_t>(a)] = collided[static_cast<std::size_t>(b)] = true;
    };
    for (int i = 0; i < kNumPlayers; ++i) {
      Player& p = w.player(i);
      if (!p.enabled || i == w.ball_catcher) continue;
      const double ps = w.ptype(i).player_size;
      if (w.ball.pos.dist2(p.pos) >= (bs + ps) * (bs + ps)) continue;
      found = true;
      p.state |= state::kBallToPlayer | state::kBallCollide;
      p.collided_ball = true;
      referee::on_ball_touched(w, out, i);
      if (w.mode == PlayMode::PlayOn) {
        separate(kBall, i, bs, ps);
      } else {
        Vec2 b2p;
        if (w.ball.pos == p.pos) {
          const double ang = w.rng_physics.drand(-kPi, kPi);
          b2p = Vec2{std::cos(ang), std::sin(ang)} * (bs + ps + kEps);
        } else {
          b2p = (p.pos - w.ball.pos).with_length(bs + ps + kEps);
        }
        add_ball_proposal(sum, cnt, kBall, w.ball.pos);
        add_ball_proposal(sum, cnt, i, w.ball.pos + b2p);
        collided[kBall] = collided[static_cast<std::size_t>(i)] = true;
      }
    }
    for (int i = 0; i < kNumPlayers - 1; ++i) {
      if (!w.player(i).enabled) continue;
      for (int j = i + 1; j < kNumPlayers; ++j) {
        if (!w.player(j).enabled) continue;
        const double si = w.ptype(i).player_size, sj = w.ptype(j).player_size;
        if (w.player(i).pos.dist2(w.player(j).pos) >= (si + sj) * (si + sj)) continue;
        found = true;
        for (int k : {i, j}) {
          w.player(k).state |= state::kPlayerCollide;
          w.player(k).collided_player = true;
        }
        separate(i, j, si, sj);
      }
    }
    for (int s = 0; s <= kNumPlayers; ++s) {
      const auto us = static_cast<std::size_t>(s);
      if (cnt[us] > 0) pos_of(s) = sum[us] / static_cast<double>(cnt[us]);
    }
    if (!found) break;
  }
  if (collided[kBall]) w.ball.vel *= -0.1;
  for (int i = 0; i < kNumPlayers; ++i)
    if (collided[static_cast<std::size_t>(i)]) w.player(i).vel *= -0.1;
}

// ---------------------------------------------------------------------------------------------
// Commands

void cmd_dash(World& w, int index, const DashCmd& c) {
  Player& p = w.player(index);
  if (c.legacy && p.command_done) return;
  auto store = [&](int leg, const DashLeg& d) {
    if (p.leg_done[static_cast<std::size_t>(leg)]) return false;
    LegDash& l = p.leg_dash[static_cast<std::size_t>(leg)];
    l.set = true;
    l.power = std::clamp(d.power, w.sp.min_dash_power, w.sp.max_dash_power);
    double dir = std::clamp(d.dir, w.sp.min_dash_angle, w.sp.max_dash_angle);
    if (w.sp.dash_angle_step >= kEps) dir = w.sp.dash_angle_step * std::rint(dir / w.sp.dash_angle_step);
    l.dir = dir;
    p.leg_done[static_cast<std::size_t>(leg)] = true;
    return true;
  };
  bool any = false;
  if (c.left) any |= store(0, *c.left);
  if (c.right) any |= store(1, *c.right);
  if (!any) return;
  p.dash_cycles = 1;
  p.command_done = true;
}

void cmd_turn(World& w, int index, double moment) {
  Player& p = w.player(index);
  if (p.command_done || p.leg_done[0] || p.leg_done[1]) return;
  const double m = std::clamp(moment, w.sp.minmoment, w.sp.maxmoment);
  const double randp = player_rand(w, index);
  const double noise = 1.0 + w.rng_physics.drand(-randp, randp);
  p.pending_body = norm_deg(p.body + noise * m / (1.0 + w.ptype(index).inertia_moment * p.vel.r()));
  ++p.counters.turn;
  p.command_done = true;
  p.leg_done = {true, true};
}

void cmd_turn_neck(World& w, int index, double moment) {
  Player& p = w.player(index);
  if (p.turn_neck_done) return;
  const double m = std::clamp(moment, w.sp.minneckmoment, w.sp.maxneckmoment);
  p.pending_neck = std::clamp(p.neck + m, w.sp.minneckang, w.sp.maxneckang);
  ++p.counters.turn_neck;
  p.turn_neck_done = true;
}

void cmd_kick(World& w, Outbox& out, int index, double power, double dir) {
  Player& p = w.player(index);
  if (p.command_done) return;
  p.command_done = true;
  p.kick_cycles = 1;
  power = std::clamp(power, w.sp.minpower, w.sp.maxpower);
  dir = std::clamp(dir, w.sp.minmoment, w.sp.maxmoment);
  p.state |= state::kKick;
  if (is_kick_forbidden_mode(w.mode)) {
    p.state |= state::kKickFault;
    return;
  }
  if (!ball_kickable(w, index)) {
    p.state |= state::kKickFault;
    referee::on_failed_kick(w, out, index);
    return;
  }
  const PlayerType& t = w.ptype(index);
  const Vec2 rel = w.ball.pos - p.pos;
  const double dir_diff = std::fabs(norm_deg(rel.th() - p.body));  // degrees
  const double dist_ball = rel.r() - t.player_size - w.sp.ball_size;
  const double eff = power * kick_power_factor(t, dir_diff, dist_ball);
  Vec2 accel = Vec2::polar(eff, dir + p.body);
  const double pos_rate = 0.5 + 0.25 * (dir_diff / 180.0 + dist_ball / t.kickable_margin);
  const double speed_rate = 0.5 + 0.5 * (w.ball.vel.r() / (w.sp.ball_speed_max * w.sp.ball_decay));
  const double max_rand = kick_rand(w, index) * (power / w.sp.maxpower) * (pos_rate + speed_rate);
  const double na = w.rng_physics.drand(-kPi, kPi);
  const double nr = w.rng_physics.drand(0.0, max_rand);
  accel += Vec2{nr * std::cos(na), nr * std::sin(na)};
  w.ball_catcher = -1;
  w.ball.acc += accel;
  referee::on_kick(w, out, index, accel.r());
  ++p.counters.kick;
}

void cmd_tackle(World& w, Outbox& out, int index, double power_or_dir, bool foul) {
  Player& p = w.player(index);
  if (p.command_done || p.leg_done[0] || p.leg_done[1]) return;
  p.command_done = true;
  p.leg_done = {true, true};
  p.tackle_cycles = w.sp.tackle_cycles;
  ++p.counters.tackle;
  const Vec2 rel = (w.ball.pos - p.pos).rotated(-p.body);
  const double reach = rel.x > 0.0 ? w.sp.tackle_dist : w.sp.tackle_back_dist;
  if (std::fabs(reach) <= 1e-5) {
    p.state |= state::kTackleFault;
    return;
  }
  double exponent = w.sp.tackle_exponent;
  if (foul) {
    foul = false;
    for (int j = 0; j < kNumPlayers; ++j) {
      const Player& o = w.player(j);
      if (o.enabled && o.side != p.side && ball_kickable(w, j)) {
        foul = true;
        exponent = w.sp.foul_exponent;
        break;
      }
    }
  }
  const double fail = std::pow(std::fabs(rel.x) / reach, exponent) +
                      std::pow(std::fabs(rel.y) / w.sp.tackle_width, exponent);
  if (fail >= 1.0) {
    referee::on_failed_tackle(w, out, index, foul);
    p.state |= state::kTackleFault;
    return;
  }
  if (!w.rng_physics.bernoulli(1.0 - fail)) {
    referee::on_failed_tackle(w, out, index, foul);
    p.state |= state::kTackle | state::kTackleFault;
    return;
  }
  p.state |= state::kTackle;
  if (is_kick_forbidden_mode(w.mode) && w.mode != PlayMode::CatchFault_l && w.mode != PlayMode::CatchFault_r)
    return;
  if (foul) p.tackle_cycles = 0;
  double power_rate = 1.0;
  Vec2 accel;
  const double ball_dir = std::fabs(rel.th());  // degrees in the body frame
  if (p.version >= 12.0) {
    const double angle = std::clamp(power_or_dir, w.sp.minmoment, w.sp.maxmoment);
    double eff = (w.sp.max_back_tackle_power +
                  (w.sp.max_tackle_power - w.sp.max_back_tackle_power) * (1.0 - std::fabs(angle) / 180.0)) *
                 w.sp.tackle_power_rate;
    eff *= 1.0 - 0.5 * (ball_dir / 180.0);
    accel = Vec2::polar(eff, angle + p.body);
  } else {
    const double power = std::clamp(power_or_dir, -w.sp.max_back_tackle_power, w.sp.max_tackle_power);
    double eff = power * w.sp.tackle_power_rate;
    if (power >= 0.0) power_rate = power / w.sp.max_tackle_power;
    else if (std::fabs(power) < 1e-10) power_rate = 0.0;
    else if (std::fabs(w.sp.max_back_tackle_power) > 1e-10) power_rate = -power / w.sp.max_back_tackle_power;
    eff *= 1.0 - 0.5 * (ball_dir / 180.0);
    accel = Vec2::polar(eff, p.body);
  }
  const double pos_rate = 0.5 + 0.5 * (1.0 - fail);
  const double speed_rate = 0.5 + 0.5 * (w.ball.vel.r() / (w.sp.ball_speed_max * w.sp.ball_decay));
  const double max_rand = kick_rand(w, index) * w.sp.tackle_rand_factor * power_rate * (pos_rate + speed_rate);
  const double na = w.rng_physics.drand(-kPi, kPi);
  const double nr = w.rng_physics.drand(0.0, max_rand);
  accel += Vec2{nr * std::cos(na), nr * std::sin(na)};
  w.ball_catcher = -1;
  w.ball.acc += accel;
  referee::on_tackle(w, out, index, accel.r(), foul);
}

void cmd_catch(World& w, Outbox& out, int index, double dir) {
  Player& p = w.player(index);
  if (p.command_done) return;
  dir = std::clamp(dir, w.sp.min_catch_angle, w.sp.max_catch_angle);
  p.command_done = true;
  p.state |= state::kCatch;
  if (!p.goalie || p.catch_ban > 0 || (w.mode != PlayMode::PlayOn && !is_penalty_mode(w.mode))) {
    p.state |= state::kCatchFault;
    return;
  }
  p.catch_ban = w.sp.catch_ban_cycle;
  const PlayerType& t = w.ptype(index);
  const double delta = w.sp.catchable_area_l * (t.catchable_area_l_stretch - 1.0);
  const double l_max = w.sp.catchable_area_l + delta;
  const double l_min = w.sp.catchable_area_l - delta;
  const double half_w = w.sp.catchable_area_w * 0.5;
  const double catch_angle = p.body + dir;
  const Vec2 rel = (w.ball.pos - p.pos).rotated(-catch_angle);
  auto inside = [&](double len) { return rel.x >= 0.0 && rel.x <= len && rel.y >= -half_w && rel.y <= half_w; };
  if (!inside(l_max)) {
    p.state |= state::kCatchFault;
    return;
  }
  double prob = w.sp.catch_probability;
  if (!inside(l_min)) {
    prob = w.sp.catch_probability - w.sp.catch_probability * ((rel.x - l_min) / (l_max - l_min));
    prob = std::clamp(prob, 0.0, 1.0);
  }
  // std::bernoulli_distribution draws even for p = 1.
  const bool success = std::bernoulli_distribution(prob)(w.rng_physics.engine());
  ++p.counters.catch_;
  p.moves_since_catch = 0;
  if (success) {
    const Vec2 d = w.ball.pos - p.pos;
    const Vec2 step = d.with_length(d.r() - w.sp.ball_size - t.player_size);
    p.pos += step;
    p.pending_body = step.th();
    p.vel = {};
    referee::on_ball_caught(w, out, index);
  } else {
    p.state |= state::kCatchFault;
    Vec2 v = w.ball.vel.rotated(-catch_angle);
    v.x = -v.x;
    v = v.rotated(catch_angle);
    w.ball.acc += v - w.ball.vel;
    referee::on_ball_touched(w, out, index);
    referee::on_ball_punched(w, out, index);
  }
}

void cmd_move(World& w, Outbox& out, int index, double x, double y) {
  Player& p = w.player(index);
  if (p.command_done || p.leg_done[0] || p.leg_done[1]) return;
  const double side = p.side;
  if (w.mode == PlayMode::BeforeKickOff || w.mode == PlayMode::AfterGoal_l || w.mode == PlayMode::AfterGoal_r) {
    if (w.mode == PlayMode::BeforeKickOff && w.sp.forbid_kick_off_offside && x >= -w.ptype(index).player_size)
      out.to_player.emplace_back(index, "(warning moving_to_opponent_field)");
    p.pos = {x * side, y * side};
    resolve_collisions(w, out);
  } else if ((w.mode == PlayMode::FreeKick_l || w.mode == PlayMode::FreeKick_r) && w.ball_catcher == index) {
    if (w.sp.goalie_max_moves < 0 || p.moves_since_catch < w.sp.goalie_max_moves) {
      p.pos = {x * side, y * side};
      ++p.moves_since_catch;
    } else {
      out.to_player.emplace_back(index, "(error too_many_moves)");
    }
  } else {
    return;
  }
  p.command_done = true;
  p.leg_done = {true, true};
  ++p.counters.move;
}

void cmd_change_view(World& w, int index, const ChangeViewCmd& c) {
  Player& p = w.player(index);
  const bool low = c.quality && *c.quality == ViewQualityArg::Low;
  if (c.quality && p.synch_see && low) return;
  p.view_width = c.width == ViewWidthArg::Narrow ? ViewWidth::Narrow
               : c.width == ViewWidthArg::Wide   ? ViewWidth::Wide
                                                 : ViewWidth::Normal;
  p.view_quality = low ? ViewQuality::Low : ViewQuality::High;
  if (!c.quality) {
    // The one-argument form keeps the focus direction inside the new view cone.
    const double base = w.sp.visible_angle;
    const double angle = p.synch_see ? (p.view_width == ViewWidth::Narrow ? base * 2.0 / 3.0
                                        : p.view_width == ViewWidth::Normal ? base * 4.0 / 3.0
                                                                            : base * 2.0)
                                     : (p.view_width == ViewWidth::Narrow ? base / 2.0
                                        : p.view_width == ViewWidth::Normal ? base
                                                                            : base * 2.0);
    p.focus_dir = std::clamp(p.focus_dir, -angle / 2.0, angle / 2.0);
  }
  ++p.counters.change_view;
}

void cmd_change_focus(World& w, int index, double dist, double dir) {
  Player& p = w.player(index);
  const double base = w.sp.visible_angle;
  const double angle = p.synch_see ? (p.view_width == ViewWidth::Narrow ? base * 2.0 / 3.0
                                      : p.view_width == ViewWidth::Normal ? base * 4.0 / 3.0
                                                                          : base * 2.0)
                                   : (p.view_width == ViewWidth::Narrow ? base / 2.0
                                      : p.view_width == ViewWidth::Normal ? base
                                                                          : base * 2.0);
  p.focus_dist = std::clamp(p.focus_dist + dist, 0.0, 40.0);
  p.focus_dir = std::clamp(norm_deg(p.focus_dir + dir), -angle / 2.0, angle / 2.0);
  ++p.counters.change_focus;
}

void cmd_pointto(World& w, int index, const PointToCmd& c) {
  Player& p = w.player(index);
  if (p.arm_timer < w.sp.point_to_ban) return;  // arm not movable yet
  if (c.off) {
    p.arm_timer = w.sp.point_to_duration;
  } else {
    p.arm_target = p.pos + Vec2::polar(c.dist, c.dir).rotated(p.body + p.neck);
    p.arm_timer = 0;
  }
  ++p.counters.pointto;
}

void cmd_attentionto(World& w, int index, const AttentionToCmd& c) {
  Player& p = w.player(index);
  if (c.off) {
    p.attention_side = kNeutral;
    p.attention_unum = 0;
    ++p.counters.attentionto;
    return;
  }
  Side target = kNeutral;
  switch (c.team) {
    case TeamRef::Our: target = p.side; break;
    case TeamRef::Opp: target = p.side == kLeft ? kRight : kLeft; break;
    case TeamRef::Left: target = kLeft; break;
    case TeamRef::Right: target = kRight; break;
    case TeamRef::Name:
      if (!w.teams[0].name.empty() && c.team_name == w.teams[0].name) target = kLeft;
      else if (!w.teams[1].name.empty() && c.team_name == w.teams[1].name) target = kRight;
      break;
    case TeamRef::None: break;
  }
  if (target == kNeutral) return;
  if (w.teams[static_cast<std::size_t>(team_of_side(target))].name.empty()) return;  // team not connected
  if (c.unum < 1 || c.unum > kTeamSize) return;
  if (target == p.side && c.unum == p.unum) return;
  if (!w.player(player_index(target, c.unum)).connected) return;
  p.attention_side = target;
  p.attention_unum = c.unum;
  ++p.counters.attentionto;
}

void cmd_ear(World& w, Outbox& out, int index, const EarCmd& c) {
  Player& p = w.player(index);
  Side s = kNeutral;
  switch (c.team) {
    case TeamRef::Our: s = p.side; break;
    case TeamRef::Opp: s = p.side == kLeft ? kRight : kLeft; break;
    case TeamRef::Left: s = kLeft; break;
    case TeamRef::Right: s = kRight; break;
    case TeamRef::Name:
      if (!w.teams[0].name.empty() && c.team_name == w.teams[0].name) s = kLeft;
      else if (!w.teams[1].name.empty() && c.team_name == w.teams[1].name) s = kRight;
      else {
        out.to_player.emplace_back(index, "(error no team with name " + c.team_name + ")");
        return;
      }
      break;
    case TeamRef::None: break;
  }
  const bool partial = c.mode != EarMode::Complete;
  const bool complete = c.mode != EarMode::Partial;
  for (int t = 0; t < 2; ++t) {
    if (s != kNeutral && team_of_side(s) != t) continue;
    if (partial) p.ear_partial[static_cast<std::size_t>(t)] = c.on;
    if (complete) p.ear_complete[static_cast<std::size_t>(t)] = c.on;
  }
}

void cmd_say(World& w, Outbox& out, int index, const SayCmd& c) {
  Player& p = w.player(index);
  if (c.text.size() > static_cast<std::size_t>(w.sp.say_msg_size)) return;
  out.says.push_back(SayMessage{w.time, index, c.text});
  ++p.counters.say;
}

// ---------------------------------------------------------------------------------------------
// Step pieces

void apply_dash_effect(World& w, int index) {
  Player& p = w.player(index);
  LegDash L = p.leg_dash[0], R = p.leg_dash[1];
  p.leg_dash = {};
  if (!L.set && !R.set) return;
  ++p.counters.dash;
  const PlayerType& t = w.ptype(index);
  auto need = [](const LegDash& d) { return d.set ? (d.power < 0.0 ? -d.power : d.power * 0.5) : 0.0; };
  const double cl = need(L), cr = need(R);
  const double total = cl + cr;
  if (total < 1e-5) return;
  const double avail = std::min(total, p.stamina + t.extra_stamina);
  const double cl2 = avail * cl / (cl + cr);
  const double den = cl2 + cr;
  const double cr2 = den > 0.0 ? avail * cr / den : 0.0;
  auto leg_accel = [&](const LegDash& d, double used) -> Vec2 {
    if (!d.set) return {};
    const double power = std::clamp(d.power < 0.0 ? -used : 2.0 * used, w.sp.min_dash_power, w.sp.max_dash_power);
    double mag = std::fabs(p.effort * power * dash_dir_rate(w.sp, d.dir) * t.dash_power_rate);
    if (p.pos.y < 0.0) mag /= slowness(w, p.side);
    Vec2 a = Vec2::polar(mag, norm_deg(p.body + d.dir));
    if (power < 0.0) a = -a;
    return a;
  };
  const Vec2 al = leg_accel(L, cl2), ar = leg_accel(R, cr2);
  p.acc += (al + ar) / 2.0;
  if (L.set) {
    const Vec2 u = Vec2::polar(1.0, p.body);
    const double omega = ((p.vel + al).dot(u) - (p.vel + ar).dot(u)) / (2.0 * t.player_size);  // radians
    const double randp = player_rand(w, index);
    const double noise = 1.0 + w.rng_physics.drand(-randp, randp);
    p.pending_body = norm_deg(p.body + noise * omega * kRad2Deg);
  }
  p.stamina = std::max(0.0, p.stamina - avail);
}

void reset_command_flags(World& w, int index) {
  Player& p = w.player(index);
  if (p.kick_cycles >= 0) --p.kick_cycles;
  if (p.dash_cycles >= 0) --p.dash_cycles;
  if (p.tackle_cycles > 0) --p.tackle_cycles;
  if (p.foul_cycles > 0) --p.foul_cycles;
  if (p.kick_cycles <= 0 && p.tackle_cycles == 0 && p.foul_cycles == 0) p.command_done = false;
  p.turn_neck_done = false;
  p.leg_done = {false, false};
  p.done = false;
  ++p.arm_timer;
  (void)w;
}

void update_stamina(World& w, int index) {
  Player& p = w.player(index);
  const ServerParams& sp = w.sp;
  const PlayerType& t = w.ptype(index);
  if (p.stamina <= sp.recover_dec_thr * sp.stamina_max) {
    if (p.recovery > sp.recover_min) p.recovery -= sp.recover_dec;
    if (p.recovery < sp.recover_min) p.recovery = sp.recover_min;
  }
  if (p.stamina <= sp.effort_dec_thr * sp.stamina_max) {
    if (p.effort > t.effort_min) p.effort -= sp.effort_dec;
    if (p.effort < t.effort_min) p.effort = t.effort_min;
  }
  if (p.stamina >= sp.effort_inc_thr * sp.stamina_max && p.effort < t.effort_max) {
    p.effort += sp.effort_inc;
    if (p.effort > t.effort_max) p.effort = t.effort_max;
  }
  double inc = std::min(p.recovery * t.stamina_inc_max, sp.stamina_max - p.stamina);
  if (sp.stamina_capacity >= 0.0 && inc > p.capacity) inc = p.capacity;
  p.stamina = std::min(p.stamina + inc, sp.stamina_max);
  if (sp.stamina_capacity >= 0.0) p.capacity = std::max(0.0, p.capacity - inc);
}

void reset_transient_state(World& w, int index) {
  Player& p = w.player(index);
  std::uint32_t keep = state::kStand | state::kGoalie | state::kDiscard | state::kYellowCard | state::kRedCard;
  if (p.kick_cycles > 0) keep |= state::kKick | state::kKickFault;
  if (p.tackle_cycles > 0) keep |= state::kTackle | state::kTackleFault;
  if (p.foul_cycles > 0) keep |= state::kFoulCharged;
  p.state &= keep;
  (void)w;
}

}  // namespace gliders::sim
