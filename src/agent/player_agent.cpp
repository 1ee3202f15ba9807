// PlayerAgent: connection, parameter intake and the per-cycle decision timing.
#include "gliders/agent/player_agent.h"

#include <time.h>

#include <algorithm>
#include <chrono>

#include <fmt/format.h>

namespace gliders::agent {

namespace {
// Silence within this many cycles of the regulation end is the end (its last messages lost).
constexpr int kEndCycles = 3;
// CPU time of the calling thread: think-time figures that a loaded machine does not inflate.
std::int64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}
}  // namespace

PlayerAgent::PlayerAgent(PlayerConfig cfg, std::unique_ptr<Brain> brain)
    : cfg_(std::move(cfg)), brain_(std::move(brain)) {}

std::string PlayerAgent::init_message() {
  if (cfg_.reconnect_unum > 0) return fmt::format("(reconnect {} {})", cfg_.team, cfg_.reconnect_unum);
  return fmt::format("(init {} (version {}){})", cfg_.team, format_number(cfg_.version),
                     cfg_.goalie ? " (goalie)" : "");
}

bool PlayerAgent::see_due_this_cycle() const {
  // Synch-see: a see every `interval` cycles; the phase follows the last see received.
  if (last_see_cycle_ < 0) return true;
  const int interval = see_interval(wm_.self().view_width);
  return wm_.cycle() - last_see_cycle_ >= interval;
}

void PlayerAgent::start_cycle_from(int cycle) {
  if (synch_ || !connected_ || cycle <= wm_.cycle() || wm_.last_sense_body_cycle() < 0) return;
  const int before = wm_.cycle();
  wm_.catch_up_to(cycle);
  if (wm_.cycle() == before) return;
  ++faults_.see_started;
  predicted_in_row_ = 0;
  if (cycle_due_ms_ >= 0) cycle_due_ms_ += static_cast<std::int64_t>(wm_.cycle() - before) * wm_.sp().simulator_step;
}

