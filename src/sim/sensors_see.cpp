// see (§8.3): visibility, quantised or Gaussian distances, change values, information levels,
// players' body/head/pointing/flags, lines.
#include <algorithm>
#include <cmath>
#include <limits>

#include "sensors_internal.h"

namespace gliders::sim {

using namespace sensors_detail;

int visual_interval(const Player& p) {
  if (p.synch_see) {
    switch (p.view_width) {
      case ViewWidth::Narrow: return 1;
      case ViewWidth::Wide: return 3;
      default: return 2;
    }
  }
  int ticks = 4;
  if (p.view_width == ViewWidth::Narrow) ticks = 2;
  if (p.view_width == ViewWidth::Wide) ticks = 8;
  if (p.view_quality == ViewQuality::Low) ticks /= 2;
  return std::max(1, ticks);
}

double view_angle_deg(const World& w, const Player& p) {
  const double base = w.sp.visible_angle;
  if (p.synch_see) {
    switch (p.view_width) {
      case ViewWidth::Narrow: return base * 2.0 / 3.0;
      case ViewWidth::Wide: return base * 2.0;
      default: return base * 4.0 / 3.0;
    }
  }
  switch (p.view_width) {
    case ViewWidth::Narrow: return base * 0.5;
    case ViewWidth::Wide: return base * 2.0;
    default: return base;
  }
}

namespace {

constexpr double kEpsLog = 1e-10;

/// exp(Quantize(ln(x + EPS), q)): the logarithmic quantisation step.
double log_quantize(double x, double q) { return std::exp(quantize(std::log(x + kEpsLog), q)); }

/// rcssserver's decide(p): no draw outside (0, 1).
bool decide(Rng& rng, double p) {
  if (std::isnan(p)) return false;
  if (p >= 1.0) return true;
  if (p <= 0.0) return false;
  return rng.bernoulli(p);
}

double far_prob(double d, double far, double too_far) {
  const double span = too_far - far;
  if (span == 0.0) {
    if (d > far) return std::numeric_limits<double>::infinity();
    if (d < far) return -std::numeric_limits<double>::infinity();
    return std::numeric_limits<double>::quiet_NaN();
  }
  return (d - far) / span;
}

struct Observer {
  const World& w;
  const Player& self;
  const PlayerType& type;
  int version;
  bool high;
  bool gaussian;
  double half_view;   // radians
  double head;        // body + neck, radians
  Vec2 focus_point;
};

/// Distance as reported (§8.3.4 quantize model with focus, §8.3.5 Gaussian model).
double observed_dist(const Observer& o, Rng& rng, Vec2 obj, double d, bool landmark) {
  const double f = o.focus_point.dist(obj);
  if (o.gaussian) {
    const double rate = landmark ? o.type.land_dist_noise_rate : o.type.dist_noise_rate;
    const double frate = landmark ? o.type.land_focus_dist_noise_rate : o.type.focus_dist_noise_rate;
    const double sd = d * rate + f * frate;
    const double noisy = sd > 0.0 ? rng.ndrand(d, sd) : d;
    return std::max(0.0, noisy);
  }
  const double q = landmark ? o.w.sp.quantize_step_l : o.w.sp.quantize_step;
  if (o.version >= 18) {
    const double err = ((f - log_quantize(f, q)) + (d - log_quantize(d, q))) / 2.0;
    return quantize(std::max(0.0, d - err), 0.1);
  }
  return quantize(log_quantize(d, q), 0.1);
}

/// Distance / direction change of §8.3.6.
void change_values(const Observer& o, Vec2 obj_pos, Vec2 obj_vel, double d, double qd,
                   double& dist_chg, double& dir_chg) {
  if (d == 0.0) {
    dist_chg = 0.0;
    dir_chg = 0.0;
    return;
  }
  const Vec2 r = obj_vel - o.self.vel;
  const Vec2 e = (obj_pos - o.self.pos) / d;
  const double raw = r.x * e.x + r.y * e.y;
  double rawdir = r.y * e.x - r.x * e.y;
  rawdir /= d;
  rawdir *= kRad2Deg;
  dir_chg = rawdir == 0.0 ? 0.0 : quantize(rawdir, 0.1);
  if (o.gaussian) {
    dist_chg = quantize(raw * qd / d, 0.01);
  } else {
    dist_chg = qd * quantize(raw / d, 0.02);
  }
}

void obj_dist_dir(std::string& s, std::string_view name, double dist, int dir) {
  s += " (";
  s += name;
  s += ' ';
  append_num(s, dist);
  s += ' ';
  append_int(s, dir);
  s += ')';
}
void obj_dir(std::string& s, std::string_view name, int dir) {
  s += " (";
  s += name;
  s += ' ';
  append_int(s, dir);
  s += ')';
}
void obj_full(std::string& s, std::string_view name, double dist, int dir, double dchg, double dirchg) {
  s += " (";
  s += name;
  s += ' ';
  append_num(s, dist);
  s += ' ';
  append_int(s, dir);
  s += ' ';
  append_num(s, dchg);
  s += ' ';
  append_num(s, dirchg);
  s += ')';
}

double rel_dir(const Observer& o, Vec2 obj) { return normalize_rad(th(obj - o.self.pos) - o.head); }

void see_landmark(const Observer& o, Rng& rng, std::string& s, const Landmark& lm) {
  const double ang = rel_dir(o, lm.pos);
  const double d = o.self.pos.dist(lm.pos);
  const std::string_view close = lm.goal ? "(G)" : "(F)";
  if (std::fabs(ang) < o.half_view && d < o.type.flag_max_observation_length) {
    if (!o.high) {
      obj_dir(s, lm.name, rad2ideg_round(ang));
      return;
    }
    const double qd = observed_dist(o, rng, lm.pos, d, true);
    const double p = o.version >= 18
                         ? far_prob(qd, o.type.flag_chg_far_length, o.type.flag_chg_too_far_length)
                         : far_prob(qd, 20.0, 40.0);
    if (decide(rng, p)) {
      obj_dist_dir(s, lm.name, qd, rad2ideg_round(ang));
    } else {
      double dchg = 0.0, dirchg = 0.0;
      change_values(o, lm.pos, Vec2{}, d, qd, dchg, dirchg);
      obj_full(s, lm.name, qd, rad2ideg_round(ang), dchg, dirchg);
    }
  } else if (d <= o.w.sp.visible_distance) {
    if (!o.high) {
      obj_dir(s, close, rad2ideg_round(ang));
      return;
    }
    obj_dist_dir(s, close, observed_dist(o, rng, lm.pos, d, true), rad2ideg_round(ang));
  }
}

void see_ball(const Observer& o, Rng& rng, std::string& s) {
  const Ball& b = o.w.ball;
  const double ang = rel_dir(o, b.pos);
  const double d = o.self.pos.dist(b.pos);
  const bool in_range = o.version < 18 || d < o.type.ball_max_observation_length;
  if (std::fabs(ang) < o.half_view && in_range) {
    if (!o.high) {
      obj_dir(s, "(b)", rad2ideg_round(ang));
      return;
    }
    const double qd = observed_dist(o, rng, b.pos, d, false);
    const double p = o.version >= 18
                         ? far_prob(qd, o.type.ball_vel_far_length, o.type.ball_vel_too_far_length)
                         : far_prob(qd, 20.0, 40.0);
    if (decide(rng, p)) {
      obj_dist_dir(s, "(b)", qd, rad2ideg_round(ang));
    } else {
      double dchg = 0.0, dirchg = 0.0;
      change_values(o, b.pos, b.vel, d, qd, dchg, dirchg);
      obj_full(s, "(b)", qd, rad2ideg_round(ang), dchg, dirchg);
    }
  } else if (d <= o.w.sp.visible_distance) {
    if (!o.high) {
      obj_dir(s, "(B)", rad2ideg_round(ang));
      return;
    }
    obj_dist_dir(s, "(B)", observed_dist(o, rng, b.pos, d, false), rad2ideg_round(ang));
  }
}

/// Pointing direction of `p` in the observer's head frame, with noise (§8.3.7).
int pointing_dir(const Observer& o, Rng& rng, const Player& p) {
  const double p_head = body_rad(p) + neck_rad(p);
  double dir = normalize_rad(th(p.arm_target - p.pos) - p_head);
  dir += p_head - o.head;
  const double too_far = o.version >= 18 ? o.type.team_too_far_length : 60.0;
  double sigma = o.self.pos.dist(p.pos) / too_far;
  sigma = std::pow(sigma, 4);
  const double min_noise = 2.5 * kDeg2Rad * 0.5;
  sigma *= kServerPi - min_noise;
  sigma += min_noise;
  return rad2ideg_round(normalize_rad(rng.ndrand(dir, sigma)));
}

void player_tail(const Observer& o, Rng& rng, std::string& s, const Player& p) {
  if (o.version >= 8 && p.pointing(o.w.sp.point_to_duration)) {
    s += ' ';
    append_int(s, pointing_dir(o, rng, p));
  }
  if (o.version >= 13) {
    if (p.tackle_cycles > 0) {
      s += " t";
    } else if (kicked(p)) {
      s += " k";
    }
  }
}

void see_player(const Observer& o, Rng& rng, std::string& s, const Player& p) {
  const double ang = rel_dir(o, p.pos);
  const double d = o.self.pos.dist(p.pos);
  const bool in_range = o.version < 18 || d < o.type.player_max_observation_length;
  const std::string team = team_name_for(o.w, p, o.self.side);
  if (std::fabs(ang) < o.half_view && in_range) {
    const int dir = rad2ideg_round(ang);
    const double qd = o.high ? observed_dist(o, rng, p.pos, d, false) : 0.0;
    const double pt = o.version >= 18
                          ? far_prob(qd, o.type.team_far_length, o.type.team_too_far_length)
                          : far_prob(qd, 40.0, 60.0);
    const double pu = o.version >= 18
                          ? far_prob(qd, o.type.unum_far_length, o.type.unum_too_far_length)
                          : far_prob(qd, 20.0, 40.0);
    // Low quality decides on the (unknown) distance too; the server uses the quantised one.
    const double lq_d = o.high ? qd : quantize(log_quantize(d, o.w.sp.quantize_step), 0.1);
    const double pt_l = o.version >= 18
                            ? far_prob(lq_d, o.type.team_far_length, o.type.team_too_far_length)
                            : far_prob(lq_d, 40.0, 60.0);
    const double pu_l = o.version >= 18
                            ? far_prob(lq_d, o.type.unum_far_length, o.type.unum_too_far_length)
                            : far_prob(lq_d, 20.0, 40.0);
    if (decide(rng, o.high ? pt : pt_l)) {
      if (o.high) {
        obj_dist_dir(s, "(p)", qd, dir);
      } else {
        obj_dir(s, "(p)", dir);
      }
      return;
    }
    std::string name = "(p \"" + team + "\"";
    if (decide(rng, o.high ? pu : pu_l)) {
      name += ')';
      if (!o.high) {
        obj_dir(s, name, dir);
        return;
      }
      s += " (";
      s += name;
      s += ' ';
      append_num(s, qd);
      s += ' ';
      append_int(s, dir);
      player_tail(o, rng, s, p);
      s += ')';
      return;
    }
    name += ' ';
    append_int(name, p.unum);
    if (p.goalie) name += " goalie";
    name += ')';
    if (!o.high) {
      obj_dir(s, name, dir);
      return;
    }
    double dchg = 0.0, dirchg = 0.0;
    change_values(o, p.pos, p.vel, d, qd, dchg, dirchg);
    s += " (";
    s += name;
    s += ' ';
    append_num(s, qd);
    s += ' ';
    append_int(s, dir);
    s += ' ';
    append_num(s, dchg);
    s += ' ';
    append_num(s, dirchg);
    s += ' ';
    append_int(s, rad2ideg_round(normalize_rad(body_rad(p) - o.head)));
    if (o.version >= 5) {
      s += ' ';
      append_int(s, rad2ideg_round(normalize_rad(body_rad(p) + neck_rad(p) - o.head)));
    }
    player_tail(o, rng, s, p);
    s += ')';
  } else if (d <= o.w.sp.visible_distance) {
    if (!o.high) {
      obj_dir(s, "(P)", rad2ideg_round(ang));
      return;
    }
    obj_dist_dir(s, "(P)", observed_dist(o, rng, p.pos, d, false), rad2ideg_round(ang));
  }
}

constexpr double kHalfLength = 52.5;
constexpr double kHalfWidth = 34.0;

/// One line (§8.3.8); returns true if it was seen (and appended).
bool see_line(const Observer& o, std::string& s, int which) {
  const Vec2 me = o.self.pos;
  double normal = 0.0, to_line = 0.0, start = 0.0, stop = 0.0;
  bool vert = true;
  const char* name = "(l l)";
  switch (which) {
    case 0:  // left
      normal = me.x < -kHalfLength ? 0.0 : kServerPi;
      to_line = -kHalfLength - me.x;
      start = -kHalfWidth;
      stop = kHalfWidth;
      name = "(l l)";
      break;
    case 1:  // right
      normal = me.x > kHalfLength ? kServerPi : 0.0;
      to_line = kHalfLength - me.x;
      start = -kHalfWidth;
      stop = kHalfWidth;
      name = "(l r)";
      break;
    case 2:  // top
      normal = me.y < -kHalfWidth ? kServerPi * 0.5 : -kServerPi * 0.5;
      to_line = -kHalfWidth - me.y;
      start = -kHalfLength;
      stop = kHalfLength;
      vert = false;
      name = "(l t)";
      break;
    default:  // bottom
      normal = me.y > kHalfWidth ? -kServerPi * 0.5 : kServerPi * 0.5;
      to_line = kHalfWidth - me.y;
      start = -kHalfLength;
      stop = kHalfLength;
      vert = false;
      name = "(l b)";
      break;
  }
  const double alpha = normalize_rad(normal - o.head);
  if (std::fabs(alpha) >= kServerPi * 0.5) return false;
  double hit = to_line * std::tan(alpha);
  hit = vert ? me.y - hit : me.x + hit;
  if (hit < start || hit > stop) return false;
  const int dir = alpha > 0.0 ? rad2ideg_round(alpha - kServerPi * 0.5) : rad2ideg_round(alpha + kServerPi * 0.5);
  if (o.high) {
    const double dist = quantize(log_quantize(std::fabs(to_line / std::cos(alpha)), o.w.sp.quantize_step_l), 0.1);
    obj_dist_dir(s, name, dist, dir);
  } else {
    obj_dir(s, name, dir);
  }
  return true;
}

}  // namespace

std::string see_message(World& w, int index) {
  const Player& self = w.player(index);
  const double head = body_rad(self) + neck_rad(self);
  const double fdir = head + self.focus_dir * kDeg2Rad;
  Observer o{w,
             self,
             w.ptype(index),
             protocol_of(self.version),
             self.view_quality == ViewQuality::High,
             self.gaussian_see,
             view_angle_deg(w, self) * kDeg2Rad * 0.5,
             head,
             self.pos + Vec2{self.focus_dist * std::cos(fdir), self.focus_dist * std::sin(fdir)}};
  Rng& rng = w.rng_sensor;
  std::string s;
  s.reserve(1600);
  s += "(see ";
  append_int(s, w.time);
  for (const Landmark& lm : landmarks()) see_landmark(o, rng, s, lm);
  see_ball(o, rng, s);
  for (int i = 0; i < kNumPlayers; ++i) {
    if (i == index) continue;
    const Player& p = w.player(i);
    if (!p.enabled) continue;
    see_player(o, rng, s, p);
  }
  const bool inside = std::fabs(self.pos.x) < kHalfLength && std::fabs(self.pos.y) < kHalfWidth;
  const int max_lines = inside ? 1 : 2;
  int lines = 0;
  for (int k = 0; k < 4 && lines < max_lines; ++k)
    if (see_line(o, s, k)) ++lines;
  s += ')';
  return s;
}

}  // namespace gliders::sim
