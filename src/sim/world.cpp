// World set-up and bookkeeping: play-mode names, connection/parking of player slots, full
// recovery, substitutions and the automatic type assignment (spec §3.6, §5, §6.3).
#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#include "gliders/sim/world.h"

namespace gliders::sim {

namespace {
constexpr std::array<std::string_view, kPlayModeCount> kModeNames = {
    "", "before_kick_off", "time_over", "play_on", "kick_off_l", "kick_off_r", "kick_in_l",
    "kick_in_r", "free_kick_l", "free_kick_r", "corner_kick_l", "corner_kick_r", "goal_kick_l",
    "goal_kick_r", "goal_l", "goal_r", "drop_ball", "offside_l", "offside_r", "penalty_kick_l",
    "penalty_kick_r", "first_half_over", "pause", "human_judge", "foul_charge_l",
    "foul_charge_r", "foul_push_l", "foul_push_r", "foul_multiple_attack_l",
    "foul_multiple_attack_r", "foul_ballout_l", "foul_ballout_r", "back_pass_l", "back_pass_r",
    "free_kick_fault_l", "free_kick_fault_r", "catch_fault_l", "catch_fault_r",
    "indirect_free_kick_l", "indirect_free_kick_r", "penalty_setup_l", "penalty_setup_r",
    "penalty_ready_l", "penalty_ready_r", "penalty_taken_l", "penalty_taken_r",
    "penalty_miss_l", "penalty_miss_r", "penalty_score_l", "penalty_score_r",
    "illegal_defense_l", "illegal_defense_r"};
}  // namespace

std::string_view play_mode_name(PlayMode m) {
  const int i = static_cast<int>(m);
  return (i >= 0 && i < kPlayModeCount) ? kModeNames[static_cast<std::size_t>(i)] : std::string_view{};
}

std::optional<PlayMode> play_mode_from_name(std::string_view name) {
  if (name.empty()) return std::nullopt;
  for (int i = 1; i < kPlayModeCount; ++i)
    if (kModeNames[static_cast<std::size_t>(i)] == name) return static_cast<PlayMode>(i);
  return std::nullopt;
}

bool is_stoppage_mode(PlayMode m) {
  switch (m) {
    case PlayMode::AfterGoal_l: case PlayMode::AfterGoal_r:
    case PlayMode::OffSide_l: case PlayMode::OffSide_r:
    case PlayMode::IllegalDefense_l: case PlayMode::IllegalDefense_r:
    case PlayMode::FoulCharge_l: case PlayMode::FoulCharge_r:
    case PlayMode::FoulPush_l: case PlayMode::FoulPush_r:
    case PlayMode::BackPass_l: case PlayMode::BackPass_r:
    case PlayMode::FreeKickFault_l: case PlayMode::FreeKickFault_r:
    case PlayMode::CatchFault_l: case PlayMode::CatchFault_r:
      return true;
    default:
      return false;
  }
}

bool is_kick_forbidden_mode(PlayMode m) {
  return m == PlayMode::BeforeKickOff || m == PlayMode::TimeOver || is_stoppage_mode(m);
}

bool is_penalty_mode(PlayMode m) {
  const int i = static_cast<int>(m);
  return m == PlayMode::PK_l || m == PlayMode::PK_r || (i >= 40 && i <= 49);
}

Vec2 parking_position(int index) {
  const double side = side_of_index(index);
  return {-3.0 * unum_of_index(index) * side, -37.0};
}

void init_world(World& w, const ServerParams& sp, const PlayerParams& pp,
                const std::array<PlayerType, kMaxPlayerTypes>* types, std::uint64_t seed) {
  w = World{};
  w.sp = sp;
  w.pp = pp;
  w.seed = seed;
  w.num_types = std::clamp(pp.player_types, 1, kMaxPlayerTypes);
  if (types) {
    w.types = *types;
  } else {
    std::uint32_t type_seed = pp.random_seed >= 0 ? static_cast<std::uint32_t>(pp.random_seed)
                                                  : static_cast<std::uint32_t>(seed);
    if (pp.random_seed < 0) w.pp.random_seed = static_cast<int>(type_seed & 0x7fffffff);
    auto gen = generate_player_types(sp, w.pp, type_seed);
    for (std::size_t i = 0; i < gen.size() && i < w.types.size(); ++i) w.types[i] = gen[i];
    w.num_types = std::min<int>(static_cast<int>(gen.size()), kMaxPlayerTypes);
  }
  w.rng_physics = Rng::derive(seed, "physics");
  w.rng_shuffle = Rng::derive(seed, "shuffle");
  w.rng_referee = Rng::derive(seed, "referee");
  w.rng_sensor = Rng::derive(seed, "sensor");
  for (int i = 0; i < kNumPlayers; ++i) {
    Player& p = w.players[static_cast<std::size_t>(i)];
    p.side = side_of_index(i);
    p.unum = unum_of_index(i);
    p.pos = parking_position(i);
    // Both sides start facing 0 (recorded: rcssserver 19 shows every right player, connected or
    // not, moved or not, with body 0 before the kick-off).
    p.body = p.pending_body = 0.0;
    p.arm_timer = sp.point_to_duration;
    p.stamina = sp.stamina_max;
    p.effort = w.types[0].effort_max;
    p.recovery = 1.0;
    p.capacity = sp.stamina_capacity;
  }
  w.teams[0].score = sp.start_goal_l;
  w.teams[1].score = sp.start_goal_r;
  // Wind (§3.3).
  if (sp.wind_none) {
    w.wind = {};
    w.wind_rand = 0.0;
  } else if (sp.wind_random) {
    // Argument order of the server's polar(drand, drand) call: GCC evaluates right to left.
    const double dir = w.rng_physics.drand(-kPi, kPi);
    const double force = w.rng_physics.drand(0.0, 100.0);
    w.wind = Vec2::polar(force, dir * kRad2Deg);
    w.wind_rand = w.rng_physics.drand(0.0, 0.5);
  } else {
    w.wind = Vec2::polar(sp.wind_force, sp.wind_dir);
    w.wind_rand = sp.wind_rand;
  }
  w.mode = PlayMode::BeforeKickOff;
  w.time = 0;
  w.stoppage_time = 0;
}

void recover_all(World& w, int index) {
  Player& p = w.player(index);
  p.stamina = w.sp.stamina_max;
  p.recovery = 1.0;
  p.effort = w.ptype(index).effort_max;
  p.capacity = w.sp.stamina_capacity;
}

void connect_player(World& w, int index, bool goalie, double version) {
  Player& p = w.player(index);
  p.connected = true;
  p.enabled = true;
  p.goalie = goalie;
  p.version = version;
  p.pos = parking_position(index);
  p.vel = p.acc = {};
  p.body = p.pending_body = 0.0;  // as init_world: 0 on both sides
  p.neck = p.pending_neck = 0.0;
  p.view_width = ViewWidth::Normal;
  p.view_quality = ViewQuality::High;
  p.synch_see = version >= 18.0;
  p.state = state::kStand | (goalie ? state::kGoalie : 0u);
  p.arm_timer = w.sp.point_to_duration;
  recover_all(w, index);
}

void disable_player(World& w, int index) {
  Player& p = w.player(index);
  p.enabled = false;
  p.connected = false;
  p.pos = parking_position(index);
  p.vel = p.acc = {};
  p.state &= (state::kDiscard | state::kRedCard);
  if (w.ball_catcher == index) w.ball_catcher = -1;
}

void substitute_player(World& w, int index, int type) {
  Player& p = w.player(index);
  Team& team = w.teams[static_cast<std::size_t>(team_of_side(p.side))];
  if (p.type >= 0 && p.type < kMaxPlayerTypes && team.type_used[static_cast<std::size_t>(p.type)] > 0)
    --team.type_used[static_cast<std::size_t>(p.type)];
  p.type = type;
  ++team.type_used[static_cast<std::size_t>(type)];
  recover_all(w, index);
  p.state &= (state::kStand | state::kGoalie | state::kDiscard);
  p.yellow_cards = 0;
  p.red_card = false;
}

void change_to_goalie(World& w, int index) {
  Player& p = w.player(index);
  p.goalie = true;
  p.enabled = true;
  p.state = state::kStand | state::kGoalie;  // as the server's setEnable: other bits dropped
}

std::vector<int> assign_player_types(World& w, Side side) {
  std::vector<int> changed;
  if (w.pp.allow_mult_default_type) return changed;
  if (w.sp.nr_normal_halfs + w.sp.nr_extra_halfs == 0) return changed;
  const int base = side == kRight ? kTeamSize : 0;
  // Order: goalie first, then the others in unum order.
  std::vector<int> order;
  for (int u = 0; u < kTeamSize; ++u)
    if (w.players[static_cast<std::size_t>(base + u)].goalie) order.push_back(base + u);
  for (int u = 0; u < kTeamSize; ++u)
    if (!w.players[static_cast<std::size_t>(base + u)].goalie) order.push_back(base + u);
  Team& team = w.teams[static_cast<std::size_t>(team_of_side(side))];
  // Explicitly substituted players keep their type (unless over-used); everybody else is
  // handed the lowest type still available, in the order above.
  std::array<int, kMaxPlayerTypes> count{};
  std::vector<bool> keep(order.size(), false);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Player& p = w.player(order[k]);
    if (!p.connected || !p.substituted) continue;
    if (count[static_cast<std::size_t>(p.type)] < w.pp.pt_max || p.type == 0) {
      keep[k] = true;
      ++count[static_cast<std::size_t>(p.type)];
    }
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int i = order[k];
    Player& p = w.player(i);
    if (!p.connected || keep[k]) continue;
    int chosen = 0;
    for (int t = 0; t < w.num_types; ++t)
      if (count[static_cast<std::size_t>(t)] < w.pp.pt_max) { chosen = t; break; }
    ++count[static_cast<std::size_t>(chosen)];
    if (chosen == p.type) continue;
    substitute_player(w, i, chosen);
    changed.push_back(i);
  }
  team.type_used = count;
  return changed;
}