void PlayerAgent::on_datagram(std::string_view text, std::vector<std::string>& out) {
  if (finished_) return;
  last_rx_ms_ = now_ms_;
  auto p = parse_percept(text, wm_.sp());
  if (!p) {
    ++stats_.parse_failures;
    return;
  }
  if (!connected_ && p->kind == PerceptKind::See && cfg_.reconnect_unum <= 0) {
    // The server sees us, so it accepted an init whose reply got lost. A second init would be
    // refused (the server has us on this address) and one from another address would take a
    // second slot; but a player that has not moved yet stands where the server put it, which
    // tells its side and number.
    if (const auto place = initial_place_from_see(p->see)) {
      wm_.set_identity(place->side, place->unum, cfg_.goalie, cfg_.team);
      connected_ = true;
      init_reply_lost_ = true;
      if (!sent_setup_) {
        out.emplace_back("(clang (ver 7 8))");
        sent_setup_ = true;
      }
    }
  }
  if (!connected_ && p->kind != PerceptKind::Init && p->kind != PerceptKind::Error &&
      ++datagrams_before_init_ >= cfg_.init_lost_after) {
    // The server talks to us, so it accepted an init whose reply got lost, and no see has
    // shown where it put us: without the side and uniform number there is no playing.
    failure_ = "the server's reply to our init was lost: it sends to us, but our side and uniform number are unknown";
    finished_ = true;
    return;
  }
  switch (p->kind) {
    case PerceptKind::Init:
      if (connected_ && init_reply_lost_) {
        // The reply came after all (late, not lost): it is the truth.
        if (p->init.side != wm_.our_side() || p->init.unum != wm_.self().unum) ++faults_.init_place_wrong;
      }
      wm_.update(*p, text);
      wm_.set_identity(p->init.side, p->init.reconnect ? cfg_.reconnect_unum : p->init.unum,
                       cfg_.goalie, cfg_.team);
      connected_ = true;
      if (!sent_setup_) {
        out.emplace_back("(clang (ver 7 8))");
        sent_setup_ = true;
      }
      return;
    case PerceptKind::Error:
      if (p->error.warning) ++stats_.warnings;
      else ++stats_.errors;
      if (stats_.first_errors.size() < 10)
        stats_.first_errors.push_back((p->error.warning ? "warning " : "error ") + p->error.text);
      // A refused connection is final. A resent init that the server refuses because it has
      // us already says that its reply is late or lost: wait for it (init_lost_after).
      if (!connected_ && !p->error.warning && p->error.text != "only_init_allowed_on_init_port") {
        failure_ = "the server refused the init: " + p->error.text;
        finished_ = true;
      }
      return;
    case PerceptKind::ServerParam:
      wm_.update(*p, text);
      if (wm_.sp().synch_mode) synch_ = true;
      return;
    case PerceptKind::SenseBody: {
      if (connected_ && p->sense_body.time < wm_.last_sense_body_cycle()) {
        ++faults_.late_sense_body;  // older than one we have: stale
        return;
      }
      // The server's clock stands (before a kick-off, in a stoppage, after the end): counted
      // from the sense_bodys themselves, as our predictions would move the model's clock on.
      stood_sense_bodys_ = connected_ && p->sense_body.time == wm_.last_sense_body_cycle() ? stood_sense_bodys_ + 1 : 0;
      const bool late = wm_.predicted_cycle() && p->sense_body.time <= wm_.cycle();
      const int predicted_to = wm_.cycle();
      wm_.update(*p, text);
      predicted_in_row_ = 0;
      if (late) ++faults_.late_sense_body;
      if (late && p->sense_body.time < predicted_to) cycle_due_ms_ = now_ms_;  // our clock ran ahead
      if (!late) {
        cycle_due_ms_ = now_ms_;
        see_arrived_ = false;
      }
      if (!told_brain_) {
        brain_->on_connect(wm_);
        told_brain_ = true;
      }
      if (pending_see_) {
        // The see that came first: now in its cycle, or stale.
        Percept see = std::move(*pending_see_);
        pending_see_.reset();
        if (see.see.time == p->sense_body.time) {
          take_see(see, out);
          return;
        }
        if (see.see.time > p->sense_body.time) {
          pending_see_ = std::move(see);
        }
      }
      {
        // The clock stands after the regulation end, and no stoppage is known: time_over (its
        // message lost) while the server waits game_over_wait before it closes. Before an
        // extra time the referee says before_kick_off.
        const ServerParams& sp = wm_.sp();
        const PlayModeType m = wm_.game_mode().type;
        if (!synch_ && wm_.last_sense_body_cycle() >= sp.half_time_cycles() * sp.nr_normal_halfs && stood_sense_bodys_ >= 10 &&
            (m == PlayModeType::PlayOn || m == PlayModeType::TimeOver)) {
          ended_silently_ = true;
          finished_ = true;
          out.emplace_back("(bye)");
          return;
        }
      }
      if (!synch_ && !cycle_decided() && !see_due_this_cycle()) decide(out, false);
      return;
    }
    case PerceptKind::See:
      if (!synch_ && connected_ && p->see.time < wm_.last_sense_body_cycle()) return;  // stale
      if (!synch_ && connected_ && wm_.last_sense_body_cycle() >= 0) {
        // Ahead of its sense_body: most often only reordered on the way; wait a little for it.
        // So too a see of a cycle that a teammate's say started (hear comes first as often as
        // not under jitter) and that is not decided yet: acting on it now would act on a
        // predicted self while the sense_body is a few milliseconds away.
        const bool ahead = p->see.time > wm_.cycle();
        const bool before_its_sense_body =
            p->see.time == wm_.cycle() && wm_.last_sense_body_cycle() < p->see.time && !cycle_decided();
        if (ahead || before_its_sense_body) {
          if (pending_see_) take_see(*pending_see_, out);
          pending_see_ = std::move(*p);
          pending_see_ms_ = now_ms_;
          // The decision deadline of the see's cycle: cycle_due_ms_ is that of the model's cycle.
          pending_see_deadline_ms_ = cycle_due_ms_ + (ahead ? std::max(1, wm_.sp().simulator_step) : 0) + cfg_.rt_deadline_ms;
          return;
        }
      }
      take_see(*p, out);
      return;
    case PerceptKind::Think:
      synch_ = true;
      if (!cycle_decided()) decide(out, true);
      else out.emplace_back("(done)");
      return;
    case PerceptKind::Hear:
      if (p->hear.sender != HearSender::Referee) start_cycle_from(p->hear.time);
      wm_.update(*p, text);
      if (p->hear.sender == HearSender::Referee && p->hear.message == "time_over") {
        out.emplace_back("(bye)");
        finished_ = true;
      }
      return;
    default:
      wm_.update(*p, text);
      return;
  }
}

