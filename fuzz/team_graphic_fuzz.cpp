// libFuzzer target for the online coach's team_graphic command (server/team_graphic.h).
// Invariants beyond "no crash": an accepted tile has 1 + NCOLORS + 8 lines, its rows are
// 8 * CPP characters, its board text reads back to the same lines, its JSON parses with that
// many lines; a rejected one has no location and a reply that is an error or a warning.
// The parser is compiled in here: gliders_server (asio, the UDP runners) is not among the
// instrumented fuzz libraries, and this file needs nothing else of it.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "../src/server/team_graphic.cpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace tg = gliders::server::team_graphic;
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  const tg::Outcome o = tg::handle_command(in, true);
  if (o.replies.empty()) __builtin_trap();
  if (!o.at) {
    const std::string& r = o.replies.back();
    if (r.rfind("(error ", 0) != 0 && r.rfind("(warning ", 0) != 0) __builtin_trap();
    return 0;
  }
  const tg::Xpm& x = o.xpm;
  // "8 8 -2 1" is an XPM without colour lines to rcssserver too.
  if (x.width != 8 || x.height != 8 || x.lines.size() != static_cast<std::size_t>(1 + std::max(x.colors, 0) + 8)) __builtin_trap();
  const auto again = tg::parse_xpm(tg::board_text('l', *o.at, x));
  if (!again || again->lines != x.lines) __builtin_trap();
  const auto j = nlohmann::json::parse(tg::json_message('r', *o.at, x), nullptr, false);
  if (j.is_discarded() || j["team_graphic"]["xpm"].size() != x.lines.size()) __builtin_trap();
  if (tg::handle_command(in, false).at) __builtin_trap();  // never after the kick-off
  return 0;
}
