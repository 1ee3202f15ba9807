// Match statistics from the show records and play-mode changes of a game log.
// The definitions are in docs/stats.md; the comments here say how the records are read.
#include "gliders/log/stats.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

namespace gliders::log {

namespace {

constexpr double kHalfLength = 52.5;      // pitch_length / 2 (fixed in rcssserver)
constexpr double kThird = 105.0 / 6.0;    // |x| beyond which the ball is in an end third
constexpr double kDribbleMinGain = 2.0;   // metres toward the goal for a run of kicks to be a dribble
constexpr double kTeleportStep = 2.5;     // a larger move in one cycle is a move command or the referee

int side_index(int slot) { return slot < 11 ? 0 : 1; }
char side_char(int slot) { return slot < 11 ? 'l' : 'r'; }
int unum_of(int slot) { return slot % 11 + 1; }
// x in the attacking frame of side `si` (0 left attacks +x, 1 right attacks -x).
double ax(double x, int si) { return si == 0 ? x : -x; }
int third_of(double x, int si) {
  const double a = ax(x, si);
  return a < -kThird ? kDefensiveThird : a > kThird ? kAttackingThird : kMiddleThird;
}

enum class ModeKind { Other, PlayOn, KickIn, Corner, FreeKick, GoalKick, KickOff, Goal, Foul, Offside, Infringement, Neutral };

struct ModeInfo {
  ModeKind kind = ModeKind::Other;
  int side = -1;      ///< the side in the mode's name (0 l, 1 r), -1 none
  bool live = true;   ///< kicks and tackles in this mode move the ball (spec §4.6 step 3)
  int favours = -1;   ///< the side the mode gives the ball to, -1 none
};

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

ModeInfo mode_info(int id) {
  const std::string_view n = playmode_name(id);
  ModeInfo m;
  if (n.size() > 2 && n[n.size() - 2] == '_' && (n.back() == 'l' || n.back() == 'r')) m.side = n.back() == 'l' ? 0 : 1;
  if (n == "play_on") {
    m.kind = ModeKind::PlayOn;
  } else if (n == "before_kick_off" || n == "time_over" || n == "first_half_over" || n == "pause" ||
             n == "human_judge") {
    m.kind = ModeKind::Neutral;
    m.live = false;
  } else if (n == "drop_ball") {
    m.kind = ModeKind::Neutral;
  } else if (starts_with(n, "kick_in_")) {
    m.kind = ModeKind::KickIn;
  } else if (starts_with(n, "corner_kick_")) {
    m.kind = ModeKind::Corner;
  } else if (starts_with(n, "free_kick_fault_")) {
    m.kind = ModeKind::Infringement;
    m.live = false;
  } else if (starts_with(n, "free_kick_") || starts_with(n, "indirect_free_kick_")) {
    m.kind = ModeKind::FreeKick;
  } else if (starts_with(n, "goal_kick_")) {
    m.kind = ModeKind::GoalKick;
  } else if (starts_with(n, "kick_off_")) {
    m.kind = ModeKind::KickOff;
  } else if (starts_with(n, "goal_")) {
    m.kind = ModeKind::Goal;
    m.live = false;
  } else if (starts_with(n, "foul_charge_") || starts_with(n, "foul_push_")) {
    m.kind = ModeKind::Foul;
    m.live = false;
  } else if (starts_with(n, "offside_")) {
    m.kind = ModeKind::Offside;
    m.live = false;
  } else if (starts_with(n, "foul_") || starts_with(n, "back_pass_") || starts_with(n, "catch_fault_") ||
             starts_with(n, "illegal_defense_")) {
    m.kind = ModeKind::Infringement;
    m.live = false;
  }
  switch (m.kind) {
    case ModeKind::KickIn:
    case ModeKind::Corner:
    case ModeKind::FreeKick:
    case ModeKind::GoalKick:
    case ModeKind::KickOff:
    case ModeKind::Goal:
      m.favours = m.side;
      break;
    case ModeKind::Foul:
    case ModeKind::Offside:
    case ModeKind::Infringement:
      m.favours = m.side < 0 ? -1 : 1 - m.side;  // "foul_charge_l": the left side fouled
      break;
    default:
      break;
  }
  return m;
}

bool is_infringement(const ModeInfo& m) {
  return m.kind == ModeKind::Foul || m.kind == ModeKind::Offside || m.kind == ModeKind::Infringement;
}

enum class TouchKind { Kick, Tackle, Catch, Punch };

struct Touch {
  int slot;
  TouchKind kind;
};

struct PendingKick {
  int slot = -1;
  int cycle = 0;
  double bx = 0, by = 0;    // where the ball was kicked from
  bool shot = false;
  double offside_line = 0;  // the kicker's frame: the opponents' second-last x at the kick
};

struct Run {
  int slot = -1;
  int kicks = 0;
  double first_ax = 0, last_ax = 0;
};

struct SetPiece {
  bool active = false;
  ModeKind kind = ModeKind::Other;
  int side = 0;
  int taker = -1;
};

double param(const Game& g, std::string_view name, double fallback) {
  if (g.server_param)
    if (auto v = g.server_param->number(name)) return *v;
  return fallback;
}

struct Params {
  double ball_decay = 0.94;
  double goal_half_width = 7.01;
  double recover_threshold = 2400;
  int half_cycles = 3000;
};

Params read_params(const Game& g) {
  Params p;
  p.ball_decay = param(g, "ball_decay", 0.94);
  p.goal_half_width = param(g, "goal_width", 14.02) / 2;
  p.recover_threshold = param(g, "recover_dec_thr", 0.3) * param(g, "stamina_max", 8000);
  const double half_time = param(g, "half_time", 300);
  const double step_ms = param(g, "simulator_step", 100);
  p.half_cycles = half_time > 0 && step_ms > 0 ? static_cast<int>(std::lround(half_time * 1000 / step_ms)) : 0;
  if (p.half_cycles <= 0) p.half_cycles = std::max(1, (g.frames.empty() ? 0 : g.frames.back().cycle) / 2);
  return p;
}

class Analyser {
 public:
  Analyser(const Game& g, MatchStats& out) : g_(g), p_(read_params(g)), s_(out) {
    s_.half_cycles = p_.half_cycles;
    // v1/v2 logs have no command counters: every one stays 0 for the whole game.
    s_.counters = std::any_of(g.frames.begin(), g.frames.end(), [](const Frame& f) {
      return std::any_of(f.players.begin(), f.players.end(), [](const Player& pl) {
        return pl.counters.kick || pl.counters.dash || pl.counters.turn;
      });
    });
  }

