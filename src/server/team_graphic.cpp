// Team graphics (team_graphic.h). The command is scanned as rcssserver scans it (sscanf's
// %u / %d / %[^"] rules, see each helper), not as an S-expression: the real server accepts
// "(team_graphic(1 2\"8 8 1 1\"…" and unbalanced parentheses, and ignores anything after the rows.
#include "gliders/server/team_graphic.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <nlohmann/json.hpp>

namespace gliders::server::team_graphic {

namespace {

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

void skip_space(std::string_view s, std::size_t& i) {
  while (i < s.size() && is_space(s[i])) ++i;
}

bool literal(std::string_view s, std::size_t& i, std::string_view word) {
  if (s.substr(i, word.size()) != word) return false;
  i += word.size();
  return true;
}

/// The digits of a %u or %d conversion (after white space and an optional sign) with strtoul's
/// saturation; nullopt without a digit.
std::optional<std::uint64_t> digits(std::string_view s, std::size_t& i, bool& negative, bool& overflow) {
  skip_space(s, i);
  negative = false;
  overflow = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  const std::size_t start = i;
  std::uint64_t v = 0;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') {
    const auto d = static_cast<std::uint64_t>(s[i] - '0');
    if (v > (std::numeric_limits<std::uint64_t>::max() - d) / 10) overflow = true;
    else v = v * 10 + d;
    ++i;
  }
  if (i == start) return std::nullopt;
  return v;
}

/// %u into an unsigned int: strtoul (a '-' negates modulo 2^64, overflow gives ULONG_MAX),
/// then truncated to 32 bits as glibc stores it.
std::optional<std::uint32_t> scan_unsigned(std::string_view s, std::size_t& i) {
  bool negative = false, overflow = false;
  const auto v = digits(s, i, negative, overflow);
  if (!v) return std::nullopt;
  const std::uint64_t u = overflow ? std::numeric_limits<std::uint64_t>::max() : negative ? (0 - *v) : *v;
  return static_cast<std::uint32_t>(u);
}

/// %d into an int: strtol's saturation at the long range, truncated to 32 bits.
std::optional<int> scan_int(std::string_view s, std::size_t& i) {
  bool negative = false, overflow = false;
  const auto v = digits(s, i, negative, overflow);
  if (!v) return std::nullopt;
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  std::int64_t l = 0;
  if (negative) l = (overflow || *v > kMax + 1) ? std::numeric_limits<std::int64_t>::min() : static_cast<std::int64_t>(0 - *v);
  else l = (overflow || *v > kMax) ? std::numeric_limits<std::int64_t>::max() : static_cast<std::int64_t>(*v);
  return static_cast<int>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(l)));
}

/// ` "%8191[^"]" %n`: a quoted line of 1 to 8191 characters. sscanf counts the line as read
/// even when its closing quote is missing, but then %n is not reached and the server's cursor
/// stays where it was (`advance` false): the next line is read from the same place.
std::optional<std::string> scan_quoted(std::string_view s, std::size_t& i) {
  std::size_t j = i;
  skip_space(s, j);
  if (j >= s.size() || s[j] != '"') return std::nullopt;
  ++j;
  const std::size_t start = j;
  while (j < s.size() && s[j] != '"' && j - start < 8191) ++j;
  if (j == start) return std::nullopt;
  std::string line(s.substr(start, j - start));
  if (j < s.size() && s[j] == '"') {
    ++j;
    skip_space(s, j);
    i = j;
  }
  return line;
}

std::string tabs_as_spaces(std::string s) {
  std::replace(s.begin(), s.end(), '\t', ' ');
  return s;
}

