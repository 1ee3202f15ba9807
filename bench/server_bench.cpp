// Simulator cost in the in-process fast mode: the Stadium with 22 players and 2 coaches whose
// thinking is excluded (they answer (done) at once), per simulated cycle; and a whole
// 6000-cycle match with those clients (logs written to a temporary directory).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "gliders/server/match.h"
#include "gliders/server/stadium.h"

namespace {

using namespace gliders;
using namespace gliders::server;

/// Connects, then answers every (think) with (done) and ignores everything else.
class DoneClient : public Client {
 public:
  DoneClient(std::string init, ServerPort port) : init_(std::move(init)), port_(port) {}
  ServerPort port() const override { return port_; }
  std::string init_message() override { return init_; }
  void on_datagram(std::string_view text, std::vector<std::string>& out) override {
    if (text == "(think)") out.emplace_back("(done)");
    if (text.substr(0, 7) == "(init l" || text.substr(0, 7) == "(init r") out.emplace_back("(eye on)");
  }
  bool finished() const override { return false; }

 private:
  std::string init_;
  ServerPort port_;
};

std::vector<std::unique_ptr<Client>> done_clients() {
  std::vector<std::unique_ptr<Client>> v;
  for (const char* t : {"BenchL", "BenchR"})
    for (int u = 1; u <= 11; ++u)
      v.push_back(std::make_unique<DoneClient>(std::string("(init ") + t + " (version 19)" + (u == 1 ? " (goalie))" : ")"),
                                               ServerPort::Player));
  v.push_back(std::make_unique<DoneClient>("(init BenchL (version 19))", ServerPort::OnlineCoach));
  v.push_back(std::make_unique<DoneClient>("(init BenchR (version 19))", ServerPort::OnlineCoach));
  return v;
}

// Per cycle: one full synch cycle (10 ticks, step, sense_body, see, coach visuals, think,
// receive of 24 (done)s) in play_on, logs off.
void BM_StadiumCycle(benchmark::State& state) {
  StadiumOptions o;
  o.sp.synch_mode = true;
  o.write_logs = false;
  o.sp.half_time = 100000;  // never reaches half time while measuring
  Stadium st(o);
  auto clients = done_clients();
  for (std::size_t i = 0; i < clients.size(); ++i) st.receive(i + 1, clients[i]->port(), false, clients[i]->init_message());
  std::vector<std::string> answers;
  auto deliver = [&] {
    for (auto& d : st.take_outgoing()) {
      answers.clear();
      clients[static_cast<std::size_t>(d.to - 1)]->on_datagram(d.text, answers);
      for (auto& a : answers) st.receive(d.to, clients[static_cast<std::size_t>(d.to - 1)]->port(), st.has_client(d.to), a);
    }
  };
  auto cycle = [&] {
    for (int t = 0; t < 10; ++t) {
      st.tick();
      deliver();
      if (st.thinking()) {
        st.receive_phase();
        deliver();
        st.end_think(!st.barrier_met());
      }
    }
  };
  for (int i = 0; i < 5; ++i) cycle();
  st.kick_off();
  for (auto _ : state) cycle();
  state.SetItemsProcessed(state.iterations());
  state.counters["cycle_us"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                  benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_StadiumCycle)->Unit(benchmark::kMicrosecond);

// A whole match (2 x 3000 cycles, auto mode waits, rcg + rcl written).
void BM_FastMatchFull(benchmark::State& state) {
  const auto dir = std::filesystem::temp_directory_path() / "gliders_server_bench";
  for (auto _ : state) {
    std::filesystem::create_directories(dir);
    MatchConfig c = MatchConfig::defaults();
    c.sp.game_log_dir = dir.string();
    c.sp.text_log_dir = dir.string();
    c.sp.nr_extra_halfs = 0;
    c.sp.penalty_shoot_outs = false;
    auto r = run_match(c, done_clients());
    if (!r || r->cycles != 6000) state.SkipWithError("match failed");
    std::filesystem::remove_all(dir);
  }
}
BENCHMARK(BM_FastMatchFull)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
