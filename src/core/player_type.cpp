// Heterogeneous player types: generation (spec 6.1), messages, derived quantities.
#include "gliders/core/player_type.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>

#include "gliders/core/sexp.h"
#include "param_numfmt.h"

namespace gliders {

namespace {

constexpr double kEps = 1e-10;
// Largest distance on the pitch (105 x 68): the observation lengths of every type (spec 6.2).
const double kMaxPitchDistance = std::sqrt(105.0 * 105.0 + 68.0 * 68.0);

void set_observation_defaults(PlayerType& t, const ServerParams& sp) {
  t.unum_far_length = 20.0;
  t.unum_too_far_length = 40.0;
  t.team_far_length = kMaxPitchDistance;
  t.team_too_far_length = kMaxPitchDistance;
  t.player_max_observation_length = kMaxPitchDistance;
  t.ball_vel_far_length = 20.0;
  t.ball_vel_too_far_length = 40.0;
  t.ball_max_observation_length = kMaxPitchDistance;
  t.flag_chg_far_length = 20.0;
  t.flag_chg_too_far_length = 40.0;
  t.flag_max_observation_length = kMaxPitchDistance;
  t.dist_noise_rate = sp.dist_noise_rate;
  t.focus_dist_noise_rate = sp.focus_dist_noise_rate;
  t.land_dist_noise_rate = sp.land_dist_noise_rate;
  t.land_focus_dist_noise_rate = sp.land_focus_dist_noise_rate;
}

// The server's delta(min, max): no draw for an empty range, swapped bounds, otherwise one
// uniform_real_distribution<double> draw (two 32-bit outputs with libstdc++).
class Delta {
 public:
  explicit Delta(std::uint32_t seed) : engine_(seed) {}
  double operator()(double lo, double hi) {
    if (lo == hi) return lo;
    if (lo > hi) std::swap(lo, hi);
    return std::uniform_real_distribution<double>(lo, hi)(engine_);
  }

