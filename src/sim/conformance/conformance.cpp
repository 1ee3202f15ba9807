// Physics conformance of our simulator against a recorded game (see conformance.h).
#include "gliders/sim/conformance.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "gliders/core/params.h"
#include "gliders/core/player_type.h"
#include "gliders/log/rcg.h"
#include "gliders/log/rcl.h"
#include "gliders/sim/commands.h"
#include "gliders/sim/physics.h"
#include "gliders/sim/referee.h"
#include "gliders/sim/simulator.h"
#include "gliders/sim/world.h"

namespace gliders::sim::conformance {

double Case::score() const { return std::max({pos_err, vel_err, ang_err / 100.0}); }

namespace {

double ang_diff(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

bool successor(const log::Frame& a, const log::Frame& b) {
  return (b.cycle == a.cycle && b.stoppage == a.stoppage + 1) || (b.cycle == a.cycle + 1 && b.stoppage == 0);
}

// Loads the observable state of a show record into the world; hidden state stays as it is.
void load_frame(World& w, const log::Frame& f) {
  w.ball.pos = {f.ball.x, f.ball.y};
  w.ball.vel = {f.ball.vx, f.ball.vy};
  w.ball.acc = {};
  w.mode = static_cast<PlayMode>(f.playmode);
  w.time = f.cycle;
  w.stoppage_time = f.stoppage;
  w.teams[0].score = f.score_l;
  w.teams[1].score = f.score_r;
  for (int i = 0; i < kNumPlayers; ++i) {
    const log::Player& lp = f.players[static_cast<std::size_t>(i)];
    Player& p = w.player(i);
    if (lp.state == 0 || (lp.state & state::kDiscard)) {
      if (p.connected) disable_player(w, i);
      p.state = lp.state;
      continue;
    }
    if (!p.connected) connect_player(w, i, (lp.state & state::kGoalie) != 0, 18.0);
    p.enabled = true;
    p.goalie = (lp.state & state::kGoalie) != 0;
    if (lp.type >= 0 && lp.type < w.num_types) p.type = lp.type;
    p.pos = {lp.x, lp.y};
    p.vel = {lp.vx, lp.vy};
    p.acc = {};
    p.body = p.pending_body = lp.body;
    p.neck = p.pending_neck = lp.neck;
    p.stamina = lp.stamina;
    p.effort = lp.effort;
    p.recovery = lp.recovery;
    if (lp.capacity >= 0) p.capacity = lp.capacity;
    p.state = lp.state;
    reset_transient_state(w, i);  // the live bits after the show (timers are ours)
    p.counters.kick = lp.counters.kick;
    p.counters.dash = lp.counters.dash;
    p.counters.turn = lp.counters.turn;
    p.counters.catch_ = lp.counters.catch_;
    p.counters.move = lp.counters.move;
    p.counters.turn_neck = lp.counters.turn_neck;
    p.counters.change_view = lp.counters.change_view;
    p.counters.say = lp.counters.say;
    p.counters.tackle = lp.counters.tackle;
    p.counters.pointto = lp.counters.pointto;
    p.counters.attentionto = lp.counters.attentionto;
    p.counters.change_focus = lp.counters.change_focus;
  }
  // The goalie holding the ball: keep ours if the log agrees, else look for one.
  auto holds = [&](int g) {
    const Player& p = w.player(g);
    if (!p.enabled || !p.goalie) return false;
    const Vec2 hold = p.pos + Vec2::polar(w.ptype(g).player_size + w.sp.ball_size, p.body);
    return std::fabs(hold.x - w.ball.pos.x) < 2e-3 && std::fabs(hold.y - w.ball.pos.y) < 2e-3;
  };
  const bool fk_l = w.mode == PlayMode::FreeKick_l, fk_r = w.mode == PlayMode::FreeKick_r;
  if (!(fk_l || fk_r)) {
    w.ball_catcher = -1;
  } else if (w.ball_catcher < 0 || !holds(w.ball_catcher)) {
    w.ball_catcher = -1;
    const int base = fk_l ? 0 : kTeamSize;
    for (int u = 0; u < kTeamSize; ++u)
      if (holds(base + u)) { w.ball_catcher = base + u; break; }
  }
}

// Objects that the server left exactly in contact (after a collision) can overlap by the
// rounding of the logged positions (each coordinate +-5e-5); move such pairs apart again so
// that a collision resolution in the receive phase (catch, move) does not see a contact the
// server did not have.
void separate_rounded_contacts(World& w) {
  constexpr double kRounding = 1.5e-4;
  auto fix = [&](Vec2& a, Vec2& b, double s) {
    const Vec2 d = b - a;
    const double r = d.r();
    if (r >= s || r < s - kRounding || r <= 0.0) return;
    const Vec2 push = d.with_length((s - r) / 2.0 + 1e-9);
    a -= push;
    b += push;
  };
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!w.player(i).enabled || i == w.ball_catcher) continue;
    fix(w.ball.pos, w.player(i).pos, w.sp.ball_size + w.ptype(i).player_size);
    for (int j = i + 1; j < kNumPlayers; ++j)
      if (w.player(j).enabled)
        fix(w.player(i).pos, w.player(j).pos, w.ptype(i).player_size + w.ptype(j).player_size);
  }
}

struct Cmds {
  std::vector<Command> list;
  bool dash = false, turn = false, kick = false, tackle = false, catch_ = false, move = false;
};

std::string player_name(int i) { return fmt::format("{}{}", i < kTeamSize ? 'l' : 'r', unum_of_index(i)); }

void add(GroupStats& g, bool ok, double pe, double ve, double ae) {
  ++g.transitions;
  if (ok) ++g.within;
  g.max_pos_err = std::max(g.max_pos_err, pe);
  g.max_vel_err = std::max(g.max_vel_err, ve);
  g.max_ang_err = std::max(g.max_ang_err, ae);
}

GroupStats& group(std::vector<GroupStats>& v, const std::string& name) {
  for (auto& g : v)
    if (g.name == name) return g;
  v.push_back(GroupStats{name});
  return v.back();
}

constexpr std::uint32_t kRandomBits = state::kTackle | state::kTackleFault | state::kCatchFault | state::kFoulCharged;

}  // namespace

