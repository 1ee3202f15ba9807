#pragma once
// Team graphics: the 8x8 XPM tiles an online coach sends before the kick-off with
// `(team_graphic (X Y "W H NCOLORS CPP" "colour"... "row"...))`, kept per team and relayed to
// the monitors and the game log as rcssserver 19 does (spec §9.2, §10.1, §11; checked against
// the real server: tests/app/real_server_e2e_test.cpp, scripts/record_team_graphics.py).
//
// What the real server does, as recorded:
//   - The coach gets `(warning only_before_kick_off)` outside before_kick_off,
//     `(error illegal_command_form)` without the two tile numbers (read as C's %u: "-1" is
//     4294967295), `(warning invalid_tile_location)` for X >= 32 or Y >= 8 and goes on,
//     `(error invalid_xpm_data)`, `(warning invalid_tile_size)` for a valid XPM other than 8x8,
//     else `(ok team_graphic X Y)`; a tile at a used location replaces the old one.
//   - The XPM is read from the first '"' of the datagram: a header of exactly four integers
//     (normalised to "W H C CPP"), then C quoted colour lines, then H quoted rows of W*CPP
//     characters; what follows is ignored. Tabs become spaces. (Where 1 + C + H < 0 the real
//     server aborts, std::length_error; ours answers invalid_xpm_data.)
//   - The game log gets every accepted tile at once as `(msg T 1 "(team_graphic_l (X Y "…" …)")`
//     (one closing parenthesis: the serializer leaves the outer list open).
//   - Each monitor gets each location once (a replaced tile is not sent again), after its show
//     of a step, at most 32 tiles a step before the kick-off and 8 afterwards, left team first,
//     locations in descending (X, Y) order: text and binary monitors as a board message, JSON
//     monitors as {"team_graphic":{"side":"l","x":X,"y":Y,"xpm":[lines]}}.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gliders::server::team_graphic {

/// A tile location; unsigned 32-bit as the server's %u reads it.
using Location = std::pair<std::uint32_t, std::uint32_t>;

/// A parsed XPM (XPMHolder): lines = normalised header, colour lines, rows (tabs as spaces).
struct Xpm {
  int width = 0;
  int height = 0;
  int colors = 0;
  std::vector<std::string> lines;
};

/// " ( team_graphic ( %u %u" at the start of `command`; nullopt = illegal_command_form.
std::optional<Location> parse_location(std::string_view command);

/// The XPM of `command` as the server reads it; nullopt = invalid_xpm_data.
std::optional<Xpm> parse_xpm(std::string_view command);

/// OnlineCoach::team_graphic: the coach's replies in order and, when accepted, the tile.
struct Outcome {
  std::vector<std::string> replies;
  std::optional<Location> at;  ///< set when the tile was accepted
  Xpm xpm;
};
Outcome handle_command(std::string_view command, bool before_kick_off);

/// The board text of a tile: `(team_graphic_l (X Y "l1" "l2" …)` (side 'l' or 'r').
std::string board_text(char side, const Location& at, const Xpm& xpm);
/// The JSON monitors' message: {"team_graphic":{"side":"l","x":X,"y":Y,"xpm":[…]}}.
std::string json_message(char side, const Location& at, const Xpm& xpm);

/// Tiles per monitor per step: 32 before the kick-off, 8 afterwards (Monitor::sendTeamGraphics).
constexpr int kTilesPerStepBeforeKickOff = 32;
constexpr int kTilesPerStep = 8;

/// The tiles of both teams (index 0 = left) and, per monitor, the locations already sent.
class Store {
 public:
  using Sent = std::array<std::set<Location>, 2>;
  void add(int side, const Location& at, Xpm xpm) { tiles_[static_cast<std::size_t>(side)][at] = std::move(xpm); }
  const Xpm* find(int side, const Location& at) const;
  std::size_t count(int side) const { return tiles_[static_cast<std::size_t>(side)].size(); }
  /// The tiles due for a monitor that was sent `sent` so far, at most `budget`, in the server's
  /// order (left first, descending locations); they are marked sent.
  std::vector<std::pair<int, Location>> take_due(Sent& sent, int budget) const;

 private:
  std::array<std::map<Location, Xpm>, 2> tiles_;
};

}  // namespace gliders::server::team_graphic