 private:
  std::mt19937 engine_;
};

// One trial of the generator; false when a trade-off left its range (the remaining draws of
// the trial are skipped, as in the server).
bool trial(PlayerType& t, const ServerParams& sp, const PlayerParams& pp, Delta& delta) {
  double d = delta(pp.player_speed_max_delta_min, pp.player_speed_max_delta_max);
  t.player_speed_max = sp.player_speed_max + d;
  if (t.player_speed_max <= 0.0) return false;
  t.stamina_inc_max = sp.stamina_inc_max + d * pp.stamina_inc_max_delta_factor;
  if (t.stamina_inc_max <= 0.0) return false;

  d = delta(pp.player_decay_delta_min, pp.player_decay_delta_max);
  t.player_decay = sp.player_decay + d;
  if (t.player_decay <= 0.0) return false;
  t.inertia_moment = sp.inertia_moment + d * pp.inertia_moment_delta_factor;
  if (t.inertia_moment < 0.0) return false;

  d = delta(pp.dash_power_rate_delta_min, pp.dash_power_rate_delta_max);
  t.dash_power_rate = sp.dash_power_rate + d;
  if (t.dash_power_rate <= 0.0) return false;
  t.player_size = sp.player_size + d * pp.player_size_delta_factor;
  if (t.player_size <= 0.0) return false;

  // The newer trade-off overwrites dash_power_rate and stamina_inc_max set above.
  d = delta(pp.new_dash_power_rate_delta_min, pp.new_dash_power_rate_delta_max);
  t.dash_power_rate = sp.dash_power_rate + d;
  if (t.dash_power_rate <= 0.0) return false;
  t.stamina_inc_max = sp.stamina_inc_max + d * pp.new_stamina_inc_max_delta_factor;
  if (t.stamina_inc_max <= 0.0) return false;

  d = delta(pp.kickable_margin_delta_min, pp.kickable_margin_delta_max);
  t.kickable_margin = sp.kickable_margin + d;
  if (t.kickable_margin <= 0.0) return false;
  t.kick_rand = sp.kick_rand + d * pp.kick_rand_delta_factor;
  if (t.kick_rand < 0.0) return false;

  d = delta(pp.extra_stamina_delta_min, pp.extra_stamina_delta_max);
  t.extra_stamina = sp.extra_stamina + d;
  if (t.extra_stamina < 0.0) return false;
  t.effort_max = sp.effort_init + d * pp.effort_max_delta_factor;
  t.effort_min = sp.effort_min + d * pp.effort_min_delta_factor;
  if (t.effort_max <= 0.0 || t.effort_min <= 0.0) return false;

  d = delta(pp.kick_power_rate_delta_min, pp.kick_power_rate_delta_max);
  t.kick_power_rate = sp.kick_power_rate + d;
  t.foul_detect_probability = sp.foul_detect_probability + d * pp.foul_detect_probability_delta_factor;

  t.catchable_area_l_stretch = delta(pp.catchable_area_l_stretch_min, pp.catchable_area_l_stretch_max);

  set_observation_defaults(t, sp);

  // Accept only types whose full-effort terminal speed lies in (speed_max_min, speed_max].
  const double terminal = sp.maxpower * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
  return sp.player_speed_max_min - kEps < terminal && terminal < t.player_speed_max + kEps;
}

}  // namespace

PlayerType PlayerType::default_type(const ServerParams& sp) {
  PlayerType t;
  t.id = 0;
  t.player_speed_max = sp.player_speed_max;
  t.stamina_inc_max = sp.stamina_inc_max;
  t.player_decay = sp.player_decay;
  t.inertia_moment = sp.inertia_moment;
  t.dash_power_rate = sp.dash_power_rate;
  t.player_size = sp.player_size;
  t.kickable_margin = sp.kickable_margin;
  t.kick_rand = sp.kick_rand;
  t.extra_stamina = sp.extra_stamina;
  t.effort_max = sp.effort_init;
  t.effort_min = sp.effort_min;
  t.kick_power_rate = sp.kick_power_rate;
  t.foul_detect_probability = sp.foul_detect_probability;
  t.catchable_area_l_stretch = 1.0;
  set_observation_defaults(t, sp);
  return t;
}

std::vector<PlayerType> generate_player_types(const ServerParams& sp, const PlayerParams& pp,
                                              std::uint32_t seed) {
  constexpr int kMaxTrials = 1000;
  std::vector<PlayerType> types;
  const int n = std::max(pp.player_types, 1);
  types.reserve(static_cast<std::size_t>(n));
  types.push_back(PlayerType::default_type(sp));
  // One engine for all types, created in id order (the server's static engine).
  Delta delta(seed);
  for (int id = 1; id < n; ++id) {
    PlayerType t;
    bool ok = false;
    for (int k = 0; k < kMaxTrials && !ok; ++k) ok = trial(t, sp, pp, delta);
    if (!ok) t = PlayerType::default_type(sp);
    t.id = id;
    types.push_back(t);
  }
  return types;
}

std::vector<PlayerType> generate_player_types(const ServerParams& sp, const PlayerParams& pp) {
  return generate_player_types(sp, pp, static_cast<std::uint32_t>(pp.random_seed));
}

std::string player_type_message(const PlayerType& t, int protocol) {
  std::string out = "(player_type (id " + std::to_string(t.id) + ")";
#define GLIDERS_PT_WRITE(name, ver)                          \
  if ((ver) <= protocol) {                                   \
    out += "(" #name " ";                                    \
    append_num(out, t.name);                                 \
    out += ')';                                              \
  }
  GLIDERS_PLAYER_TYPE_FIELDS(GLIDERS_PT_WRITE)
#undef GLIDERS_PT_WRITE
  out += ')';
  return out;
}

Result<PlayerType> parse_player_type_message(std::string_view message, const ServerParams& sp,
                                             Warnings* warnings) {
  const std::string where = "player_type message";
  auto doc = sexp::parse(message, where);
  if (!doc) return tl::unexpected(doc.error());
  if (doc->size() != 1) return fail(where, 0, "expected exactly one expression");
  const sexp::View top = (*doc)[0];
  if (!top.is_list() || top.head() != "player_type") return fail(where, top.offset(), "expected (player_type ...)");
  PlayerType t = PlayerType::default_type(sp);
  bool have_id = false;
  bool first = true;
  for (sexp::View item : top) {
    if (first) {
      first = false;
      continue;
    }
    if (!item.is_list() || item.size() != 2 || !item[0].is_atom() || !item[1].is_atom())
      return fail(where, item.offset(), "expected (NAME NUMBER)");
    const std::string_view name = item[0].text();
    const std::string_view text = item[1].text();
    if (name == "id") {
      auto v = item[1].as_int();
      if (!v || *v < 0) return fail(where, item[1].offset(), "bad player type id '" + std::string(text) + "'");
      t.id = static_cast<int>(*v);
      have_id = true;
      continue;
    }
    auto v = item[1].as_double();
    if (!v) return fail(where, item[1].offset(), "parameter " + std::string(name) + ": bad double value '" + std::string(text) + "'");
    bool known = false;
#define GLIDERS_PT_READ(field, ver) \
  if (!known && name == #field) {   \
    t.field = *v;                   \
    known = true;                   \
  }
    GLIDERS_PLAYER_TYPE_FIELDS(GLIDERS_PT_READ)
#undef GLIDERS_PT_READ
    if (!known && warnings) warnings->push_back(where + ": unknown item '" + std::string(name) + "' ignored");
  }
  if (!have_id) return fail(where, top.offset(), "missing (id N)");
  return t;
}

// ---- derived quantities -------------------------------------------------------------------

double PlayerType::kickable_area(const ServerParams& sp) const {
  return player_size + kickable_margin + sp.ball_size;
}

double PlayerType::max_catchable_length(const ServerParams& sp) const {
  return sp.catchable_area_l * catchable_area_l_stretch;
}

double PlayerType::reliable_catchable_length(const ServerParams& sp) const {
  return (2.0 - catchable_area_l_stretch) * sp.catchable_area_l;
}

double PlayerType::real_speed_max(const ServerParams& sp) const {
  const double accel = sp.max_dash_power * dash_power_rate * effort_max;
  if (player_decay >= 1.0) return player_speed_max;  // no decay loss: only the cap limits
  return std::min(player_speed_max, accel / (1.0 - player_decay));
}

double PlayerType::dash_power_to_keep_max_speed(const ServerParams& sp, double effort) const {
  const double power = player_speed_max * (1.0 - player_decay) / (effort * dash_power_rate);
  return std::min(power, sp.max_dash_power);
}

double PlayerType::sustainable_speed(const ServerParams& sp) const {
  if (player_decay >= 1.0) return real_speed_max(sp);
  const double speed = stamina_inc_max * dash_power_rate * effort_max / (1.0 - player_decay);
  return std::min(real_speed_max(sp), speed);
}

double PlayerType::stamina_drain_at_max_speed(const ServerParams& sp) const {
  return dash_power_to_keep_max_speed(sp, effort_max) - stamina_inc_max;
}

int PlayerType::cycles_to_reach_max_speed(const ServerParams& sp) const {
  // Speed after n full dashes from rest: a*(1-decay^n)/(1-decay). Solve for the first n with
  // speed >= target - 0.01.
  const double accel = sp.max_dash_power * dash_power_rate * effort_max;
  const double target = real_speed_max(sp);
  if (!(accel > 0.0) || player_decay <= 0.0 || player_decay >= 1.0) return 1;
  const double remaining = 1.0 - (target - 0.01) * (1.0 - player_decay) / accel;
  if (remaining <= 0.0) return 1;
  return std::max(1, static_cast<int>(std::ceil(std::log(remaining) / std::log(player_decay))));
}

std::vector<double> PlayerType::dash_distance_table(const ServerParams& sp, int n) const {
  std::vector<double> table;
  if (n <= 0) return table;
  table.reserve(static_cast<std::size_t>(n));
  double speed = 0.0;
  double dist = 0.0;
  double stamina = sp.stamina_max;
  double effort = effort_max;
  double recovery = 1.0;
  for (int k = 0; k < n; ++k) {
    double power = sp.max_dash_power;
    double accel = power * dash_power_rate * effort;
    if (speed + accel > player_speed_max) {  // the last dash of the ramp only tops up
      accel = player_speed_max - speed;
      power = std::min(sp.max_dash_power, accel / (dash_power_rate * effort));
    }
    speed += accel;
    dist += speed;
    table.push_back(dist);
    speed *= player_decay;
    // Stamina after this dash, then the per-step updates of spec 5 (no capacity limit).
    stamina = std::max(0.0, stamina - power);
    if (stamina <= sp.recover_dec_thr * sp.stamina_max && recovery > sp.recover_min)
      recovery = std::max(recovery - sp.recover_dec, sp.recover_min);
    if (stamina <= sp.effort_dec_thr * sp.stamina_max && effort > effort_min)
      effort = std::max(effort - sp.effort_dec, effort_min);
    if (stamina >= sp.effort_inc_thr * sp.stamina_max && effort < effort_max)
      effort = std::min(effort + sp.effort_inc, effort_max);
    stamina = std::min(stamina + recovery * stamina_inc_max, sp.stamina_max);
    if (stamina <= 0.0) break;
  }
  return table;
}

int PlayerType::cycles_to_cover_distance(const ServerParams& sp, double distance) const {
  if (distance <= 0.001) return 0;
  const std::vector<double> table = dash_distance_table(sp, 50);
  auto it = std::lower_bound(table.begin(), table.end(), distance - 0.001);
  if (it != table.end()) return static_cast<int>(it - table.begin()) + 1;
  const double rest = distance - table.back();
  return static_cast<int>(table.size()) + static_cast<int>(std::ceil(rest / real_speed_max(sp)));
}

}  // namespace gliders
