// The in-process fast mode: Stadium + Client objects, no sockets, no sleeps.
#include "gliders/server/match.h"

#include <fmt/core.h>

#include <functional>
#include <utility>

#include "phase_pool.h"

namespace gliders::server {

namespace {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

MatchConfig MatchConfig::defaults() {
  MatchConfig c;
  c.sp.synch_mode = true;
  c.sp.auto_mode = true;
  return c;
}

Result<MatchResult> run_match(const MatchConfig& config, std::vector<std::unique_ptr<Client>> clients) {
  StadiumOptions o;
  o.sp = config.sp;
  o.pp = config.pp;
  // Fast mode is synch mode without the wall clock; auto mode provides the kick-offs of both
  // halves and the end of the game (nobody else could: there is no monitor or trainer).
  o.sp.synch_mode = true;
  o.sp.auto_mode = true;
  o.seed = config.seed;
  o.log_date = config.log_date;
  o.result_date = config.result_date;
  o.write_logs = config.write_logs;
  Stadium st(std::move(o));

  std::vector<ServerPort> ports;
  for (auto& c : clients) {
    if (!c) return tl::unexpected(Error{"run_match", 0, "null client"});
    ports.push_back(c->port());
  }
  auto ep_of = [](std::size_t i) { return static_cast<Endpoint>(i + 1); };
  for (std::size_t i = 0; i < clients.size(); ++i) st.receive(ep_of(i), ports[i], false, clients[i]->init_message());

  // Hands the Stadium's datagrams to the clients, each client getting its own in production
  // order; their answers go back as received datagrams (on the client's own socket once it is
  // accepted) in production order. A client sees only its own datagrams, so the clients of one
  // batch can think at the same time (config.threads) and the Stadium still receives the same
  // bytes in the same order. Returns the number of answers.
  std::unique_ptr<PhasePool> pool;
  if (config.threads > 1 && clients.size() > 1) pool = std::make_unique<PhasePool>(config.threads);
  std::vector<Datagram> batch;
  std::vector<std::vector<std::string>> answers;        // per datagram of the batch
  std::vector<std::vector<std::size_t>> of_client(clients.size());  // datagram indices per client
  std::vector<std::size_t> busy;                        // clients with datagrams in the batch
  const std::function<void(std::size_t)> serve = [&](std::size_t j) {
    const std::size_t i = busy[j];
    for (const std::size_t k : of_client[i])
      if (!clients[i]->finished()) clients[i]->on_datagram(batch[k].text, answers[k]);
  };
  auto deliver = [&]() {
    batch = st.take_outgoing();
    if (answers.size() < batch.size()) answers.resize(batch.size());
    busy.clear();
    for (std::size_t k = 0; k < batch.size(); ++k) {
      answers[k].clear();
      const std::size_t i = static_cast<std::size_t>(batch[k].to - 1);
      if (i >= clients.size()) continue;
      if (of_client[i].empty()) busy.push_back(i);
      of_client[i].push_back(k);
    }
    if (pool && busy.size() > 1) pool->run(busy.size(), serve);
    else
      for (std::size_t j = 0; j < busy.size(); ++j) serve(j);
    std::size_t n = 0;
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const Endpoint to = batch[k].to;
      const std::size_t i = static_cast<std::size_t>(to - 1);
      if (i >= clients.size()) continue;
      for (const std::string& a : answers[k]) st.receive(to, ports[i], st.has_client(to), a);
      n += answers[k].size();
    }
    for (const std::size_t i : busy) of_client[i].clear();
    return n;
  };