  void run() {
    for (std::size_t i = 0; i < g_.frames.size(); ++i) frame(g_.frames[i], i ? &g_.frames[i - 1] : nullptr);
    finish();
  }

 private:
  const Game& g_;
  Params p_;
  MatchStats& s_;
  int owner_ = -1;              // slot of the last effective touch
  TouchKind owner_kind_ = TouchKind::Kick;
  std::optional<PendingKick> pending_;
  Run run_;
  SetPiece sp_;
  std::array<double, kSlices * 2> stamina_sum_{};
  std::array<int, kSlices * 2> stamina_n_{};
  std::array<double, 2> overall_sum_{};
  std::array<int, 2> overall_n_{};
  std::array<bool, 22> have_last_{};
  std::array<std::pair<double, double>, 22> last_pos_{};
  std::array<int, 22> last_cycle_{};
  int last_sampled_ = -1;

  SideStats& side(int si) { return s_.sides[static_cast<std::size_t>(si)]; }

  static int delta(int now, int before) { return now > before ? now - before : 0; }

  std::vector<Touch> touches(const Frame& f, const Frame* prev) {
    std::vector<Touch> out;
    for (int k = 0; k < 22; ++k) {
      const Player& pl = f.players[static_cast<std::size_t>(k)];
      if (!pl.connected()) continue;
      const Player* pp = prev ? &prev->players[static_cast<std::size_t>(k)] : nullptr;
      const std::uint32_t st = pl.state;
      int kicks = 0, tackles = 0, catches = 0;
      if (s_.counters) {
        // Counters only step on real commands (spec §4.19): kick = successful kicks, tackle =
        // every tackle command, catch = attempts with the ball in reach.
        kicks = pp ? delta(pl.counters.kick, pp->counters.kick) : 0;
        tackles = pp ? delta(pl.counters.tackle, pp->counters.tackle) : 0;
        catches = pp ? delta(pl.counters.catch_, pp->counters.catch_) : 0;
      } else {
        // No counters (v1/v2): the KICK and CATCH bits last one show, TACKLE lasts while the
        // player is frozen, so only its first show is an event.
        kicks = (st & state::kKick) && !(st & state::kKickFault) ? 1 : 0;
        const std::uint32_t tb = state::kTackle | state::kTackleFault;
        tackles = (st & tb) && !(pp && (pp->state & tb)) ? 1 : 0;
        catches = (st & state::kCatch) && !(st & state::kCatchFault) ? 1 : 0;
      }
      const int si = side_index(k);
      if (kicks) {
        side(si).kicks += kicks;
        out.push_back({k, TouchKind::Kick});
      }
      if (tackles) {
        const bool won = (st & state::kTackle) && !(st & state::kTackleFault);
        side(si).tackles += tackles;
        (won ? side(si).tackles_won : side(si).tackles_lost) += tackles;
        s_.tackles.push_back({f.cycle, side_char(k), unum_of(k), won});
        if (won) out.push_back({k, TouchKind::Tackle});
      }
      if (catches) {
        const bool caught = (st & state::kCatch) && !(st & state::kCatchFault);
        if (caught) ++side(si).catches;
        out.push_back({k, caught ? TouchKind::Catch : TouchKind::Punch});
      }
      if (pp && (st & state::kYellowCard) && !(pp->state & state::kYellowCard)) ++side(si).yellow_cards;
      if (pp && (st & state::kRedCard) && !(pp->state & state::kRedCard)) ++side(si).red_cards;
    }
    return out;
  }

