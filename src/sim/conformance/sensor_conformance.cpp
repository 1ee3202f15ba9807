// Sensor conformance against recorded rcssserver transcripts (see sensor_conformance.h).
#include "gliders/sim/sensor_conformance.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <utility>

#include "gliders/sim/sensors.h"
#include "sensors_internal.h"

namespace gliders::sim {

using namespace sensors_detail;

ConformanceCount SensorConformanceReport::objects_total() const {
  ConformanceCount c;
  for (const auto& [k, v] : see_objects) {
    c.total += v.total;
    c.match += v.match;
  }
  return c;
}

namespace {

// ---- uncertainty of logged values --------------------------------------------------------

/// Half a unit of the last digit the rcg prints: positions and velocities have 4 decimals,
/// at most 6 significant digits.
double print_delta(double v) {
  const double a = std::fabs(v);
  double d = 5e-5;
  if (a > 0.0) d = std::max(d, 0.5 * std::pow(10.0, std::floor(std::log10(a)) - 5.0));
  return d;
}
/// The same for body and neck angles, which the rcg v6 prints with 3 decimals of a degree
/// (e.g. `26.05`, `9.361`, `-168.086`), not 4.
double angle_delta(double deg) { return std::max(5e-4, print_delta(deg)); }

// ---- building a World from a show record --------------------------------------------------

double num_or(const log::ParamRecord* r, std::string_view name, double def) {
  if (r == nullptr) return def;
  const auto v = r->number(name);
  return v ? *v : def;
}

struct Context {
  World base;  // parameters, types, team names
};

Context make_context(const log::Game& g) {
  Context c;
  World& w = c.base;
  const log::ParamRecord* sp = g.server_param ? &*g.server_param : nullptr;
  w.sp.visible_angle = num_or(sp, "visible_angle", w.sp.visible_angle);
  w.sp.visible_distance = num_or(sp, "visible_distance", w.sp.visible_distance);
  w.sp.quantize_step = num_or(sp, "quantize_step", w.sp.quantize_step);
  w.sp.quantize_step_l = num_or(sp, "quantize_step_l", w.sp.quantize_step_l);
  w.sp.point_to_ban = static_cast<int>(num_or(sp, "point_to_ban", w.sp.point_to_ban));
  w.sp.point_to_duration = static_cast<int>(num_or(sp, "point_to_duration", w.sp.point_to_duration));
  w.sp.hear_max = static_cast<int>(num_or(sp, "hear_max", w.sp.hear_max));
  w.sp.hear_inc = static_cast<int>(num_or(sp, "hear_inc", w.sp.hear_inc));
  w.sp.hear_decay = static_cast<int>(num_or(sp, "hear_decay", w.sp.hear_decay));
  w.sp.audio_cut_dist = num_or(sp, "audio_cut_dist", w.sp.audio_cut_dist);
  w.num_types = std::min<int>(kMaxPlayerTypes, static_cast<int>(g.player_types.size()));
  for (std::size_t i = 0; i < g.player_types.size() && i < kMaxPlayerTypes; ++i) {
    const log::ParamRecord& r = g.player_types[i];
    PlayerType& t = w.types[i];
    t.id = static_cast<int>(num_or(&r, "id", static_cast<double>(i)));
#define GLIDERS_PT_FROM_LOG(name, ver) t.name = num_or(&r, #name, 0.0);
    GLIDERS_PLAYER_TYPE_FIELDS(GLIDERS_PT_FROM_LOG)
#undef GLIDERS_PT_FROM_LOG
  }
  w.teams[0].name = g.team_l();
  w.teams[1].name = g.team_r();
  w.rng_sensor = Rng(20261214u);
  return c;
}

using LaterStates = std::array<std::uint32_t, kNumPlayers>;

bool is_successor(const log::Frame& f, const log::Frame& n) {
  return (n.cycle == f.cycle && n.stoppage == f.stoppage + 1) || (n.cycle == f.cycle + 1 && n.stoppage == 0);
}

/// What the record after `game.frames[i]` shows of each player's state (see load_frame). With no
/// successor (the game's last record, the half-time gap) the TACKLE bit is projected from the
/// tackle counter instead: the tackle that raised it ran `tackle_cycles` steps (recorded: a
/// tackle first shown at 391 reads "(expires 0)" in the sense_body of 400, the last record).
LaterStates later_states(const log::Game& game, std::size_t i, int tackle_cycles) {
  LaterStates out{};
  const log::Frame& f = game.frames[i];
  const bool has_next = i + 1 < game.frames.size() && is_successor(f, game.frames[i + 1]);
  for (int p = 0; p < kNumPlayers; ++p) {
    const auto pi = static_cast<std::size_t>(p);
    if (has_next) {
      out[pi] = game.frames[i + 1].players[pi].state;
      continue;
    }
    std::uint32_t st = f.players[pi].state;
    if (st & log::state::kTackle) {
      // The first record showing the current tackle count, walking back over successors.
      const int count = f.players[pi].counters.tackle;
      std::size_t first = i;
      bool found = false;
      while (first > 0 && is_successor(game.frames[first - 1], game.frames[first])) {
        if (game.frames[first - 1].players[pi].counters.tackle != count) {
          found = true;
          break;
        }
        --first;
      }
      const long steps = static_cast<long>(i - first) + 1;  // steps since the tackle, this one included
      if (found && steps >= tackle_cycles) st &= ~log::state::kTackle;
    }
    out[pi] = st;
  }
  return out;
}

/// The World at show record `f`. `later` (the states of the following record, later_states)
/// tells what the log cannot say by itself: the TACKLE and FOUL_CHARGED bits of a show were set
/// before the step and survive its end only while the tackle / foul cycles are still running,
/// so the state the sensors saw after this step is the one the next record still shows (a foul
/// call clears the tackler's cycles but not the bit already written).
void load_frame(World& w, const log::Frame& f, const LaterStates& later_of) {
  w.time = f.cycle;
  w.stoppage_time = f.stoppage;
  if (auto m = play_mode_from_name(log::playmode_name(f.playmode))) w.mode = *m;
  w.teams[0].score = f.score_l;
  w.teams[1].score = f.score_r;
  w.ball.pos = {f.ball.x, f.ball.y};
  w.ball.vel = {f.ball.vx, f.ball.vy};
  for (int i = 0; i < kNumPlayers; ++i) {
    const log::Player& lp = f.players[static_cast<std::size_t>(i)];
    Player& p = w.player(i);
    p = Player{};
    p.connected = p.enabled = lp.state != 0;
    p.side = lp.side == 'r' ? kRight : kLeft;
    p.unum = lp.unum;
    p.goalie = lp.goalie();
    p.type = std::clamp(lp.type, 0, kMaxPlayerTypes - 1);
    p.version = 18.0;
    p.pos = {lp.x, lp.y};
    p.vel = {lp.vx, lp.vy};
    p.body = lp.body;
    p.neck = lp.neck;
    p.stamina = lp.stamina;
    p.effort = lp.effort;
    p.recovery = lp.recovery;
    p.capacity = lp.capacity;
    p.state = lp.state;
    p.kick_cycles = (lp.state & log::state::kKick) ? 1 : 0;
    const std::uint32_t later = later_of[static_cast<std::size_t>(i)];
    p.tackle_cycles = (lp.state & later & log::state::kTackle) ? 1 : 0;
    p.foul_cycles = (lp.state & later & log::state::kFoulCharged) ? 1 : 0;
    p.yellow_cards = (lp.state & log::state::kYellowCard) ? 1 : 0;
    p.red_card = (lp.state & log::state::kRedCard) != 0;
    p.collided_ball = (lp.state & log::state::kBallCollide) != 0;
    p.collided_player = (lp.state & log::state::kPlayerCollide) != 0;
    p.collided_post = (lp.state & log::state::kPostCollide) != 0;
    p.arm_timer = lp.pointing ? 0 : w.sp.point_to_duration;
    p.arm_target = {lp.point_x, lp.point_y};
    if (lp.focus_side != 0) {
      p.attention_side = lp.focus_side == 'r' ? kRight : kLeft;
      p.attention_unum = lp.focus_unum;
    }
    p.view_quality = lp.view_quality == 'l' ? ViewQuality::Low : ViewQuality::High;
    p.view_width = lp.view_width < 90.0 ? ViewWidth::Narrow : (lp.view_width > 150.0 ? ViewWidth::Wide : ViewWidth::Normal);
    p.synch_see = true;
    p.focus_dist = lp.focus_dist;
    p.focus_dir = lp.focus_dir;
    const log::Counters& c = lp.counters;
    p.counters.kick = c.kick;
    p.counters.dash = c.dash;
    p.counters.turn = c.turn;
    p.counters.catch_ = c.catch_;
    p.counters.move = c.move;
    p.counters.turn_neck = c.turn_neck;
    p.counters.change_view = c.change_view;
    p.counters.say = c.say;
    p.counters.tackle = c.tackle;
    p.counters.pointto = c.pointto;
    p.counters.attentionto = c.attentionto;
    p.counters.change_focus = c.change_focus;
  }
}

// ---- message parsing ----------------------------------------------------------------------

/// The text inside the first top-level group `(name ...)` of a sense_body, without the name.
std::optional<std::string_view> group(std::string_view msg, std::string_view name) {
  const std::string key = "(" + std::string(name) + " ";
  std::size_t at = msg.find(key, 1);
  while (at != std::string_view::npos) {
    // top level = depth 1 inside the message
    int depth = 0;
    for (std::size_t i = 0; i < at; ++i) depth += msg[i] == '(' ? 1 : (msg[i] == ')' ? -1 : 0);
    if (depth == 1) break;
    at = msg.find(key, at + 1);
  }
  if (at == std::string_view::npos) return std::nullopt;
  int depth = 0;
  for (std::size_t i = at; i < msg.size(); ++i) {
    if (msg[i] == '(') ++depth;
    if (msg[i] == ')' && --depth == 0) return msg.substr(at + key.size(), i - at - key.size());
  }
  return std::nullopt;
}

std::vector<double> numbers(std::string_view s) {
  std::vector<double> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '(' || s[i] == ')')) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != ')' && s[j] != '(') ++j;
    if (j > i) {
      const std::string tok(s.substr(i, j - i));
      char* end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      if (end != nullptr && *end == '\0') out.push_back(v);
    }
    i = j;
  }
  return out;
}

