// sense_body (§8.2), fullstate (§8.5).
#include <cmath>

#include "sensors_internal.h"

namespace gliders::sim {

using namespace sensors_detail;

namespace {

const char* width_name(ViewWidth w) {
  switch (w) {
    case ViewWidth::Narrow: return "narrow";
    case ViewWidth::Wide: return "wide";
    default: return "normal";
  }
}

void count(std::string& s, const char* name, int n) {
  s += " (";
  s += name;
  s += ' ';
  append_int(s, n);
  s += ')';
}

}  // namespace

std::string sense_body_message(const World& w, int index) {
  const Player& p = w.player(index);
  const int v = protocol_of(p.version);
  std::string s;
  s.reserve(560);
  s += "(sense_body ";
  append_int(s, w.time);
  s += " (view_mode ";
  s += p.view_quality == ViewQuality::High ? "high " : "low ";
  s += width_name(p.view_width);
  s += ") (stamina ";
  append_num(s, p.stamina);
  s += ' ';
  append_num(s, p.effort);
  if (v >= 13) {
    s += ' ';
    append_num(s, p.capacity);
  }
  s += ") (speed ";
  append_num(s, quantize(p.vel.r(), 0.01));
  if (v >= 6) {
    s += ' ';
    append_int(s, rad2ideg(normalize_rad(th(p.vel) - body_rad(p) - neck_rad(p))));
  }
  s += ')';
  if (v >= 5) {
    s += " (head_angle ";
    append_int(s, rad2ideg(neck_rad(p)));
    s += ')';
  }
  const Counters& c = p.counters;
  count(s, "kick", c.kick);
  count(s, "dash", c.dash);
  count(s, "turn", c.turn);
  count(s, "say", c.say);
  if (v >= 5) count(s, "turn_neck", c.turn_neck);
  if (v >= 7) {
    count(s, "catch", c.catch_);
    count(s, "move", c.move);
    count(s, "change_view", c.change_view);
  }
  if (v >= 18) count(s, "change_focus", c.change_focus);
  if (v >= 8) {
    const int ban = w.sp.point_to_ban;
    const int dur = w.sp.point_to_duration;
    const bool pointing = p.arm_timer < dur;
    s += " (arm (movable ";
    append_int(s, p.arm_timer < ban ? ban - p.arm_timer : 0);
    s += ") (expires ";
    append_int(s, pointing ? dur - p.arm_timer : 0);
    s += ") (target ";
    if (pointing) {
      const Vec2 rel = p.arm_target - p.pos;
      const double head = normalize_rad(th(rel) - body_rad(p) - neck_rad(p));
      append_num(s, quantize(rel.r(), 0.1));
      s += ' ';
      append_int(s, static_cast<int>(quantize(head * kRad2Deg, 0.1)));
    } else {
      s += "0 0";
    }
    s += ") (count ";
    append_int(s, c.pointto);
    s += ")) (focus (target ";
    if (p.attention_side == kNeutral) {
      s += "none";
    } else {
      s += side_letter(p.attention_side);
      s += ' ';
      append_int(s, p.attention_unum);
    }
    s += ") (count ";
    append_int(s, c.attentionto);
    s += ")) (tackle (expires ";
    append_int(s, p.tackle_cycles);
    s += ") (count ";
    append_int(s, c.tackle);
    s += "))";
  }
  if (v >= 12) {
    s += " (collision";
    if (!p.collided_ball && !p.collided_player && !p.collided_post) {
      s += " none";
    } else {
      if (p.collided_ball) s += " (ball)";
      if (p.collided_player) s += " (player)";
      if (p.collided_post) s += " (post)";
    }
    s += ')';
  }
  if (v >= 14) {
    s += " (foul (charged ";
    append_int(s, p.foul_cycles);
    s += ") (card ";
    s += p.red_card ? "red" : (p.yellow_cards > 0 ? "yellow" : "none");
    s += "))";
  }
  if (v >= 18) {
    s += " (focus_point ";
    append_num(s, p.focus_dist);
    s += ' ';
    append_num(s, p.focus_dir);
    s += ')';
  }
  s += ')';
  return s;
}

namespace {

bool goalie_holds_in_free_kick(const World& w) {
  return w.ball_catcher >= 0 && (w.mode == PlayMode::FreeKick_l || w.mode == PlayMode::FreeKick_r);
}

}  // namespace

std::string fullstate_message(const World& w, int index) {
  const Player& self = w.player(index);
  const int v = protocol_of(self.version);
  std::string s;
  s.reserve(3000);
  s += "(fullstate ";
  append_int(s, w.time);
  s += " (pmode ";
  if (goalie_holds_in_free_kick(w)) {
    s += w.mode == PlayMode::FreeKick_l ? "goalie_catch_ball_l" : "goalie_catch_ball_r";
  } else {
    s += play_mode_name(w.mode);
  }
  s += ") (vmode ";
  s += self.view_quality == ViewQuality::High ? "high " : "low ";
  s += width_name(self.view_width);
  s += ") (count ";
  const Counters& c = self.counters;
  for (int n : {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say}) {
    append_int(s, n);
    s += ' ';
  }
  if (v >= 18) {
    append_int(s, c.change_focus);
  } else {
    s.pop_back();
  }
  const int ban = w.sp.point_to_ban;
  const int dur = w.sp.point_to_duration;
  const bool pointing = self.arm_timer < dur;
  s += ") (arm (movable ";
  append_int(s, self.arm_timer < ban ? ban - self.arm_timer : 0);
  s += ") (expires ";
  append_int(s, pointing ? dur - self.arm_timer : 0);
  s += ") (target ";
  if (pointing) {
    const Vec2 rel = self.arm_target - self.pos;
    append_num(s, rel.r());
    s += ' ';
    append_int(s, rad2ideg_round(normalize_rad(th(rel) - body_rad(self) - neck_rad(self))));
  } else {
    s += "0 0";
  }
  s += ") (count ";
  append_int(s, c.pointto);
  s += ")) (score ";
  const int own = team_of_side(self.side);
  append_int(s, w.teams[static_cast<std::size_t>(own)].score);
  s += ' ';
  append_int(s, w.teams[static_cast<std::size_t>(1 - own)].score);
  s += ") ((b) ";
  append_num(s, w.ball.pos.x);
  s += ' ';
  append_num(s, w.ball.pos.y);
  s += ' ';
  append_num(s, w.ball.vel.x);
  s += ' ';
  append_num(s, w.ball.vel.y);
  s += ')';
  for (int i = 0; i < kNumPlayers; ++i) {
    const Player& p = w.player(i);
    if (!p.enabled) continue;
    s += " ((p ";
    s += side_letter(p.side);
    s += ' ';
    append_int(s, p.unum);
    if (p.goalie) s += " g";
    if (!(v == 13 && p.goalie)) {
      s += ' ';
      append_int(s, p.type);
    }
    s += ") ";
    append_num(s, p.pos.x);
    s += ' ';
    append_num(s, p.pos.y);
    s += ' ';
    append_num(s, p.vel.x);
    s += ' ';
    append_num(s, p.vel.y);
    s += ' ';
    append_num(s, p.body);
    s += ' ';
    append_num(s, p.neck);
    if (p.arm_timer < dur) {
      const Vec2 rel = p.arm_target - p.pos;
      s += ' ';
      append_num(s, rel.r());
      s += ' ';
      append_num(s, normalize_rad(th(rel) - body_rad(p) - neck_rad(p)));
    }
    if (v >= 18) {
      s += " (focus_point ";
      append_num(s, p.focus_dist);
      s += ' ';
      append_num(s, p.focus_dir);
      s += ')';
    }
    s += " (stamina ";
    append_num(s, p.stamina);
    s += ' ';
    append_num(s, p.effort);
    s += ' ';
    append_num(s, p.recovery);
    if (v >= 13) {
      s += ' ';
      append_num(s, p.capacity);
    }
    s += ')';
    if (v >= 13) {
      if (p.tackle_cycles > 0) {
        s += " t";
      } else if (kicked(p)) {
        s += " k";
      } else if (p.foul_cycles > 0) {
        s += " f";
      }
      if (p.red_card) {
        s += " r";
      } else if (p.yellow_cards > 0) {
        s += " y";
      }
    }
    s += ')';
  }
  s += ')';
  return s;
}

}  // namespace gliders::sim
