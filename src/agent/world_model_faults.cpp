// WorldModel under network faults (real time): predicted cycles when a sense_body is missing,
// and commands that the sense_body counters show were not executed.
#include <algorithm>
#include <cmath>
#include <string>

#include "gliders/agent/brain.h"
#include "gliders/agent/skills.h"
#include "gliders/core/angle.h"
#include "gliders/agent/world_model.h"

namespace gliders::agent {

void WorldModel::predict_next_cycle() {
  if (!predicted_cycle()) {
    self_before_prediction_ = self_;
    turn_before_prediction_ = last_turn_moment_;
    move_before_prediction_ = last_move_;
  }
  const PlayerType& t = self_type();
  const double speed = self_.vel.r();
  new_cycle(time_.cycle + 1);
  predicted_time_ = time_.cycle;
  // As update_sense_body, with the velocity predicted instead of reported. A sent turn or
  // move is assumed to have been executed.
  if (last_turn_moment_) self_.body = normalize_deg(self_.body + *last_turn_moment_ / (1.0 + t.inertia_moment * speed));
  if (last_move_) {
    self_.pos = *last_move_;
    self_.vel = {};
  } else {
    // The dash sent acts before the step (spec 4.3): without it a chasing player would see
    // itself lag behind by up to half a metre per predicted cycle.
    if (last_dash_power_) {
      const double power = std::clamp(*last_dash_power_, sp_.min_dash_power, sp_.max_dash_power);
      const double dir = last_dash_dir_.value_or(0.0);
      const double eff = std::fabs(power) * t.dash_power_rate * self_.effort * dash_dir_rate(sp_, dir);
      self_.vel += Vec2::polar(power < 0 ? -eff : eff, self_.body + dir);
      if (self_.vel.r() > t.player_speed_max) self_.vel = self_.vel * (t.player_speed_max / self_.vel.r());
    }
    self_.pos += self_.vel;
    self_.vel *= t.player_decay;
  }
  if (last_neck_moment_)
    self_.neck = std::clamp(self_.neck + *last_neck_moment_, sp_.minneckang, sp_.maxneckang);
  self_.pos_error += 0.05;
  self_.pos_count = std::min(self_.pos_count + 1, kUnknownCount);
  self_.vel_count = std::min(self_.vel_count + 1, kUnknownCount);
  self_.body_count = std::min(self_.body_count + 1, kUnknownCount);
  last_turn_moment_.reset();
  last_move_.reset();
  last_dash_power_.reset();
  last_dash_dir_.reset();
  last_neck_moment_.reset();
  if (self_.catch_ban > 0) --self_.catch_ban;
  update_derived();
}

void WorldModel::catch_up_to(int cycle) {
  if (sense_time_ < 0 || !mode_.is_play_on()) return;
  for (int n = 0; time_.cycle < cycle && n < 10; ++n) predict_next_cycle();
}

void WorldModel::note_sent(const CommandSet& c) {
  switch (c.body()) {
    case BodyCommand::Kick: ++sent_.kick; ++sent_total_.kick; break;
    case BodyCommand::Dash: ++sent_.dash; ++sent_total_.dash; break;
    case BodyCommand::Turn: ++sent_.turn; ++sent_total_.turn; break;
    case BodyCommand::Tackle: ++sent_.tackle; ++sent_total_.tackle; break;
    case BodyCommand::Catch: ++sent_.catch_; ++sent_total_.catch_; break;
    case BodyCommand::Move: ++sent_.move; ++sent_total_.move; break;
    case BodyCommand::None: break;
  }
  if (!c.say_message().empty()) {
    ++sent_.say;
    ++sent_total_.say;
  }
  if (c.turn_neck_moment()) {
    ++sent_.turn_neck;
    ++sent_total_.turn_neck;
  }
}

void WorldModel::check_lost_commands(const SenseBody& sb) {
  // Counters only grow (a reconnect starts them again: then nothing is counted).
  const auto lost = [](int sent, int now, int before) { return now >= before ? std::max(0, sent - (now - before)) : 0; };
  const int lost_kicks = lost(sent_.kick, sb.kick, self_.kick_count);
  lost_.kick += lost_kicks;
  lost_.dash += lost(sent_.dash, sb.dash, self_.dash_count);
  lost_.turn += lost(sent_.turn, sb.turn, self_.turn_count);
  lost_.tackle += lost(sent_.tackle, sb.tackle_count, self_.tackle_count);
  lost_.catch_ += lost(sent_.catch_, sb.catch_, self_.catch_count);
  lost_.move += lost(sent_.move, sb.move, self_.move_count);
  lost_.say += lost(sent_.say, sb.say, self_.say_count);
  lost_.turn_neck += lost(sent_.turn_neck, sb.turn_neck, self_.turn_neck_count);
  // A kick that was not executed did not change the ball: keep its velocity estimate instead
  // of waiting for a see to re-estimate a kick that never happened (real time: in synch mode
  // nothing is lost, and the game plays exactly as before).
  if (!sp_.synch_mode && lost_kicks > 0 && sent_.kick == lost_kicks && ball_.vel_count >= kUnknownCount &&
      sent_.ball_vel_count < kUnknownCount)
    ball_.vel_count = std::min(sent_.ball_vel_count + 1, kUnknownCount - 1);
  // The kick's expected effect was carried (real time) but the kick was not executed: the
  // ball went on as before it, unless a see has placed it since.
  if (!sp_.synch_mode && lost_kicks > 0 && sent_.kick == lost_kicks && sent_.ball_vel_estimated && ball_.seen_pos_count > 0) {
    ball_.pos = sent_.ball_pos + sent_.ball_vel;
    ball_.vel = sent_.ball_vel * sp_.ball_decay;
    ball_.vel_count = std::min(sent_.ball_vel_count + 1, kUnknownCount - 1);
  }
  sent_ = SentSince{};
}

}  // namespace gliders::agent

