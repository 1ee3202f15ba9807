// Reader of the JSON game log of rcssserver 18/19 (game_log_version -1): a JSON array whose
// elements are one-key objects, one per line: version, timestamp, server_param, player_param,
// player_type, playmode, team, show, msg.
#include <cmath>
#include <nlohmann/json.hpp>

#include "internal.h"

namespace gliders::log::detail {
namespace {

using json = nlohmann::ordered_json;

int get_int(const json& o, const char* key, int def = 0) {
  const auto it = o.find(key);
  if (it == o.end() || !it->is_number()) return def;
  // Through double, clamped: a hostile value must not overflow the conversion.
  const double d = it->get<double>();
  return std::isfinite(d) && std::abs(d) < 2e9 ? static_cast<int>(d) : def;
}
double get_num(const json& o, const char* key, double def = 0) {
  const auto it = o.find(key);
  return it != o.end() && it->is_number() ? it->get<double>() : def;
}
std::string get_str(const json& o, const char* key) {
  const auto it = o.find(key);
  return it != o.end() && it->is_string() ? it->get<std::string>() : std::string();
}
char get_char(const json& o, const char* key, char def) {
  const std::string s = get_str(o, key);
  return s.size() == 1 ? s[0] : def;
}

ParamRecord params(const json& rec, const json& body) {
  ParamRecord r;
  r.raw = rec.dump(-1, ' ', false, json::error_handler_t::replace);
  for (auto it = body.begin(); it != body.end(); ++it) r.values.emplace_back(it.key(), it.value().dump(-1, ' ', false, json::error_handler_t::replace));
  return r;
}

// Returns an empty string when the record was understood, else what was wrong.
std::string record(const json& rec, Game& g, FrameTracker& t, std::string_view where, std::size_t offset) {
  if (!rec.is_object() || rec.size() != 1) return "record is not a one-key object";
  const std::string& key = rec.begin().key();
  const json& b = rec.begin().value();
  if (key == "version") {
    if (!b.is_string()) return "bad version";
    g.json_version = b.get<std::string>();
    g.version = std::atoi(g.json_version.c_str());
  } else if (key == "timestamp") {
    if (b.is_string()) g.json_timestamp = b.get<std::string>();
  } else if (key == "server_param" || key == "player_param" || key == "player_type") {
    if (!b.is_object()) return "bad " + key;
    if (key == "server_param") {
      g.server_param = params(rec, b);
      g.order.push_back({RecordKind::ServerParam, 0});
    } else if (key == "player_param") {
      g.player_param = params(rec, b);
      g.order.push_back({RecordKind::PlayerParam, 0});
    } else {
      g.order.push_back({RecordKind::PlayerType, static_cast<std::uint32_t>(g.player_types.size())});
      g.player_types.push_back(params(rec, b));
    }
  } else if (key == "playmode") {
    if (!b.is_object()) return "bad playmode";
    PlayModeRecord r;
    r.cycle = get_int(b, "time");
    r.stime = get_int(b, "stime", -1);
    r.name = get_str(b, "mode");
    r.mode = playmode_id(r.name);
    add_playmode(g, t, std::move(r));
  } else if (key == "team") {
    if (!b.is_object() || !b.contains("l") || !b.contains("r")) return "bad team";
    TeamRecord r;
    r.cycle = get_int(b, "time");
    r.stime = get_int(b, "stime", -1);
    const json& l = b["l"];
    const json& rr = b["r"];
    r.name_l = get_str(l, "name");
    r.name_r = get_str(rr, "name");
    if (r.name_l.empty()) r.name_l = "null";
    if (r.name_r.empty()) r.name_r = "null";
    r.score_l = get_int(l, "score");
    r.score_r = get_int(rr, "score");
    if (l.contains("pen_score") || rr.contains("pen_score")) {
      r.has_penalties = true;
      r.pen_score_l = get_int(l, "pen_score");
      r.pen_miss_l = get_int(l, "pen_miss");
      r.pen_score_r = get_int(rr, "pen_score");
      r.pen_miss_r = get_int(rr, "pen_miss");
    }
    add_team(g, t, std::move(r));
  } else if (key == "msg") {
    if (!b.is_object()) return "bad msg";
    MsgRecord m;
    m.cycle = get_int(b, "time");
    m.stime = get_int(b, "stime", -1);
    m.board = get_int(b, "board", 1);
    m.text = get_str(b, "message");
    add_msg(g, std::move(m));
  } else if (key == "show") {
    if (!b.is_object() || !b.contains("ball") || !b.contains("players") || !b["players"].is_array())
      return "bad show";
    Frame f;
    f.cycle = get_int(b, "time");
    f.stime = get_int(b, "stime", -1);
    const json& ball = b["ball"];
    f.ball = Ball{get_num(ball, "x"), get_num(ball, "y"), get_num(ball, "vx"), get_num(ball, "vy")};
    for (std::size_t i = 0; i < 22; ++i) {
      f.players[i].side = i < 11 ? 'l' : 'r';
      f.players[i].unum = static_cast<int>(i % 11) + 1;
    }
    for (const json& pj : b["players"]) {
      if (!pj.is_object()) return "bad player";
      Player p;
      p.side = get_char(pj, "side", 'n');
      p.unum = get_int(pj, "unum");
      if ((p.side != 'l' && p.side != 'r') || p.unum < 1 || p.unum > 11) return "bad player side/unum";
      p.type = get_int(pj, "type");
      p.state = static_cast<std::uint32_t>(get_int(pj, "state"));  // fits: state bits < 2^21
      p.x = get_num(pj, "x");
      p.y = get_num(pj, "y");
      p.vx = get_num(pj, "vx");
      p.vy = get_num(pj, "vy");
      p.body = get_num(pj, "body");
      p.neck = get_num(pj, "neck");
      if (pj.contains("px") && pj.contains("py")) {
        p.pointing = true;
        p.point_x = get_num(pj, "px");
        p.point_y = get_num(pj, "py");
      }
      p.view_quality = get_char(pj, "vq", 'h');
      p.view_width = get_num(pj, "vw");
      if (pj.contains("fdist")) {
        p.has_focus_point = true;
        p.focus_dist = get_num(pj, "fdist");
        p.focus_dir = get_num(pj, "fdir");
      }
      p.stamina = get_num(pj, "stamina");
      p.effort = get_num(pj, "effort");
      p.recovery = get_num(pj, "recovery");
      p.capacity = get_num(pj, "capacity", -1);
      if (pj.contains("fside")) {
        p.focus_side = get_char(pj, "fside", 0);
        p.focus_unum = get_int(pj, "fnum");
      }
      Counters& c = p.counters;
      c.kick = get_int(pj, "kick");
      c.dash = get_int(pj, "dash");
      c.turn = get_int(pj, "turn");
      c.catch_ = get_int(pj, "catch");
      c.move = get_int(pj, "move");
      c.turn_neck = get_int(pj, "turn_neck");
      c.change_view = get_int(pj, "change_view");
      c.say = get_int(pj, "say");
      c.tackle = get_int(pj, "tackle");
      c.pointto = get_int(pj, "pointto");
      c.attentionto = get_int(pj, "attentionto");
      c.change_focus = get_int(pj, "change_focus");
      f.players[(p.side == 'r' ? 11u : 0u) + static_cast<std::size_t>(p.unum - 1)] = p;
    }
    add_frame(g, t, std::move(f));
  } else {
    g.warnings.push_back(std::string(where) + ":" + std::to_string(offset) + ": unknown JSON record \"" + key +
                         "\" skipped");
  }
  return {};
}

}  // namespace

void read_json(std::string_view data, std::string_view where, ReadOutcome& out) {
  Game& g = out.game;
  g.version = 0;
  FrameTracker t;
  // The server writes one record per line; reading line by line keeps everything before a
  // truncation. A file laid out otherwise is parsed as a whole.
  std::size_t pos = data.find('[');
  pos = pos == std::string_view::npos ? data.size() : pos + 1;
  bool closed = false;
  bool any = false;
  while (pos < data.size()) {
    const std::size_t start = pos;
    std::size_t nl = data.find('\n', pos);
    if (nl == std::string_view::npos) nl = data.size();
    std::string_view line = data.substr(pos, nl - pos);
    pos = nl + 1;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
    while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) line.remove_prefix(1);
    if (line.empty()) continue;
    if (line == "]") {
      closed = true;
      break;
    }
    if (line.back() == ',') line.remove_suffix(1);
    if (line.size() > 1 && line.back() == ']' && line[line.size() - 2] == '}') {
      line.remove_suffix(1);
      closed = true;
    }
    json rec = json::parse(line, nullptr, false);
    if (rec.is_discarded()) {
      if (!any) {
        // Not one record per line: try the whole document.
        json all = json::parse(data, nullptr, false);
        if (all.is_discarded() || !all.is_array()) {
          out.error = Error{std::string(where), start, "bad JSON game log"};
          return;
        }
        for (const json& r : all) {
          const std::string why = record(r, g, t, where, 0);
          if (!why.empty()) {
            out.error = Error{std::string(where), 0, why};
            return;
          }
        }
        return;
      }
      out.error = Error{std::string(where), start, pos > data.size() ? "truncated JSON record" : "bad JSON record"};
      return;
    }
    any = true;
    const std::string why = record(rec, g, t, where, start);
    if (!why.empty()) {
      out.error = Error{std::string(where), start, why};
      return;
    }
    if (closed) break;
  }
  if (!closed) out.error = Error{std::string(where), data.size(), "truncated JSON game log (no closing ']')"};
}

}  // namespace gliders::log::detail
