#pragma once
// PlayerAgent: one player as a sans-I/O gliders::Client. It connects (init/reconnect), takes in
// the parameters, keeps the WorldModel up to date and asks its Brain for the commands once per
// cycle:
//  - synch mode (server_param synch_mode=1, or once a (think) has arrived): on (think), the
//    commands followed by (done) in one datagram;
//  - real-time mode: as soon as the cycle's sense_body and, when one is due this cycle, its see
//    have arrived (with synch_see the see comes right after the sense_body); on_tick() sends
//    anyway once `rt_deadline_ms` have passed since the sense_body.
// It finishes after time_over (saying bye), after a fatal init error, or after (bye).
#include <cstdint>
#include <functional>
#include <memory>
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
  std::int64_t now_ms_ = 0, sense_ms_ = -1;
  int sense_serial_ = 0, decided_serial_ = -1;
  bool see_arrived_ = false;
  int last_see_cycle_ = -1;
  int say_phase_ = 0;
};

}  // namespace gliders::agent