struct SeeObj {
  std::string name;         // "(f c t)", "(p \"T\" 3 goalie)", "(F)"
  std::vector<double> nums;
  std::string flags;        // "k", "t" or ""
};

std::optional<std::vector<SeeObj>> parse_see(std::string_view msg) {
  std::vector<SeeObj> out;
  std::size_t i = msg.find(' ', 5);  // after "(see T"
  if (msg.substr(0, 5) != "(see " || i == std::string_view::npos) return std::nullopt;
  while (true) {
    while (i < msg.size() && msg[i] == ' ') ++i;
    if (i >= msg.size()) return std::nullopt;
    if (msg[i] == ')') break;
    if (msg[i] != '(' || i + 1 >= msg.size() || msg[i + 1] != '(') return std::nullopt;
    SeeObj o;
    std::size_t j = i + 1;
    bool quote = false;
    for (; j < msg.size(); ++j) {
      if (msg[j] == '"') quote = !quote;
      if (!quote && msg[j] == ')') break;
    }
    if (j >= msg.size()) return std::nullopt;
    o.name = std::string(msg.substr(i + 1, j - i));
    std::size_t k = j + 1;
    while (k < msg.size() && msg[k] != ')') {
      while (k < msg.size() && msg[k] == ' ') ++k;
      std::size_t e = k;
      while (e < msg.size() && msg[e] != ' ' && msg[e] != ')') ++e;
      const std::string tok(msg.substr(k, e - k));
      if (!tok.empty()) {
        char* end = nullptr;
        const double v = std::strtod(tok.c_str(), &end);
        if (end != nullptr && *end == '\0') {
          o.nums.push_back(v);
        } else {
          o.flags += tok;
        }
      }
      k = e;
    }
    if (k >= msg.size()) return std::nullopt;
    out.push_back(std::move(o));
    i = k + 1;
  }
  return out;
}

