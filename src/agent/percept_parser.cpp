// Parsers of the server's messages to players and coaches (spec section 8).
#include <cmath>
#include <string>

#include "gliders/agent/percept.h"
#include "gliders/core/sexp.h"

namespace gliders::agent {
namespace {

using sexp::View;

tl::unexpected<Error> bad(std::string_view where, const View& at, std::string what) {
  return fail(std::string(where), at.valid() ? at.offset() : 0, std::move(what));
}

std::optional<double> num(const View& v) { return v.is_atom() ? v.as_double() : std::nullopt; }
std::optional<int> inum(const View& v) {
  if (!v.is_atom()) return std::nullopt;
  if (auto i = v.as_int()) return static_cast<int>(*i);
  if (auto d = v.as_double()) return static_cast<int>(std::lround(*d));
  return std::nullopt;
}

/// "(f c t 10)" -> "f c t 10"
std::string joined_name(const View& list) {
  std::string s;
  for (View c : list) {
    if (!s.empty()) s += ' ';
    if (c.is_string())
      s += '"' + std::string(c.text()) + '"';
    else
      s += c.text();
  }
  return s;
}

Result<View> parse_top(sexp::Document& doc, std::string_view text, std::string_view where,
                       std::string_view head) {
  auto r = sexp::parse_into(doc, text, where);
  if (!r) return tl::unexpected(r.error());
  View top = doc[0];
  if (!top.is_list() || top.head() != head)
    return fail(std::string(where), 0, "expected (" + std::string(head) + " ...)");
  return top;
}

std::optional<Side> side_of(std::string_view s) {
  if (s == "l") return Side::Left;
  if (s == "r") return Side::Right;
  return std::nullopt;
}

// Numbers after an object's name; returns the count of numbers and sets trailing flags.
struct Tail {
  double v[8] = {};
  int n = 0;
  bool tackle = false, kick = false, foul = false;
  Card card = Card::None;
};
Tail read_tail(View first) {
  Tail t;
  for (View c = first; c.valid(); c = c.next()) {
    if (!c.is_atom()) continue;
    if (auto d = c.as_double()) {
      if (t.n < 8) t.v[t.n++] = *d;
      continue;
    }
    std::string_view a = c.text();
    if (a == "t") t.tackle = true;
    else if (a == "k") t.kick = true;
    else if (a == "f") t.foul = true;
    else if (a == "y") t.card = Card::Yellow;
    else if (a == "r") t.card = Card::Red;
  }
  return t;
}

// Parses the (p "TEAM" U [goalie]) / (p l U [g] TYPE) name list into a player's identity.
void read_player_name(const View& name, std::string& team, int& unum, bool& goalie) {
  View c = name[1];
  if (c.is_string()) {
    team = std::string(c.text());
    c = c.next();
  }
  if (c.valid()) {
    if (auto u = inum(c)) {
      unum = *u;
      c = c.next();
    }
  }
  if (c.valid() && c.is_atom() && c.text() == "goalie") goalie = true;
}

}  // namespace

std::string_view view_width_name(ViewWidth w) {
  switch (w) {
    case ViewWidth::Narrow: return "narrow";
    case ViewWidth::Normal: return "normal";
    case ViewWidth::Wide: return "wide";
  }
  return "normal";
}
double view_angle_deg(ViewWidth w, double visible_angle) {
  switch (w) {
    case ViewWidth::Narrow: return visible_angle * 2.0 / 3.0;
    case ViewWidth::Normal: return visible_angle * 4.0 / 3.0;
    case ViewWidth::Wide: return visible_angle * 2.0;
  }
  return visible_angle;
}
int see_interval(ViewWidth w) {
  switch (w) {
    case ViewWidth::Narrow: return 1;
    case ViewWidth::Normal: return 2;
    case ViewWidth::Wide: return 3;
  }
  return 2;
}

Result<InitReply> parse_init(std::string_view text) {
  sexp::Document doc;
  auto r = sexp::parse_into(doc, text, "init");
  if (!r) return tl::unexpected(r.error());
  View top = doc[0];
  if (!top.is_list() || (top.head() != "init" && top.head() != "reconnect"))
    return fail("init", 0, "expected (init ...) or (reconnect ...)");
  InitReply out;
  out.reconnect = top.head() == "reconnect";
  auto side = side_of(top[1].text());
  if (!side) return bad("init", top[1], "expected side l or r");
  out.side = *side;
  if (out.reconnect) {
    out.play_mode = std::string(top[2].text());
    return out;
  }
  if (top[2].is_atom() && top[2].text() == "ok") {
    out.coach = true;
    return out;
  }
  auto u = inum(top[2]);
  if (!u) return bad("init", top[2], "expected a uniform number");
  out.unum = *u;
  out.play_mode = std::string(top[3].text());
  return out;
}

Result<SenseBody> parse_sense_body(std::string_view text) {
  sexp::Document doc;
  auto top = parse_top(doc, text, "sense_body", "sense_body");
  if (!top) return tl::unexpected(top.error());
  SenseBody sb;
  auto t = inum((*top)[1]);
  if (!t) return bad("sense_body", (*top)[1], "expected the time");
  sb.time = *t;
  for (View item = (*top)[2]; item.valid(); item = item.next()) {
    if (!item.is_list()) continue;
    std::string_view h = item.head();
    auto n1 = [&] { return num(item[1]).value_or(0.0); };
    auto i1 = [&] { return inum(item[1]).value_or(0); };
    if (h == "view_mode") {
      sb.view_quality = item[1].text() == "low" ? ViewQuality::Low : ViewQuality::High;
      std::string_view w = item[2].text();
      sb.view_width = w == "narrow" ? ViewWidth::Narrow : w == "wide" ? ViewWidth::Wide
                                                                      : ViewWidth::Normal;
    } else if (h == "stamina") {
      sb.stamina = n1();
      sb.effort = num(item[2]).value_or(0.0);
      sb.capacity = num(item[3]).value_or(0.0);
    } else if (h == "speed") {
      sb.speed = n1();
      sb.speed_dir = num(item[2]).value_or(0.0);
    } else if (h == "head_angle") sb.head_angle = n1();
    else if (h == "kick") sb.kick = i1();
    else if (h == "dash") sb.dash = i1();
    else if (h == "turn") sb.turn = i1();
    else if (h == "say") sb.say = i1();
    else if (h == "turn_neck") sb.turn_neck = i1();
    else if (h == "catch") sb.catch_ = i1();
    else if (h == "move") sb.move = i1();
    else if (h == "change_view") sb.change_view = i1();
    else if (h == "change_focus") sb.change_focus = i1();
    else if (h == "arm") {
      for (View a : item) {
        if (!a.is_list()) continue;
        if (a.head() == "movable") sb.arm_movable = inum(a[1]).value_or(0);
        else if (a.head() == "expires") sb.arm_expires = inum(a[1]).value_or(0);
        else if (a.head() == "count") sb.arm_count = inum(a[1]).value_or(0);
        else if (a.head() == "target") {
          sb.arm_target_dist = num(a[1]).value_or(0.0);
          sb.arm_target_dir = num(a[2]).value_or(0.0);
        }
      }
    } else if (h == "focus") {
      for (View a : item) {
        if (!a.is_list()) continue;
        if (a.head() == "target") {
          if (auto s = side_of(a[1].text())) {
            sb.focus_side = *s;
            sb.focus_unum = inum(a[2]).value_or(0);
          }
        } else if (a.head() == "count") sb.focus_count = inum(a[1]).value_or(0);
      }
    } else if (h == "tackle") {
      for (View a : item) {
        if (!a.is_list()) continue;
        if (a.head() == "expires") sb.tackle_expires = inum(a[1]).value_or(0);
        else if (a.head() == "count") sb.tackle_count = inum(a[1]).value_or(0);
      }
    } else if (h == "collision") {
      for (View a : item) {
        if (!a.is_list()) continue;
        if (a.head() == "ball") sb.collision_ball = true;
        else if (a.head() == "player") sb.collision_player = true;
        else if (a.head() == "post") sb.collision_post = true;
      }
    } else if (h == "foul") {
      for (View a : item) {
        if (!a.is_list()) continue;
        if (a.head() == "charged") sb.foul_charged = inum(a[1]).value_or(0);
        else if (a.head() == "card") {
          std::string_view c = a[1].text();
          sb.card = c == "yellow" ? Card::Yellow : c == "red" ? Card::Red : Card::None;
        }
      }
    } else if (h == "focus_point") {
      sb.focus_point_dist = n1();
      sb.focus_point_dir = num(item[2]).value_or(0.0);
    }
  }
  return sb;
}

Result<See> parse_see(std::string_view text) {
  sexp::Document doc;
  auto top = parse_top(doc, text, "see", "see");
  if (!top) return tl::unexpected(top.error());
  See see;
  auto t = inum((*top)[1]);
  if (!t) return bad("see", (*top)[1], "expected the time");
  see.time = *t;
  for (View obj = (*top)[2]; obj.valid(); obj = obj.next()) {
    if (!obj.is_list() || obj.size() < 2) return bad("see", obj, "expected an object");
    View name = obj[0];
    if (!name.is_list() || name.size() == 0) return bad("see", obj, "expected an object name");
    std::string_view k = name[0].text();
    Tail tail = read_tail(obj[1]);
    if (tail.n == 1) see.low_quality = true;
    double d = tail.n >= 2 ? tail.v[0] : 0.0;
    double dir = tail.n >= 2 ? tail.v[1] : tail.v[0];
    if (tail.n == 0) return bad("see", obj, "object without numbers");
    if (k == "f" || k == "g" || k == "F" || k == "G") {
      SeenLandmark lm;
      lm.close_only = (k == "F" || k == "G");
      lm.name = joined_name(name);
      lm.dist = d;
      lm.dir = dir;
      if (tail.n >= 4) {
        lm.dist_chg = tail.v[2];
        lm.dir_chg = tail.v[3];
      }
      see.landmarks.push_back(std::move(lm));
    } else if (k == "l") {
      SeenLine ln;
      std::string_view w = name[1].text();
      if (w == "l") ln.id = LineId::Left;
      else if (w == "r") ln.id = LineId::Right;
      else if (w == "t") ln.id = LineId::Top;
      else if (w == "b") ln.id = LineId::Bottom;
      else return bad("see", name, "unknown line");
      ln.dist = d;
      ln.dir = dir;
      see.lines.push_back(ln);
    } else if (k == "b" || k == "B") {
      SeenBall b;
      b.close_only = k == "B";
      b.dist = d;
      b.dir = dir;
      if (tail.n >= 4) {
        b.dist_chg = tail.v[2];
        b.dir_chg = tail.v[3];
      }
      see.ball = b;
    } else if (k == "p" || k == "P") {
      SeenPlayer p;
      p.close_only = k == "P";
      read_player_name(name, p.team, p.unum, p.goalie);
      p.dist = d;
      p.dir = dir;
      p.tackling = tail.tackle;
      p.kicking = tail.kick;
      // counts: 2 d dir | 3 +pdir | 4 +chg | 5 chg+pdir | 6 chg+body+head | 7 +pdir
      if (tail.n == 3) p.pointto_dir = tail.v[2];
      if (tail.n >= 4) {
        p.dist_chg = tail.v[2];
        p.dir_chg = tail.v[3];
      }
      if (tail.n == 5) p.pointto_dir = tail.v[4];
      if (tail.n >= 6) {
        p.body_dir = tail.v[4];
        p.head_dir = tail.v[5];
      }
      if (tail.n >= 7) p.pointto_dir = tail.v[6];
      see.players.push_back(std::move(p));
    } else {
      return bad("see", name, "unknown object " + std::string(k));
    }
  }
  return see;
}

Result<Hear> parse_hear(std::string_view text) {
  sexp::Document doc;
  auto top = parse_top(doc, text, "hear", "hear");
  if (!top) return tl::unexpected(top.error());
  Hear h;
  View a = (*top)[1];
  // offline coach's "(hear referee T MSG)" order
  if (a.is_atom() && a.text() == "referee") {
    h.sender = HearSender::Referee;
    h.time = inum(a.next()).value_or(0);
    View m = a.next().next();
    h.message = m.is_list() ? sexp::to_text(m) : std::string(m.text());
    return h;
  }
  auto t = inum(a);
  if (!t) return bad("hear", a, "expected the time");
  h.time = *t;
  View s = a.next();
  if (!s.valid()) return bad("hear", *top, "missing sender");
  auto rest_text = [](View m) {
    return m.is_list() ? sexp::to_text(m) : m.is_string() ? m.unescaped() : std::string(m.text());
  };
  if (s.is_list()) {  // coach hearing a player: (p "TEAM" U [goalie])
    h.sender = HearSender::Player;
    read_player_name(s, h.team, h.unum, h.goalie);
    h.message = rest_text(s.next());
    return h;
  }
  std::string_view w = s.text();
  if (w == "referee") {
    h.sender = HearSender::Referee;
    h.message = rest_text(s.next());
  } else if (w == "self") {
    h.sender = HearSender::Self;
    h.message = rest_text(s.next());
  } else if (w == "coach") {
    h.sender = HearSender::Coach;
    h.message = rest_text(s.next());
  } else if (w == "online_coach_left" || w == "online_coach_right") {
    h.sender = HearSender::OnlineCoach;
    h.coach_side = w == "online_coach_left" ? Side::Left : Side::Right;
    h.message = rest_text(s.next());
  } else if (w == "our" || w == "opp") {  // partial
    h.sender = w == "our" ? HearSender::Teammate : HearSender::Opponent;
    h.partial = true;
    h.unum = inum(s.next()).value_or(0);
  } else if (auto dir = num(s)) {
    h.dir = *dir;
    View who = s.next();
    if (who.text() == "our") {
      h.sender = HearSender::Teammate;
      h.unum = inum(who.next()).value_or(0);
      h.message = rest_text(who.next().next());
    } else if (who.text() == "opp") {
      h.sender = HearSender::Opponent;
      h.message = rest_text(who.next());
    } else {
      return bad("hear", who, "expected our or opp");
    }
  } else {
    return bad("hear", s, "unknown sender");
  }
  return h;
}

Result<GlobalState> parse_fullstate(std::string_view text) {
  sexp::Document doc;
  auto top = parse_top(doc, text, "fullstate", "fullstate");
  if (!top) return tl::unexpected(top.error());
  GlobalState g;
  g.time = inum((*top)[1]).value_or(0);
  for (View item = (*top)[2]; item.valid(); item = item.next()) {
    if (!item.is_list()) continue;
    View name = item[0];
    if (name.is_atom()) {
      if (name.text() == "pmode") g.play_mode = std::string(item[1].text());
      else if (name.text() == "score") {
        g.score_our = inum(item[1]).value_or(0);
        g.score_their = inum(item[2]).value_or(0);
      }
      continue;
    }
    if (!name.is_list()) continue;
    std::string_view k = name[0].text();
    Tail t = read_tail(item[1]);
    if (k == "b") {
      if (t.n < 4) return bad("fullstate", item, "ball needs 4 numbers");
      g.ball_pos = {t.v[0], t.v[1]};
      g.ball_vel = {t.v[2], t.v[3]};
    } else if (k == "p") {
      GlobalPlayer p;
      auto side = side_of(name[1].text());
      if (!side) return bad("fullstate", name, "expected side");
      p.side = *side;
      p.unum = inum(name[2]).value_or(0);
      View c = name[3];
      if (c.is_atom() && c.text() == "g") {
        p.goalie = true;
        c = c.next();
      }
      p.type = inum(c).value_or(-1);
      if (t.n < 6) return bad("fullstate", item, "player needs 6 numbers");
      p.pos = {t.v[0], t.v[1]};
      p.vel = {t.v[2], t.v[3]};
      p.body = t.v[4];
      p.neck = t.v[5];
      if (t.n >= 8) p.pointto_dir = t.v[7] * 180.0 / 3.14159265358979323846;
      p.tackling = t.tackle;
      p.kicking = t.kick;
      p.foul_charged = t.foul;
      p.card = t.card;
      if (View st = item.find("stamina"); st.valid()) {
        p.stamina = num(st[1]).value_or(0.0);
        p.effort = num(st[2]).value_or(0.0);
        p.recovery = num(st[3]).value_or(0.0);
        p.capacity = num(st[4]).value_or(0.0);
      }
      g.players.push_back(std::move(p));
    }
  }
  return g;
}

Result<GlobalState> parse_see_global(std::string_view text) {
  sexp::Document doc;
  auto r = sexp::parse_into(doc, text, "see_global");
  if (!r) return tl::unexpected(r.error());
  View top = doc[0];
  View first;
  if (top.is_list() && top.head() == "see_global") first = top[1];
  else if (top.is_list() && top.head() == "ok" && top[1].text() == "look") first = top[2];
  else return fail("see_global", 0, "expected (see_global ...) or (ok look ...)");
  GlobalState g;
  g.time = inum(first).value_or(0);
  for (View item = first.next(); item.valid(); item = item.next()) {
    if (!item.is_list() || !item[0].is_list()) continue;
    View name = item[0];
    std::string_view k = name[0].text();
    Tail t = read_tail(item[1]);
    if (k == "b") {
      if (t.n < 4) return bad("see_global", item, "ball needs 4 numbers");
      g.ball_pos = {t.v[0], t.v[1]};
      g.ball_vel = {t.v[2], t.v[3]};
    } else if (k == "p") {
      GlobalPlayer p;
      read_player_name(name, p.team, p.unum, p.goalie);
      if (t.n < 6) return bad("see_global", item, "player needs 6 numbers");
      p.pos = {t.v[0], t.v[1]};
      p.vel = {t.v[2], t.v[3]};
      p.body = t.v[4];
      p.neck = t.v[5];
      if (t.n >= 7) p.pointto_dir = t.v[6];
      p.tackling = t.tackle;
      p.kicking = t.kick;
      p.foul_charged = t.foul;
      p.card = t.card;
      g.players.push_back(std::move(p));
    }
  }
  return g;
}

Result<ChangePlayerType> parse_change_player_type(std::string_view text) {
  sexp::Document doc;
  auto top = parse_top(doc, text, "change_player_type", "change_player_type");
  if (!top) return tl::unexpected(top.error());
  ChangePlayerType c;
  View a = (*top)[1];
  if (a.is_atom() && side_of(a.text())) a = a.next();  // monitor/coach form with side
  auto u = inum(a);
  if (!u) return bad("change_player_type", a, "expected a uniform number");
  c.unum = *u;
  View b = a.next();
  if (b.valid()) {
    if (b.text() == "goalie") c.goalie = true;
    else if (auto t = inum(b)) c.type = *t;
  }
  return c;
}

Result<Percept> parse_percept(std::string_view text, const ServerParams& sp) {
  Percept p;
  // The head is the first atom after the opening paren.
  std::size_t i = 0;
  while (i < text.size() && text[i] != '(') ++i;
  std::size_t j = i + 1;
  while (j < text.size() && text[j] != ' ' && text[j] != ')' && text[j] != '(') ++j;
  if (i >= text.size()) return fail("message", 0, "not an S-expression");
  std::string_view head = text.substr(i + 1, j - i - 1);
  p.head = head;
  auto take = [&](auto&& result, auto& slot, PerceptKind kind) -> Result<Percept> {
    if (!result) return tl::unexpected(result.error());
    slot = std::move(*result);
    p.kind = kind;
    return std::move(p);
  };
  if (head == "sense_body") return take(parse_sense_body(text), p.sense_body, PerceptKind::SenseBody);
  if (head == "see") return take(parse_see(text), p.see, PerceptKind::See);
  if (head == "hear") return take(parse_hear(text), p.hear, PerceptKind::Hear);
  if (head == "think") {
    p.kind = PerceptKind::Think;
    return p;
  }
  if (head == "see_global") return take(parse_see_global(text), p.global, PerceptKind::SeeGlobal);
  if (head == "fullstate") return take(parse_fullstate(text), p.global, PerceptKind::Fullstate);
  if (head == "init" || head == "reconnect") return take(parse_init(text), p.init, PerceptKind::Init);
  if (head == "change_player_type")
    return take(parse_change_player_type(text), p.change_type, PerceptKind::ChangePlayerType);
  if (head == "player_type")
    return take(parse_player_type_message(text, sp), p.player_type, PerceptKind::PlayerType);
  if (head == "server_param") {
    p.kind = PerceptKind::ServerParam;
    return p;
  }
  if (head == "player_param") {
    p.kind = PerceptKind::PlayerParam;
    return p;
  }
  auto body_text = [&] {
    std::string_view rest = text.substr(j);
    while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
    while (!rest.empty() && (rest.back() == ')' || rest.back() == '\0')) rest.remove_suffix(1);
    return std::string(rest);
  };
  if (head == "error" || head == "warning") {
    p.kind = PerceptKind::Error;
    p.error.warning = head == "warning";
    p.error.text = body_text();
    return p;
  }
  if (head == "ok") {
    if (text.substr(j).starts_with(" look")) return take(parse_see_global(text), p.global, PerceptKind::SeeGlobal);
    p.kind = PerceptKind::Ok;
    p.ok_text = body_text();
    return p;
  }
  if (head == "clang") {
    p.kind = PerceptKind::Clang;
    p.ok_text = body_text();
    return p;
  }
  if (head == "score") {
    sexp::Document doc;
    auto top = parse_top(doc, text, "score", "score");
    if (!top) return tl::unexpected(top.error());
    p.kind = PerceptKind::Score;
    p.score_time = inum((*top)[1]).value_or(0);
    p.score_our = inum((*top)[2]).value_or(0);
    p.score_their = inum((*top)[3]).value_or(0);
    return p;
  }
  return fail("message", i, "unknown message head " + std::string(head));
}

}  // namespace gliders::agent