namespace gliders::agent {

namespace {
/// Set plays in which the ball stays where the referee put it until the taker kicks it.
bool ball_waits_for_the_taker(PlayModeType t) {
  switch (t) {
    case PlayModeType::KickOff: case PlayModeType::KickIn: case PlayModeType::FreeKick:
    case PlayModeType::CornerKick: case PlayModeType::IndirectFreeKick: case PlayModeType::GoalKick:
      return true;
    default: return false;
  }
}
/// Stoppages: the clock stands still, then the referee names the restart.
bool clock_stands(PlayModeType t) {
  switch (t) {
    case PlayModeType::AfterGoal: case PlayModeType::Offside: case PlayModeType::FoulCharge:
    case PlayModeType::FoulPush: case PlayModeType::BackPass: case PlayModeType::FreeKickFault:
    case PlayModeType::CatchFault: case PlayModeType::IllegalDefense:
      return true;
    default: return false;
  }
}
}  // namespace

// Only in real time: in synch mode (and the fast mode) nothing is lost, and a lossless game
// must play exactly as before.
void WorldModel::infer_mode_from_sense_body(const SenseBody& sb) {
  if (sp_.synch_mode) return;
  const PlayModeType t = mode_.type;
  const bool clock_ran = sb.time > mode_cycle_;
  if (t == PlayModeType::BeforeKickOff && clock_ran) {
    // The clock stands before a kick-off: it runs, so the kick-off (and likely its kick) was missed.
    set_play_mode("play_on");
    ++inferred_modes_;
  } else if (clock_stands(t) && clock_ran) {
    // The restart after a goal is the other team's kick-off, after an offence its free kick.
    const bool ours_next = mode_.side == Team::Theirs;
    const char* letter = (ours_next == (side_ == Side::Left)) ? "l" : "r";
    set_play_mode(std::string(t == PlayModeType::AfterGoal ? "kick_off_" : "free_kick_") + letter);
    ++inferred_modes_;
  }
}

void WorldModel::infer_mode_from_see() {
  // A kicked ball: fast, and seen close enough for its velocity to be reliable.
  if (sp_.synch_mode || !ball_waits_for_the_taker(mode_.type) || ball_.vel_count != 0 || ball_.vel.r() < 0.8 ||
      ball_.dist_from_self > 30.0)
    return;
  // A goal kick stays on while the ball rolls inside the penalty area.
  if (mode_.type == PlayModeType::GoalKick && std::fabs(ball_.pos.x) > 52.5 - 16.5 - 1.0 && std::fabs(ball_.pos.y) < 20.16 + 1.0)
    return;
  set_play_mode("play_on");
  ++inferred_modes_;
}

}  // namespace gliders::agent
