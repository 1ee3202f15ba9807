// Fuzzes the player command parser and the receive phase: any datagram must parse without
// crashing, report errors inside the input, and executing the parsed commands on a world must
// keep every player's state finite and within the parameter ranges.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "gliders/sim/commands.h"
#include "gliders/sim/physics.h"
#include "gliders/sim/referee.h"
#include "gliders/sim/simulator.h"
#include "gliders/sim/world.h"

namespace {

gliders::sim::World make() {
  using namespace gliders::sim;
  World w;
  gliders::PlayerParams pp;
  pp.random_seed = 1;
  init_world(w, gliders::ServerParams{}, pp, nullptr, 1);
  referee::init(w);
  w.teams[0].name = std::string(1, 'L');
  w.teams[1].name = std::string(1, 'R');
  for (int i = 0; i < kNumPlayers; ++i) {
    connect_player(w, i, unum_of_index(i) == 1, 18.0);
    w.player(i).pos = {-40.0 + 8.0 * (i % 11), i < 11 ? -5.0 : 5.0};
  }
  w.player(0).pos = {0.5, 0.0};
  w.mode = PlayMode::PlayOn;
  w.time = 10;
  return w;
}

bool finite(gliders::Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gliders::sim;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const ParsedDatagram d = parse_player_commands(text);
  if (d.syntax_error && d.error_offset > size) __builtin_trap();
  for (const Command& c : d.commands)
    if (command_name(c).empty()) __builtin_trap();

  static const World base = make();
  World w = base;
  Outbox out;
  // The same datagram from a field player next to the ball and from the goalie, then a step.
  apply_player_datagram(w, 0, text, out);
  apply_player_datagram(w, 13, text, out);
  step(w, out);
  for (const Player& p : w.players) {
    if (!finite(p.pos) || !finite(p.vel) || !std::isfinite(p.body) || !std::isfinite(p.neck)) __builtin_trap();
    if (p.neck < w.sp.minneckang - 1e-9 || p.neck > w.sp.maxneckang + 1e-9) __builtin_trap();
    if (p.stamina < 0.0 || p.stamina > w.sp.stamina_max) __builtin_trap();
    if (p.focus_dist < 0.0 || p.focus_dist > 40.0) __builtin_trap();
  }
  if (!finite(w.ball.pos) || !finite(w.ball.vel)) __builtin_trap();
  return 0;
}
