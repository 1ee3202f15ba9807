// The text log (rcl): reader, writer and grouping by (cycle, stoppage).
#include "gliders/log/rcl.h"

#include <charconv>

#include "internal.h"

namespace gliders::log {
namespace {

bool to_int(std::string_view s, int& out) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size() && !s.empty();
}

// "HELIOS_L_1" → team HELIOS_L, unum 1; "HELIOS_L_Coach" → coach; "Coach" → offline coach.
void split_sender(RclLine& l) {
  if (l.sender == "Coach") {
    l.coach = true;
    return;
  }
  const auto us = l.sender.rfind('_');
  if (us == std::string::npos) {
    l.team = l.sender;
    return;
  }
  l.team = l.sender.substr(0, us);
  const std::string tail = l.sender.substr(us + 1);
  if (tail == "Coach") {
    l.coach = true;
  } else if (!to_int(tail, l.unum) || l.unum < 1 || l.unum > 11) {
    l.unum = 0;
    l.team = l.sender;
  }
}

// The team named by an "(init NAME ...)" command, or "".
std::string_view init_team(std::string_view msg) {
  if (!msg.starts_with("(init ")) return {};
  msg.remove_prefix(6);
  const auto e = msg.find_first_of(" ()");
  return msg.substr(0, e);
}

}  // namespace

std::vector<std::string_view> split_commands(std::string_view m) {
  std::vector<std::string_view> out;
  int depth = 0;
  bool in_str = false;
  std::size_t start = 0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const char c = m[i];
    if (in_str) {
      if (c == '\\' && i + 1 < m.size()) {
        ++i;
      } else if (c == '"') {
        in_str = false;
      }
      continue;
    }
    if (c == '"' && depth > 0) {
      in_str = true;
    } else if (c == '(') {
      if (depth++ == 0) start = i;
    } else if (c == ')' && depth > 0) {
      if (--depth == 0) out.push_back(m.substr(start, i - start + 1));
    }
  }
  if (depth > 0) out.push_back(m.substr(start));  // unterminated last command: keep it as sent
  return out;
}

std::vector<RclStep> Rcl::steps() const {
  std::string l = team_l, r = team_r;
  if (l.empty() || r.empty()) {
    for (const RclLine& line : lines) {
      if (line.kind != RclLine::Kind::Recv) continue;
      const std::string_view t = init_team(line.message);
      if (t.empty()) continue;
      if (l.empty()) l = std::string(t);
      else if (r.empty() && t != l) r = std::string(t);
    }
  }
  std::vector<RclStep> out;
  for (const RclLine& line : lines) {
    if (out.empty() || out.back().cycle != line.cycle || out.back().stoppage != line.stoppage) {
      out.emplace_back();
      out.back().cycle = line.cycle;
      out.back().stoppage = line.stoppage;
    }
    RclStep& s = out.back();
    if (line.kind == RclLine::Kind::Referee) {
      s.referee.push_back(line.message);
      continue;
    }
    if (line.kind != RclLine::Kind::Recv) continue;
    std::vector<std::string>* dst = nullptr;
    const int side = line.team == l ? 0 : line.team == r ? 1 : -1;
    if (line.coach && line.team.empty()) {
      dst = &s.offline_coach;
    } else if (side < 0) {
      continue;
    } else if (line.coach) {
      dst = &s.coach[static_cast<std::size_t>(side)];
    } else if (line.unum >= 1) {
      dst = &s.player[static_cast<std::size_t>(side * 11 + line.unum - 1)];
    }
    if (!dst) continue;
    for (std::string_view c : split_commands(line.message)) dst->emplace_back(c);
  }
  return out;
}

RclReadOutcome read_rcl_partial(std::string_view bytes, std::string_view where) {
  RclReadOutcome out;
  std::string inflated;
  const std::string_view data = detail::plain_text(bytes, where, inflated, out.error);
  std::size_t pos = 0;
  while (pos < data.size()) {
    const std::size_t start = pos;
    std::size_t nl = data.find('\n', pos);
    const bool last = nl == std::string_view::npos;
    if (last) nl = data.size();
    std::string_view line = data.substr(pos, nl - pos);
    pos = last ? data.size() : nl + 1;
    if (line.empty()) continue;
    const auto bad = [&](const char* what) {
      if (!out.error) out.error = Error{std::string(where), start, last ? std::string("truncated line: ") + what : what};
    };
    const auto comma = line.find(',');
    const auto tab = line.find('\t');
    RclLine l;
    if (comma == std::string_view::npos || tab == std::string_view::npos || comma > tab ||
        !to_int(line.substr(0, comma), l.cycle) || !to_int(line.substr(comma + 1, tab - comma - 1), l.stoppage)) {
      bad("expected CYCLE,STOPPAGE<TAB>TEXT");
      break;
    }
    const std::string_view text = line.substr(tab + 1);
    if (text.starts_with("Recv ")) {
      const auto colon = text.find(": ");
      if (colon == std::string_view::npos) {
        bad("Recv line without ': '");
        break;
      }
      l.kind = RclLine::Kind::Recv;
      l.sender = std::string(text.substr(5, colon - 5));
      l.message = std::string(text.substr(colon + 2));
      split_sender(l);
    } else if (text.starts_with("(referee ") && text.ends_with(")")) {
      l.kind = RclLine::Kind::Referee;
      l.message = std::string(text.substr(9, text.size() - 10));
    } else {
      l.kind = RclLine::Kind::Other;
      l.message = std::string(text);
      out.rcl.warnings.push_back(std::string(where) + ":" + std::to_string(start) + ": unknown rcl line kept verbatim");
    }
    out.rcl.lines.push_back(std::move(l));
  }
  // Sides from the first inits.
  for (const RclLine& line : out.rcl.lines) {
    if (line.kind != RclLine::Kind::Recv) continue;
    const std::string_view t = init_team(line.message);
    if (t.empty()) continue;
    if (out.rcl.team_l.empty()) out.rcl.team_l = std::string(t);
    else if (out.rcl.team_r.empty() && t != out.rcl.team_l) out.rcl.team_r = std::string(t);
  }
  return out;
}

Result<Rcl> read_rcl_memory(std::string_view bytes, std::string_view where) {
  auto r = read_rcl_partial(bytes, where);
  if (r.error) return tl::unexpected(*r.error);
  return std::move(r.rcl);
}

Result<Rcl> read_rcl(const std::string& path) {
  auto bytes = detail::read_file(path);
  if (!bytes) return tl::unexpected(bytes.error());
  return read_rcl_memory(*bytes, path);
}

std::string format_rcl_line(const RclLine& l) {
  std::string s = std::to_string(l.cycle);
  s += ',';
  s += std::to_string(l.stoppage);
  s += '\t';
  switch (l.kind) {
    case RclLine::Kind::Recv:
      s += "Recv ";
      s += l.sender;
      s += ": ";
      s += l.message;
      break;
    case RclLine::Kind::Referee:
      s += "(referee ";
      s += l.message;
      s += ')';
      break;
    case RclLine::Kind::Other: s += l.message; break;
  }
  return s;
}

std::string write_rcl_text(const Rcl& rcl) {
  std::string s;
  s.reserve(rcl.lines.size() * 48);
  for (const RclLine& l : rcl.lines) {
    s += format_rcl_line(l);
    s += '\n';
  }
  return s;
}

Result<void> write_rcl(const Rcl& rcl, const std::string& path, bool gzip) {
  const std::string text = write_rcl_text(rcl);
  return detail::write_file(path, gzip ? detail::gzip(text) : text);
}

}  // namespace gliders::log