// ---- the checker's model: candidates with bounds --------------------------------------------

enum class Kind { Flag, Goal, Ball, Player, Line };

struct Candidate {
  Kind kind = Kind::Flag;
  std::string name;     // landmark / line name; "" for ball and players
  int slot = -1;        // player index
  Vec2 pos, vel;
  double d = 0, dd = 0;       // true distance and its uncertainty
  double ang = 0, dang = 0;   // radians, relative to the head; uncertainty
  bool view_possible = false, view_certain = false;
  bool close_possible = false, close_certain = false;
  // lines: bounds found by perturbation
  double line_dmin = 0, line_dmax = 0;
  int line_dirmin = 0, line_dirmax = 0;
};

struct Bounds {
  const World& w;
  const Player& self;
  const PlayerType& type;
  double half_view;
  double head;
  double dhead;  // uncertainty of body + neck, radians
};

double log_q(double x, double q) { return std::exp(quantize(std::log(x + 1e-10), q)); }
double qdist(double d, double q) { return quantize(std::max(0.0, d - (d - log_q(d, q))), 0.1); }

Candidate point_candidate(const Bounds& b, Kind kind, Vec2 pos, Vec2 vel, double dpos_obj, double max_obs) {
  Candidate c;
  c.kind = kind;
  c.pos = pos;
  c.vel = vel;
  const Vec2 rel = pos - b.self.pos;
  c.d = rel.r();
  c.dd = std::sqrt(2.0) * (print_delta(b.self.pos.x) + dpos_obj) + 1e-9;
  c.ang = normalize_rad(th(rel) - b.head);
  c.dang = (c.d > c.dd ? std::asin(std::min(1.0, c.dd / c.d)) : kServerPi) + b.dhead + 1e-9;
  const double a = std::fabs(c.ang);
  c.view_possible = a - c.dang < b.half_view && c.d - c.dd < max_obs;
  c.view_certain = a + c.dang < b.half_view && c.d + c.dd < max_obs;
  const double vis = b.w.sp.visible_distance;
  c.close_possible = !c.view_certain && c.d - c.dd <= vis;
  c.close_certain = !c.view_possible && c.d + c.dd <= vis;
  return c;
}

/// Line seen / distance / direction for a given position and head (radians), as §8.3.8.
bool line_eval(int which, Vec2 me, double head, double q, double& dist, int& dir) {
  constexpr double hl = 52.5, hw = 34.0;
  double normal = 0.0, to_line = 0.0, start = -hw, stop = hw;
  bool vert = true;
  switch (which) {
    case 0: normal = me.x < -hl ? 0.0 : kServerPi; to_line = -hl - me.x; break;
    case 1: normal = me.x > hl ? kServerPi : 0.0; to_line = hl - me.x; break;
    case 2: normal = me.y < -hw ? kServerPi * 0.5 : -kServerPi * 0.5; to_line = -hw - me.y; start = -hl; stop = hl; vert = false; break;
    default: normal = me.y > hw ? -kServerPi * 0.5 : kServerPi * 0.5; to_line = hw - me.y; start = -hl; stop = hl; vert = false; break;
  }
  const double alpha = normalize_rad(normal - head);
  if (std::fabs(alpha) >= kServerPi * 0.5) return false;
  double hit = to_line * std::tan(alpha);
  hit = vert ? me.y - hit : me.x + hit;
  if (hit < start || hit > stop) return false;
  dir = alpha > 0.0 ? rad2ideg_round(alpha - kServerPi * 0.5) : rad2ideg_round(alpha + kServerPi * 0.5);
  dist = quantize(log_q(std::fabs(to_line / std::cos(alpha)), q), 0.1);
  return true;
}

std::vector<Candidate> candidates(const Bounds& b, int self_index) {
  std::vector<Candidate> out;
  for (const Landmark& lm : landmarks()) {
    Candidate c = point_candidate(b, lm.goal ? Kind::Goal : Kind::Flag, lm.pos, Vec2{}, 0.0,
                                  b.type.flag_max_observation_length);
    c.name = std::string(lm.name);
    out.push_back(std::move(c));
  }
  {
    const Ball& ball = b.w.ball;
    out.push_back(point_candidate(b, Kind::Ball, ball.pos, ball.vel, print_delta(ball.pos.x),
                                  b.type.ball_max_observation_length));
  }
  for (int i = 0; i < kNumPlayers; ++i) {
    if (i == self_index || !b.w.player(i).enabled) continue;
    const Player& p = b.w.player(i);
    Candidate c = point_candidate(b, Kind::Player, p.pos, p.vel, print_delta(p.pos.x),
                                  b.type.player_max_observation_length);
    c.slot = i;
    out.push_back(std::move(c));
  }
  static const char* names[4] = {"(l l)", "(l r)", "(l t)", "(l b)"};
  const double dp = print_delta(b.self.pos.x) + 1e-9;
  for (int k = 0; k < 4; ++k) {
    Candidate c;
    c.kind = Kind::Line;
    c.name = names[k];
    int seen = 0, tried = 0;
    bool first = true;
    for (double ox : {-dp, 0.0, dp})
      for (double oy : {-dp, 0.0, dp})
        for (double oh : {-b.dhead, 0.0, b.dhead}) {
          double dist = 0;
          int dir = 0;
          ++tried;
          if (!line_eval(k, b.self.pos + Vec2{ox, oy}, b.head + oh, b.w.sp.quantize_step_l, dist, dir)) continue;
          ++seen;
          if (first) {
            c.line_dmin = c.line_dmax = dist;
            c.line_dirmin = c.line_dirmax = dir;
            first = false;
          }
          c.line_dmin = std::min(c.line_dmin, dist);
          c.line_dmax = std::max(c.line_dmax, dist);
          c.line_dirmin = std::min(c.line_dirmin, dir);
          c.line_dirmax = std::max(c.line_dirmax, dir);
        }
    c.view_possible = seen > 0;
    c.view_certain = seen == tried;
    out.push_back(std::move(c));
  }
  return out;
}

