// hear (§8.4): say buffering, audio cut distance, hear capacity, ear, focus, referee and
// coach messages.
#include <algorithm>
#include <cmath>

#include "sensors_internal.h"

namespace gliders::sim {

using namespace sensors_detail;

namespace {

std::string quoted(std::string_view msg) {
  std::string s;
  s.reserve(msg.size() + 2);
  s += '"';
  s += msg;
  s += '"';
  return s;
}

/// The short name of a player as coaches see it: `(p "TEAM" U[ goalie])`.
std::string coach_player_name(const World& w, const Player& p, Side rx_side) {
  std::string s = "(p \"" + team_name_for(w, p, rx_side) + "\" ";
  append_int(s, p.unum);
  if (p.goalie) s += " goalie";
  s += ')';
  return s;
}

bool ear_open(const Player& listener, Side speaker_side) {
  const std::size_t t = static_cast<std::size_t>(team_of_side(speaker_side));
  return listener.ear_complete[t] || listener.ear_partial[t];
}

}  // namespace

void reset_player_sensors(World& w, int index) {
  PlayerSensorState& st = w.player_sensors[static_cast<std::size_t>(index)];
  st = PlayerSensorState{};
  st.hear_capacity_team = w.sp.hear_max;
  st.hear_capacity_opp = w.sp.hear_max;
}

void refill_hear_capacity(World& w) {
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!w.player(i).enabled) continue;
    PlayerSensorState& st = w.player_sensors[static_cast<std::size_t>(i)];
    st.hear_capacity_team = std::min(w.sp.hear_max, st.hear_capacity_team + w.sp.hear_inc);
    st.hear_capacity_opp = std::min(w.sp.hear_max, st.hear_capacity_opp + w.sp.hear_inc);
  }
}

void set_ear(World& w, int index, bool on, int team, bool complete, bool partial) {
  Player& p = w.player(index);
  for (int t = 0; t < 2; ++t) {
    if (team >= 0 && team != t) continue;
    if (complete) p.ear_complete[static_cast<std::size_t>(t)] = on;
    if (partial) p.ear_partial[static_cast<std::size_t>(t)] = on;
  }
}

Deliveries player_say(World& w, int speaker, std::string_view msg) {
  if (static_cast<int>(msg.size()) > w.sp.say_msg_size) return {};
  w.player(speaker).counters.say += 1;
  return queue_say(w, speaker, msg);
}

Deliveries queue_say(World& w, int speaker, std::string_view msg) {
  Deliveries out;
  const Player& sp = w.player(speaker);
  for (int i = 0; i < kNumPlayers; ++i) {
    const Player& l = w.player(i);
    if (!l.connected || !l.enabled) continue;
    PlayerSensorState& st = w.player_sensors[static_cast<std::size_t>(i)];
    if (i == speaker) {
      st.self_msgs.emplace_back(msg);
      continue;
    }
    if (sp.pos.dist(l.pos) > w.sp.audio_cut_dist) continue;
    if (!ear_open(l, sp.side)) continue;  // ear off for that side: never cached
    // Keep the buffer ordered by speaker (the server's multimap), insertion order within one.
    auto it = std::upper_bound(st.player_msgs.begin(), st.player_msgs.end(), speaker,
                               [](int s, const QueuedSay& q) { return s < q.speaker; });
    st.player_msgs.insert(it, QueuedSay{speaker, std::string(msg)});
  }
  for (int side = 0; side < 2; ++side) {
    const CoachSensorState& c = w.coach_sensors[static_cast<std::size_t>(side)];
    if (!c.connected) continue;
    std::string s = "(hear ";
    append_int(s, w.time);
    s += ' ';
    s += coach_player_name(w, sp, side == 0 ? kLeft : kRight);
    s += ' ';
    s += quoted(msg);
    s += ')';
    out.push_back({Delivery::To::OnlineCoach, side, std::move(s)});
  }
  return out;
}

Deliveries offline_coach_say(World& w, std::string_view msg) {
  Deliveries out;
  for (int i = 0; i < kNumPlayers; ++i) {
    const Player& l = w.player(i);
    if (!l.connected || !l.enabled) continue;
    w.player_sensors[static_cast<std::size_t>(i)].coach_msgs.push_back({"coach", std::string(msg)});
  }
  for (int side = 0; side < 2; ++side) {
    if (!w.coach_sensors[static_cast<std::size_t>(side)].connected) continue;
    std::string s = "(hear ";
    append_int(s, w.time);
    s += " referee ";
    s += msg;
    s += ')';
    out.push_back({Delivery::To::OnlineCoach, side, std::move(s)});
  }
  return out;
}