Result<Report> run(const log::Game& game, const log::Rcl& rcl_in, const Options& opt) {
  if (!game.server_param || !game.player_param)
    return tl::unexpected(Error{"rcg", 0, "the log has no server_param/player_param record"});
  Warnings warn;
  auto sp = parse_server_param_message(game.server_param->raw, &warn);
  if (!sp) return tl::unexpected(sp.error());
  auto pp = parse_player_param_message(game.player_param->raw, &warn);
  if (!pp) return tl::unexpected(pp.error());
  std::array<PlayerType, kMaxPlayerTypes> types{};
  for (auto& t : types) t = PlayerType::default_type(*sp);
  for (std::size_t k = 0; k < game.player_types.size() && k < types.size(); ++k) {
    auto t = parse_player_type_message(game.player_types[k].raw, *sp, &warn);
    if (!t) return tl::unexpected(t.error());
    if (t->id >= 0 && t->id < kMaxPlayerTypes) types[static_cast<std::size_t>(t->id)] = *t;
  }
  World w;
  init_world(w, *sp, *pp, &types, 1);
  w.num_types = std::max(1, std::min<int>(pp->player_types, kMaxPlayerTypes));
  referee::init(w);
  w.teams[0].name = game.team_l();
  w.teams[1].name = game.team_r();

  log::Rcl rcl = rcl_in;
  if (!w.teams[0].name.empty()) rcl.team_l = w.teams[0].name;
  if (!w.teams[1].name.empty()) rcl.team_r = w.teams[1].name;
  // Player datagrams per (cycle, stoppage), in arrival (file) order across players.
  std::map<std::pair<int, int>, std::vector<std::pair<int, const std::string*>>> by_time;
  for (const log::RclLine& line : rcl.lines) {
    if (line.kind != log::RclLine::Kind::Recv) continue;
    Side side = kNeutral;
    if (line.team == rcl.team_l) side = kLeft;
    else if (line.team == rcl.team_r) side = kRight;
    if (side == kNeutral) continue;
    if (line.coach) {
      // Online coach: only substitutions matter for the physics; index -1 (left) / -2 (right).
      if (line.message.find("(change_player_type") != std::string::npos)
        by_time[{line.cycle, line.stoppage}].emplace_back(side == kLeft ? -1 : -2, &line.message);
      continue;
    }
    if (line.unum < 1 || line.unum > kTeamSize) continue;
    by_time[{line.cycle, line.stoppage}].emplace_back(player_index(side, line.unum), &line.message);
  }

  Report rep;
  rep.ball.name = "ball";
  rep.players.name = "players";
  rep.stamina.name = "stamina";
  rep.frames = static_cast<long>(game.frames.size());
  std::vector<Case> cases;

  for (std::size_t k = 0; k + 1 < game.frames.size(); ++k) {
    const log::Frame& A = game.frames[k];
    const log::Frame& B = game.frames[k + 1];
    if (!successor(A, B)) {
      // Steps are missing (half time): our hidden per-player timers would be stale.
      ++rep.skipped;
      for (Player& p : w.players) {
        p.command_done = p.turn_neck_done = false;
        p.leg_done = {false, false};
        p.kick_cycles = p.tackle_cycles = p.foul_cycles = p.dash_cycles = p.catch_ban = 0;
      }
      continue;
    }
    ++rep.steps;
    load_frame(w, A);
    separate_rounded_contacts(w);
    std::array<Cmds, kNumPlayers> cmds{};
    std::vector<std::pair<int, Command>> sequence;  // arrival order
    std::vector<std::pair<std::size_t, std::pair<int, int>>> subs;  // (position in sequence, (player, type))
    bool random_events = false;
    if (auto it = by_time.find({A.cycle, A.stoppage}); it != by_time.end()) {
      for (const auto& [i, text] : it->second) {
        if (i < 0) {
          // A coach substitution, applied when the log shows its effect (the coach's checks
          // are not re-done here).
          int unum = 0, type = 0;
          if (std::sscanf(text->c_str(), " (change_player_type %d %d)", &unum, &type) == 2 && unum >= 1 &&
              unum <= kTeamSize && type >= 0 && type < w.num_types) {
            const int idx = player_index(i == -1 ? kLeft : kRight, unum);
            if (B.players[static_cast<std::size_t>(idx)].type == type && A.players[static_cast<std::size_t>(idx)].type != type)
              subs.push_back({sequence.size(), {idx, type}});
          }
          continue;
        }
        ParsedDatagram d = parse_player_commands(*text);
        Cmds& m = cmds[static_cast<std::size_t>(i)];
        for (Command& c : d.commands) {
          if (std::holds_alternative<DashCmd>(c)) m.dash = true;
          if (std::holds_alternative<TurnCmd>(c)) m.turn = true;
          if (std::holds_alternative<KickCmd>(c)) m.kick = true;
          if (std::holds_alternative<TackleCmd>(c)) m.tackle = random_events = true;
          if (std::holds_alternative<CatchCmd>(c)) m.catch_ = random_events = true;
          if (std::holds_alternative<MoveCmd>(c)) m.move = true;
          m.list.push_back(c);
          sequence.emplace_back(i, std::move(c));
        }
      }
    }
    const World start = w;
    bool matched = false;
    for (int attempt = 0; attempt <= (random_events ? opt.retries : 0); ++attempt) {
      w = start;
      if (attempt > 0) {
        w.rng_physics = Rng::derive(static_cast<std::uint64_t>(k) * 1000 + static_cast<std::uint64_t>(attempt), "conformance-physics");
        w.rng_referee = Rng::derive(static_cast<std::uint64_t>(k) * 1000 + static_cast<std::uint64_t>(attempt), "conformance-referee");
      }
      Outbox out;
      std::size_t next_sub = 0;
      for (std::size_t n = 0; n <= sequence.size(); ++n) {
        for (; next_sub < subs.size() && subs[next_sub].first == n; ++next_sub)
          substitute_player(w, subs[next_sub].second.first, subs[next_sub].second.second);
        if (n < sequence.size()) apply_player_command(w, sequence[n].first, sequence[n].second, out);
      }
      step(w, out);
      bool ok = static_cast<int>(w.mode) == B.playmode;
      for (int i = 0; i < kNumPlayers && ok; ++i) {
        const log::Player& lb = B.players[static_cast<std::size_t>(i)];
        if (lb.state == 0) continue;
        ok = (w.player(i).shown_state & kRandomBits) == (lb.state & kRandomBits);
      }
      if (ok) {
        matched = true;
        if (attempt > 0) ++rep.retried;
        break;
      }
    }
    if (!matched && random_events) ++rep.unmatched_random;

    const bool mode_change = A.playmode != B.playmode;
    const bool play_on = A.playmode == static_cast<int>(PlayMode::PlayOn);
    // Ball.
    {
      const double pe = std::max(std::fabs(w.ball.pos.x - B.ball.x), std::fabs(w.ball.pos.y - B.ball.y));
      const double ve = std::max(std::fabs(w.ball.vel.x - B.ball.vx), std::fabs(w.ball.vel.y - B.ball.vy));
      const bool ok = pe <= opt.pos_tol && ve <= opt.pos_tol;
      bool collided = false, any_kick = false, any_tackle = false, any_catch = false;
      for (int i = 0; i < kNumPlayers; ++i) {
        collided |= (B.players[static_cast<std::size_t>(i)].state & state::kBallCollide) != 0;
        any_kick |= cmds[static_cast<std::size_t>(i)].kick;
        any_tackle |= cmds[static_cast<std::size_t>(i)].tackle;
        any_catch |= cmds[static_cast<std::size_t>(i)].catch_;
      }
      const std::string g = mode_change ? "play-mode change"
                            : collided  ? "collision"
                            : any_catch ? "catch"
                            : any_tackle ? "tackle"
                            : any_kick  ? "kick"
                            : start.ball_catcher >= 0 ? "held by goalie"
                            : !play_on  ? "stopped play"
                                        : "free movement";
      add(rep.ball, ok, pe, ve, 0.0);
      add(group(rep.ball_groups, g), ok, pe, ve, 0.0);
      if (!ok)
        cases.push_back(Case{A.cycle, A.stoppage, "ball", g, pe, ve, 0.0,
                             fmt::format("mode {}->{}; A ({:.4f},{:.4f}) v({:.4f},{:.4f}); log B ({:.4f},{:.4f}) "
                                         "v({:.4f},{:.4f}); sim ({:.4f},{:.4f}) v({:.4f},{:.4f})",
                                         A.playmode, B.playmode, A.ball.x, A.ball.y, A.ball.vx, A.ball.vy, B.ball.x,
                                         B.ball.y, B.ball.vx, B.ball.vy, w.ball.pos.x, w.ball.pos.y, w.ball.vel.x,
                                         w.ball.vel.y)});
    }
    // Players.
    for (int i = 0; i < kNumPlayers; ++i) {
      const log::Player& la = A.players[static_cast<std::size_t>(i)];
      const log::Player& lb = B.players[static_cast<std::size_t>(i)];
      if (la.state == 0 || lb.state == 0 || (la.state & state::kDiscard) || (lb.state & state::kDiscard)) continue;
      const Player& p = w.player(i);
      const double pe = std::max(std::fabs(p.pos.x - lb.x), std::fabs(p.pos.y - lb.y));
      const double ve = std::max(std::fabs(p.vel.x - lb.vx), std::fabs(p.vel.y - lb.vy));
      const double ae = std::max(ang_diff(p.body, lb.body), ang_diff(p.neck, lb.neck));
      const bool ok = pe <= opt.pos_tol && ve <= opt.pos_tol && ae <= opt.ang_tol;
      const Cmds& m = cmds[static_cast<std::size_t>(i)];
      const bool collided = (lb.state & (state::kPlayerCollide | state::kBallCollide | state::kPostCollide)) != 0;
      const std::string g = mode_change ? "play-mode change"
                            : collided  ? "collision"
                            : !play_on  ? "stopped play"
                            : m.tackle  ? "tackle"
                            : m.catch_  ? "catch"
                            : m.kick    ? "kick"
                            : m.move    ? "move"
                            : m.dash    ? "dash"
                            : m.turn    ? "turn"
                                        : "free movement";
      add(rep.players, ok, pe, ve, ae);
      add(group(rep.player_groups, g), ok, pe, ve, ae);
      {
        const bool sok = std::fabs(p.stamina - lb.stamina) <= 0.011 + 1e-6 * lb.stamina &&
                         std::fabs(p.effort - lb.effort) <= 5e-6 && std::fabs(p.recovery - lb.recovery) <= 5e-6;
        add(rep.stamina, sok, std::fabs(p.stamina - lb.stamina), 0.0, 0.0);
      }
      if (!ok) {
        std::string text;
        for (const Command& c : m.list) text += std::string(command_name(c)) + " ";
        cases.push_back(Case{A.cycle, A.stoppage, player_name(i), g, pe, ve, ae,
                             fmt::format("mode {}->{}; cmds [{}]; A ({:.4f},{:.4f}) v({:.4f},{:.4f}) b{:.3f} n{:.3f}; "
                                         "log B ({:.4f},{:.4f}) v({:.4f},{:.4f}) b{:.3f} n{:.3f} st {:#x}; "
                                         "sim ({:.4f},{:.4f}) v({:.4f},{:.4f}) b{:.3f} n{:.3f} st {:#x}",
                                         A.playmode, B.playmode, text, la.x, la.y, la.vx, la.vy, la.body, la.neck,
                                         lb.x, lb.y, lb.vx, lb.vy, lb.body, lb.neck, lb.state, p.pos.x, p.pos.y,
                                         p.vel.x, p.vel.y, p.body, p.neck, p.shown_state)});
      }
    }
  }
  std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.score() > b.score(); });
  if (cases.size() > static_cast<std::size_t>(std::max(0, opt.worst))) cases.resize(static_cast<std::size_t>(std::max(0, opt.worst)));
  rep.worst = std::move(cases);
  auto by_count = [](const GroupStats& a, const GroupStats& b) { return a.transitions > b.transitions; };
  std::sort(rep.ball_groups.begin(), rep.ball_groups.end(), by_count);
  std::sort(rep.player_groups.begin(), rep.player_groups.end(), by_count);
  return rep;
}