std::string quoted_json(const std::string& s) {
  return nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

std::optional<Location> parse_location(std::string_view command) {
  std::size_t i = 0;
  skip_space(command, i);
  if (!literal(command, i, "(")) return std::nullopt;
  skip_space(command, i);
  if (!literal(command, i, "team_graphic")) return std::nullopt;
  skip_space(command, i);
  if (!literal(command, i, "(")) return std::nullopt;
  const auto x = scan_unsigned(command, i);
  if (!x) return std::nullopt;
  const auto y = scan_unsigned(command, i);
  if (!y) return std::nullopt;
  return Location{*x, *y};
}

std::optional<Xpm> parse_xpm(std::string_view command) {
  std::size_t i = command.find('"');
  if (i == std::string_view::npos) return std::nullopt;
  // Header ` " %d %d %d %d " %n`: exactly four integers between two quotes.
  ++i;
  Xpm x;
  int cpp = 0;
  int* fields[] = {&x.width, &x.height, &x.colors, &cpp};
  for (int* f : fields) {
    const auto v = scan_int(command, i);
    if (!v) return std::nullopt;
    *f = *v;
  }
  skip_space(command, i);
  if (!literal(command, i, "\"")) return std::nullopt;
  skip_space(command, i);
  // A line without its closing quote is read again and again (scan_quoted): the real server
  // would repeat it NCOLORS or H times, even 2^31; more lines than the datagram has characters
  // are refused here instead (the one place where we differ, and only for such datagrams).
  if (x.colors > static_cast<int>(command.size()) || x.height > static_cast<int>(command.size())) return std::nullopt;
  // rcssserver 19 reserves 1 + NCOLORS + H lines and aborts (std::length_error) when that is
  // negative, e.g. for "8 -8 2 1": refused here.
  if (1 + static_cast<std::int64_t>(x.colors) + x.height < 0) return std::nullopt;
  x.lines.push_back(std::to_string(x.width) + " " + std::to_string(x.height) + " " + std::to_string(x.colors) + " " +
                    std::to_string(cpp));
  for (int c = 0; c < x.colors; ++c) {
    auto line = scan_quoted(command, i);
    if (!line) return std::nullopt;
    x.lines.push_back(tabs_as_spaces(std::move(*line)));
  }
  const std::int64_t row_size = static_cast<std::int64_t>(x.width) * cpp;
  for (int r = 0; r < x.height; ++r) {
    auto line = scan_quoted(command, i);
    if (!line || static_cast<std::int64_t>(line->size()) != row_size) return std::nullopt;
    x.lines.push_back(tabs_as_spaces(std::move(*line)));
  }
  return x;
}

Outcome handle_command(std::string_view command, bool before_kick_off) {
  Outcome o;
  if (!before_kick_off) {
    o.replies.emplace_back("(warning only_before_kick_off)");
    return o;
  }
  const auto at = parse_location(command);
  if (!at) {
    o.replies.emplace_back("(error illegal_command_form)");
    return o;
  }
  if (at->first >= 32 || at->second >= 8) o.replies.emplace_back("(warning invalid_tile_location)");
  auto xpm = parse_xpm(command);
  if (!xpm) {
    o.replies.emplace_back("(error invalid_xpm_data)");
    return o;
  }
  if (xpm->width != 8 || xpm->height != 8) {
    o.replies.emplace_back("(warning invalid_tile_size)");
    return o;
  }
  o.replies.push_back("(ok team_graphic " + std::to_string(at->first) + " " + std::to_string(at->second) + ")");
  o.at = at;
  o.xpm = std::move(*xpm);
  return o;
}

std::string board_text(char side, const Location& at, const Xpm& xpm) {
  std::string s = "(team_graphic_";
  s += side;
  s += " (" + std::to_string(at.first) + " " + std::to_string(at.second);
  for (const auto& line : xpm.lines) {
    s += " \"";
    s += line;
    s += '"';
  }
  s += ')';
  return s;
}

std::string json_message(char side, const Location& at, const Xpm& xpm) {
  std::string s = "{\"team_graphic\":{\"side\":\"";
  s += side;
  s += "\",\"x\":" + std::to_string(at.first) + ",\"y\":" + std::to_string(at.second) + ",\"xpm\":[";
  for (std::size_t k = 0; k < xpm.lines.size(); ++k) {
    if (k) s += ',';
    s += quoted_json(xpm.lines[k]);
  }
  s += "]}}";
  return s;
}

const Xpm* Store::find(int side, const Location& at) const {
  const auto& m = tiles_[static_cast<std::size_t>(side)];
  const auto it = m.find(at);
  return it == m.end() ? nullptr : &it->second;
}

std::vector<std::pair<int, Location>> Store::take_due(Sent& sent, int budget) const {
  std::vector<std::pair<int, Location>> due;
  for (int side = 0; side < 2; ++side) {
    const auto& m = tiles_[static_cast<std::size_t>(side)];
    auto& s = sent[static_cast<std::size_t>(side)];
    if (s.size() >= m.size()) continue;
    for (auto it = m.rbegin(); it != m.rend() && static_cast<int>(due.size()) < budget; ++it) {
      if (s.count(it->first)) continue;
      s.insert(it->first);
      due.emplace_back(side, it->first);
    }
  }
  return due;
}

}  // namespace gliders::server::team_graphic