  // Of several players touching the ball in one cycle, the one nearest to it counts.
  static Touch effective(const std::vector<Touch>& ts, const Frame& at) {
    Touch best = ts.front();
    double best_d = std::numeric_limits<double>::max();
    for (const Touch& t : ts) {
      const Player& pl = at.players[static_cast<std::size_t>(t.slot)];
      const double d = std::hypot(pl.x - at.ball.x, pl.y - at.ball.y);
      if (d < best_d) {
        best_d = d;
        best = t;
      }
    }
    return best;
  }

  bool would_score(const Frame& f, const Frame* prev, int si) const {
    double vx = f.ball.vx, vy = f.ball.vy;
    if (vx == 0 && vy == 0 && prev) {  // logs without ball velocity (v1)
      vx = (f.ball.x - prev->ball.x) * p_.ball_decay;
      vy = (f.ball.y - prev->ball.y) * p_.ball_decay;
    }
    const double toward = ax(vx, si);
    const double to_line = kHalfLength - ax(f.ball.x, si);
    if (toward <= 0 || to_line <= 0) return false;
    // The ball moves v, v·d, v·d², ...: it can travel v / (1 - d) at most.
    if (toward / (1 - p_.ball_decay) < to_line) return false;
    const double y_cross = f.ball.y + vy * to_line / toward;
    return std::abs(y_cross) < p_.goal_half_width;
  }

  static double offside_line(const Frame& at, int si) {
    double first = -kHalfLength, second = -kHalfLength;
    for (int k = 0; k < 22; ++k) {
      if (side_index(k) == si || !at.players[static_cast<std::size_t>(k)].connected()) continue;
      const double a = ax(at.players[static_cast<std::size_t>(k)].x, si);
      if (a > first) {
        second = first;
        first = a;
      } else if (a > second) {
        second = a;
      }
    }
    return second;
  }

  void add_shot(const PendingKick& k, ShotOutcome o) {
    const int si = side_index(k.slot);
    ++side(si).shots;
    if (o == ShotOutcome::Goal || o == ShotOutcome::Saved) ++side(si).shots_on_target;
    if (o == ShotOutcome::Saved) ++side(si).shots_saved;
    if (o == ShotOutcome::Blocked) ++side(si).shots_blocked;
    s_.shots.push_back({k.cycle, side_char(k.slot), unum_of(k.slot), k.bx, k.by, o});
  }

  void add_pass(const PendingKick& k, int end_cycle, int receiver, double rx, double ry) {
    const int si = side_index(k.slot);
    PassEvent e;
    e.cycle = k.cycle;
    e.end_cycle = end_cycle;
    e.side = side_char(k.slot);
    e.from = unum_of(k.slot);
    ++side(si).passes;
    if (receiver >= 0 && side_index(receiver) == si) {
      e.completed = true;
      e.to = unum_of(receiver);
      e.length = std::hypot(rx - k.bx, ry - k.by);
      e.through = ax(rx, si) > k.offside_line && ax(rx, si) > ax(k.bx, si);
      ++side(si).passes_completed;
      side(si).pass_length_sum += e.length;
      if (e.through) ++side(si).through_passes;
    } else if (receiver >= 0) {
      e.intercepted = true;
      ++side(si).passes_intercepted;
      ++side(1 - si).interceptions;
    }
    s_.passes.push_back(e);
  }

