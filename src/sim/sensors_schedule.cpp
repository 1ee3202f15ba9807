// The per-cycle send schedule (§1.3-§1.5c): sense_body phase, visual phases, coach visuals.
#include <algorithm>
#include <vector>

#include "sensors_internal.h"

namespace gliders::sim {

using namespace sensors_detail;

namespace {

/// The connected & enabled players in a shuffled order (the server shuffles each phase).
std::vector<int> shuffled_players(World& w) {
  std::vector<int> order;
  order.reserve(kNumPlayers);
  for (int i = 0; i < kNumPlayers; ++i)
    if (w.player(i).connected && w.player(i).enabled) order.push_back(i);
  std::shuffle(order.begin(), order.end(), w.rng_shuffle.engine());
  return order;
}

}  // namespace

Deliveries route_outbox(World& w, Outbox& out) {
  Deliveries d;
  auto append = [&d](Deliveries more) {
    for (Delivery& x : more) d.push_back(std::move(x));
  };
  for (const RefereeMessage& r : out.referee) append(referee_say(w, r.text, r.time));
  for (const SayMessage& m : out.says) append(queue_say(w, m.speaker, m.text));
  for (int changed : out.substitutions) append(change_player_type_notifications(w, changed));
  for (int i : out.sense_body_requests)
    if (w.player(i).connected) d.push_back({Delivery::To::Player, i, sense_body_message(w, i)});
  out.referee.clear();
  out.says.clear();
  out.substitutions.clear();
  out.sense_body_requests.clear();
  return d;
}

bool visual_tick(World& w, int index, Deliveries& out) {
  PlayerSensorState& st = w.player_sensors[static_cast<std::size_t>(index)];
  st.visual_count += 1;
  if (st.visual_count < visual_interval(w.player(index))) return false;
  st.visual_count = 0;
  out.push_back({Delivery::To::Player, index, see_message(w, index)});
  return true;
}

void sense_body_phase(World& w, Deliveries& out) {
  refill_hear_capacity(w);
  for (int i : shuffled_players(w)) {
    Player& p = w.player(i);
    out.push_back({Delivery::To::Player, i, sense_body_message(w, i)});
    const bool full = p.side == kLeft ? w.sp.fullstate_l : w.sp.fullstate_r;
    if (full) out.push_back({Delivery::To::Player, i, fullstate_message(w, i)});
    p.collided_ball = false;
    p.collided_player = false;
    p.collided_post = false;
  }
  for (int i = 0; i < kNumPlayers; ++i) {
    const Player& p = w.player(i);
    if (!p.connected || !p.enabled) continue;
    for (std::string& m : deliver_hears(w, i)) out.push_back({Delivery::To::Player, i, std::move(m)});
  }
}

void synch_visual_phase(World& w, Deliveries& out) {
  for (int i : shuffled_players(w))
    if (w.player(i).synch_see) visual_tick(w, i, out);
}

void async_visual_phase(World& w, Deliveries& out) {
  for (int i : shuffled_players(w))
    if (!w.player(i).synch_see) visual_tick(w, i, out);
}

void coach_visual_phase(const World& w, Deliveries& out) {
  for (int side = 0; side < 2; ++side) {
    const CoachSensorState& c = w.coach_sensors[static_cast<std::size_t>(side)];
    if (c.connected && c.eye_on) out.push_back({Delivery::To::OnlineCoach, side, see_global_message(w, side)});
  }
}

}  // namespace gliders::sim
