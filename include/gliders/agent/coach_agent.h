#pragma once
// CoachAgent: the online coach as a sans-I/O gliders::Client (olcoach port). It connects with
// (init TEAM (version V)), turns the eye on, follows see_global, and before the first kick-off
// assigns heterogeneous types with change_player_type: the fastest types to the forwards, the
// types that can sustain the highest speed on their stamina to the midfielders, the next
// fastest to the defenders, the goalie keeps type 0 -- each type at most pt_max times. The
// server tells the players their types (change_player_type broadcast), so no message is needed.
// It estimates the opponents' types from see_global (type_estimator.h) and tells its players
// with a freeform message whenever the estimates changed and play is stopped.
// In synch mode it answers (think) with (done).
// Under network faults (real time): a missed see_global only loses that observation (the type
// estimator uses consecutive cycles only); a change_player_type that the server did not
// confirm is sent again (up to 3 times, before the kick-off); after the regulation time a
// silent server ends the coach (time_over lost).
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/agent/percept.h"
#include "gliders/agent/type_estimator.h"
#include "gliders/core/client.h"
#include "gliders/core/params.h"
#include "gliders/core/player_type.h"

namespace gliders::agent {

struct CoachConfig {
  std::string team = "gliders";
  double version = 19.0;
  bool assign_types = true;
  int end_silence_ms = 1000;      ///< after the regulation time: silence that ends the game
  int confirm_wait_cycles = 10;   ///< see_globals to wait for the type changes' confirmation
};

/// Type per unum (index 1..11) chosen for `types` under `pp` (pt_max); index 0 unused.
std::array<int, 12> choose_player_types(const std::vector<PlayerType>& types,
                                        const ServerParams& sp, const PlayerParams& pp);

/// True when a freeform say sent now cannot reach the server in play_on: in `play_mode` (the
/// last referee mode) no kick can end the stoppage during this cycle's receive phase, given the
/// positions of `see` (the see_global of this cycle).
bool freeform_cannot_meet_play_on(std::string_view play_mode, const GlobalState& see);

class CoachAgent : public Client {
 public:
  explicit CoachAgent(CoachConfig cfg);

  ServerPort port() const override { return ServerPort::OnlineCoach; }
  std::string init_message() override;
  void on_datagram(std::string_view text, std::vector<std::string>& out) override;
  void on_tick(std::int64_t now_ms, std::vector<std::string>& out) override;
  bool finished() const override { return finished_; }
  /// Type changes sent again because the server had not confirmed them.
  int type_changes_resent() const { return resent_; }
  bool ended_without_time_over() const { return ended_silently_; }
  /// see_global cycles that never arrived (real time).
  int missed_see_globals() const { return missed_see_; }
  /// see_globals older than one already taken (reordered), ignored.
  int stale_see_globals() const { return stale_see_; }

  const std::string& team_name() const { return cfg_.team; }
  bool connected() const { return connected_; }
  Side side() const { return side_; }
  const GlobalState& last_see() const { return see_; }
  int errors() const { return errors_; }
  const std::vector<std::string>& error_texts() const { return error_texts_; }
  bool types_assigned() const { return assigned_; }
  /// Estimated opponent types by unum (index 1..11; -1 unknown).
  std::array<int, 12> opponent_types() const { return opponent_estimator_.estimates(types_); }
  int opponent_type_messages() const { return type_messages_; }
  const TypeEstimator& opponent_estimator() const { return opponent_estimator_; }
  const std::vector<PlayerType>& player_types() const { return types_; }

 private:
  CoachConfig cfg_;
  ServerParams sp_ = ServerParams::defaults();
  PlayerParams pp_ = PlayerParams::defaults();
  std::vector<PlayerType> types_;
  Side side_ = Side::Left;
  GlobalState see_;
  bool connected_ = false, finished_ = false, assigned_ = false;
  int errors_ = 0;
  std::vector<std::string> error_texts_;
  std::string play_mode_ = "before_kick_off";
  std::array<int, 12> current_types_{};  ///< our players' types as the server announced them
  TypeEstimator opponent_estimator_;
  std::string sent_opponent_types_ = encode_opponent_types(std::array<int, 12>{-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1});
  int type_messages_ = 0;
  std::array<int, 12> chosen_{};
  int see_since_assign_ = 0, resend_rounds_ = 0, resent_ = 0, missed_see_ = 0, stale_see_ = 0, stood_ = 0;
  std::int64_t now_ms_ = 0, last_rx_ms_ = -1;
  bool ended_silently_ = false;
  void tell_opponent_types(std::vector<std::string>& out);
  void confirm_types(std::vector<std::string>& out);
};

}  // namespace gliders::agent