bool near(double a, double b) { return std::fabs(a - b) <= 1e-6 * std::max(1.0, std::fabs(b)); }

/// Is there a direction x in [ang - dang, ang + dang] (radians, taken modulo 2 pi as the
/// server normalises) that prints as `dir` degrees (rounded, or truncated)?
bool dir_in_range(int dir, double ang, double dang, bool round) {
  auto conv = [round](double x) { return round ? rad2ideg_round(x) : rad2ideg(x); };
  const double lo = ang - dang, hi = ang + dang;
  std::pair<double, double> parts[2];
  int n = 0;
  if (dang >= kServerPi) return true;
  if (lo < -kServerPi) {
    parts[n++] = {lo + 2.0 * kServerPi, kServerPi};
    parts[n++] = {-kServerPi, hi};
  } else if (hi > kServerPi) {
    parts[n++] = {lo, kServerPi};
    parts[n++] = {-kServerPi, hi - 2.0 * kServerPi};
  } else {
    parts[n++] = {lo, hi};
  }
  for (int i = 0; i < n; ++i)
    if (dir >= conv(parts[i].first) && dir <= conv(parts[i].second)) return true;
  return false;
}
bool dir_ok(int dir, double ang, double dang) { return dir_in_range(dir, ang, dang, true); }

bool dist_ok(double printed, const Candidate& c, double q) {
  const double lo = qdist(std::max(0.0, c.d - c.dd), q), hi = qdist(c.d + c.dd, q);
  return printed >= lo - 1e-6 && printed <= hi + 1e-6;
}

/// Bounds of raw/d (for DCHG) and rawdir (DIRCHG) over the uncertainty box, by sampling corners.
void change_bounds(const Bounds& b, const Candidate& c, double& qmin, double& qmax, double& rmin, double& rmax) {
  const double dp = print_delta(b.self.pos.x) + (c.kind == Kind::Flag || c.kind == Kind::Goal ? 0.0 : print_delta(c.pos.x));
  const double dv = 2.0 * 5e-5 + 1e-9;
  bool first = true;
  for (double px : {-dp, dp})
    for (double py : {-dp, dp})
      for (double vx : {-dv, dv})
        for (double vy : {-dv, dv}) {
          const Vec2 rel = c.pos - b.self.pos + Vec2{px, py};
          const double d = rel.r();
          if (d == 0.0) continue;
          Vec2 r = c.vel - b.self.vel + Vec2{vx, vy};
          if (c.kind == Kind::Flag || c.kind == Kind::Goal) r = Vec2{} - b.self.vel + Vec2{vx, vy} * 0.5;
          const Vec2 e = rel / d;
          const double raw = (r.x * e.x + r.y * e.y) / d;
          const double rd = (r.y * e.x - r.x * e.y) / d * kRad2Deg;
          if (first) {
            qmin = qmax = raw;
            rmin = rmax = rd;
            first = false;
          }
          qmin = std::min(qmin, raw);
          qmax = std::max(qmax, raw);
          rmin = std::min(rmin, rd);
          rmax = std::max(rmax, rd);
        }
}

bool change_ok(const Bounds& b, const Candidate& c, double D, double dchg, double dirchg) {
  double qmin = 0, qmax = 0, rmin = 0, rmax = 0;
  change_bounds(b, c, qmin, qmax, rmin, rmax);
  bool ok_d = false;
  for (double k = std::rint(qmin / 0.02); k <= std::rint(qmax / 0.02); k += 1.0)
    if (near(dchg, D * (k * 0.02)) || (k == 0.0 && dchg == 0.0)) ok_d = true;
  bool ok_r = false;
  if (rmin <= 0.0 && rmax >= 0.0 && dirchg == 0.0) ok_r = true;
  for (double k = std::rint(rmin / 0.1); k <= std::rint(rmax / 0.1); k += 1.0)
    if (near(dirchg, k * 0.1)) ok_r = true;
  return ok_d && ok_r;
}

std::string player_name(const World& w, const Player& p, Side rx, int level) {
  if (level == 0) return "(p)";
  std::string s = "(p \"" + team_name_for(w, p, rx) + "\"";
  if (level >= 2) {
    s += ' ';
    append_int(s, p.unum);
    if (p.goalie) s += " goalie";
  }
  return s + ")";
}

/// Can transcript/our object `o` be candidate `c`? (identity and coarse direction)
bool compatible(const Bounds& b, const SeeObj& o, const Candidate& c) {
  const bool close_name = o.name == "(F)" || o.name == "(G)" || o.name == "(B)" || o.name == "(P)";
  if (close_name) {
    if (!c.close_possible) return false;
    if ((o.name == "(F)") != (c.kind == Kind::Flag) || (o.name == "(G)") != (c.kind == Kind::Goal) ||
        (o.name == "(B)") != (c.kind == Kind::Ball) || (o.name == "(P)") != (c.kind == Kind::Player))
      return false;
    return o.nums.size() >= 2 && dir_ok(static_cast<int>(o.nums[1]), c.ang, c.dang + 2.0 * kDeg2Rad);
  }
  if (!c.view_possible) return false;
  switch (c.kind) {
    case Kind::Flag:
    case Kind::Goal:
    case Kind::Line: return o.name == c.name;
    case Kind::Ball: return o.name == "(b)";
    case Kind::Player: {
      const Player& p = b.w.player(c.slot);
      if (o.name != player_name(b.w, p, b.self.side, 0) && o.name != player_name(b.w, p, b.self.side, 1) &&
          o.name != player_name(b.w, p, b.self.side, 2))
        return false;
      return o.nums.size() >= 2 && dir_ok(static_cast<int>(o.nums[1]), c.ang, c.dang + 2.0 * kDeg2Rad);
    }
  }
  return false;
}

