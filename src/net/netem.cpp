// Netem (netem.h) on standalone asio: one io_context, asynchronous receives on the listen
// sockets and on each client's upstream socket, one steady_timer per delayed datagram.
#include "gliders/net/netem.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <array>
#include <asio.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include <fmt/format.h>

#include "gliders/core/rng.h"

namespace gliders::net {

using asio::ip::udp;
using Clock = std::chrono::steady_clock;

int draw_delay_ms(const Faults& f, double uniform01) {
  const int jitter = std::max(0, f.jitter_ms);
  const double d = static_cast<double>(f.delay_ms) + (2.0 * uniform01 - 1.0) * static_cast<double>(jitter);
  return std::max(0, static_cast<int>(std::lround(d)));
}

std::string transcript_line(std::int64_t ms, bool to_server, std::string_view d) {
  while (!d.empty() && d.back() == '\0') d.remove_suffix(1);
  std::string out = fmt::format("{}\t{}\t", ms, to_server ? "C2S" : "S2C");
  out.reserve(out.size() + d.size() + 1);
  for (char ch : d) {
    switch (ch) {
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\0': out += "\\0"; break;
      default: out += ch;
    }
  }
  out += '\n';
  return out;
}

std::string transcript_name(std::string_view up, std::string_view down) {
  char side = 0;
  int unum = 0;
  const std::string reply(down.substr(0, 64));
  if (up.starts_with("(dispinit")) return "monitor.txt";
  if (reply.starts_with("(init ok)")) return "trainer.txt";
  if (std::sscanf(reply.c_str(), "(init %c %d", &side, &unum) == 2 && (side == 'l' || side == 'r') && unum >= 1 &&
      unum <= 11) {
    const bool goalie = up.find("(goalie)") != std::string_view::npos;
    return fmt::format("player{:02d}{}{}.txt", unum, goalie ? "-goalie" : "", side == 'r' ? "-r" : "");
  }
  if (std::sscanf(reply.c_str(), "(reconnect %c %d", &side, &unum) == 2 && (side == 'l' || side == 'r'))
    return fmt::format("player{:02d}{}.txt", unum, side == 'r' ? "-r" : "");
  if (reply.starts_with("(init l ok)")) return "coach.txt";
  if (reply.starts_with("(init r ok)")) return "coach-r.txt";
  return "client.txt";
}

namespace {
enum class Dir : std::uint8_t { Up, Down };

struct ClientLink {
  int id = 0;
  std::size_t listen_index = 0;
  udp::endpoint client;       ///< the client's address
  udp::endpoint upstream_to;  ///< where its datagrams go: the server's port, then its reply port
  std::unique_ptr<udp::socket> upstream;
  std::array<char, 65536> buf{};
  udp::endpoint from;
  std::int64_t seen_up = 0, seen_down = 0;
  bool followed = false;
  // Transcript: lines wait in `pending` until the server's first reply names the file.
  std::string first_up, pending;
  std::FILE* transcript = nullptr;
  ~ClientLink() {
    if (transcript) std::fclose(transcript);
  }
};
}  // namespace

struct Netem::Impl {
  NetemConfig cfg;
  asio::io_context io;
  std::vector<std::unique_ptr<udp::socket>> listen;
  std::vector<udp::endpoint> upstream_of;  ///< per listen socket
  std::vector<std::array<char, 65536>> listen_buf;
  std::vector<udp::endpoint> listen_from;
  std::map<std::pair<std::size_t, udp::endpoint>, std::unique_ptr<ClientLink>> clients;
  Rng up_rng, down_rng;
  mutable std::mutex stats_mutex;
  NetemStats st;
  std::FILE* log = nullptr;
  Clock::time_point start = Clock::now();
  std::set<std::string> transcript_names;

  explicit Impl(NetemConfig c)
      : cfg(std::move(c)), up_rng(Rng::derive(cfg.seed, "netem up")), down_rng(Rng::derive(cfg.seed, "netem down")) {}
  ~Impl() {
    if (log) std::fclose(log);
  }

  std::int64_t now_ms() const {
    return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count();
  }

  void record(Dir d, int client, const char* action, int delay, const char* data, std::size_t n) {
    if (!log) return;
    std::string text(data, std::min<std::size_t>(n, 40));
    for (char& ch : text)
      if (ch == '\0' || ch == '\n' || ch == '\r') ch = ' ';
    fmt::print(log, "{} {} {} {} {} {} {}\n", now_ms(), d == Dir::Up ? "up" : "down", client, action, delay, n, text);
  }

  /// Appends one datagram to the client's transcript (C2S as sent, S2C as delivered).
  void transcribe(Dir d, ClientLink& c, std::string_view data) {
    if (cfg.transcript_dir.empty()) return;
    if (d == Dir::Up && c.first_up.empty()) c.first_up.assign(data.substr(0, 256));
    c.pending += transcript_line(now_ms(), d == Dir::Up, data);
    if (!c.transcript && d == Dir::Down) open_transcript(c, data);
    if (c.transcript) {
      std::fwrite(c.pending.data(), 1, c.pending.size(), c.transcript);
      c.pending.clear();
    }
  }