  void close_run() {
    if (run_.slot >= 0 && run_.kicks >= 2 && run_.last_ax - run_.first_ax >= kDribbleMinGain) {
      SideStats& st = side(side_index(run_.slot));
      ++st.dribbles;
      st.dribble_distance += run_.last_ax - run_.first_ax;
    }
    run_ = Run{};
  }

  void close_set_piece(bool kept) {
    if (!sp_.active) return;
    SideStats& st = side(sp_.side);
    if (kept) {
      switch (sp_.kind) {
        case ModeKind::KickIn: ++st.kick_ins.kept; break;
        case ModeKind::Corner: ++st.corners.kept; break;
        case ModeKind::FreeKick: ++st.free_kicks.kept; break;
        case ModeKind::GoalKick: ++st.goal_kicks.kept; break;
        default: break;
      }
    }
    sp_ = SetPiece{};
  }

  // A touch by another player than the pending kicker ends the kick as a pass or a shot.
  void resolve_by_touch(const Touch& t, const Frame& f, const Frame& before) {
    if (!pending_) return;
    const PendingKick k = *pending_;
    pending_.reset();
    const int si = side_index(k.slot);
    const bool opponent = side_index(t.slot) != si;
    if (k.shot) {
      const bool goalie = before.players[static_cast<std::size_t>(t.slot)].goalie() ||
                          f.players[static_cast<std::size_t>(t.slot)].goalie();
      add_shot(k, !opponent ? ShotOutcome::Missed : goalie ? ShotOutcome::Saved : ShotOutcome::Blocked);
      return;
    }
    add_pass(k, f.cycle, t.slot, before.ball.x, before.ball.y);
  }

  // The play stopped (mode `m`) before anyone else touched the pending kick.
  void resolve_by_stop(const ModeInfo& m, int cycle) {
    if (!pending_) return;
    const PendingKick k = *pending_;
    pending_.reset();
    const int si = side_index(k.slot);
    if (m.kind == ModeKind::Goal && m.side == si) {
      add_shot(k, ShotOutcome::Goal);  // a kick that scored crossed the line inside the posts
      return;
    }
    if (m.kind == ModeKind::Neutral || m.kind == ModeKind::Goal) return;  // half over, own goal
    if (k.shot) {
      add_shot(k, ShotOutcome::Missed);
      return;
    }
    add_pass(k, cycle, -1, 0, 0);
  }

  void touch(const Touch& t, const Frame& f, const Frame& before) {
    if (pending_ && pending_->slot == t.slot)
      pending_.reset();  // the same player again: the kick was a step of a dribble or a kick
    else
      resolve_by_touch(t, f, before);
    if (sp_.active) {
      if (sp_.taker < 0 && side_index(t.slot) == sp_.side)
        sp_.taker = t.slot;
      else if (t.slot != sp_.taker)
        close_set_piece(side_index(t.slot) == sp_.side);
    }
    owner_ = t.slot;
    owner_kind_ = t.kind;
    const int si = side_index(t.slot);
    PendingKick k;
    k.slot = t.slot;
    k.cycle = f.cycle;
    k.bx = before.ball.x;
    k.by = before.ball.y;
    k.shot = (t.kind == TouchKind::Kick || t.kind == TouchKind::Tackle) && would_score(f, &before, si);
    k.offside_line = offside_line(before, si);
    if (t.kind != TouchKind::Kick) {
      close_run();
      // A tackle that sends the ball at the goal mouth is a shot (helios shoots so); other
      // tackles, catches and punches start no pass.
      if (k.shot) pending_ = k;
      return;
    }
    const double bax = ax(before.ball.x, si);
    if (run_.slot == t.slot) {
      ++run_.kicks;
      run_.last_ax = bax;
    } else {
      close_run();
      run_ = Run{t.slot, 1, bax, bax};
    }
    pending_ = k;
  }

