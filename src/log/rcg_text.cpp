// Reader of the text game logs v4, v5 and v6 ("ULG4".."ULG6"): one record per line.
#include <charconv>
#include <cmath>
#include <cstring>

#include "gliders/core/sexp.h"
#include "internal.h"

namespace gliders::log::detail {
namespace {

bool to_int(std::string_view s, int& out) {
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

bool num(const sexp::View& v, double& out) {
  if (!v.is_atom()) return false;
  const auto d = v.as_double();
  if (!d) return false;
  out = *d;
  return true;
}

bool num(const sexp::View& v, int& out) {
  if (!v.is_atom()) return false;
  const auto d = v.as_int();
  if (!d) return false;
  out = static_cast<int>(*d);
  return true;
}

// "(server_param (name value)...)" → values. Strings keep their quotes.
bool parse_params(const sexp::View& rec, ParamRecord& r) {
  bool first = true;
  for (sexp::View item : rec) {
    if (first) {
      first = false;
      continue;
    }
    if (!item.is_list() || item.size() != 2 || !item[0].is_atom()) return false;
    const sexp::View v = item[1];
    if (v.is_string()) {
      std::string q;
      q.reserve(v.text().size() + 2);
      q.push_back('"');
      q.append(v.text());
      q.push_back('"');
      r.values.emplace_back(std::string(item[0].text()), std::move(q));
    }
    else if (v.is_atom())
      r.values.emplace_back(std::string(item[0].text()), std::string(v.text()));
    else
      return false;
  }
  return true;
}

// One "((l 1) TYPE STATE X Y VX VY BODY NECK [PX PY] (v Q W) (fp D A) (s ...) [(f S U)] (c ...))".
bool parse_player(const sexp::View& pv, Player& p, std::string& why) {
  sexp::View id = pv[0];
  if (!id.is_list() || id.size() != 2 || !id[0].is_atom() || id[0].text().size() != 1) {
    why = "bad player id";
    return false;
  }
  p.side = id[0].text()[0];
  if ((p.side != 'l' && p.side != 'r') || !num(id[1], p.unum) || p.unum < 1 || p.unum > 11) {
    why = "bad player id";
    return false;
  }
  double nums[10];
  std::size_t n = 0;
  sexp::View it = id.next();
  for (; it && it.is_atom() && n < 10; it = it.next()) {
    if (n == 1) {
      const auto st = it.as_int();
      if (!st || *st < 0) {
        why = "bad player state";
        return false;
      }
      p.state = static_cast<std::uint32_t>(*st);
      nums[n++] = 0;
      continue;
    }
    if (!num(it, nums[n])) {
      why = "bad number in player";
      return false;
    }
    ++n;
  }
  if (n != 8 && n != 10) {
    why = "player has " + std::to_string(n) + " leading numbers (8 or 10 expected)";
    return false;
  }
  // The type is an integer in every real log; a hostile huge value must not overflow the cast.
  p.type = std::isfinite(nums[0]) && std::abs(nums[0]) < 1e9 ? static_cast<int>(nums[0]) : -1;
  p.x = nums[2];
  p.y = nums[3];
  p.vx = nums[4];
  p.vy = nums[5];
  p.body = nums[6];
  p.neck = nums[7];
  p.pointing = n == 10;
  if (p.pointing) {
    p.point_x = nums[8];
    p.point_y = nums[9];
  }
  for (; it; it = it.next()) {
    if (!it.is_list()) {
      why = "unexpected atom in player";
      return false;
    }
    const std::string_view h = it.head();
    if (h == "v") {
      if (it.size() != 3 || !it[1].is_atom() || it[1].text().size() != 1 || !num(it[2], p.view_width)) {
        why = "bad (v ...)";
        return false;
      }
      p.view_quality = it[1].text()[0];
    } else if (h == "fp") {
      if (it.size() != 3 || !num(it[1], p.focus_dist) || !num(it[2], p.focus_dir)) {
        why = "bad (fp ...)";
        return false;
      }
      p.has_focus_point = true;
    } else if (h == "s") {
      if (it.size() < 4 || it.size() > 5 || !num(it[1], p.stamina) || !num(it[2], p.effort) ||
          !num(it[3], p.recovery) || (it.size() == 5 && !num(it[4], p.capacity))) {
        why = "bad (s ...)";
        return false;
      }
    } else if (h == "f") {
      if (it.size() != 3 || !it[1].is_atom() || it[1].text().size() != 1 || !num(it[2], p.focus_unum)) {
        why = "bad (f ...)";
        return false;
      }
      p.focus_side = it[1].text()[0];
    } else if (h == "c") {
      int c[12] = {};
      const std::size_t k = it.size() - 1;
      if (k < 11 || k > 12) {
        why = "bad (c ...)";
        return false;
      }
      for (std::size_t i = 0; i < k; ++i)
        if (!num(it[i + 1], c[i])) {
          why = "bad counter";
          return false;
        }
      p.counters = Counters{c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], c[10], c[11]};
    } else {
      why = "unknown player item (" + std::string(h) + " ...)";
      return false;
    }
  }
  return true;
}

bool parse_show(const sexp::View& rec, Frame& f, std::string& why) {
  if (rec.size() != 25) {
    why = "show record has " + std::to_string(rec.size() ? rec.size() - 2 : 0) + " objects (23 expected)";
    return false;
  }
  if (!num(rec[1], f.cycle)) {
    why = "bad show time";
    return false;
  }
  const sexp::View b = rec[2];
  if (!b.is_list() || b.size() != 5 || b[0].head() != "b" || !num(b[1], f.ball.x) || !num(b[2], f.ball.y) ||
      !num(b[3], f.ball.vx) || !num(b[4], f.ball.vy)) {
    why = "bad ball";
    return false;
  }
  std::size_t i = 0;
  for (sexp::View pv = rec[3]; pv; pv = pv.next(), ++i) {
    Player p;
    if (!pv.is_list() || !parse_player(pv, p, why)) {
      why = "player " + std::to_string(i + 1) + ": " + why;
      return false;
    }
    const std::size_t slot = (p.side == 'r' ? 11u : 0u) + static_cast<std::size_t>(p.unum - 1);
    f.players[slot] = p;
  }
  return true;
}

// "(msg T B "TEXT")": the text may hold quotes and parentheses, so it is taken as everything
// between the first quote and the last quote before the final ')'.
bool parse_msg(std::string_view line, MsgRecord& m) {
  std::string_view s = line.substr(5);  // after "(msg "
  const auto sp1 = s.find(' ');
  if (sp1 == std::string_view::npos || !to_int(s.substr(0, sp1), m.cycle)) return false;
  s = s.substr(sp1 + 1);
  const auto sp2 = s.find(' ');
  if (sp2 == std::string_view::npos || !to_int(s.substr(0, sp2), m.board)) return false;
  s = s.substr(sp2 + 1);
  if (s.size() < 3 || s.front() != '"' || s.substr(s.size() - 2) != "\")") return false;
  m.text = std::string(s.substr(1, s.size() - 3));
  return true;
}

}  // namespace

void read_text(std::string_view data, Format format, std::string_view where, ReadOutcome& out) {
  Game& g = out.game;
  g.version = format == Format::V4 ? 4 : format == Format::V5 ? 5 : 6;
  FrameTracker t;
  sexp::Document doc;
  std::size_t pos = data.find('\n');
  if (pos == std::string_view::npos) {
    out.error = Error{std::string(where), data.size(), "no record after the ULG header"};
    return;
  }
  ++pos;
  const auto bad = [&](std::size_t at, std::string what) { out.error = Error{std::string(where), at, std::move(what)}; };
  while (pos < data.size()) {
    const std::size_t start = pos;
    std::size_t nl = data.find('\n', pos);
    const bool last = nl == std::string_view::npos;
    if (last) nl = data.size();
    std::string_view line = data.substr(pos, nl - pos);
    pos = last ? data.size() : nl + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    if (line.starts_with("(msg ")) {
      MsgRecord m;
      if (!parse_msg(line, m)) {
        bad(start, last ? "truncated msg record" : "bad msg record");
        return;
      }
      add_msg(g, std::move(m));
      continue;
    }
    auto parsed = sexp::parse_into(doc, line, where);
    if (!parsed) {
      bad(start + parsed.error().offset, (last ? "truncated record: " : "bad record: ") + parsed.error().what);
      return;
    }
    if (doc.size() != 1 || !doc[0].is_list()) {
      bad(start, "a record line must hold one list");
      return;
    }
    const sexp::View rec = doc[0];
    const std::string_view head = rec.head();
    std::string why;
    if (head == "show") {
      Frame f;
      if (!parse_show(rec, f, why)) {
        bad(start, "bad show record: " + why);
        return;
      }
      add_frame(g, t, std::move(f));
    } else if (head == "playmode") {
      PlayModeRecord r;
      if (rec.size() != 3 || !num(rec[1], r.cycle) || !rec[2].is_atom()) {
        bad(start, "bad playmode record");
        return;
      }
      r.name = std::string(rec[2].text());
      r.mode = playmode_id(r.name);
      if (r.mode == 0) g.warnings.push_back(std::string(where) + ":" + std::to_string(start) + ": unknown play mode " + r.name);
      add_playmode(g, t, std::move(r));
    } else if (head == "team") {
      TeamRecord r;
      const bool ok = (rec.size() == 6 || rec.size() == 10) && num(rec[1], r.cycle) && rec[2].is_atom() &&
                      rec[3].is_atom() && num(rec[4], r.score_l) && num(rec[5], r.score_r) &&
                      (rec.size() == 6 || (num(rec[6], r.pen_score_l) && num(rec[7], r.pen_miss_l) &&
                                           num(rec[8], r.pen_score_r) && num(rec[9], r.pen_miss_r)));
      if (!ok) {
        bad(start, "bad team record");
        return;
      }
      r.name_l = std::string(rec[2].text());
      r.name_r = std::string(rec[3].text());
      r.has_penalties = rec.size() == 10;
      add_team(g, t, std::move(r));
    } else if (head == "server_param" || head == "player_param" || head == "player_type") {
      ParamRecord r;
      r.raw = std::string(line);
      if (!parse_params(rec, r)) {
        bad(start, "bad " + std::string(head) + " record");
        return;
      }
      if (head == "server_param") {
        g.server_param = std::move(r);
        g.order.push_back({RecordKind::ServerParam, 0});
      } else if (head == "player_param") {
        g.player_param = std::move(r);
        g.order.push_back({RecordKind::PlayerParam, 0});
      } else {
        g.order.push_back({RecordKind::PlayerType, static_cast<std::uint32_t>(g.player_types.size())});
        g.player_types.push_back(std::move(r));
      }
    } else {
      g.warnings.push_back(std::string(where) + ":" + std::to_string(start) + ": unknown record (" +
                           std::string(head.substr(0, 40)) + " ...) skipped");
    }
  }
}

}  // namespace gliders::log::detail