  void open_transcript(ClientLink& c, std::string_view first_down) {
    const std::string base = transcript_name(c.first_up, first_down);
    std::string name = base;
    for (int k = 2; transcript_names.count(name) != 0; ++k)  // a second client of the same name
      name = base.substr(0, base.size() - 4) + fmt::format("-{}.txt", k);
    transcript_names.insert(name);
    const std::string path = (std::filesystem::path(cfg.transcript_dir) / name).string();
    c.transcript = std::fopen(path.c_str(), "w");
    if (!c.transcript) {
      std::fprintf(stderr, "netem: cannot write the transcript %s\n", path.c_str());
      cfg.transcript_dir.clear();  // said once; forwarding goes on
    }
  }

  /// Clients that never got a reply still leave their datagrams.
  void flush_transcripts() {
    for (auto& [key, c] : clients) {
      if (cfg.transcript_dir.empty()) break;
      if (!c->transcript && !c->pending.empty()) open_transcript(*c, "");
      if (c->transcript) {
        std::fwrite(c->pending.data(), 1, c->pending.size(), c->transcript);
        c->pending.clear();
        std::fflush(c->transcript);
      }
    }
  }

  /// Applies the faults of direction `d` to one datagram and schedules its copies.
  void pass(Dir d, ClientLink& c, const char* data, std::size_t n) {
    const Faults& f = d == Dir::Up ? cfg.up : cfg.down;
    Rng& rng = d == Dir::Up ? up_rng : down_rng;
    const std::int64_t seen = d == Dir::Up ? ++c.seen_up : ++c.seen_down;
    if (d == Dir::Up) transcribe(d, c, std::string_view(data, n));
    // Draw for every datagram, spared or not, so that one stream decides the same way
    // whatever spare_first is for the datagrams after the spared ones.
    const bool lose = rng.bernoulli(f.loss);
    const bool dup = rng.bernoulli(f.duplicate);
    const int delay1 = draw_delay_ms(f, rng.drand(0.0, 1.0));
    const int delay2 = draw_delay_ms(f, rng.drand(0.0, 1.0));
    {
      std::lock_guard<std::mutex> lock(stats_mutex);
      DirectionStats& ds = d == Dir::Up ? st.up : st.down;
      ++ds.received;
      const int drop_first = d == Dir::Up ? cfg.drop_first_up : cfg.drop_first_down;
      if (seen <= drop_first || (lose && seen > cfg.spare_first)) {
        ++ds.dropped;
        record(d, c.id, "drop", 0, data, n);
        return;
      }
      if (dup) ++ds.duplicated;
    }
    auto payload = std::make_shared<std::string>(data, n);
    record(d, c.id, "pass", delay1, data, n);
    schedule(d, c, payload, delay1);
    if (dup) {
      record(d, c.id, "dup", delay2, data, n);
      schedule(d, c, payload, delay2);
    }
  }

  void send_now(Dir d, ClientLink& c, const std::string& payload) {
    asio::error_code ec;
    if (d == Dir::Up) {
      c.upstream->send_to(asio::buffer(payload), c.upstream_to, 0, ec);
    } else {
      listen[c.listen_index]->send_to(asio::buffer(payload), c.client, 0, ec);
      transcribe(d, c, payload);
    }
    std::lock_guard<std::mutex> lock(stats_mutex);
    ++(d == Dir::Up ? st.up : st.down).delivered;
  }

  void schedule(Dir d, ClientLink& c, const std::shared_ptr<std::string>& payload, int delay_ms) {
    if (delay_ms <= 0) {
      send_now(d, c, *payload);
      return;
    }
    auto timer = std::make_shared<asio::steady_timer>(io, std::chrono::milliseconds(delay_ms));
    // Clients are never erased while the io_context runs, so the reference stays valid.
    timer->async_wait([this, d, &c, payload, timer](const asio::error_code& ec) {
      if (!ec) send_now(d, c, *payload);
    });
  }

  ClientLink* link_for(std::size_t li, const udp::endpoint& from) {
    auto key = std::make_pair(li, from);
    auto it = clients.find(key);
    if (it != clients.end()) return it->second.get();
    auto c = std::make_unique<ClientLink>();
    asio::error_code ec;
    c->upstream = std::make_unique<udp::socket>(io);
    c->upstream->open(upstream_of[li].protocol(), ec);
    if (!ec) c->upstream->bind(udp::endpoint(upstream_of[li].address(), 0), ec);
    if (ec) return nullptr;
    c->listen_index = li;
    c->client = from;
    c->upstream_to = upstream_of[li];
    {
      std::lock_guard<std::mutex> lock(stats_mutex);
      c->id = ++st.clients;
    }
    ClientLink* raw = c.get();
    clients.emplace(key, std::move(c));
    receive_upstream(*raw);
    return raw;
  }

