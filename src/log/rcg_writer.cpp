// Writer of the text game logs (v6, and v4/v5 for round trips), byte-identical to rcssserver.
#include "gliders/log/rcg_writer.h"

#include <algorithm>

#include "gliders/core/numfmt.h"
#include "internal.h"

namespace gliders::log {
namespace {

void append_player(std::string& s, const Player& p, int version) {
  s += "((";
  s += p.side;
  s += ' ';
  append_num(s, p.unum);
  s += ") ";
  append_num(s, p.type);
  s += ' ';
  append_hex_showbase(s, p.state);
  for (double v : {p.x, p.y, p.vx, p.vy, p.body, p.neck}) {
    s += ' ';
    append_num(s, v);
  }
  if (p.pointing) {
    s += ' ';
    append_num(s, p.point_x);
    s += ' ';
    append_num(s, p.point_y);
  }
  s += " (v ";
  s += p.view_quality;
  s += ' ';
  append_num(s, p.view_width);
  s += ')';
  if (version >= 6) {
    s += " (fp ";
    append_num(s, p.focus_dist);
    s += ' ';
    append_num(s, p.focus_dir);
    s += ')';
  }
  s += " (s ";
  append_num(s, p.stamina);
  s += ' ';
  append_num(s, p.effort);
  s += ' ';
  append_num(s, p.recovery);
  if (version >= 5) {
    s += ' ';
    append_num(s, p.capacity);
  }
  s += ')';
  if (p.focus_side) {
    s += " (f ";
    s += p.focus_side;
    s += ' ';
    append_num(s, p.focus_unum);
    s += ')';
  }
  const Counters& c = p.counters;
  s += " (c ";
  const int counts[12] = {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say, c.tackle,
                          c.pointto, c.attentionto, c.change_focus};
  const int n = version >= 6 ? 12 : 11;
  for (int i = 0; i < n; ++i) {
    if (i) s += ' ';
    append_num(s, counts[i]);
  }
  s += "))";
}

void append_params(std::string& s, const char* head, const ParamRecord& r) {
  if (!r.raw.empty() && r.raw.front() == '(') {
    s += r.raw;
    return;
  }
  // The server writes "(server_param (a 1)(b 2))": a space after the head only.
  s += '(';
  s += head;
  s += ' ';
  for (const auto& [k, v] : r.values) {
    s += "(";
    s += k;
    s += ' ';
    s += v;
    s += ')';
  }
  s += ')';
}

void append_show(std::string& s, const Frame& f, int version) {
  s += "(show ";
  append_num(s, f.cycle);
  s += " ((b)";
  for (double v : {f.ball.x, f.ball.y, f.ball.vx, f.ball.vy}) {
    s += ' ';
    append_num(s, v);
  }
  s += ')';
  for (const Player& p : f.players) {
    s += ' ';
    append_player(s, p, version);
  }
  s += ')';
}

// The server's order when a game has no recorded order: per show, first the msgs, playmode and
// team records of cycles up to it, then the show; what remains after the last show at the end.
std::vector<RecordRef> default_order(const Game& g) {
  std::vector<RecordRef> o;
  std::size_t pm = 0, tm = 0, ms = 0;
  for (std::uint32_t i = 0; i < g.frames.size(); ++i) {
    const int c = g.frames[i].cycle;
    while (ms < g.msgs.size() && g.msgs[ms].cycle < c) o.push_back({RecordKind::Msg, static_cast<std::uint32_t>(ms++)});
    while (pm < g.playmodes.size() && g.playmodes[pm].cycle <= c)
      o.push_back({RecordKind::PlayMode, static_cast<std::uint32_t>(pm++)});
    while (tm < g.teams.size() && g.teams[tm].cycle <= c && (i + 1 == g.frames.size() ? tm + 1 < g.teams.size() : true))
      o.push_back({RecordKind::Team, static_cast<std::uint32_t>(tm++)});
    o.push_back({RecordKind::Show, i});
  }
  while (pm < g.playmodes.size()) o.push_back({RecordKind::PlayMode, static_cast<std::uint32_t>(pm++)});
  while (ms < g.msgs.size()) o.push_back({RecordKind::Msg, static_cast<std::uint32_t>(ms++)});
  while (tm < g.teams.size()) o.push_back({RecordKind::Team, static_cast<std::uint32_t>(tm++)});
  return o;
}

}  // namespace

std::string format_show(const Frame& frame, int version) {
  std::string s;
  s.reserve(4096);
  append_show(s, frame, version);
  return s;
}
std::string format_show_v6(const Frame& frame) { return format_show(frame, 6); }

std::string format_playmode(const PlayModeRecord& r) {
  std::string s = "(playmode ";
  append_num(s, r.cycle);
  s += ' ';
  s += r.name.empty() ? std::string(playmode_name(r.mode)) : r.name;
  s += ')';
  return s;
}

std::string format_team(const TeamRecord& r) {
  std::string s = "(team ";
  append_num(s, r.cycle);
  s += ' ';
  s += r.name_l.empty() ? "null" : r.name_l;
  s += ' ';
  s += r.name_r.empty() ? "null" : r.name_r;
  for (int v : {r.score_l, r.score_r}) {
    s += ' ';
    append_num(s, v);
  }
  if (r.has_penalties)
    for (int v : {r.pen_score_l, r.pen_miss_l, r.pen_score_r, r.pen_miss_r}) {
      s += ' ';
      append_num(s, v);
    }
  s += ')';
  return s;
}

std::string format_msg(const MsgRecord& r) {
  std::string s = "(msg ";
  append_num(s, r.cycle);
  s += ' ';
  append_num(s, r.board);
  s += " \"";
  s += r.text;
  s += "\")";
  return s;
}

std::string write_rcg_text(const Game& g, int version) {
  if (version < 4 || version > 6) version = 6;
  std::string s;
  s.reserve(g.frames.size() * 5200 + 65536);
  s += "ULG";
  s += static_cast<char>('0' + version);
  s += '\n';
  const bool has_param_order = std::any_of(g.order.begin(), g.order.end(), [](const RecordRef& r) {
    return r.kind == RecordKind::ServerParam || r.kind == RecordKind::PlayerParam || r.kind == RecordKind::PlayerType;
  });
  if (!has_param_order) {
    if (g.server_param) append_params(s, "server_param", *g.server_param), s += '\n';
    if (g.player_param) append_params(s, "player_param", *g.player_param), s += '\n';
    for (const ParamRecord& t : g.player_types) append_params(s, "player_type", t), s += '\n';
  }
  const std::vector<RecordRef> fallback = g.order.empty() ? default_order(g) : std::vector<RecordRef>{};
  for (const RecordRef& r : g.order.empty() ? fallback : g.order) {
    switch (r.kind) {
      case RecordKind::ServerParam:
        if (g.server_param) append_params(s, "server_param", *g.server_param);
        break;
      case RecordKind::PlayerParam:
        if (g.player_param) append_params(s, "player_param", *g.player_param);
        break;
      case RecordKind::PlayerType:
        if (r.index < g.player_types.size()) append_params(s, "player_type", g.player_types[r.index]);
        break;
      case RecordKind::PlayMode: s += format_playmode(g.playmodes.at(r.index)); break;
      case RecordKind::Team: s += format_team(g.teams.at(r.index)); break;
      case RecordKind::Show: append_show(s, g.frames.at(r.index), version); break;
      case RecordKind::Msg: s += format_msg(g.msgs.at(r.index)); break;
    }
    s += '\n';
  }
  return s;
}

std::string write_rcg_v6_text(const Game& game) { return write_rcg_text(game, 6); }

Result<void> write_rcg(const Game& game, const std::string& path, bool gzip) {
  const std::string text = write_rcg_v6_text(game);
  return detail::write_file(path, gzip ? detail::gzip(text) : text);
}

std::string gzip_bytes(std::string_view data, int level) { return detail::gzip(data, level); }
Result<std::string> gunzip_bytes(std::string_view data) { return detail::gunzip(data, "gzip"); }

}  // namespace gliders::log