/// Assigns objects to candidates preserving order (LCS over the compatibility relation).
std::vector<int> align(const Bounds& b, const std::vector<SeeObj>& objs, const std::vector<Candidate>& cands) {
  const std::size_t n = objs.size(), m = cands.size();
  std::vector<std::vector<int>> dp(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;) {
      int best = std::max(dp[i + 1][j], dp[i][j + 1]);
      if (compatible(b, objs[i], cands[j])) best = std::max(best, 1 + dp[i + 1][j + 1]);
      dp[i][j] = best;
    }
  std::vector<int> match(n, -1);
  std::size_t i = 0, j = 0;
  while (i < n && j < m) {
    if (compatible(b, objs[i], cands[j]) && dp[i][j] == 1 + dp[i + 1][j + 1]) {
      match[i] = static_cast<int>(j);
      ++i;
      ++j;
    } else if (dp[i][j] == dp[i + 1][j]) {
      ++i;
    } else {
      ++j;
    }
  }
  return match;
}

const char* kind_name(Kind k, bool close) {
  if (close) return "close";
  switch (k) {
    case Kind::Flag: return "flag";
    case Kind::Goal: return "goal";
    case Kind::Ball: return "ball";
    case Kind::Player: return "player";
    case Kind::Line: return "line";
  }
  return "?";
}

/// Every check of one object against its candidate (bounds of the logged state).
bool object_ok(const Bounds& b, const SeeObj& o, const Candidate& c, std::string* why) {
  auto fail = [&](const char* what) {
    if (why) *why = what;
    return false;
  };
  const bool close = o.name == "(F)" || o.name == "(G)" || o.name == "(B)" || o.name == "(P)";
  const double q = (c.kind == Kind::Flag || c.kind == Kind::Goal || c.kind == Kind::Line) ? b.w.sp.quantize_step_l
                                                                                          : b.w.sp.quantize_step;
  if (c.kind == Kind::Line) {
    if (o.nums.size() != 2) return fail("line fields");
    if (o.nums[0] < c.line_dmin - 1e-6 || o.nums[0] > c.line_dmax + 1e-6) return fail("line distance");
    const int dir = static_cast<int>(o.nums[1]);
    if (dir < c.line_dirmin || dir > c.line_dirmax) return fail("line direction");
    return true;
  }
  if (o.nums.size() < 2) return fail("fields");
  const double D = o.nums[0];
  const int dir = static_cast<int>(o.nums[1]);
  if (!dist_ok(D, c, q)) return fail("distance");
  if (!dir_ok(dir, c.ang, c.dang)) return fail("direction");
  if (close) return o.nums.size() == 2 ? true : fail("close fields");
  const PlayerType& t = b.type;
  switch (c.kind) {
    case Kind::Flag:
    case Kind::Goal:
    case Kind::Ball: {
      const double far = c.kind == Kind::Ball ? t.ball_vel_far_length : t.flag_chg_far_length;
      const double too = c.kind == Kind::Ball ? t.ball_vel_too_far_length : t.flag_chg_too_far_length;
      if (o.nums.size() == 2) return D > far ? true : fail("missing change values");
      if (o.nums.size() != 4) return fail("fields");
      if (!(D < too)) return fail("change values beyond range");
      return change_ok(b, c, D, o.nums[2], o.nums[3]) ? true : fail("change values");
    }
    case Kind::Player: {
      const Player& p = b.w.player(c.slot);
      const bool pointing = p.pointing(b.w.sp.point_to_duration);
      const std::string want_flag = p.tackle_cycles > 0 ? "t" : (kicked(p) ? "k" : "");
      if (o.name == "(p)") {
        if (!(D > t.team_far_length)) return fail("team unknown within range");
        return o.nums.size() == 2 ? true : fail("fields");
      }
      if (o.flags != want_flag) return fail("kick/tackle flag");
      const bool identified = o.name != player_name(b.w, p, b.self.side, 1);
      const std::size_t base = identified ? 6 : 2;
      if (o.nums.size() != base + (pointing ? 1 : 0)) return fail("fields");
      if (!identified) return D > t.unum_far_length ? true : fail("unum missing within range");
      if (!(D < t.unum_too_far_length)) return fail("unum beyond range");
      if (!change_ok(b, c, D, o.nums[2], o.nums[3])) return fail("change values");
      const double dp = (angle_delta(p.body) + angle_delta(b.self.body) + angle_delta(b.self.neck)) * kDeg2Rad + 1e-9;
      if (!dir_ok(static_cast<int>(o.nums[4]), normalize_rad(body_rad(p) - b.head), dp)) return fail("body");
      const double dh = dp + angle_delta(p.neck) * kDeg2Rad;
      if (!dir_ok(static_cast<int>(o.nums[5]), normalize_rad(body_rad(p) + neck_rad(p) - b.head), dh)) return fail("head");
      return true;
    }
    case Kind::Line: break;
  }
  return true;
}

std::string object_text(const SeeObj& o) {
  std::string s = "(";
  s += o.name;
  for (double v : o.nums) {
    s += ' ';
    append_num(s, v);
  }
  if (!o.flags.empty()) {
    s += ' ';
    s += o.flags;
  }
  s += ')';
  return s;
}