  void receive_listen(std::size_t li) {
    listen[li]->async_receive_from(asio::buffer(listen_buf[li]), listen_from[li],
                                   [this, li](const asio::error_code& ec, std::size_t n) {
                                     if (ec == asio::error::operation_aborted) return;
                                     if (!ec)
                                       if (ClientLink* c = link_for(li, listen_from[li]))
                                         pass(Dir::Up, *c, listen_buf[li].data(), n);
                                     receive_listen(li);
                                   });
  }

  void receive_upstream(ClientLink& c) {
    c.upstream->async_receive_from(asio::buffer(c.buf), c.from, [this, &c](const asio::error_code& ec, std::size_t n) {
      if (ec == asio::error::operation_aborted) return;
      if (!ec) {
        // Follow the server's per-client port, as a client does: the first reply's source.
        // (Later replies from the shared port, e.g. errors, must not move it back.)
        if (!c.followed) {
          c.followed = true;
          c.upstream_to = c.from;
          std::lock_guard<std::mutex> lock(stats_mutex);
          ++st.followed;
        }
        pass(Dir::Down, c, c.buf.data(), n);
      }
      receive_upstream(c);
    });
  }
};

Netem::Netem(NetemConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {}
Netem::~Netem() = default;

Result<void> Netem::bind() {
  Impl& I = *impl_;
  asio::error_code ec;
  const auto laddr = asio::ip::make_address(I.cfg.listen_address, ec);
  if (ec) return fail("netem", 0, "listen address " + I.cfg.listen_address + ": " + ec.message());
  udp::resolver resolver(I.io);
  auto up = resolver.resolve(udp::v4(), I.cfg.upstream_host, "0", ec);
  if (ec || up.empty()) return fail("netem", 0, "cannot resolve upstream " + I.cfg.upstream_host + ": " + ec.message());
  const auto uaddr = up.begin()->endpoint().address();
  if (I.cfg.ports.empty()) return fail("netem", 0, "no ports to forward");
  for (const PortMap& m : I.cfg.ports) {
    if (m.upstream <= 0 || m.upstream > 65535) return fail("netem", 0, fmt::format("bad upstream port {}", m.upstream));
    auto s = std::make_unique<udp::socket>(I.io);
    s->open(laddr.is_v6() ? udp::v6() : udp::v4(), ec);
    if (!ec) s->bind(udp::endpoint(laddr, static_cast<unsigned short>(m.listen)), ec);
    if (ec) return fail("netem", 0, fmt::format("listen {}:{}: {}", I.cfg.listen_address, m.listen, ec.message()));
    I.listen.push_back(std::move(s));
    I.upstream_of.emplace_back(uaddr, static_cast<unsigned short>(m.upstream));
  }
  I.listen_buf.resize(I.listen.size());
  I.listen_from.resize(I.listen.size());
  if (!I.cfg.transcript_dir.empty()) {
    std::filesystem::create_directories(I.cfg.transcript_dir, ec);
    if (ec || !std::filesystem::is_directory(I.cfg.transcript_dir))
      return fail(I.cfg.transcript_dir, 0, "cannot make the transcript directory: " + ec.message());
  }
  if (!I.cfg.log_path.empty()) {
    I.log = std::fopen(I.cfg.log_path.c_str(), "w");
    if (!I.log) return fail(I.cfg.log_path, 0, "cannot open the netem log for writing");
  }
  return {};
}

std::vector<int> Netem::listen_ports() const {
  std::vector<int> out;
  for (const auto& s : impl_->listen) out.push_back(s->local_endpoint().port());
  return out;
}

void Netem::run(std::chrono::milliseconds limit) {
  Impl& I = *impl_;
  I.start = Clock::now();
  const auto end = I.start + limit;
  for (std::size_t i = 0; i < I.listen.size(); ++i) I.receive_listen(i);
  asio::steady_timer watch(I.io);
  std::function<void()> arm = [&] {
    watch.expires_after(std::chrono::milliseconds(10));
    watch.async_wait([&](const asio::error_code& ec) {
      if (ec) return;
      if (stop_.load() || Clock::now() >= end) {
        I.io.stop();
        return;
      }
      arm();
    });
  };
  arm();
  I.io.run();
  if (I.log) std::fflush(I.log);
  I.flush_transcripts();
}

NetemStats Netem::stats() const {
  std::lock_guard<std::mutex> lock(impl_->stats_mutex);
  return impl_->st;
}

std::string stats_json(const NetemStats& s) {
  const auto dir = [](const DirectionStats& d) {
    return fmt::format(R"({{"received":{},"dropped":{},"duplicated":{},"delivered":{}}})", d.received, d.dropped,
                       d.duplicated, d.delivered);
  };
  return fmt::format(R"({{"clients":{},"followed":{},"up":{},"down":{}}})", s.clients, s.followed, dir(s.up),
                     dir(s.down));
}

}  // namespace gliders::net
