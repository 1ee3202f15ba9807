// The engine API: receive phase (commands as they are parsed) and the simulation step of
// rcssserver 19 (spec §1.5a/b).
#include "gliders/sim/simulator.h"

#include <algorithm>
#include <string>

#include "gliders/sim/physics.h"
#include "gliders/sim/referee.h"

namespace gliders::sim {

namespace {

template <class... Ts>
struct Overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

void announce(World& w, Outbox& out, std::string text) {
  out.referee.push_back(RefereeMessage{w.time, w.stoppage_time, std::move(text)});
}

void apply_player_command(World& w, int index, const Command& cmd, Outbox& out) {
  Player& p = w.player(index);
  if (!p.enabled) return;
  std::visit(Overloaded{
                 [&](const DashCmd& c) { cmd_dash(w, index, c); },
                 [&](const TurnCmd& c) { cmd_turn(w, index, c.moment); },
                 [&](const TurnNeckCmd& c) { cmd_turn_neck(w, index, c.moment); },
                 [&](const ChangeFocusCmd& c) { cmd_change_focus(w, index, c.dist, c.dir); },
                 [&](const KickCmd& c) { cmd_kick(w, out, index, c.power, c.dir); },
                 [&](const LongKickCmd&) {},  // accepted, does nothing (§4.7)
                 [&](const CatchCmd& c) { cmd_catch(w, out, index, c.dir); },
                 [&](const SayCmd& c) { cmd_say(w, out, index, c); },
                 [&](const SenseBodyCmd&) { out.sense_body_requests.push_back(index); },
                 [&](const ScoreCmd&) {
                   const int own = team_of_side(p.side);
                   out.to_player.emplace_back(
                       index, "(score " + std::to_string(w.time) + " " +
                                  std::to_string(w.teams[static_cast<std::size_t>(own)].score) + " " +
                                  std::to_string(w.teams[static_cast<std::size_t>(1 - own)].score) + ")");
                 },
                 [&](const MoveCmd& c) { cmd_move(w, out, index, c.x, c.y); },
                 [&](const ChangeViewCmd& c) { cmd_change_view(w, index, c); },
                 [&](const CompressionCmd& c) {
                   if (c.level > 9) return;  // ignored silently
                   out.to_player.emplace_back(index, "(ok compression " + std::to_string(c.level) + ")");
                   out.compression.emplace_back(index, c.level);
                 },
                 [&](const ByeCmd&) {
                   disable_player(w, index);
                   p.command_done = true;
                   out.byes.push_back(index);
                 },
                 [&](const DoneCmd&) { p.done = true; },
                 [&](const PointToCmd& c) { cmd_pointto(w, index, c); },
                 [&](const AttentionToCmd& c) { cmd_attentionto(w, index, c); },
                 [&](const TackleCmd& c) { cmd_tackle(w, out, index, c.power_or_dir, c.foul); },
                 [&](const ClangCmd& c) {
                   p.clang_min = c.min;
                   p.clang_max = c.max;
                   out.to_player.emplace_back(index, "(ok clang (ver " + std::to_string(c.min) + " " +
                                                         std::to_string(c.max) + "))");
                 },
                 [&](const EarCmd& c) { cmd_ear(w, out, index, c); },
                 [&](const SynchSeeCmd&) {
                   p.synch_see = true;
                   p.view_quality = ViewQuality::High;
                   out.to_player.emplace_back(index, "(ok synch_see)");
                 },
                 [&](const GaussianSeeCmd&) {
                   p.gaussian_see = true;
                   out.to_player.emplace_back(index, "(ok gaussian_see)");
                 },
             },
             cmd);
}

void apply_player_datagram(World& w, int index, std::string_view text, Outbox& out) {
  const ParsedDatagram d = parse_player_commands(text);
  for (const Command& c : d.commands) apply_player_command(w, index, c, out);
  if (d.syntax_error && w.player(index).connected) out.to_player.emplace_back(index, "(error illegal_command_form)");
}

void step(World& w, Outbox& out) {
  // 1. Stored dashes, per-cycle flags, arm timers (fixed slot order).
  for (int i = 0; i < kNumPlayers; ++i) {
    apply_dash_effect(w, i);
    reset_command_flags(w, i);
  }
  // 3. Play-mode dependent update.
  const PlayMode mode = w.mode;
  if (mode == PlayMode::BeforeKickOff) {
    std::array<int, kNumPlayers> order{};
    int n = 0;
    for (int i = 0; i < kNumPlayers; ++i)
      if (w.player(i).enabled) order[static_cast<std::size_t>(n++)] = i;
    // The ball is in the movable list too (its turn does nothing); shuffle with it included
    // so the RNG consumption matches a list of n + 1 objects.
    std::array<int, kNumPlayers + 1> list{};
    list[0] = -1;
    for (int k = 0; k < n; ++k) list[static_cast<std::size_t>(k + 1)] = order[static_cast<std::size_t>(k)];
    std::shuffle(list.begin(), list.begin() + n + 1, w.rng_shuffle.engine());
    for (int k = 0; k <= n; ++k)
      if (list[static_cast<std::size_t>(k)] >= 0) turn_player_in_place(w, list[static_cast<std::size_t>(k)]);
    ++w.stoppage_time;
    referee::analyse(w, out);
  } else if (is_stoppage_mode(mode)) {
    w.ball_catcher = -1;
    move_objects(w, out);
    ++w.stoppage_time;
    referee::analyse(w, out);
    if (w.mode != mode) {
      ++w.time;
      w.stoppage_time = 0;
    }
  } else if (mode == PlayMode::TimeOver) {
    ++w.stoppage_time;
  } else {
    move_objects(w, out);
    ++w.time;
    w.stoppage_time = 0;
    referee::analyse(w, out);
  }
  // 4. Stamina, catch ban.
  for (int i = 0; i < kNumPlayers; ++i) {
    Player& p = w.player(i);
    if (!p.enabled) continue;
    update_stamina(w, i);
    if (p.catch_ban > 0) --p.catch_ban;
  }
  // 6/7. The show carries the full bits; then the transient ones are reduced.
  for (int i = 0; i < kNumPlayers; ++i) {
    Player& p = w.player(i);
    p.shown_state = p.state;
    reset_transient_state(w, i);
  }
}

}  // namespace gliders::sim