/// True when the server's information level for this object involves no random draw.
bool deterministic_level(const Bounds& b, const Candidate& c, const SeeObj& o) {
  if (c.kind == Kind::Line) return true;
  if (o.name == "(F)" || o.name == "(G)" || o.name == "(B)" || o.name == "(P)") return true;
  if (o.nums.empty()) return false;
  const double D = o.nums[0];
  const PlayerType& t = b.type;
  switch (c.kind) {
    case Kind::Flag:
    case Kind::Goal: return D <= t.flag_chg_far_length || D >= t.flag_chg_too_far_length;
    case Kind::Ball: return D <= t.ball_vel_far_length || D >= t.ball_vel_too_far_length;
    case Kind::Player: return D <= t.unum_far_length || D >= t.unum_too_far_length;
    case Kind::Line: break;
  }
  return true;
}

struct SeeResult {
  bool structure = true;
  bool all = true;
};

SeeResult check_see(World& w, int self_index, std::string_view recorded, SensorConformanceReport& r,
                    std::size_t max_examples) {
  SeeResult res;
  const Player& self = w.player(self_index);
  const double dhead = (angle_delta(self.body) + angle_delta(self.neck)) * kDeg2Rad + 1e-9;
  Bounds b{w, self, w.ptype(self_index), view_angle_deg(w, self) * kDeg2Rad * 0.5,
           body_rad(self) + neck_rad(self), dhead};
  const std::vector<Candidate> cands = candidates(b, self_index);
  const auto rec = parse_see(recorded);
  const std::string ours_text = see_message(w, self_index);
  const auto ours = parse_see(ours_text);
  auto example = [&](const std::string& s) {
    if (r.examples.size() < max_examples) r.examples.push_back(s);
  };
  if (!rec || !ours) {
    res.structure = res.all = false;
    example("unparsable see: " + std::string(recorded.substr(0, 80)));
    return res;
  }
  const std::vector<int> mr = align(b, *rec, cands);
  const std::vector<int> mo = align(b, *ours, cands);
  std::vector<int> rec_of(cands.size(), -1), ours_of(cands.size(), -1);
  for (std::size_t i = 0; i < mr.size(); ++i)
    if (mr[i] >= 0) rec_of[static_cast<std::size_t>(mr[i])] = static_cast<int>(i);
  for (std::size_t i = 0; i < mo.size(); ++i)
    if (mo[i] >= 0) ours_of[static_cast<std::size_t>(mo[i])] = static_cast<int>(i);

  // Recorded objects the model cannot explain.
  for (std::size_t i = 0; i < mr.size(); ++i) {
    if (mr[i] >= 0) continue;
    const SeeObj& o = (*rec)[i];
    const bool close = o.name == "(F)" || o.name == "(G)" || o.name == "(B)" || o.name == "(P)";
    std::string kind = close ? "close" : (o.name.rfind("(f", 0) == 0 ? "flag" : o.name.rfind("(g", 0) == 0 ? "goal"
                                          : o.name.rfind("(l", 0) == 0 ? "line" : o.name == "(b)" ? "ball" : "player");
    r.see_objects[kind].total += 1;
    res.structure = res.all = false;
    example("T" + std::to_string(w.time) + " p" + std::to_string(self_index) + " unexpected " + o.name);
  }
  for (std::size_t j = 0; j < cands.size(); ++j) {
    const Candidate& c = cands[j];
    const int ri = rec_of[j], oi = ours_of[j];
    const bool certain = c.view_certain || c.close_certain;
    if (ri < 0) {
      if (oi >= 0 && certain) {
        r.see_objects[kind_name(c.kind, false)].total += 1;  // missing from the recording
        res.structure = res.all = false;
        example("T" + std::to_string(w.time) + " p" + std::to_string(self_index) + " missing in record: " +
                (*ours)[static_cast<std::size_t>(oi)].name);
      }
      if (oi < 0 && certain) {
        r.see_objects[kind_name(c.kind, c.close_certain)].total += 1;
        res.structure = res.all = false;
        example("T" + std::to_string(w.time) + " p" + std::to_string(self_index) + " certain object absent: " +
                c.name + (c.slot >= 0 ? "slot " + std::to_string(c.slot) : ""));
      }
      continue;
    }
    const SeeObj& ro = (*rec)[static_cast<std::size_t>(ri)];
    const bool close = ro.name == "(F)" || ro.name == "(G)" || ro.name == "(B)" || ro.name == "(P)";
    ConformanceCount& cnt = r.see_objects[kind_name(c.kind, close)];
    cnt.total += 1;
    std::string why;
    bool ok = object_ok(b, ro, c, &why);
    if (!ok) {
      std::string detail;
      for (double v : ro.nums) {
        detail += ' ';
        append_num(detail, v);
      }
      detail += " flags '" + ro.flags + "' | true d " + fmt_num(c.d) + " +-" + fmt_num(c.dd) + " dir " +
                fmt_num(c.ang * kRad2Deg) + " +-" + fmt_num(c.dang * kRad2Deg);
      if (c.kind == Kind::Line)
        detail += " line d [" + fmt_num(c.line_dmin) + "," + fmt_num(c.line_dmax) + "] dir [" +
                  std::to_string(c.line_dirmin) + "," + std::to_string(c.line_dirmax) + "]";
      if (c.slot >= 0) detail += " state " + std::to_string(w.player(c.slot).state);
      example("T" + std::to_string(w.time) + "/" + std::to_string(w.stoppage_time) + " p" + std::to_string(self_index) +
              " recorded " + ro.name + ": " + why + ":" + detail);
    }
    if (oi < 0) {
      // We did not produce it: fine only where visibility is uncertain.
      if (certain) {
        ok = false;
        res.structure = false;
        example("T" + std::to_string(w.time) + " p" + std::to_string(self_index) + " we miss " + ro.name);
      }
    } else {
      const SeeObj& oo = (*ours)[static_cast<std::size_t>(oi)];
      std::string why2;
      if (!object_ok(b, oo, c, &why2)) {
        ok = false;
        example("T" + std::to_string(w.time) + " p" + std::to_string(self_index) + " ours " + oo.name + ": " + why2);
      }
      const bool oclose = oo.name == "(F)" || oo.name == "(G)" || oo.name == "(B)" || oo.name == "(P)";
      if (oclose != close && certain) res.structure = false;
      // Where the information level is not random, the texts must be identical (up to the
      // rounding box, which the exactness figure shows).
      if (oclose == close && deterministic_level(b, c, ro)) {
        ConformanceCount& ex = r.see_objects_exact[kind_name(c.kind, close)];
        ex.total += 1;
        if (object_text(oo) == object_text(ro)) {
          ex.match += 1;
        } else {
          example("T" + std::to_string(w.time) + " p" + std::to_string(self_index) + " not identical: recorded " +
                  object_text(ro) + " ours " + object_text(oo));
        }
      }
    }
    if (ok) {
      cnt.match += 1;
    } else {
      res.all = false;
    }
  }
  for (std::size_t i = 0; i < mo.size(); ++i) {
    if (mo[i] >= 0) continue;
    res.structure = res.all = false;
    example("T" + std::to_string(w.time) + " p" + std::to_string(self_index) + " ours unexplained " + (*ours)[i].name);
  }
  if (!res.structure) res.all = false;
  return res;
}

