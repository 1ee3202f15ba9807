// Replay of the recorded games against our referee: the positions of the rcg shows (real
// rcssserver 19 + helios-base) are fed into a World, the ball contacts seen in the log
// (kick/tackle counters, collision bits) are reported through the referee hooks, and the
// out-of-play calls of our referee (kick_in, corner_kick, goal_kick, goal, offside) are
// compared with the logged playmode records, cycle by cycle.
//
// The referee analyses the ball position *before* it places the ball, which the log does not
// show when a call was made. It is reconstructed from the log alone (no look at the playmode
// records): a ball that moved freely was at prev.pos + v(t)/ball_decay (exact with and without
// movement noise, because the noise is added to the velocity before the move); a ball at rest
// in the show (placed by the referee) was at prev.pos + prev.vel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <vector>
#include "gliders/log/rcl.h"
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "gliders/log/rcg.h"
#include "referee_support.h"

namespace gliders::sim {
namespace {

namespace fs = std::filesystem;

std::string find_game(const std::string& dir, const std::string& stem_part) {
  const fs::path d = fs::path(GLIDERS_FIXTURES) / dir;
  if (!fs::exists(d)) return {};
  for (const auto& e : fs::directory_iterator(d)) {
    const std::string name = e.path().filename().string();
    if (name.find(stem_part) != std::string::npos && name.size() > 7 &&
        name.compare(name.size() - 7, 7, ".rcg.gz") == 0)
      return e.path().string();
  }
  return {};
}

bool is_out_of_play_call(PlayMode m) {
  switch (m) {
    case PlayMode::KickIn_l: case PlayMode::KickIn_r: case PlayMode::CornerKick_l:
    case PlayMode::CornerKick_r: case PlayMode::GoalKick_l: case PlayMode::GoalKick_r:
    case PlayMode::AfterGoal_l: case PlayMode::AfterGoal_r: case PlayMode::OffSide_l:
    case PlayMode::OffSide_r:
      return true;
    default:
      return false;
  }
}

struct Call {
  int cycle;
  int mode;
  bool operator<(const Call& o) const { return std::tie(cycle, mode) < std::tie(o.cycle, o.mode); }
};

struct ReplayResult {
  std::set<Call> logged, ours;
  std::set<int> ambiguous;  ///< cycles of our calls decided by a same-cycle two-team contact
  int drop_balls = 0;  ///< drop balls we called (the games have none)
};

void load_state(World& w, const log::Frame& f) {
  w.ball.pos = {f.ball.x, f.ball.y};
  w.ball.vel = {f.ball.vx, f.ball.vy};
  for (int i = 0; i < kNumPlayers; ++i) {
    const log::Player& lp = f.players[static_cast<std::size_t>(i)];
    Player& p = w.player(i);
    p.enabled = p.connected = lp.connected();
    p.goalie = lp.goalie();
    p.type = std::clamp(lp.type, 0, kMaxPlayerTypes - 1);
    p.pos = {lp.x, lp.y};
    p.vel = {lp.vx, lp.vy};
    p.body = lp.body;
    p.counters.dash = lp.counters.dash;
  }
  w.teams[0].score = f.score_l;
  w.teams[1].score = f.score_r;
}

/// A kick or tackle command as received (rcl), in arrival order within its (cycle, stoppage).
struct Contact {
  int order = 0;
  bool tackle = false;
  double a = 0.0, b = 0.0;  ///< kick: power, direction; tackle: direction
};
using ContactMap = std::map<std::pair<int, int>, std::map<int, Contact>>;  // (cycle, stop) -> index -> first command

ContactMap read_contacts(const std::string& rcl_path, const std::string& team_l) {
  ContactMap m;
  auto r = log::read_rcl(rcl_path);
  if (!r) return m;
  int order = 0;
  for (const log::RclLine& line : r->lines) {
    if (line.kind != log::RclLine::Kind::Recv || line.coach || line.unum < 1 || line.unum > 11) continue;
    const int index = (line.team == team_l ? 0 : kTeamSize) + line.unum - 1;
    for (std::string_view cmd : log::split_commands(line.message)) {
      const bool kick = cmd.rfind("(kick ", 0) == 0;
      const bool tackle = cmd.rfind("(tackle ", 0) == 0;
      if (!kick && !tackle) continue;
      Contact c;
      c.order = order++;
      c.tackle = tackle;
      const std::string args(cmd.substr(kick ? 6 : 8));
      std::sscanf(args.c_str(), "%lf %lf", &c.a, &c.b);
      m[{line.cycle, line.stoppage}].emplace(index, c);  // keeps the first per player
      break;
    }
  }
  return m;
}

/// The |acceleration| a kick or tackle gave the ball (spec §4.6 / §4.8, without noise),
/// from the positions of the show before it.
double contact_accel(const World& w, int i, const Contact& c) {
  const Player& p = w.player(i);
  const PlayerType& t = w.ptype(i);
  const Vec2 rel = (w.ball.pos - p.pos).rotated(-p.body);
  const double dir_diff = std::fabs(rel.th());  // degrees
  if (c.tackle) {
    const double angle = std::clamp(c.a, w.sp.minmoment, w.sp.maxmoment);
    double eff = (w.sp.max_back_tackle_power +
                  (w.sp.max_tackle_power - w.sp.max_back_tackle_power) * (1.0 - std::fabs(angle) / 180.0)) *
                 w.sp.tackle_power_rate;
    return eff * (1.0 - 0.5 * dir_diff / 180.0);
  }
  const double power = std::clamp(c.a, w.sp.minpower, w.sp.maxpower);
  const double dist_ball = w.ball.pos.dist(p.pos) - t.player_size - w.sp.ball_size;
  return std::fabs(power * t.kick_power_rate *
                   (1.0 - 0.25 * dir_diff / 180.0 - 0.25 * dist_ball / t.kickable_margin));
}

/// The receive phase between two shows: successful kicks and tackles (counter increments,
/// kickable / no TACKLE_FAULT) in the arrival order of the rcl with their accelerations, then
/// successful catches (CATCH without CATCH_FAULT).
void receive_phase(World& w, Outbox& out, const log::Frame& prev, const log::Frame& cur,
                   const ContactMap& contacts, std::map<int, int>& contact_sides) {
    const auto ct = contacts.find({prev.cycle, prev.stoppage});
    struct Touch {
      int order, index;
      bool tackle;
      double accel;
    };
    std::vector<Touch> touches;
    for (int i = 0; i < kNumPlayers; ++i) {
      const log::Player& a = prev.players[static_cast<std::size_t>(i)];
      const log::Player& b = cur.players[static_cast<std::size_t>(i)];
      if (!a.connected() || !b.connected()) continue;
      const PlayerType& t = w.ptype(i);
      const double kickable = t.player_size + t.kickable_margin + w.sp.ball_size;
      const bool kicked = b.counters.kick > a.counters.kick && w.player(i).pos.dist(w.ball.pos) <= kickable;
      const bool tackled = b.counters.tackle > a.counters.tackle && (b.state & log::state::kTackle) &&
                           !(b.state & log::state::kTackleFault);
      if (!kicked && !tackled) continue;
      Touch touch{1000000 + i, i, tackled, 1.0};
      if (ct != contacts.end()) {
        const auto c = ct->second.find(i);
        if (c != ct->second.end() && c->second.tackle == tackled) {
          touch.order = c->second.order;
          touch.accel = contact_accel(w, i, c->second);
        }
      }
      touches.push_back(touch);
    }
    std::sort(touches.begin(), touches.end(), [](const Touch& x, const Touch& y) { return x.order < y.order; });
    for (const Touch& t : touches) {
      w.ball_catcher = -1;  // Stadium::kickTaken / tackleTaken
      if (t.tackle) referee::on_tackle(w, out, t.index, t.accel, false);
      else referee::on_kick(w, out, t.index, t.accel);
      contact_sides[w.time] |= (t.index < kTeamSize ? 1 : 2);
    }
    for (int i = 0; i < kNumPlayers; ++i) {
      const log::Player& a = prev.players[static_cast<std::size_t>(i)];
      const log::Player& b = cur.players[static_cast<std::size_t>(i)];
      if (b.counters.catch_ > a.counters.catch_ && (b.state & log::state::kCatch) &&
          !(b.state & log::state::kCatchFault)) {
        referee::on_ball_caught(w, out, i);
      }
    }
}

/// A World with the log's parameters and player types (fouls off: their detection is random).
World replay_world(const log::Game& g) {
  ServerParams sp = ServerParams::defaults();
  sp.nr_extra_halfs = 0;  // the fixtures' options
  sp.penalty_shoot_outs = false;
  World w = test::make_world(sp);
  if (g.server_param) {
    if (auto v = g.server_param->number("ball_size")) w.sp.ball_size = *v;
    if (auto v = g.server_param->number("ball_decay")) w.sp.ball_decay = *v;
    if (auto v = g.server_param->number("half_time")) w.sp.half_time = static_cast<int>(*v);
  }
  for (const log::ParamRecord& t : g.player_types) {
    const auto id = t.number("id");
    if (!id || *id < 0 || *id >= kMaxPlayerTypes) continue;
    PlayerType& pt = w.types[static_cast<std::size_t>(*id)];
    if (auto v = t.number("player_size")) pt.player_size = *v;
    if (auto v = t.number("kickable_margin")) pt.kickable_margin = *v;
    if (auto v = t.number("kick_power_rate")) pt.kick_power_rate = *v;
    pt.foul_detect_probability = 0.0;
  }
  return w;
}

/// The ball position the referee saw in the step from `prev` to `cur` (see the file comment).
Vec2 ball_before_analysis(const World& w, const log::Frame& prev, const log::Frame& cur) {
  const Vec2 pv{cur.ball.vx, cur.ball.vy};
  if (pv.x != 0.0 || pv.y != 0.0) return Vec2{prev.ball.x, prev.ball.y} + pv / w.sp.ball_decay;
  return Vec2{prev.ball.x + prev.ball.vx, prev.ball.y + prev.ball.vy};
}

ReplayResult replay(const log::Game& g, const ContactMap& contacts) {
  ReplayResult res;
  World w = replay_world(g);
  for (const log::PlayModeRecord& r : g.playmodes) {
    const auto m = play_mode_from_name(r.name);
    if (m && is_out_of_play_call(*m)) res.logged.insert({r.cycle, static_cast<int>(*m)});
  }

  Outbox out;
  std::map<int, int> contact_sides;  // cycle -> bit 1 left / bit 2 right played the ball
  for (std::size_t k = 1; k < g.frames.size(); ++k) {
    const log::Frame& prev = g.frames[k - 1];
    const log::Frame& cur = g.frames[k];
    // A step in play advances the cycle; a stoppage called in the receive phase (offside)
    // repeats the cycle. Skip the stoppage repeats and the half-time gap.
    const bool advance = cur.cycle == prev.cycle + 1;
    const PlayMode logged_prev = static_cast<PlayMode>(prev.playmode);
    if (!advance && (cur.cycle != prev.cycle || is_kick_forbidden_mode(logged_prev))) continue;
    // Keep our mode in step with the log (the hooks reset their bookkeeping as in the server).
    load_state(w, prev);
    w.time = prev.cycle;
    w.stoppage_time = 0;
    if (w.mode != logged_prev) referee::change_play_mode(w, out, logged_prev);
    load_state(w, prev);  // the mode change may have relocated players: back to the log
    w.referee.touch_prev_ball = w.ball.pos;
    receive_phase(w, out, prev, cur, contacts, contact_sides);
    if (w.mode != logged_prev && is_out_of_play_call(w.mode)) {
      res.ours.insert({prev.cycle, static_cast<int>(w.mode)});  // called in the receive phase
    }
    if (!advance || w.mode != PlayMode::PlayOn) continue;  // not a step in play
    // The step: collisions carry the old time, then time + 1 and the analysis.
    for (int i = 0; i < kNumPlayers; ++i) {
      if (cur.players[static_cast<std::size_t>(i)].state & log::state::kBallCollide) {
        referee::on_ball_touched(w, out, i);
        contact_sides[w.time] |= (i < kTeamSize ? 1 : 2);
      }
    }
    if (w.mode != PlayMode::PlayOn) continue;
    const Vec2 pv{cur.ball.vx, cur.ball.vy};
    Vec2 before;
    if (pv.x != 0.0 || pv.y != 0.0) before = Vec2{prev.ball.x, prev.ball.y} + pv / w.sp.ball_decay;
    else before = Vec2{prev.ball.x + prev.ball.vx, prev.ball.y + prev.ball.vy};
    for (int i = 0; i < kNumPlayers; ++i) {
      const log::Player& lp = cur.players[static_cast<std::size_t>(i)];
      w.player(i).pos = {lp.x, lp.y};
    }
    w.ball.pos = before;
    w.ball.vel = pv;
    w.time = cur.cycle;
    const int touch_time = w.referee.last_touched >= 0 ? w.referee.last_touched_time : -1;
    out.clear();
    referee::analyse(w, out);
    for (const auto& m : out.referee)
      if (m.text == "drop_ball") ++res.drop_balls;
    if (w.mode != PlayMode::PlayOn && is_out_of_play_call(w.mode)) {
      res.ours.insert({cur.cycle, static_cast<int>(w.mode)});
      // Who touched last decides corner vs goal kick and the kick-in side. When both teams
      // played the ball in that cycle, the server takes the stronger push (or the later one
      // if equal) -- the log shows neither the arrival order nor the accelerations.
      const auto it = contact_sides.find(touch_time);
      if (it != contact_sides.end() && it->second == 3) res.ambiguous.insert(cur.cycle);
    }
  }
  return res;
}

struct Agreement {
  int matched = 0, missed = 0, extra = 0, ambiguous = 0;
};

Agreement report(const std::string& name, const ReplayResult& r) {
  int matched = 0, missed = 0, extra = 0, ambiguous = 0;
  for (const Call& c : r.logged) {
    if (r.ours.count(c)) ++matched;
    else if (r.ambiguous.count(c.cycle)) {
      ++ambiguous;
      std::printf("  %s: logged %s at %d; ours differs after a two-team contact in one cycle\n",
                  name.c_str(), std::string(play_mode_name(static_cast<PlayMode>(c.mode))).c_str(), c.cycle);
    } else {
      ++missed;
      std::printf("  %s: logged %s at %d, not called by us\n", name.c_str(),
                  std::string(play_mode_name(static_cast<PlayMode>(c.mode))).c_str(), c.cycle);
    }
  }
  for (const Call& c : r.ours) {
    if (!r.logged.count(c) && !r.ambiguous.count(c.cycle)) {
      ++extra;
      std::printf("  %s: we called %s at %d, not in the log\n", name.c_str(),
                  std::string(play_mode_name(static_cast<PlayMode>(c.mode))).c_str(), c.cycle);
    }
  }
  std::printf("[replay] %s: %d logged out-of-play calls, %d matched (same mode, same cycle), "
              "%d differ after an ambiguous two-team contact, %d missed, %d extra, %d drop balls\n",
              name.c_str(), static_cast<int>(r.logged.size()), matched, ambiguous, missed, extra,
              r.drop_balls);
  return {matched, missed, extra, ambiguous};
}

/// Closed-loop prediction of every play-mode record: for each pair of consecutive shows, start
/// from the logged mode and positions of the first, run the receive-phase hooks and the step's
/// analysis (stoppage steps included), and compare our mode with the mode of the second show.
/// Fouls are random (foul_detect_probability) and are not predicted; after a logged foul our
/// mode is re-synchronised to the log, as after any disagreement.
struct ModeAgreement {
  std::map<std::string, std::pair<int, int>> by_mode;  ///< logged mode name -> (changes, predicted)
  int changes = 0, predicted = 0, spurious = 0, fouls = 0;
  std::vector<std::string> problems;
};

ModeAgreement replay_modes(const log::Game& g, const ContactMap& contacts) {
  ModeAgreement res;
  World w = replay_world(g);
  Outbox out;
  std::map<int, int> contact_sides;
  for (std::size_t k = 1; k < g.frames.size(); ++k) {
    const log::Frame& prev = g.frames[k - 1];
    const log::Frame& cur = g.frames[k];
    const PlayMode logged_prev = static_cast<PlayMode>(prev.playmode);
    const PlayMode logged_cur = static_cast<PlayMode>(cur.playmode);
    const bool half_time_gap = cur.cycle == prev.cycle + 2;  // no show for the half-time cycle
    if (cur.cycle != prev.cycle && cur.cycle != prev.cycle + 1 && !half_time_gap) continue;
    load_state(w, prev);
    w.time = prev.cycle;
    w.stoppage_time = prev.stoppage;
    if (w.mode != logged_prev) {
      referee::change_play_mode(w, out, logged_prev);
      load_state(w, prev);
    }
    if (logged_prev != PlayMode::FreeKick_l && logged_prev != PlayMode::FreeKick_r) w.ball_catcher = -1;
    w.referee.touch_prev_ball = w.ball.pos;
    if (!is_kick_forbidden_mode(logged_prev)) receive_phase(w, out, prev, cur, contacts, contact_sides);
    const bool logged_foul = logged_cur != logged_prev &&
                             (logged_cur == PlayMode::FoulCharge_l || logged_cur == PlayMode::FoulCharge_r);
    if (logged_foul && w.mode != logged_cur) {
      // A foul the server detected by chance in this receive phase: take it from the log.
      referee::change_play_mode(w, out, logged_cur);
    }
    const PlayMode step_mode = w.mode;
    if (step_mode != PlayMode::TimeOver && step_mode != PlayMode::BeforeKickOff) {
      for (int i = 0; i < kNumPlayers; ++i)
        if (cur.players[static_cast<std::size_t>(i)].state & log::state::kBallCollide) referee::on_ball_touched(w, out, i);
      for (int i = 0; i < kNumPlayers; ++i) {
        const log::Player& lp = cur.players[static_cast<std::size_t>(i)];
        w.player(i).pos = {lp.x, lp.y};
      }
      w.ball.pos = half_time_gap ? Vec2{prev.ball.x + prev.ball.vx, prev.ball.y + prev.ball.vy}
                                 : ball_before_analysis(w, prev, cur);
      w.ball.vel = {cur.ball.vx, cur.ball.vy};
      if (w.ball_catcher >= 0) w.ball.pos = {cur.ball.x, cur.ball.y};  // held: in front of the goalie
      if (is_stoppage_mode(step_mode)) {
        ++w.stoppage_time;
        referee::analyse(w, out);
        if (w.mode != step_mode) ++w.time;
      } else {
        w.time = prev.cycle + 1;
        w.stoppage_time = 0;
        referee::analyse(w, out);
      }
    }
    PlayMode ours = w.mode;
    if (half_time_gap) {
      // The step into the half-time cycle must have called half time (before_kick_off); the
      // kick-off that follows comes from the auto-mode wait, outside the referee.
      const std::string key = "half_time";
      ++res.changes;
      ++res.by_mode[key].first;
      if (ours == PlayMode::BeforeKickOff && w.time == prev.cycle + 1) {
        ++res.predicted;
        ++res.by_mode[key].second;
      } else {
        res.problems.push_back("half time at " + std::to_string(prev.cycle + 1) + " not called");
      }
      referee::kick_off(w, out);
      continue;
    }
    const bool logged_change = logged_cur != logged_prev;
    const bool our_change = ours != logged_prev;
    if (!logged_change && !our_change) continue;
    if (logged_change && (logged_cur == PlayMode::FoulCharge_l || logged_cur == PlayMode::FoulCharge_r)) {
      ++res.fouls;
      continue;
    }
    const std::string name(play_mode_name(logged_cur));
    if (logged_change) {
      ++res.changes;
      ++res.by_mode[name].first;
      if (ours == logged_cur) {
        ++res.predicted;
        ++res.by_mode[name].second;
      } else {
        res.problems.push_back("cycle " + std::to_string(cur.cycle) + ": logged " + name + ", ours " +
                               std::string(play_mode_name(ours)));
      }
    } else {
      ++res.spurious;
      res.problems.push_back("cycle " + std::to_string(cur.cycle) + ": we changed to " +
                             std::string(play_mode_name(ours)) + ", log stays " + name);
    }
  }
  return res;
}

void print_modes(const std::string& name, const ModeAgreement& a) {
  for (const std::string& p : a.problems) std::printf("  %s: %s\n", name.c_str(), p.c_str());
  std::string detail;
  for (const auto& [mode, c] : a.by_mode) detail += " " + mode + " " + std::to_string(c.second) + "/" + std::to_string(c.first);
  std::printf("[replay-modes] %s: %d of %d logged play-mode changes predicted at the same cycle, "
              "%d spurious, %d random fouls not predicted;%s\n",
              name.c_str(), a.predicted, a.changes, a.spurious, a.fouls, detail.c_str());
}

/// Each log is read once per test program (the tests share them; reading dominates the run time).
const Result<log::Game>& cached_game(const std::string& path) {
  static std::map<std::string, Result<log::Game>> cache;
  auto it = cache.find(path);
  if (it == cache.end()) it = cache.emplace(path, log::read_rcg(path)).first;
  return it->second;
}

TEST(RefereeReplay, PhysicsFixtureEveryPlayModeChange) {
  const std::string path = find_game("physics", "HELIOS_L");
  ASSERT_FALSE(path.empty());
  const auto& g = cached_game(path);
  ASSERT_TRUE(g.has_value()) << g.error().to_string();
  const std::string rcl = path.substr(0, path.size() - 7) + ".rcl.gz";
  const ContactMap contacts = read_contacts(rcl, g->team_l());
  // 1. Open loop: the out-of-play calls (kick_in, corner_kick, goal_kick, goal, offside).
  const ReplayResult r = replay(*g, contacts);
  const Agreement o = report("physics", r);
  // The noise-free game: 6 goals, corners, goal kicks, kick-ins and one offside (README).
  ASSERT_GE(r.logged.size(), 15u);
  EXPECT_EQ(o.matched, static_cast<int>(r.logged.size()));
  EXPECT_EQ(o.missed, 0);
  EXPECT_EQ(o.extra, 0);
  EXPECT_EQ(r.drop_balls, 0);
  // 2. Closed loop: every play-mode change.
  const ModeAgreement a = replay_modes(*g, contacts);
  print_modes("physics", a);
  ASSERT_GE(a.changes, 60);
  EXPECT_EQ(a.predicted, a.changes);
  EXPECT_EQ(a.spurious, 0);
}

TEST(RefereeReplay, NormalMatchAndShortGameEveryPlayModeChange) {
  struct Game {
    std::string name, rcg, rcl;
  };
  std::vector<Game> games;
  const std::string full = GLIDERS_FIXTURES + std::string("/rcg/full-v6-match");
  if (fs::exists(full + ".rcg.gz")) games.push_back({"full-v6-match", full + ".rcg.gz", full + ".rcl.gz"});
  const std::string tr = find_game("transcripts", "HELIOS_A");
  if (!tr.empty()) games.push_back({"transcripts", tr, tr.substr(0, tr.size() - 7) + ".rcl.gz"});
  if (games.empty()) GTEST_SKIP() << "no fixtures";
  for (const Game& game : games) {
    const auto& g = cached_game(game.rcg);
    ASSERT_TRUE(g.has_value()) << g.error().to_string();
    const ContactMap contacts = read_contacts(game.rcl, g->team_l());
    const ReplayResult r = replay(*g, contacts);
    const Agreement o = report(game.name, r);
    EXPECT_EQ(o.missed, 0) << game.name;
    EXPECT_EQ(o.extra, 0) << game.name;
    EXPECT_EQ(r.drop_balls, 0) << game.name;
    const ModeAgreement a = replay_modes(*g, contacts);
    print_modes(game.name, a);
    ASSERT_GE(a.changes, 10) << game.name;
    EXPECT_EQ(a.predicted, a.changes) << game.name;
    EXPECT_EQ(a.spurious, 0) << game.name;
  }
}

}  // namespace
}  // namespace gliders::sim