namespace {
struct Hasher {
  std::uint64_t h = 1469598103934665603ULL;
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) { h ^= c[i]; h *= 1099511628211ULL; }
  }
  void d(double v) { const auto u = std::bit_cast<std::uint64_t>(v); bytes(&u, sizeof u); }
  void i(std::int64_t v) { bytes(&v, sizeof v); }
  void v(Vec2 x) { d(x.x); d(x.y); }
  void rng(const Rng& r) {
    Rng copy = r;  // the next outputs identify the engine state
    for (int k = 0; k < 4; ++k) i(copy.engine()());
  }
};
}  // namespace

std::uint64_t world_hash(const World& w) {
  Hasher h;
  h.v(w.ball.pos); h.v(w.ball.vel); h.v(w.ball.acc);
  for (const Player& p : w.players) {
    h.i(p.connected); h.i(p.enabled); h.i(p.type); h.i(p.goalie);
    h.v(p.pos); h.v(p.vel); h.v(p.acc);
    h.d(p.body); h.d(p.neck); h.d(p.pending_body); h.d(p.pending_neck);
    h.d(p.stamina); h.d(p.effort); h.d(p.recovery); h.d(p.capacity);
    h.i(p.state); h.i(p.kick_cycles); h.i(p.tackle_cycles); h.i(p.foul_cycles); h.i(p.catch_ban);
    const Counters& c = p.counters;
    for (int x : {c.kick, c.dash, c.turn, c.say, c.turn_neck, c.catch_, c.move, c.change_view,
                  c.change_focus, c.tackle, c.pointto, c.attentionto}) h.i(x);
    h.i(p.arm_timer); h.v(p.arm_target); h.i(p.attention_side); h.i(p.attention_unum);
    h.i(static_cast<int>(p.view_width)); h.d(p.focus_dist); h.d(p.focus_dir);
  }
  for (const Team& t : w.teams) { h.i(t.score); h.i(t.subs_used); }
  h.i(static_cast<int>(w.mode)); h.i(w.time); h.i(w.stoppage_time); h.i(w.ball_catcher);
  h.rng(w.rng_physics); h.rng(w.rng_shuffle); h.rng(w.rng_referee); h.rng(w.rng_sensor);
  return h.h;
}

}  // namespace gliders::sim