  void mode_change(const ModeInfo& m, const Frame& f) {
    if (m.kind == ModeKind::PlayOn) return;
    resolve_by_stop(m, f.cycle);
    close_run();
    if (m.kind == ModeKind::Goal && m.side >= 0) {
      ++side(m.side).goals;
      GoalEvent e;
      e.cycle = f.cycle;
      e.side = m.side == 0 ? 'l' : 'r';
      if (owner_ >= 0) {
        e.scorer_side = side_char(owner_);
        e.scorer_unum = unum_of(owner_);
      }
      if (e.own_goal()) ++side(1 - m.side).own_goals;
      s_.goals.push_back(e);
    }
    if (m.kind == ModeKind::Foul && m.side >= 0) ++side(m.side).fouls;
    if (m.kind == ModeKind::Offside && m.side >= 0) ++side(m.side).offsides;
    close_set_piece(m.favours >= 0 && m.favours == sp_.side);
    const bool restart = m.kind == ModeKind::KickIn || m.kind == ModeKind::Corner || m.kind == ModeKind::FreeKick ||
                         m.kind == ModeKind::GoalKick;
    // A goalie's free kick after his catch is not a set piece won from the other side.
    const bool after_catch = m.kind == ModeKind::FreeKick && owner_ >= 0 && owner_kind_ == TouchKind::Catch &&
                             side_index(owner_) == m.side;
    if (restart && m.side >= 0 && !after_catch) {
      sp_ = SetPiece{true, m.kind, m.side, -1};
      SideStats& st = side(m.side);
      switch (m.kind) {
        case ModeKind::KickIn: ++st.kick_ins.taken; break;
        case ModeKind::Corner: ++st.corners.taken; break;
        case ModeKind::FreeKick: ++st.free_kicks.taken; break;
        case ModeKind::GoalKick: ++st.goal_kicks.taken; break;
        default: break;
      }
    }
  }

  void per_cycle(const Frame& f) {
    const ModeInfo m = mode_info(f.playmode);
    if (m.kind == ModeKind::PlayOn) {
      ++s_.play_on_cycles;
      for (int si = 0; si < 2; ++si) ++side(si).ball_cycles_by_third[static_cast<std::size_t>(third_of(f.ball.x, si))];
      if (owner_ >= 0) {
        const int si = side_index(owner_);
        SideStats& st = side(si);
        ++st.possession_cycles;
        ++st.possession_cycles_by_third[static_cast<std::size_t>(third_of(f.ball.x, si))];
        if (const int sl = slice(f.cycle); sl >= 0) ++st.possession_cycles_by_slice[static_cast<std::size_t>(sl)];
      }
    }
    const int sl = slice(f.cycle);
    for (int k = 0; k < 22; ++k) {
      const Player& pl = f.players[static_cast<std::size_t>(k)];
      const auto uk = static_cast<std::size_t>(k);
      if (!pl.connected()) {
        have_last_[uk] = false;
        continue;
      }
      const int si = side_index(k);
      SideStats& st = side(si);
      if (pl.state & state::kTackle) ++st.tackle_bit_cycles;
      if (have_last_[uk] && f.cycle == last_cycle_[uk] + 1 && playmode_name(f.playmode) != "before_kick_off") {
        const double step = std::hypot(pl.x - last_pos_[uk].first, pl.y - last_pos_[uk].second);
        if (step <= kTeleportStep) st.distance[static_cast<std::size_t>(k % 11)] += step;
      }
      have_last_[uk] = true;
      last_pos_[uk] = {pl.x, pl.y};
      last_cycle_[uk] = f.cycle;
      if (sl < 0) continue;
      const auto idx = static_cast<std::size_t>(si * kSlices + sl);
      if (stamina_n_[idx] == 0 || pl.stamina < st.stamina_min[static_cast<std::size_t>(sl)])
        st.stamina_min[static_cast<std::size_t>(sl)] = pl.stamina;
      if (overall_n_[static_cast<std::size_t>(si)] == 0 || pl.stamina < st.stamina_overall_min)
        st.stamina_overall_min = pl.stamina;
      stamina_sum_[idx] += pl.stamina;
      ++stamina_n_[idx];
      overall_sum_[static_cast<std::size_t>(si)] += pl.stamina;
      ++overall_n_[static_cast<std::size_t>(si)];
      if (pl.stamina < p_.recover_threshold) ++st.below_recovery_cycles;
    }
    if (f.cycle % s_.timeline.step == 0 && f.cycle != last_sampled_) sample(f);
  }

