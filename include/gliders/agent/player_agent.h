#pragma once
// PlayerAgent: one player as a sans-I/O gliders::Client. It connects (init/reconnect), takes in
// the parameters, keeps the WorldModel up to date and asks its Brain for the commands once per
// cycle:
//  - synch mode (server_param synch_mode=1, or once a (think) has arrived): on (think), the
//    commands followed by (done) in one datagram;
//  - real-time mode: as soon as the cycle's sense_body and, when one is due this cycle, its see
//    have arrived (with synch_see the see comes right after the sense_body); on_tick() sends
//    anyway once `rt_deadline_ms` have passed since the sense_body. Under network faults it
//    still acts once per cycle: a see without its sense_body (none by the cycle's deadline)
//    starts the cycle from the see (the model predicts up to it), and when no message of the next cycle has come
//    `rt_late_ms` after the cycle was due, the model predicts that cycle and the agent acts on
//    the prediction (in play_on, at most `rt_max_predicted` cycles in a row).
// It finishes after time_over (saying bye), after a fatal init error (failure() says why),
// after (bye), or when time_over was evidently lost: within 3 cycles of the regulation end the
// server has been silent for `end_silence_ms`, or after it the clock stood for 10 sense_bodys
// with play believed on. No cycle is predicted while the sense_bodys show the clock standing.
// Against upstream loss the once-per-cycle commands are sent again in a datagram of their own
// (rt_repeat). Faults are counted in FaultStats (also the world model's lost_commands()).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gliders/agent/brain.h"
#include "gliders/agent/think_time.h"
#include "gliders/agent/world_model.h"
#include "gliders/core/client.h"

namespace gliders::agent {

struct PlayerConfig {
  std::string team = "gliders";
  bool goalie = false;
  double version = 19.0;
  int reconnect_unum = 0;      ///< > 0: send (reconnect TEAM UNUM) instead of init
  int rt_deadline_ms = 40;     ///< real-time: decide at the latest this long after sense_body
  bool default_say = true;     ///< say the ball / own position when the brain says nothing
  int rt_late_ms = 45;         ///< real-time: predict a cycle this long after it was due
  /// real-time: a see ahead of its sense_body waits at least this long for it, and until the
  /// cycle's decision deadline (rt_deadline_ms after the cycle was due)
  int see_wait_ms = 20;
  int rt_max_predicted = 5;    ///< real-time: predicted cycles in a row at most
  /// real-time: send the repeatable commands (CommandSet::render_repeatable) this many more
  /// times, each in a datagram of its own, right after the cycle's commands: a datagram lost on
  /// the way loses its cycle's dash or kick, and the server executes one body command per cycle
  /// and ignores the copies of one that arrived. 0: off.
  int rt_repeat = 1;
  /// real-time: repeat only commands sent this soon after their cycle's sense_body came (or was
  /// due): a copy of a later one could arrive in the next cycle and be executed there.
  int rt_repeat_within_ms = 30;
  int end_silence_ms = 1000;   ///< after the regulation time: silence that ends the game
  /// datagrams without an init reply and without a see that shows who we are: give up
  int init_lost_after = 60;
  /// Debug stream (agent/debug_stream.h): called after each think() whose trace is of the
  /// current cycle. Empty = off, no cost.
  std::function<void(const DecisionTrace&, const WorldModel&)> on_trace;
};

struct AgentStats {
  std::int64_t thinks = 0;           ///< Brain::think calls
  std::int64_t think_ns_total = 0;   ///< wall time spent in Brain::think
  std::int64_t think_ns_max = 0;
  DurationHistogram think_ns;        ///< per-think wall time (median, p99)
  DurationHistogram think_cpu_ns;    ///< per-think CPU time of the thinking thread (load-independent)
  std::int64_t errors = 0;           ///< (error ...) replies
  std::int64_t warnings = 0;
  std::int64_t parse_failures = 0;   ///< server messages we could not parse
  std::vector<std::string> first_errors;  ///< up to 10 error/warning texts
};

/// What the agent did about missing or late messages (real time).
struct FaultStats {
  std::int64_t predicted_cycles = 0;  ///< cycles acted on from the model's prediction
  std::int64_t see_started = 0;       ///< cycles started from a see (sense_body missing or late)
  std::int64_t late_sense_body = 0;   ///< sense_bodys that came after their cycle was predicted
  std::int64_t skipped_cycles = 0;    ///< cycles with no decision at all
  std::int64_t init_place_wrong = 0;  ///< a late init reply contradicted the identity read from the initial place
  std::int64_t repeated = 0;          ///< copies of commands sent (rt_repeat)
};

class PlayerAgent : public Client {
 public:
  PlayerAgent(PlayerConfig cfg, std::unique_ptr<Brain> brain);

  ServerPort port() const override { return ServerPort::Player; }
  std::string init_message() override;
  void on_datagram(std::string_view text, std::vector<std::string>& out) override;
  void on_tick(std::int64_t now_ms, std::vector<std::string>& out) override;
  bool finished() const override { return finished_; }

  const WorldModel& world() const { return wm_; }
  const AgentStats& stats() const { return stats_; }
  const std::string& team_name() const { return cfg_.team; }
  bool connected() const { return connected_; }
  bool synch_mode() const { return synch_; }
  const FaultStats& faults() const { return faults_; }
  /// Why the agent stopped when it could not play (refused or lost init), else empty.
  const std::string& failure() const { return failure_; }
  /// The init reply was lost: side and uniform number were read from where the server put us.
  bool init_reply_lost() const { return init_reply_lost_; }
  /// The game ended without a time_over (lost): the regulation time was over and the server silent.
  bool ended_without_time_over() const { return ended_silently_; }

 private:
  void decide(std::vector<std::string>& out, bool with_done);
  bool see_due_this_cycle() const;

  PlayerConfig cfg_;
  std::unique_ptr<Brain> brain_;
  WorldModel wm_;
  AgentStats stats_;
  bool connected_ = false, finished_ = false, synch_ = false, told_brain_ = false;
  bool sent_setup_ = false;
  // real-time bookkeeping
  std::int64_t now_ms_ = 0;
  bool see_arrived_ = false;
  int last_see_cycle_ = -1;
  // fault handling
  FaultStats faults_;
  std::string failure_;
  bool ended_silently_ = false;
  bool init_reply_lost_ = false;
  std::int64_t last_rx_ms_ = 0;
  std::int64_t cycle_due_ms_ = -1;   ///< when the current cycle's sense_body came (or was due)
  int predicted_in_row_ = 0;
  int stood_sense_bodys_ = 0;  ///< sense_bodys in a row whose time did not advance
  int datagrams_before_init_ = 0;
  GameTime decided_time_{-1, 0};
  bool decided_any_ = false;
  int last_decided_cycle_ = -1;
  bool cycle_decided() const { return decided_any_ && decided_time_ == wm_.time(); }
  /// A see or hear of a cycle ahead of the model (its sense_body missing or late).
  void start_cycle_from(int cycle);
  /// A see, in its cycle (real time: after that cycle's sense_body or once it stopped waiting).
  void take_see(const Percept& p, std::vector<std::string>& out);
  std::optional<Percept> pending_see_;  ///< a see that came before its sense_body (reordered)
  std::int64_t pending_see_ms_ = 0;
  std::int64_t pending_see_deadline_ms_ = 0;  ///< the pending see's cycle's decision deadline
  int say_phase_ = 0;
};

}  // namespace gliders::agent