  const ServerParams& sp = st.world().sp;
  const std::int64_t total = static_cast<std::int64_t>(sp.nr_normal_halfs) * sp.half_time_cycles() +
                             static_cast<std::int64_t>(sp.nr_extra_halfs) * sp.extra_half_time_cycles();
  // Generous cap on virtual time (stoppages, waits, penalties): a stuck match ends with an error.
  const std::int64_t max_ms = (total * 3 + 100000) * std::max(1, sp.simulator_step);
  while (!st.finished()) {
    st.tick();
    deliver();
    if (st.thinking()) {
      // One think phase: receive phases until every awaited client is done. Clients answer at
      // once, so when a round brings no new datagram nobody else is going to answer.
      for (int round = 0; round < 64; ++round) {
        st.receive_phase();
        const std::size_t n = deliver();
        if (st.barrier_met() || n == 0) break;
      }
      if (config.observe) config.observe(st.world(), clients, false);
      st.end_think(!st.barrier_met());
    }
    if (st.now_ms() > max_ms)
      return tl::unexpected(Error{"run_match", 0, fmt::format("match did not end after {} ms of virtual time", max_ms)});
  }
  if (config.observe) config.observe(st.world(), clients, true);
  MatchResult r;
  const sim::World& w = st.world();
  r.team_l = w.teams[0].name;
  r.team_r = w.teams[1].name;
  r.score_l = w.teams[0].score;
  r.score_r = w.teams[1].score;
  r.cycles = w.time;
  r.steps = st.now_ms() / std::max(1, sp.simulator_step);
  r.logs = st.close();
  return r;
}

Result<std::vector<std::unique_ptr<Client>>> make_team(const TeamEntry& team, const std::string& team_name, bool left,
                                                       std::uint64_t match_seed, double version,
                                                       const std::string& debug_dir) {
  std::vector<std::unique_ptr<Client>> out;
  if (!team.make_player) return tl::unexpected(Error{"team " + team.name, 0, "no player factory"});
  for (int unum = 1; unum <= 11; ++unum) {
    MemberSpec m;
    m.team_name = team_name;
    m.unum = unum;
    m.goalie = unum == 1;
    m.seed = mix64(match_seed ^ mix64((left ? 0x100u : 0x200u) + static_cast<unsigned>(unum)));
    m.version = version;
    m.left = left;
    m.debug_dir = debug_dir;
    auto c = team.make_player(m);
    if (!c) return tl::unexpected(Error{"team " + team.name, 0, fmt::format("factory gave no player {}", unum)});
    out.push_back(std::move(c));
  }
  if (team.make_coach) {
    MemberSpec m;
    m.team_name = team_name;
    m.unum = 0;
    m.seed = mix64(match_seed ^ mix64(left ? 0x1ffu : 0x2ffu));
    m.version = version;
    m.left = left;
    if (auto c = team.make_coach(m)) out.push_back(std::move(c));
  }
  return out;
}

Result<MatchResult> run_team_match(const MatchConfig& config, const TeamRegistry& registry, const std::string& left,
                                   const std::string& right) {
  const TeamEntry* l = registry.find(left);
  const TeamEntry* r = registry.find(right);
  if (!l) return tl::unexpected(Error{"match", 0, "unknown team '" + left + "'"});
  if (!r) return tl::unexpected(Error{"match", 0, "unknown team '" + right + "'"});
  // (init TEAM ...) accepts at most 15 characters: longer registry names are cut
  const auto wire = [](std::string n, std::size_t max) { return n.size() > max ? n.substr(0, max) : n; };
  const std::string name_l = wire(left, 15);
  std::string name_r = wire(right, 15);
  if (name_r == name_l) name_r = wire(right, 13) + "_2";
  auto lc = make_team(*l, name_l, true, config.seed, 19.0, config.debug_dir);
  if (!lc) return tl::unexpected(lc.error());
  auto rc = make_team(*r, name_r, false, config.seed, 19.0, config.debug_dir);
  if (!rc) return tl::unexpected(rc.error());
  // Players of both teams first (left first, so it gets the left side), then the coaches
  // (an online coach needs its team to exist).
  std::vector<std::unique_ptr<Client>> all, coaches;
  for (auto* team : {&*lc, &*rc})
    for (auto& c : *team) (c->port() == ServerPort::Player ? all : coaches).push_back(std::move(c));
  for (auto& c : coaches) all.push_back(std::move(c));
  return run_match(config, std::move(all));
}

}  // namespace gliders::server