  int slice(int cycle) const {
    if (cycle < 1 || cycle > 2 * p_.half_cycles) return -1;
    return std::min(kSlices - 1, (cycle - 1) * kSlicesPerHalf / p_.half_cycles);
  }

  static double side_mean_stamina(const Frame& f, int si) {
    double sum = 0;
    int n = 0;
    for (int k = si * 11; k < si * 11 + 11; ++k)
      if (f.players[static_cast<std::size_t>(k)].connected()) {
        sum += f.players[static_cast<std::size_t>(k)].stamina;
        ++n;
      }
    return n ? sum / n : 0;
  }

  void sample(const Frame& f) {
    Timeline& t = s_.timeline;
    t.cycles.push_back(f.cycle);
    t.possession_l.push_back(s_.sides[0].possession_cycles);
    t.possession_r.push_back(s_.sides[1].possession_cycles);
    t.stamina_l.push_back(side_mean_stamina(f, 0));
    t.stamina_r.push_back(side_mean_stamina(f, 1));
    last_sampled_ = f.cycle;
  }

  void frame(const Frame& f, const Frame* prev) {
    const Frame& before = prev ? *prev : f;
    const ModeInfo m = mode_info(f.playmode);
    std::vector<Touch> ts = touches(f, prev);
    // Commands act in the mode shown by the previous record; an offside or foul called in this
    // step was called on the very touch, which then does not count as one.
    const bool live = mode_info(before.playmode).live && !is_infringement(m);
    if (live && !ts.empty()) touch(effective(ts, before), f, before);
    if (!prev || f.playmode != prev->playmode) mode_change(m, f);
    if (f.stoppage == 0) per_cycle(f);
  }