void PlayerAgent::take_see(const Percept& p, std::vector<std::string>& out) {
  start_cycle_from(p.see.time);
  wm_.update(p, {});
  last_see_cycle_ = p.see.time;
  see_arrived_ = true;
  if (!synch_ && !cycle_decided() && wm_.last_sense_body_cycle() >= 0) decide(out, false);
}

void PlayerAgent::on_tick(std::int64_t now_ms, std::vector<std::string>& out) {
  now_ms_ = now_ms;
  if (finished_ || synch_ || cycle_due_ms_ < 0) return;
  const std::int64_t step = std::max(1, wm_.sp().simulator_step);
  // A see that came first waits at least see_wait_ms, and up to the decision deadline of the
  // cycle it belongs to, for its sense_body.
  if (pending_see_ && now_ms - pending_see_ms_ >= cfg_.see_wait_ms && now_ms >= pending_see_deadline_ms_) {
    // Its sense_body is lost (or very late): the see starts the cycle.
    Percept see = std::move(*pending_see_);
    pending_see_.reset();
    take_see(see, out);
  }
  const ServerParams& sp = wm_.sp();
  // Regulation time over and the server silent: its time_over was lost.
  if (wm_.last_sense_body_cycle() >= sp.half_time_cycles() * sp.nr_normal_halfs - kEndCycles &&
      now_ms - last_rx_ms_ >= cfg_.end_silence_ms) {
    ended_silently_ = true;
    finished_ = true;
    out.emplace_back("(bye)");
    return;
  }
  if (!cycle_decided() && now_ms - cycle_due_ms_ >= cfg_.rt_deadline_ms) decide(out, false);
  if (wm_.game_mode().is_play_on() && now_ms - cycle_due_ms_ >= step + cfg_.rt_late_ms &&
      predicted_in_row_ < cfg_.rt_max_predicted && stood_sense_bodys_ == 0) {
    // No message of the next cycle yet: act on the prediction, as the server will not wait.
    wm_.predict_next_cycle();
    cycle_due_ms_ += step;
    ++predicted_in_row_;
    ++faults_.predicted_cycles;
    decide(out, false);
  }
}

void PlayerAgent::decide(std::vector<std::string>& out, bool with_done) {
  if (decided_any_ && wm_.game_mode().is_play_on() && wm_.cycle() > last_decided_cycle_ + 1)
    faults_.skipped_cycles += wm_.cycle() - last_decided_cycle_ - 1;
  decided_time_ = wm_.time();
  decided_any_ = true;
  last_decided_cycle_ = wm_.cycle();
  CommandSet cmds;
  if (wm_.cycle() >= 0 && connected_) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t cpu0 = thread_cpu_ns();
    brain_->think(wm_, cmds);
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::steady_clock::now() - t0).count();
    ++stats_.thinks;
    stats_.think_ns_total += ns;
    stats_.think_ns_max = std::max<std::int64_t>(stats_.think_ns_max, ns);
    stats_.think_ns.add(ns);
    stats_.think_cpu_ns.add(thread_cpu_ns() - cpu0);
    if (cfg_.on_trace)
      if (const DecisionTrace* t = brain_->trace(); t && t->cycle >= 0 && t->cycle == wm_.cycle()) cfg_.on_trace(*t, wm_);
  }
  if (cfg_.default_say && cmds.say_message().empty()) {
    // Share what we see: the ball when it was seen this cycle (alternating with the own
    // position), so teammates without a view of it can use it.
    const auto& b = wm_.ball();
    ++say_phase_;
    if (b.seen_pos_count == 0 && b.vel_count == 0 && (say_phase_ % 3 != 0))
      cmds.say(say::encode_ball(b.pos, b.vel));
    else if (wm_.self().pos_count == 0)
      cmds.say(say::encode_self(wm_.self().pos));
  }
  wm_.update_after_commands(cmds);
  std::string text = cmds.render();
  if (with_done) text += "(done)";
  if (!text.empty()) out.push_back(std::move(text));
  // Real time: a copy of the commands the server executes once per cycle, against a lost
  // datagram (in synch mode nothing is lost, and the game plays exactly as before).
  if (!synch_ && !with_done && cfg_.rt_repeat > 0 && cycle_due_ms_ >= 0 && now_ms_ - cycle_due_ms_ <= cfg_.rt_repeat_within_ms) {
    const std::string copy = cmds.render_repeatable();
    if (!copy.empty())
      for (int i = 0; i < cfg_.rt_repeat; ++i) {
        out.push_back(copy);
        ++faults_.repeated;
      }
  }
}

}  // namespace gliders::agent
