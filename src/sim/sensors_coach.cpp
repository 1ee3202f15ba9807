// Coach visual information (§8.6): see_global and look.
#include "sensors_internal.h"

namespace gliders::sim {

using namespace sensors_detail;

std::string see_global_message(const World& w, int coach_side, bool look) {
  const Side rx = coach_side == 0 ? kLeft : (coach_side == 1 ? kRight : kNeutral);
  std::string s;
  s.reserve(2200);
  s += look ? "(ok look " : "(see_global ";
  append_int(s, w.time);
  s += " ((g r) 52.5 0) ((g l) -52.5 0) ((b) ";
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
    s += " ((p \"";
    s += team_name_for(w, p, rx);
    s += "\" ";
    append_int(s, p.unum);
    if (p.goalie) s += " goalie";
    s += ") ";
    append_num(s, p.pos.x);
    s += ' ';
    append_num(s, p.pos.y);
    s += ' ';
    append_num(s, p.vel.x);
    s += ' ';
    append_num(s, p.vel.y);
    s += ' ';
    append_int(s, rad2ideg_round(body_rad(p)));
    s += ' ';
    append_int(s, rad2ideg_round(neck_rad(p)));
    const bool pointing = p.pointing(w.sp.point_to_duration);
    if (pointing) {
      s += ' ';
      append_int(s, rad2ideg_round(th(p.arm_target - p.pos)));
    }
    if (p.tackle_cycles > 0) {
      s += " t";
    } else if (!look && kicked(p)) {
      s += " k";
    } else if (!look && !pointing && p.foul_cycles > 0) {
      s += " f";
    }
    if (!look) {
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