  void finish() {
    if (pending_ && pending_->shot) add_shot(*pending_, ShotOutcome::Missed);
    pending_.reset();
    close_run();
    close_set_piece(false);
    if (!g_.frames.empty()) {
      const Frame& last = g_.frames.back();
      s_.cycles = last.cycle;
      if (last.cycle != last_sampled_) sample(last);
      for (int si = 0; si < 2; ++si) side(si).stamina_end_mean = side_mean_stamina(last, si);
    }
    for (int si = 0; si < 2; ++si) {
      SideStats& st = side(si);
      for (int sl = 0; sl < kSlices; ++sl) {
        const auto idx = static_cast<std::size_t>(si * kSlices + sl);
        st.stamina_mean[static_cast<std::size_t>(sl)] = stamina_n_[idx] ? stamina_sum_[idx] / stamina_n_[idx] : 0;
      }
      const auto usi = static_cast<std::size_t>(si);
      st.stamina_overall_mean = overall_n_[usi] ? overall_sum_[usi] / overall_n_[usi] : 0;
    }
    const int both = s_.sides[0].possession_cycles + s_.sides[1].possession_cycles;
    for (auto& st : s_.sides) st.possession_share = both ? static_cast<double>(st.possession_cycles) / both : 0;
  }
};

double ratio(double a, double b) { return b > 0 ? a / b : 0; }

}  // namespace

double SideStats::distance_total() const {
  double t = 0;
  for (double d : distance) t += d;
  return t;
}

const char* to_string(ShotOutcome o) {
  switch (o) {
    case ShotOutcome::Goal: return "goal";
    case ShotOutcome::Saved: return "saved";
    case ShotOutcome::Blocked: return "blocked";
    case ShotOutcome::Missed: return "missed";
  }
  return "missed";
}

MatchStats compute_stats(const Game& game) {
  MatchStats s;
  s.team_l = game.team_l();
  s.team_r = game.team_r();
  std::tie(s.score_l, s.score_r) = game.final_score();
  Analyser(game, s).run();
  return s;
}

namespace {
// The possession share of side s in the third `t` of its own frame: the other side sees the
// same part of the pitch as its third 2 - t.
double third_share(const MatchStats& m, int si, int t) {
  const auto& me = m.sides[static_cast<std::size_t>(si)];
  const auto& other = m.sides[static_cast<std::size_t>(1 - si)];
  return ratio(me.possession_cycles_by_third[static_cast<std::size_t>(t)],
               me.possession_cycles_by_third[static_cast<std::size_t>(t)] +
                   other.possession_cycles_by_third[static_cast<std::size_t>(2 - t)]);
}

}  // namespace

std::vector<std::pair<std::string, double>> side_figures(const MatchStats& m, char side_char_) {
  const int si = side_char_ == 'r' ? 1 : 0;
  const SideStats& s = m.sides[static_cast<std::size_t>(si)];
  const double play_on = s.ball_cycles_by_third[0] + s.ball_cycles_by_third[1] + s.ball_cycles_by_third[2];
  double longest = 0;
  for (double d : s.distance) longest = std::max(longest, d);
  return {
      {"goals", s.goals},
      {"own_goals", s.own_goals},
      {"shots", s.shots},
      {"shots_on_target", s.shots_on_target},
      {"shots_saved", s.shots_saved},
      {"shots_blocked", s.shots_blocked},
      {"kicks", s.kicks},
      {"catches", s.catches},
      {"possession", s.possession_share},
      {"possession_cycles", s.possession_cycles},
      {"possession_def_third", third_share(m, si, kDefensiveThird)},
      {"possession_mid_third", third_share(m, si, kMiddleThird)},
      {"possession_att_third", third_share(m, si, kAttackingThird)},
      {"ball_def_third", ratio(s.ball_cycles_by_third[0], play_on)},
      {"ball_mid_third", ratio(s.ball_cycles_by_third[1], play_on)},
      {"ball_att_third", ratio(s.ball_cycles_by_third[2], play_on)},
      {"passes", s.passes},
      {"passes_completed", s.passes_completed},
      {"pass_completion", ratio(s.passes_completed, s.passes)},
      {"passes_intercepted", s.passes_intercepted},
      {"interceptions", s.interceptions},
      {"through_passes", s.through_passes},
      {"pass_length_mean", ratio(s.pass_length_sum, s.passes_completed)},
      {"dribbles", s.dribbles},
      {"dribble_distance", s.dribble_distance},
      {"tackles", s.tackles},
      {"tackles_won", s.tackles_won},
      {"tackles_lost", s.tackles_lost},
      {"tackle_bit_cycles", s.tackle_bit_cycles},
      {"fouls", s.fouls},
      {"yellow_cards", s.yellow_cards},
      {"red_cards", s.red_cards},
      {"offsides", s.offsides},
      {"kick_ins", s.kick_ins.taken},
      {"kick_ins_kept", s.kick_ins.kept},
      {"corners", s.corners.taken},
      {"corners_kept", s.corners.kept},
      {"free_kicks", s.free_kicks.taken},
      {"free_kicks_kept", s.free_kicks.kept},
      {"goal_kicks", s.goal_kicks.taken},
      {"goal_kicks_kept", s.goal_kicks.kept},
      {"stamina_mean", s.stamina_overall_mean},
      {"stamina_min", s.stamina_overall_min},
      {"stamina_end_mean", s.stamina_end_mean},
      {"below_recovery_cycles", s.below_recovery_cycles},
      {"distance_total", s.distance_total()},
      {"distance_max_player", longest},
  };
}

std::string stats_json(const MatchStats& m, const std::string& source) {
  using nlohmann::json;
  json j;
  if (!source.empty()) j["file"] = source;
  j["teams"] = {{"l", m.team_l}, {"r", m.team_r}};
  j["score"] = {m.score_l, m.score_r};
  j["cycles"] = m.cycles;
  j["play_on_cycles"] = m.play_on_cycles;
  j["half_cycles"] = m.half_cycles;
  j["slices_per_half"] = kSlicesPerHalf;
  j["counters"] = m.counters;
  for (int si = 0; si < 2; ++si) {
    const SideStats& s = m.sides[static_cast<std::size_t>(si)];
    json side;
    for (const auto& [name, v] : side_figures(m, si == 0 ? 'l' : 'r')) side[name] = v;
    side["stamina_mean_slices"] = s.stamina_mean;
    side["stamina_min_slices"] = s.stamina_min;
    json poss = json::array();
    for (int sl = 0; sl < kSlices; ++sl) {
      const auto u = static_cast<std::size_t>(sl);
      poss.push_back(ratio(s.possession_cycles_by_slice[u],
                           m.sides[0].possession_cycles_by_slice[u] + m.sides[1].possession_cycles_by_slice[u]));
    }
    side["possession_slices"] = poss;
    side["distance"] = s.distance;
    j["sides"][si == 0 ? "l" : "r"] = side;
  }
  json goals = json::array();
  for (const auto& g : m.goals)
    goals.push_back({{"cycle", g.cycle}, {"side", std::string(1, g.side)},
                     {"scorer", g.scorer_side ? fmt::format("{}{}", g.scorer_side, g.scorer_unum) : std::string()},
                     {"own_goal", g.own_goal()}});
  j["goals"] = goals;
  json shots = json::array();
  for (const auto& s : m.shots)
    shots.push_back({{"cycle", s.cycle}, {"side", std::string(1, s.side)}, {"unum", s.unum},
                     {"x", std::round(s.x * 100) / 100}, {"y", std::round(s.y * 100) / 100},
                     {"outcome", to_string(s.outcome)}});
  j["shots"] = shots;
  json passes = json::array();
  for (const auto& p : m.passes)
    passes.push_back({{"cycle", p.cycle}, {"end", p.end_cycle}, {"side", std::string(1, p.side)}, {"from", p.from},
                      {"to", p.to}, {"completed", p.completed}, {"intercepted", p.intercepted},
                      {"through", p.through}, {"length", std::round(p.length * 100) / 100}});
  j["passes"] = passes;
  json tackles = json::array();
  for (const auto& t : m.tackles)
    tackles.push_back({{"cycle", t.cycle}, {"side", std::string(1, t.side)}, {"unum", t.unum}, {"won", t.won}});
  j["tackles"] = tackles;
  j["timeline"] = {{"step", m.timeline.step},           {"cycles", m.timeline.cycles},
                   {"possession_l", m.timeline.possession_l}, {"possession_r", m.timeline.possession_r},
                   {"stamina_l", m.timeline.stamina_l}, {"stamina_r", m.timeline.stamina_r}};
  return j.dump();
}

namespace {
std::string number(const std::string& name, double v) {
  const bool share = name == "possession" || name == "pass_completion" || name.find("third") != std::string::npos;
  if (share) return fmt::format("{:.3f}", v);
  if (v == std::floor(v) && std::abs(v) < 1e12) return fmt::format("{:.0f}", v);
  return fmt::format("{:.1f}", v);
}
}  // namespace

std::string stats_table(const MatchStats& m, const std::string& source) {
  const auto l = side_figures(m, 'l'), r = side_figures(m, 'r');
  const std::string tl = m.team_l.empty() ? "left" : m.team_l, tr = m.team_r.empty() ? "right" : m.team_r;
  std::string out;
  if (!source.empty()) out += source + "\n";
  out += fmt::format("{} {} - {} {}   ({} cycles, {} play_on)\n", tl, m.score_l, m.score_r, tr, m.cycles,
                     m.play_on_cycles);
  const std::size_t w = std::max<std::size_t>({10, tl.size(), tr.size()});
  out += fmt::format("{:<24}{:>{}}  {:>{}}\n", "figure", tl, w, tr, w);
  for (std::size_t i = 0; i < l.size(); ++i)
    out += fmt::format("{:<24}{:>{}}  {:>{}}\n", l[i].first, number(l[i].first, l[i].second), w,
                       number(r[i].first, r[i].second), w);
  std::string goals;
  for (const auto& g : m.goals)
    goals += fmt::format(" {}{}@{}{}", g.scorer_side ? std::string(1, g.scorer_side) : "?", g.scorer_unum, g.cycle,
                         g.own_goal() ? "(og)" : "");
  out += fmt::format("{:<24}{}\n", "goals (scorer@cycle)", goals.empty() ? " none" : goals);
  for (int si = 0; si < 2; ++si) {
    std::string curve;
    for (double v : m.sides[static_cast<std::size_t>(si)].stamina_mean) curve += fmt::format(" {:.0f}", v);
    out += fmt::format("stamina slices {}:{}\n", si == 0 ? tl : tr, curve);
  }
  return out;
}

std::string stats_csv(const MatchStats& m, const std::string& source, bool header) {
  const auto l = side_figures(m, 'l'), r = side_figures(m, 'r');
  auto quote = [](const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string out;
  if (header) {
    out += "file,side,team";
    for (const auto& f : l) out += "," + f.first;
    out += "\n";
  }
  for (int si = 0; si < 2; ++si) {
    out += quote(source) + "," + (si == 0 ? "l" : "r") + "," + quote(si == 0 ? m.team_l : m.team_r);
    for (const auto& f : si == 0 ? l : r) out += fmt::format(",{}", f.second);
    out += "\n";
  }
  return out;
}

}  // namespace gliders::log