// ---- sense_body ---------------------------------------------------------------------------

bool check_sense_body(const World& w, int index, std::string_view recorded, SensorConformanceReport& r,
                      std::size_t max_examples) {
  const std::string ours = sense_body_message(w, index);
  const Player& p = w.player(index);
  bool all = true;
  auto field = [&](const char* name, bool ok) {
    ConformanceCount& c = r.sense_fields[name];
    c.total += 1;
    if (ok) {
      c.match += 1;
    } else {
      all = false;
      if (r.examples.size() < max_examples)
        r.examples.push_back("T" + std::to_string(w.time) + " p" + std::to_string(index) + " sense_body " + name +
                             ": recorded (" + std::string(group(recorded, name).value_or("?")) + ") ours (" +
                             std::string(group(ours, name).value_or("?")) + ")");
    }
  };
  auto same = [&](const char* name) {
    const auto a = group(recorded, name), o = group(ours, name);
    field(name, a && o && *a == *o);
  };
  for (const char* n : {"view_mode", "stamina", "kick", "dash", "turn", "say", "turn_neck", "catch", "move",
                        "change_view", "change_focus", "focus", "collision", "focus_point"})
    same(n);
  {  // speed: |v| quantised to 0.01, direction truncated relative to the head
    const auto g = group(recorded, "speed");
    const std::vector<double> v = g ? numbers(*g) : std::vector<double>{};
    bool ok = v.size() == 2;
    if (ok) {
      const double dv = std::sqrt(2.0) * 5e-5 + 1e-9;
      const double sp = p.vel.r();
      ok = v[0] >= quantize(std::max(0.0, sp - dv), 0.01) - 1e-9 && v[0] <= quantize(sp + dv, 0.01) + 1e-9;
      if (sp > dv) {
        const double a = normalize_rad(th(p.vel) - body_rad(p) - neck_rad(p));
        const double da = std::asin(std::min(1.0, dv / sp)) + (angle_delta(p.body) + angle_delta(p.neck)) * kDeg2Rad;
        ok = ok && dir_in_range(static_cast<int>(v[1]), a, da, false);
      }
    }
    field("speed", ok);
  }
  {
    const auto g = group(recorded, "head_angle");
    const std::vector<double> v = g ? numbers(*g) : std::vector<double>{};
    const double dn = angle_delta(p.neck);
    const int lo = static_cast<int>(p.neck - dn), hi = static_cast<int>(p.neck + dn);
    field("head_angle", v.size() == 1 && v[0] >= lo && v[0] <= hi);
  }
  {  // arm: the log gives the count and whether the player points
    const auto a = group(recorded, "arm"), o = group(ours, "arm");
    bool ok = a && o;
    if (ok) {
      const std::string as = "(x " + std::string(*a) + ")", os = "(x " + std::string(*o) + ")";
      const auto rc = group(as, "count"), oc = group(os, "count");
      const auto rt = group(as, "target"), ot = group(os, "target");
      ok = rc && oc && *rc == *oc && rt && ot && ((*rt == "0 0") == (*ot == "0 0"));
    }
    field("arm", ok);
  }
  {  // tackle: count exact, expiry known only as zero / non-zero
    const auto a = group(recorded, "tackle");
    const std::vector<double> v = a ? numbers(*a) : std::vector<double>{};
    field("tackle", v.size() == 2 && v[1] == p.counters.tackle && ((v[0] > 0) == (p.tackle_cycles > 0)));
  }
  {  // foul: charged cycles known only as zero / non-zero; card exact
    const auto a = group(recorded, "foul");
    bool ok = false;
    if (a) {
      const std::string s(*a);
      const std::string wrapped = "(x " + s + ")";
      const auto ch = group(wrapped, "charged"), cd = group(wrapped, "card");
      const std::string want = p.red_card ? "red" : (p.yellow_cards > 0 ? "yellow" : "none");
      ok = ch && cd && ((std::atoi(std::string(*ch).c_str()) > 0) == (p.foul_cycles > 0)) && *cd == want;
    }
    field("foul", ok);
  }
  return all;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = text.find('\n', i);
    if (j == std::string_view::npos) j = text.size();
    std::string_view line = text.substr(i, j - i);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    out.push_back(line);
    i = j + 1;
  }
  return out;
}

}  // namespace

World world_from_rcg(const log::Game& game, std::size_t frame_index, std::uint32_t seed) {
  Context ctx = make_context(game);
  ctx.base.rng_sensor = Rng(seed);
  if (frame_index < game.frames.size()) {
    load_frame(ctx.base, game.frames[frame_index], later_states(game, frame_index, ctx.base.sp.tackle_cycles));
  }
  return ctx.base;
}