Result<Report> run_files(const std::string& rcg_path, const std::string& rcl_path, const Options& opt) {
  auto game = log::read_rcg(rcg_path);
  if (!game) return tl::unexpected(game.error());
  auto rcl = log::read_rcl(rcl_path);
  if (!rcl) return tl::unexpected(rcl.error());
  return run(*game, *rcl, opt);
}

namespace {
std::string group_line(const GroupStats& g) {
  return fmt::format("  {:<18} {:>7} {:>7}  {:>8.5f}   max err pos {:.2e} vel {:.2e} ang {:.2e}\n", g.name,
                     g.transitions, g.within, g.fraction(), g.max_pos_err, g.max_vel_err, g.max_ang_err);
}
nlohmann::json group_json(const GroupStats& g) {
  return {{"name", g.name},           {"transitions", g.transitions}, {"within_tolerance", g.within},
          {"fraction", g.fraction()}, {"max_pos_err", g.max_pos_err}, {"max_vel_err", g.max_vel_err},
          {"max_ang_err", g.max_ang_err}};
}
}  // namespace

std::string Report::text() const {
  std::string s;
  s += fmt::format("frames {}, steps simulated {}, record pairs skipped (not one step apart) {}\n", frames, steps,
                   skipped);
  s += fmt::format("random outcomes re-drawn in {} steps, unmatched in {}\n", retried, unmatched_random);
  s += fmt::format("transitions {}, within tolerance {}, fraction {:.5f}\n\n", transitions(), within_tolerance(),
                   fraction());
  s += "  group              transitions within  fraction\n";
  s += "ball:\n" + group_line(ball);
  for (const auto& g : ball_groups) s += group_line(g);
  s += "players:\n" + group_line(players);
  for (const auto& g : player_groups) s += group_line(g);
  s += "stamina/effort/recovery (information):\n" + group_line(stamina);
  if (!worst.empty()) {
    s += "\nworst cases:\n";
    for (const auto& c : worst)
      s += fmt::format("  {},{} {} [{}] pos {:.4f} vel {:.4f} ang {:.3f}: {}\n", c.cycle, c.stoppage, c.object, c.group,
                       c.pos_err, c.vel_err, c.ang_err, c.detail);
  }
  return s;
}

std::string Report::json() const {
  nlohmann::json j;
  j["frames"] = frames;
  j["steps"] = steps;
  j["skipped"] = skipped;
  j["retried"] = retried;
  j["unmatched_random"] = unmatched_random;
  j["transitions"] = transitions();
  j["within_tolerance"] = within_tolerance();
  j["fraction"] = fraction();
  j["ball"] = group_json(ball);
  j["players"] = group_json(players);
  j["stamina"] = group_json(stamina);
  auto& bg = j["ball_groups"] = nlohmann::json::array();
  for (const auto& g : ball_groups) bg.push_back(group_json(g));
  auto& pg = j["player_groups"] = nlohmann::json::array();
  for (const auto& g : player_groups) pg.push_back(group_json(g));
  auto& wc = j["worst"] = nlohmann::json::array();
  for (const auto& c : worst)
    wc.push_back({{"cycle", c.cycle}, {"stoppage", c.stoppage}, {"object", c.object}, {"group", c.group},
                  {"pos_err", c.pos_err}, {"vel_err", c.vel_err}, {"ang_err", c.ang_err}, {"detail", c.detail}});
  return j.dump(2);
}

}  // namespace gliders::sim::conformance
