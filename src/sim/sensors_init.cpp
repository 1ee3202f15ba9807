// Init replies (§8.7) and change_player_type notifications (§8.8).
#include "sensors_internal.h"

namespace gliders::sim {

using namespace sensors_detail;

std::string change_player_type_text(const World& w, int changed, Side rx_side) {
  const Player& p = w.player(changed);
  std::string s = "(change_player_type ";
  append_int(s, p.unum);
  if (p.side == rx_side) {
    s += ' ';
    append_int(s, p.type);
  }
  s += ')';
  return s;
}

Deliveries change_player_type_notifications(const World& w, int changed) {
  Deliveries out;
  for (int i = 0; i < kNumPlayers; ++i) {
    const Player& p = w.player(i);
    if (!p.connected || protocol_of(p.version) < 7) continue;
    out.push_back({Delivery::To::Player, i, change_player_type_text(w, changed, p.side)});
  }
  for (int side = 0; side < 2; ++side) {
    const CoachSensorState& c = w.coach_sensors[static_cast<std::size_t>(side)];
    if (!c.connected || protocol_of(c.version) < 7) continue;
    out.push_back({Delivery::To::OnlineCoach, side,
                   change_player_type_text(w, changed, side == 0 ? kLeft : kRight)});
  }
  return out;
}

namespace {

void param_messages(const World& w, int protocol, Side rx_side, std::vector<std::string>& out) {
  out.push_back(server_param_message(w.sp, protocol));
  out.push_back(player_param_message(w.pp, protocol));
  for (int t = 0; t < w.num_types && t < kMaxPlayerTypes; ++t)
    out.push_back(player_type_message(w.types[static_cast<std::size_t>(t)], protocol));
  for (int i = 0; i < kNumPlayers; ++i) {
    const Player& p = w.player(i);
    if (!p.connected || p.type == 0) continue;
    out.push_back(change_player_type_text(w, i, rx_side));
  }
}

}  // namespace

std::vector<std::string> player_init_replies(const World& w, int index, bool reconnect) {
  const Player& p = w.player(index);
  const int v = protocol_of(p.version);
  std::vector<std::string> out;
  std::string first = reconnect ? "(reconnect " : "(init ";
  first += side_letter(p.side);
  first += ' ';
  if (!reconnect) {
    append_int(first, p.unum);
    first += ' ';
  }
  first += play_mode_name(w.mode);
  first += ')';
  out.push_back(std::move(first));
  if (v >= 8) param_messages(w, v, p.side, out);
  if (v >= 18) out.emplace_back("(ok synch_see)");
  return out;
}

std::vector<std::string> online_coach_init_replies(const World& w, int side) {
  const CoachSensorState& c = w.coach_sensors[static_cast<std::size_t>(side)];
  const int v = protocol_of(c.version);
  const Side s = side == 0 ? kLeft : kRight;
  std::vector<std::string> out;
  if (v >= 6) {
    out.push_back(side == 0 ? "(init l ok)" : "(init r ok)");
  } else {
    out.emplace_back("(init ok)");
  }
  if (v >= 8) param_messages(w, v, s, out);
  if (v >= 8) {
    for (int i = 0; i < kNumPlayers; ++i) {
      const Player& p = w.player(i);
      if (!p.connected || p.side != s || p.clang_max <= 0) continue;
      std::string m = "(clang (ver (p \"" + w.teams[static_cast<std::size_t>(side)].name + "\" ";
      append_int(m, p.unum);
      if (p.goalie) m += " goalie";
      m += ") ";
      append_int(m, p.clang_min);
      m += ' ';
      append_int(m, p.clang_max);
      m += "))";
      out.push_back(std::move(m));
    }
  }
  return out;
}

}  // namespace gliders::sim
