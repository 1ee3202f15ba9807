// PlayerAgent: connection, parameter intake and the per-cycle decision timing.
#include "gliders/agent/player_agent.h"

#include <time.h>

#include <chrono>

#include <fmt/format.h>

namespace gliders::agent {

namespace {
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

void PlayerAgent::on_datagram(std::string_view text, std::vector<std::string>& out) {
  if (finished_) return;
  auto p = parse_percept(text, wm_.sp());
  if (!p) {
    ++stats_.parse_failures;
    return;
  }
  switch (p->kind) {
    case PerceptKind::Init:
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
      // A refused connection is final.
      if (!connected_ && !p->error.warning) finished_ = true;
      return;
    case PerceptKind::ServerParam:
      wm_.update(*p, text);
      if (wm_.sp().synch_mode) synch_ = true;
      return;
    case PerceptKind::SenseBody:
      wm_.update(*p, text);
      sense_ms_ = now_ms_;
      ++sense_serial_;
      see_arrived_ = false;
      if (!told_brain_) {
        brain_->on_connect(wm_);
        told_brain_ = true;
      }
      if (!synch_ && !see_due_this_cycle()) decide(out, false);
      return;
    case PerceptKind::See:
      wm_.update(*p, text);
      last_see_cycle_ = p->see.time;
      see_arrived_ = true;
      if (!synch_ && decided_serial_ != sense_serial_) decide(out, false);
      return;
    case PerceptKind::Think:
      synch_ = true;
      if (decided_serial_ != sense_serial_) decide(out, true);
      else out.emplace_back("(done)");
      return;
    case PerceptKind::Hear:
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

void PlayerAgent::on_tick(std::int64_t now_ms, std::vector<std::string>& out) {
  now_ms_ = now_ms;
  if (finished_ || synch_ || sense_ms_ < 0) return;
  if (decided_serial_ != sense_serial_ && now_ms - sense_ms_ >= cfg_.rt_deadline_ms) decide(out, false);
}

void PlayerAgent::decide(std::vector<std::string>& out, bool with_done) {
  decided_serial_ = sense_serial_;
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
}

}  // namespace gliders::agent
