// The JSON monitor protocol (rcssserver 20) written from the log model, and the text monitor
// show read into it.
#include "gliders/log/monitor_json.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <variant>
#include <nlohmann/json.hpp>

#include "gliders/core/sexp.h"

namespace gliders::log {
namespace {

using nlohmann::json;

void append_string(std::string& out, std::string_view s) {
  // nlohmann's escaping; invalid UTF-8 (a team's say text) is replaced rather than thrown.
  out += json(std::string(s)).dump(-1, ' ', false, json::error_handler_t::replace);
}

void team_side(std::string& o, const std::string& name, int score, bool pen, int pen_score, int pen_miss) {
  o += "{\"name\":";
  if (name.empty() || name == "null") o += "null";
  else append_string(o, name);
  fmt::format_to(std::back_inserter(o), ",\"score\":{}", score);
  if (pen) fmt::format_to(std::back_inserter(o), ",\"pen_score\":{},\"pen_miss\":{}", pen_score, pen_miss);
  o += '}';
}

template <class Params>
std::string params_json(const char* key, const Params& p) {
  json body = json::object();
  for (const ParamInfo& info : Params::table()) {
    const auto v = p.get(info.name);
    if (!v) continue;
    std::visit([&](const auto& x) { body[std::string(info.name)] = x; }, *v);
  }
  return json{{key, body}}.dump(-1, ' ', false, json::error_handler_t::replace);
}

// JSON has no NaN or infinity; a hostile text show may carry them.
double finite(double v) { return std::isfinite(v) ? v : 0.0; }

}  // namespace

std::string server_param_json(const ServerParams& sp) { return params_json("server_param", sp); }
std::string player_param_json(const PlayerParams& pp) { return params_json("player_param", pp); }

std::string monitor_show_json(const Frame& f, std::string_view mode, const TeamRecord& t) {
  std::string o;
  o.reserve(4096);
  auto out = std::back_inserter(o);
  fmt::format_to(out, "{{\"show\":{{\"time\":{}", f.cycle);
  if (f.stoppage > 0) fmt::format_to(out, ",\"stime\":{}", f.stoppage);
  o += ",\"mode\":";
  append_string(o, mode);
  o += ",\"team\":{\"l\":";
  team_side(o, t.name_l, t.score_l, t.has_penalties, t.pen_score_l, t.pen_miss_l);
  o += ",\"r\":";
  team_side(o, t.name_r, t.score_r, t.has_penalties, t.pen_score_r, t.pen_miss_r);
  fmt::format_to(out, "}},\"ball\":{{\"x\":{},\"y\":{},\"vx\":{},\"vy\":{}}},\"players\":[", finite(f.ball.x),
                 finite(f.ball.y), finite(f.ball.vx), finite(f.ball.vy));
  for (std::size_t i = 0; i < f.players.size(); ++i) {
    const Player& p = f.players[i];
    if (i) o += ',';
    fmt::format_to(out, "{{\"side\":\"{}\",\"unum\":{},\"type\":{},\"state\":{},\"x\":{},\"y\":{},\"vx\":{},\"vy\":{},"
                        "\"body\":{},\"neck\":{}",
                   p.side, p.unum, p.type, p.state, finite(p.x), finite(p.y), finite(p.vx), finite(p.vy),
                   finite(p.body), finite(p.neck));
    if (p.pointing) fmt::format_to(out, ",\"px\":{},\"py\":{}", finite(p.point_x), finite(p.point_y));
    fmt::format_to(out, ",\"vq\":\"{}\",\"vw\":{},\"fdist\":{},\"fdir\":{},\"stamina\":{},\"effort\":{},\"recovery\":{}",
                   p.view_quality == 'l' ? 'l' : 'h', finite(p.view_width), finite(p.focus_dist), finite(p.focus_dir), finite(p.stamina),
                   finite(p.effort), finite(p.recovery));
    if (p.capacity >= 0) fmt::format_to(out, ",\"capacity\":{}", finite(p.capacity));
    if (p.state != 0 && (p.focus_side == 'l' || p.focus_side == 'r')) fmt::format_to(out, ",\"fside\":\"{}\",\"fnum\":{}", p.focus_side, p.focus_unum);
    o += '}';
  }
  o += "]}}";
  return o;
}

std::string monitor_msg_json(int time, int stime, int board, std::string_view text) {
  std::string o = fmt::format("{{\"msg\":{{\"time\":{}", time);
  if (stime > 0) o += fmt::format(",\"stime\":{}", stime);
  o += fmt::format(",\"board\":{},\"message\":", board);
  append_string(o, text);
  o += "}}";
  return o;
}

Result<std::string> param_message_json(std::string_view message) {
  auto doc = sexp::parse(message, "param message");
  if (!doc) return tl::unexpected(doc.error());
  if (doc->size() != 1 || !(*doc)[0].is_list() || (*doc)[0].size() < 1)
    return fail("param message", 0, "not one list");
  const sexp::View rec = (*doc)[0];
  const std::string head(rec.head());
  json body = json::object();
  bool first = true;
  for (sexp::View item : rec) {
    if (first) {
      first = false;
      continue;
    }
    if (!item.is_list() || item.size() != 2 || !item[0].is_atom())
      return fail("param message", 0, "bad item in (" + head + " ...)");
    const std::string name(item[0].text());
    const sexp::View v = item[1];
    if (v.is_string()) {
      body[name] = std::string(v.text());
    } else if (const auto i = v.as_int(); i && v.text().find_first_of(".eE") == std::string_view::npos) {
      body[name] = *i;
    } else if (const auto d = v.as_double()) {
      body[name] = *d;
    } else {
      body[name] = std::string(v.text());
    }
  }
  return json{{head, body}}.dump(-1, ' ', false, json::error_handler_t::replace);  // bytes from the wire: not always UTF-8
}

Result<MonitorShow> parse_monitor_show(std::string_view text) {
  const auto bad = [&](std::size_t at, const std::string& what) { return fail("monitor show", at, what); };
  if (!text.starts_with("(show ")) return bad(0, "not a show");
  MonitorShow out;
  // Cut "(pm M) (tm ...)" out of the text; what is left is an rcg v6 show line.
  std::string line(text);
  while (!line.empty() && (line.back() == '\0' || line.back() == '\n')) line.pop_back();
  const auto cut_list = [&](std::string_view head) -> std::optional<std::string> {
    std::string needle(1, '(');
    needle.append(head);
    needle.push_back(' ');
    const std::size_t at = line.find(needle);
    const std::size_t ball = line.find("((b)");
    if (at == std::string::npos || (ball != std::string::npos && at > ball)) return std::nullopt;
    const std::size_t end = line.find(')', at);
    if (end == std::string::npos) return std::nullopt;
    std::string inner = line.substr(at + head.size() + 2, end - at - head.size() - 2);
    std::size_t from = at;
    if (from > 0 && line[from - 1] == ' ') --from;
    line.erase(from, end + 1 - from);
    return inner;
  };
  if (const auto pm = cut_list("pm")) {
    int m = 0;
    const auto [p, ec] = std::from_chars(pm->data(), pm->data() + pm->size(), m);
    if (ec != std::errc()) return bad(0, "bad (pm ...)");
    (void)p;
    out.mode = m;
  }
  if (const auto tm = cut_list("tm")) {
    const std::string list = "(" + *tm + ")";  // the document's views point into it
    auto doc = sexp::parse(list, "monitor show");
    if (!doc || doc->size() != 1 || (*doc)[0].size() < 4) return bad(0, "bad (tm ...)");
    const sexp::View t = (*doc)[0];
    out.teams.name_l = std::string(t[0].text());
    out.teams.name_r = std::string(t[1].text());
    out.teams.score_l = static_cast<int>(t[2].as_int().value_or(0));
    out.teams.score_r = static_cast<int>(t[3].as_int().value_or(0));
    if (t.size() >= 8) {
      out.teams.has_penalties = true;
      out.teams.pen_score_l = static_cast<int>(t[4].as_int().value_or(0));
      out.teams.pen_miss_l = static_cast<int>(t[5].as_int().value_or(0));
      out.teams.pen_score_r = static_cast<int>(t[6].as_int().value_or(0));
      out.teams.pen_miss_r = static_cast<int>(t[7].as_int().value_or(0));
    }
  }
  auto g = read_rcg_memory("ULG6\n" + line + "\n", "monitor show");
  if (!g) return tl::unexpected(g.error());
  if (g->frames.size() != 1) return bad(0, "no show record");
  out.frame = g->frames.front();
  out.frame.playmode = out.mode;
  out.frame.score_l = out.teams.score_l;
  out.frame.score_r = out.teams.score_r;
  out.teams.cycle = out.frame.cycle;
  return out;
}

}  // namespace gliders::log