Deliveries referee_say(const World& w, std::string_view msg) { return referee_say(w, msg, w.time); }

Deliveries referee_say(const World& w, std::string_view msg, int time) {
  Deliveries out;
  std::string s = "(hear ";
  append_int(s, time);
  s += " referee ";
  s += msg;
  s += ')';
  for (int i = 0; i < kNumPlayers; ++i) {
    if (!w.player(i).connected) continue;
    out.push_back({Delivery::To::Player, i, s});
  }
  for (int side = 0; side < 2; ++side) {
    if (!w.coach_sensors[static_cast<std::size_t>(side)].connected) continue;
    out.push_back({Delivery::To::OnlineCoach, side, s});
  }
  return out;
}

Deliveries online_coach_message(const World& w, int coach_side, std::string_view msg,
                                int release_time, int clang_version) {
  Deliveries out;
  const Side side = coach_side == 0 ? kLeft : kRight;
  for (int i = 0; i < kNumPlayers; ++i) {
    const Player& p = w.player(i);
    if (!p.connected || p.side != side) continue;
    std::string s = "(hear ";
    append_int(s, release_time);
    s += coach_side == 0 ? " online_coach_left " : " online_coach_right ";
    const bool supported =
        clang_version <= 0 || (clang_version >= p.clang_min && clang_version <= p.clang_max);
    if (supported) {
      s += msg;
    } else {
      s += "(unsupported_clang)";
    }
    s += ')';
    out.push_back({Delivery::To::Player, i, std::move(s)});
  }
  return out;
}

std::vector<std::string> deliver_hears(World& w, int listener) {
  std::vector<std::string> out;
  PlayerSensorState& st = w.player_sensors[static_cast<std::size_t>(listener)];
  const Player& l = w.player(listener);
  for (const QueuedCoachSay& c : st.coach_msgs) {
    std::string s = "(hear ";
    append_int(s, w.time);
    s += ' ';
    s += c.sender;
    s += ' ';
    s += quoted(c.text);
    s += ')';
    out.push_back(std::move(s));
  }
  st.coach_msgs.clear();
  for (const std::string& m : st.self_msgs) {
    std::string s = "(hear ";
    append_int(s, w.time);
    s += " self ";
    s += quoted(m);
    s += ')';
    out.push_back(std::move(s));
  }
  st.self_msgs.clear();

  const int focus = l.attention_side == kNeutral ? -1 : player_index(l.attention_side, l.attention_unum);
  while (!st.player_msgs.empty()) {
    std::size_t pick = 0;
    auto first = st.player_msgs.end();
    if (focus >= 0)
      first = std::find_if(st.player_msgs.begin(), st.player_msgs.end(),
                           [focus](const QueuedSay& q) { return q.speaker == focus; });
    if (first != st.player_msgs.end()) {
      auto last = std::find_if(first, st.player_msgs.end(),
                               [focus](const QueuedSay& q) { return q.speaker != focus; });
      const int n = static_cast<int>(last - first);
      pick = static_cast<std::size_t>(first - st.player_msgs.begin()) +
             static_cast<std::size_t>(w.rng_sensor.irand(n));
    } else {
      pick = static_cast<std::size_t>(w.rng_sensor.irand(static_cast<int>(st.player_msgs.size())));
    }
    const QueuedSay q = st.player_msgs[pick];
    st.player_msgs.erase(st.player_msgs.begin() + static_cast<std::ptrdiff_t>(pick));

    const Player& sp = w.player(q.speaker);
    const bool team = sp.side == l.side;
    int& cap = team ? st.hear_capacity_team : st.hear_capacity_opp;
    const std::size_t t = static_cast<std::size_t>(team_of_side(sp.side));
    std::string s = "(hear ";
    append_int(s, w.time);
    if (cap >= w.sp.hear_decay) {
      if (!l.ear_complete[t]) continue;  // capacity left but complete off: nothing
      const int dir = rad2ideg(normalize_rad(th(sp.pos - l.pos) - body_rad(l)));
      s += ' ';
      append_int(s, dir);
      if (team) {
        s += " our ";
        append_int(s, sp.unum);
      } else {
        s += " opp";
      }
      s += ' ';
      s += quoted(q.text);
      s += ')';
      cap -= w.sp.hear_decay;
      out.push_back(std::move(s));
    } else if (l.ear_partial[t]) {
      if (team) {
        s += " our ";
        append_int(s, sp.unum);
      } else {
        s += " opp";
      }
      s += ')';
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace gliders::sim
