// CoachAgent: online coach with the heterogeneous type assignment.
#include "gliders/agent/coach_agent.h"

#include <algorithm>
#include <cstdio>

#include <fmt/format.h>

#include "gliders/agent/brain.h"

namespace gliders::agent {

std::array<int, 12> choose_player_types(const std::vector<PlayerType>& types,
                                        const ServerParams& sp, const PlayerParams& pp) {
  std::array<int, 12> out{};
  out.fill(0);
  if (types.empty()) return out;
  std::vector<int> used(types.size(), 0);
  const int pt_max = std::max(1, pp.pt_max);
  auto id_index = [&](int id) {
    for (std::size_t i = 0; i < types.size(); ++i)
      if (types[i].id == id) return static_cast<int>(i);
    return -1;
  };
  // Goalie keeps the default type (largest catchable area is not type-dependent in v19; the
  // default type has the best stamina).
  if (int i = id_index(0); i >= 0) {
    out[1] = 0;
    ++used[static_cast<std::size_t>(i)];
  }
  auto pick = [&](auto score) {
    int best = -1;
    double bs = -1e300;
    for (std::size_t i = 0; i < types.size(); ++i) {
      const bool free = used[i] < pt_max || (types[i].id == 0 && pp.allow_mult_default_type);
      if (!free) continue;
      const double s = score(types[i]);
      if (s > bs) {
        bs = s;
        best = static_cast<int>(i);
      }
    }
    if (best < 0) return 0;
    ++used[static_cast<std::size_t>(best)];
    return types[static_cast<std::size_t>(best)].id;
  };
  const auto speed = [&](const PlayerType& t) {
    // fast, and not too short of stamina
    return t.real_speed_max(sp) - 0.002 * std::max(0.0, t.stamina_drain_at_max_speed(sp));
  };
  const auto endurance = [&](const PlayerType& t) {
    return t.sustainable_speed(sp) + 0.3 * t.real_speed_max(sp);
  };
  for (int u : {11, 9, 10}) out[static_cast<std::size_t>(u)] = pick(speed);
  for (int u : {7, 8, 6}) out[static_cast<std::size_t>(u)] = pick(endurance);
  for (int u : {2, 3, 4, 5}) out[static_cast<std::size_t>(u)] = pick(speed);
  return out;
}

// Freeform is allowed whenever play is stopped (spec §9.2: not play_on); the server's allowance
// (say_coach_cnt_max per half) is far above what changes of the estimates need. A set piece
// becomes play_on the moment its taker kicks, in the same receive phase as our say, and the real
// server then answers (error cannot_say_freeform_while_playon). So the coach speaks only while no
// kick can end the stoppage this cycle: before kick-off and in the referee's stoppages (goal,
// foul, offside, back pass, faults) kicks are void, a goal kick ends only in the step, and in
// the other set pieces nobody may be within reach (kick, tackle, catch) of the ball.
bool freeform_cannot_meet_play_on(std::string_view play_mode, const GlobalState& see) {
  for (const char* m : {"before_kick_off", "goal_l", "goal_r", "foul_", "offside_", "back_pass_", "free_kick_fault_",
                        "catch_fault_", "illegal_defense_", "goal_kick_"})
    if (play_mode.rfind(m, 0) == 0) return true;
  bool set_piece = false;
  for (const char* m : {"kick_off_", "kick_in_", "corner_kick_", "free_kick_", "indirect_free_kick_", "half_time"})
    set_piece = set_piece || play_mode.rfind(m, 0) == 0;
  if (!set_piece) return false;
  constexpr double kReach = 3.5;  // above tackle_dist (2) and the goalie's catch reach
  for (const auto& pl : see.players)
    if (pl.pos.dist(see.ball_pos) < kReach) return false;
  return true;
}

void CoachAgent::tell_opponent_types(std::vector<std::string>& out) {
  constexpr int kMaxMessages = 40;
  if (!connected_ || type_messages_ >= kMaxMessages) return;
  if (!freeform_cannot_meet_play_on(play_mode_, see_)) return;
  const std::string text = encode_opponent_types(opponent_types());
  if (text == sent_opponent_types_) return;
  out.push_back(fmt::format("(say (freeform \"{}\"))", text));
  sent_opponent_types_ = text;
  ++type_messages_;
}

CoachAgent::CoachAgent(CoachConfig cfg) : cfg_(std::move(cfg)) {}

std::string CoachAgent::init_message() {
  return fmt::format("(init {} (version {}))", cfg_.team, format_number(cfg_.version));
}

// The server confirms each change to the coach and announces it to the team; a change that
// is still unconfirmed after a while was lost (or refused): send it again, a few times.
void CoachAgent::confirm_types(std::vector<std::string>& out) {
  if (!assigned_ || resend_rounds_ >= 3 || play_mode_ != "before_kick_off" || see_.time > 0) return;
  if (++see_since_assign_ < cfg_.confirm_wait_cycles) return;
  see_since_assign_ = 0;
  bool any = false;
  for (int u = 1; u <= 11; ++u)
    if (chosen_[static_cast<std::size_t>(u)] != current_types_[static_cast<std::size_t>(u)]) {
      out.push_back(fmt::format("(change_player_type {} {})", u, chosen_[static_cast<std::size_t>(u)]));
      ++resent_;
      any = true;
    }
  if (any) ++resend_rounds_;
}

void CoachAgent::on_tick(std::int64_t now_ms, std::vector<std::string>& out) {
  now_ms_ = now_ms;
  if (finished_ || !connected_ || last_rx_ms_ < 0 || sp_.synch_mode) return;
  // Within 3 cycles of the end: the last see_globals may be lost too.
  if (see_.time >= sp_.half_time_cycles() * sp_.nr_normal_halfs - 3 && now_ms - last_rx_ms_ >= cfg_.end_silence_ms) {
    ended_silently_ = true;
    finished_ = true;
    out.emplace_back("(bye)");
  }
}

void CoachAgent::on_datagram(std::string_view text, std::vector<std::string>& out) {
  if (finished_) return;
  last_rx_ms_ = now_ms_;
  auto p = parse_percept(text, sp_);
  if (!p) return;
  switch (p->kind) {
    case PerceptKind::Init:
      side_ = p->init.side;
      connected_ = true;
      out.emplace_back("(eye on)");
      return;
    case PerceptKind::ServerParam: (void)apply_server_param_message(text, sp_); return;
    case PerceptKind::PlayerParam: (void)apply_player_param_message(text, pp_); return;
    case PerceptKind::PlayerType: {
      auto it = std::find_if(types_.begin(), types_.end(),
                             [&](const PlayerType& t) { return t.id == p->player_type.id; });
      if (it != types_.end()) *it = p->player_type;
      else types_.push_back(p->player_type);
      return;
    }
    case PerceptKind::SeeGlobal: {
      if (p->global.time < see_.time) {
        // Reordered on the way (real time): older than the one we have, so it would move the
        // picture and the type estimates back in time.
        ++stale_see_;
        return;
      }
      if (see_.time > 0 && p->global.time > see_.time + 1) missed_see_ += p->global.time - see_.time - 1;
      // After the regulation end a standing clock with play believed on: time_over was lost.
      stood_ = p->global.time == see_.time ? stood_ + 1 : 0;
      if (!sp_.synch_mode && p->global.time >= sp_.half_time_cycles() * sp_.nr_normal_halfs && stood_ >= 10 &&
          (play_mode_ == "play_on" || play_mode_ == "time_over")) {
        ended_silently_ = true;
        finished_ = true;
        out.emplace_back("(bye)");
        return;
      }
      see_ = std::move(p->global);
      confirm_types(out);
      for (const auto& pl : see_.players)
        if (!pl.team.empty() && pl.team != cfg_.team) opponent_estimator_.observe(see_.time, pl.unum, pl.pos, pl.vel);
      tell_opponent_types(out);
      if (cfg_.assign_types && !assigned_ && play_mode_ == "before_kick_off" &&
          types_.size() >= static_cast<std::size_t>(std::max(1, pp_.player_types))) {
        int ours = 0;
        for (const auto& pl : see_.players)
          if (pl.team == cfg_.team) ++ours;
        if (ours >= 11) {
          chosen_ = choose_player_types(types_, sp_, pp_);
          for (int u = 1; u <= 11; ++u)
            if (chosen_[static_cast<std::size_t>(u)] != current_types_[static_cast<std::size_t>(u)])
              out.push_back(fmt::format("(change_player_type {} {})", u, chosen_[static_cast<std::size_t>(u)]));
          assigned_ = true;
        }
      }
      return;
    }
    case PerceptKind::Hear:
      if (p->hear.sender == HearSender::Referee) {
        play_mode_ = p->hear.message;
        if (play_mode_ == "time_over") {
          out.emplace_back("(bye)");
          finished_ = true;
        }
      }
      return;
    case PerceptKind::ChangePlayerType:
      if (p->change_type.type && p->change_type.unum >= 1 && p->change_type.unum <= 11)
        current_types_[static_cast<std::size_t>(p->change_type.unum)] = *p->change_type.type;
      else if (!p->change_type.type && !p->change_type.goalie)
        opponent_estimator_.reset(p->change_type.unum);
      return;
    case PerceptKind::Ok: {
      // (ok change_player_type UNUM TYPE): the server's confirmation of our change.
      int unum = 0, type = -1;
      if (std::sscanf(p->ok_text.c_str(), "change_player_type %d %d", &unum, &type) == 2 && unum >= 1 && unum <= 11)
        current_types_[static_cast<std::size_t>(unum)] = type;
      return;
    }
    case PerceptKind::Think: out.emplace_back("(done)"); return;
    case PerceptKind::Error:
      if (!p->error.warning) ++errors_;
      if (error_texts_.size() < 10) error_texts_.push_back(p->error.text);
      if (!connected_ && !p->error.warning) finished_ = true;
      return;
    default: return;
  }
}

}  // namespace gliders::agent