SensorConformanceReport check_sensor_conformance(const log::Game& game,
                                                 const std::vector<TranscriptText>& transcripts,
                                                 std::size_t max_examples) {
  SensorConformanceReport r;
  Context ctx = make_context(game);
  std::map<std::pair<int, int>, std::size_t> frame_at;
  for (std::size_t i = 0; i < game.frames.size(); ++i)
    frame_at.emplace(std::make_pair(game.frames[i].cycle, game.frames[i].stoppage), i);

  const int tackle_cycles = ctx.base.sp.tackle_cycles;
  auto next_of = [&game, tackle_cycles](std::size_t i) { return later_states(game, i, tackle_cycles); };
  for (const TranscriptText& t : transcripts) {
    int self = -1;
    std::map<int, int> occurrences;  // sense_body count per cycle
    long current = -1;
    int current_cycle = -1;
    for (std::string_view line : split_lines(t.text)) {
      const std::size_t t1 = line.find('\t');
      if (t1 == std::string_view::npos) continue;
      const std::size_t t2 = line.find('\t', t1 + 1);
      if (t2 == std::string_view::npos) continue;
      if (line.substr(t1 + 1, t2 - t1 - 1) != "S2C") continue;
      const std::string_view msg = line.substr(t2 + 1);
      if (msg.rfind("(init ", 0) == 0 && self < 0) {
        char side = 0;
        int unum = 0;
        if (std::sscanf(std::string(msg).c_str(), "(init %c %d", &side, &unum) == 2 && unum >= 1 && unum <= 11) {
          self = player_index(side == 'r' ? kRight : kLeft, unum);
          r.players += 1;
        }
        continue;
      }
      if (self < 0) continue;
      if (msg.rfind("(sense_body ", 0) == 0) {
        const int cycle = std::atoi(std::string(msg.substr(12, 8)).c_str());
        const int k = occurrences[cycle]++;
        const auto it = frame_at.find({cycle, k});
        current_cycle = cycle;
        if (it == frame_at.end()) {
          current = -1;
          r.skipped_no_state += 1;
          continue;
        }
        current = static_cast<long>(it->second);
        load_frame(ctx.base, game.frames[it->second], next_of(it->second));
        r.sense_body.total += 1;
        if (check_sense_body(ctx.base, self, msg, r, max_examples)) r.sense_body.match += 1;
        r.sense_body_exact.total += 1;
        if (sense_body_message(ctx.base, self) == msg) r.sense_body_exact.match += 1;
      } else if (msg.rfind("(see ", 0) == 0) {
        const int cycle = std::atoi(std::string(msg.substr(5, 8)).c_str());
        if (current < 0 || cycle != current_cycle) {
          r.skipped_no_state += 1;
          continue;
        }
        load_frame(ctx.base, game.frames[static_cast<std::size_t>(current)], next_of(static_cast<std::size_t>(current)));
        r.see.total += 1;
        const SeeResult s = check_see(ctx.base, self, msg, r, max_examples);
        r.see_structure.total += 1;
        if (s.structure) r.see_structure.match += 1;
        if (s.all) r.see.match += 1;
      }
    }
  }
  return r;
}

namespace {

Result<std::string> read_maybe_gz(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return tl::make_unexpected(Error{path, 0, "cannot open"});
  std::string out;
  char buf[1 << 16];
  while (true) {
    const int n = gzread(f, buf, sizeof buf);
    if (n < 0) {
      gzclose(f);
      return tl::make_unexpected(Error{path, out.size(), "read error"});
    }
    if (n == 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  gzclose(f);
  return out;
}

}  // namespace

Result<SensorConformanceReport> check_sensor_conformance_dir(const std::string& dir, std::size_t max_examples) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<std::string> names;
  std::string rcg;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.find(".rcg") != std::string::npos) rcg = e.path().string();
    if (n.rfind("player", 0) == 0 && n.find(".txt") != std::string::npos) names.push_back(e.path().string());
  }
  if (ec) return tl::make_unexpected(Error{dir, 0, "cannot list directory: " + ec.message()});
  if (rcg.empty()) return tl::make_unexpected(Error{dir, 0, "no .rcg file"});
  std::sort(names.begin(), names.end());
  auto game = log::read_rcg(rcg);
  if (!game) return tl::make_unexpected(game.error());
  std::vector<TranscriptText> ts;
  for (const std::string& n : names) {
    auto text = read_maybe_gz(n);
    if (!text) return tl::make_unexpected(text.error());
    ts.push_back({fs::path(n).filename().string(), std::move(*text)});
  }
  return check_sensor_conformance(*game, ts, max_examples);
}

std::string format_sensor_conformance(const SensorConformanceReport& r) {
  std::string s;
  char buf[200];
  auto row = [&](const std::string& name, const ConformanceCount& c) {
    std::snprintf(buf, sizeof buf, "  %-22s %8ld / %8ld  %7.3f%%\n", name.c_str(), c.match, c.total, 100.0 * c.fraction());
    s += buf;
  };
  std::snprintf(buf, sizeof buf, "sensor conformance: %ld player transcripts, %ld messages without a logged state\n",
                r.players, r.skipped_no_state);
  s += buf;
  s += "messages:\n";
  row("sense_body", r.sense_body);
  row("see (all objects)", r.see);
  row("see structure", r.see_structure);
  s += "see objects by kind:\n";
  for (const auto& [k, v] : r.see_objects) row(k, v);
  row("all objects", r.objects_total());
  s += "byte-identical to our generator (sense_body message; see objects at deterministic levels):\n";
  row("sense_body text", r.sense_body_exact);
  for (const auto& [k, v] : r.see_objects_exact) row(k, v);
  s += "sense_body fields:\n";
  for (const auto& [k, v] : r.sense_fields) row(k, v);
  if (!r.examples.empty()) {
    s += "first differences (mismatches, then texts not byte-identical):\n";
    for (const std::string& e : r.examples) s += "  " + e + "\n";
  }
  return s;
}

}  // namespace gliders::sim
