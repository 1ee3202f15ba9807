// UDP runner: sockets, per-client reply sockets, real-time and synch timers around the Stadium.
#include "gliders/server/udp.h"

#include "gliders/server/compression.h"
#include "ws_gateway.h"

#include <poll.h>

#include <algorithm>
#include <asio.hpp>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <thread>
#include <vector>

namespace gliders::server {

using asio::ip::udp;
using Clock = std::chrono::steady_clock;

struct UdpServer::Impl {
  UdpServerConfig cfg;
  asio::io_context io;
  std::unique_ptr<Stadium> st;
  udp::socket player{io}, trainer{io}, olcoach{io};
  std::map<udp::endpoint, Endpoint> ids;
  std::map<Endpoint, udp::endpoint> addr;
  std::map<Endpoint, udp::socket*> shared_of;  ///< the shared socket a client last wrote to
  std::map<Endpoint, std::unique_ptr<udp::socket>> own;
  Endpoint next_id = 1;
  std::unique_ptr<WsGateway> ws;  ///< the WebSocket monitor port, when configured
  int ws_port = 0;
  std::vector<char> buf = std::vector<char>(65536);
  std::vector<std::int64_t> cycle_starts_ns;

  explicit Impl(UdpServerConfig c) : cfg(std::move(c)) {}

  Result<void> open(udp::socket& s, int port) {
    asio::error_code ec;
    const auto ip = asio::ip::make_address(cfg.address, ec);
    if (ec) return tl::unexpected(Error{"address", 0, cfg.address + ": " + ec.message()});
    s.open(ip.is_v6() ? udp::v6() : udp::v4(), ec);
    if (!ec) s.bind(udp::endpoint(ip, static_cast<unsigned short>(port)), ec);
    if (ec) return tl::unexpected(Error{"bind", 0, cfg.address + ":" + std::to_string(port) + ": " + ec.message()});
    s.non_blocking(true);
    return {};
  }

  Endpoint id_of(const udp::endpoint& from) {
    auto it = ids.find(from);
    if (it != ids.end()) return it->second;
    const Endpoint id = next_id++;
    ids[from] = id;
    addr[id] = from;
    return id;
  }

  /// Reads every pending datagram of every socket into the Stadium (or, with `only_ready`, of
  /// the sockets the last wait_readable() found readable). Returns the count.
  int drain(bool only_ready = false) {
    int n = 0;
    const auto wanted = [&](udp::socket& s) { return !only_ready || ready.count(s.native_handle()) != 0; };
    auto read = [&](udp::socket& s, ServerPort port, bool own_socket, Endpoint owner) {
      for (;;) {
        udp::endpoint from;
        asio::error_code ec;
        const std::size_t len = s.receive_from(asio::buffer(buf), from, 0, ec);
        if (ec) return;
        const Endpoint id = own_socket ? owner : id_of(from);
        if (!own_socket) shared_of[id] = &s;
        st->receive(id, port, own_socket, std::string_view(buf.data(), len));
        ++n;
      }
    };
    if (wanted(player)) read(player, ServerPort::Player, false, 0);
    if (wanted(olcoach)) read(olcoach, ServerPort::OnlineCoach, false, 0);
    if (wanted(trainer)) read(trainer, ServerPort::Trainer, false, 0);
    if (ws && (!only_ready || ready.count(ws->wake_fd()))) n += drain_websocket();
    for (auto& [id, s] : own) {
      if (!wanted(*s)) continue;
      const ClientKind k = st->kind_of(id);
      read(*s, k == ClientKind::OnlineCoach ? ServerPort::OnlineCoach
                : k == ClientKind::Trainer  ? ServerPort::Trainer
                                            : ServerPort::Player,
           true, id);
    }
    return n;
  }

  /// WebSocket monitors: only a monitor init reaches the Stadium from an unknown connection
  /// (no player over this port); messages go in as datagrams of the player port.
  int drain_websocket() {
    int n = 0;
    for (WsEvent& e : ws->take_events()) {
      if (e.kind == WsEvent::Kind::Opened) {
        st->mark_websocket(e.ep);
      } else if (e.kind == WsEvent::Kind::Closed) {
        st->disconnect(e.ep);
      } else if (!st->has_client(e.ep) && !e.text.starts_with("(dispinit")) {
        ws->send(e.ep, "(error unknown_command)");
      } else {
        e.text.push_back('\0');
        st->receive(e.ep, ServerPort::Player, st->has_client(e.ep), e.text);
        ++n;
      }
    }
    return n;
  }

  void flush() {
    // WebSocket messages of this flush: one hand-over, and a run of the same text (the show
    // the Stadium renders once for every JSON monitor) becomes one shared buffer.
    std::vector<WsGateway::Broadcast> to_ws;
    for (Datagram& d : st->take_outgoing()) {
      if (ws && ws->owns(d.to)) {
        if (!to_ws.empty() && to_ws.back().text == d.text) to_ws.back().to.push_back(d.to);
        else to_ws.push_back({{d.to}, std::move(d.text)});
        continue;
      }
      auto a = addr.find(d.to);
      if (a == addr.end()) continue;
      udp::socket* s = nullptr;
      if (st->has_client(d.to) && !d.from_shared_port) {
        auto& o = own[d.to];
        if (!o) {
          o = std::make_unique<udp::socket>(io);
          asio::error_code ec;
          o->open(a->second.protocol(), ec);
          if (!ec) o->bind(udp::endpoint(asio::ip::make_address(cfg.address), 0), ec);
          if (!ec) o->non_blocking(true);
          if (ec) {
            own.erase(d.to);
            continue;
          }
        }
        s = o.get();
      } else {
        auto sh = shared_of.find(d.to);
        s = sh == shared_of.end() ? &player : sh->second;
      }
      if (!d.binary) d.text.push_back('\0');
      // The NUL is part of what rcssserver compresses (RemoteClient::send writes len + 1).
      if (d.compression >= 0) d.text = compress_datagram(d.text, d.compression);
      asio::error_code ec;
      s->send_to(asio::buffer(d.text), a->second, 0, ec);
    }
    if (!to_ws.empty()) ws->send(std::move(to_ws));
    // Reply sockets of clients that are gone.
    for (auto it = own.begin(); it != own.end();) {
      if (!st->has_client(it->first)) it = own.erase(it);
      else ++it;
    }
  }

  /// Waits up to `ms` for any socket to become readable; the readable ones go to `ready`.
  void wait_readable(int ms) {
    fds.clear();
    for (udp::socket* s : {&player, &olcoach, &trainer}) fds.push_back({s->native_handle(), POLLIN, 0});
    for (auto& [id, s] : own) fds.push_back({s->native_handle(), POLLIN, 0});
    if (ws) fds.push_back({ws->wake_fd(), POLLIN, 0});
    ready.clear();
    if (::poll(fds.data(), fds.size(), ms) <= 0) return;
    for (const pollfd& p : fds)
      if (p.revents) ready.insert(p.fd);
  }
  std::vector<pollfd> fds;
  std::set<int> ready;
};

UdpServer::UdpServer(UdpServerConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {}
UdpServer::~UdpServer() = default;

Result<void> UdpServer::bind() {
  Impl& I = *impl_;
  const ServerParams& sp = I.cfg.stadium.sp;
  if (auto r = I.open(I.player, sp.port); !r) return r;
  if (auto r = I.open(I.trainer, sp.coach_port); !r) return r;
  if (auto r = I.open(I.olcoach, sp.olcoach_port); !r) return r;
  // The Stadium reports the ports actually bound (ephemeral 0 -> the real number).
  StadiumOptions o = I.cfg.stadium;
  o.sp.port = I.player.local_endpoint().port();
  o.sp.coach_port = I.trainer.local_endpoint().port();
  o.sp.olcoach_port = I.olcoach.local_endpoint().port();
  o.warn_unterminated = true;
  I.st = std::make_unique<Stadium>(std::move(o));
  if (I.cfg.ws_port) {
    WsGatewayOptions wo;
    wo.address = I.cfg.address;
    wo.port = *I.cfg.ws_port;
    wo.allowed_origins = I.cfg.ws_allowed_origins;
    wo.stamp_shows = I.cfg.ws_stamp_shows;
    wo.batch_interval_ms = I.cfg.ws_batch_interval_ms;
    // Endpoints apart from the UDP ones, which count up from 1.
    I.ws = std::make_unique<WsGateway>(std::move(wo), Endpoint{1} << 62);
    auto port = I.ws->start();
    if (!port) return tl::unexpected(port.error());
    I.ws_port = *port;
  }
  return {};
}

UdpPorts UdpServer::ports() const {
  const Impl& I = *impl_;
  if (!I.st) return {};
  return {I.st->world().sp.port, I.st->world().sp.coach_port, I.st->world().sp.olcoach_port, I.ws_port};
}

const Stadium& UdpServer::stadium() const { return *impl_->st; }
const std::vector<std::int64_t>& UdpServer::cycle_starts_ns() const { return impl_->cycle_starts_ns; }

std::uint64_t UdpServer::ws_dropped_shows() const { return impl_->ws ? impl_->ws->stats().dropped : 0; }

Result<LogPaths> UdpServer::run() {
  Impl& I = *impl_;
  if (!I.st) return tl::unexpected(Error{"server", 0, "bind() first"});
  Stadium& st = *I.st;
  const bool synch = st.world().sp.synch_mode;
  auto next = Clock::now();
  const auto run_start = next;
  int think_calls = 0;
  while (!st.finished() && !stop_.load()) {
    if (!synch) {
      // Real time: one 10 ms tick per 10 ms of wall clock; the receive action is inside tick().
      I.drain();
      st.tick();
      I.flush();
      if (const std::int64_t sim_step = std::max(1, st.world().sp.simulator_step); st.now_ms() % sim_step == 0)
        I.cycle_starts_ns.push_back(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - run_start).count());
      next += std::chrono::milliseconds(10);
      const auto now = Clock::now();
      if (next < now - std::chrono::milliseconds(100)) next = now;  // no catch-up bursts
      while (Clock::now() < next && !stop_.load()) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(next - Clock::now()).count();
        if (left > 0) I.wait_readable(static_cast<int>(left));
        I.drain();
      }
      continue;
    }
    st.tick();
    I.flush();
    if (!st.thinking()) continue;
    // Think phase (§1.4): before the kick-off give clients wall time to connect.
    ++think_calls;
    if (st.world().time <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const auto start = Clock::now();
    bool timed_out = false;
    I.drain();
    for (;;) {
      st.receive_phase();
      I.flush();
      if (st.barrier_met()) break;
      if (Clock::now() - start > std::chrono::milliseconds(I.cfg.think_timeout_ms)) {
        timed_out = true;
        break;
      }
      if (stop_.load()) break;
      // Until a datagram (or a WebSocket event) comes, not every millisecond: the think phase has
      // nothing else to do, and a wake-up reads only the sockets that have something. (Polling
      // every 1 ms made the server's CPU per cycle grow with the wall time of the cycle, so
      // that anything slowing the match, such as watchers, also cost the server.) 20 ms at most,
      // for request_stop().
      const auto waited = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start).count();
      I.wait_readable(static_cast<int>(std::clamp<std::int64_t>(I.cfg.think_timeout_ms - waited + 1, 1, 20)));
      I.drain(true);
    }
    if (timed_out && st.world().time > 0 && I.cfg.print_progress)
      std::fprintf(stderr, "Someone missed a cycle at %d\n", st.world().time);
    st.end_think(timed_out);
  }
  (void)think_calls;
  I.flush();
  return st.close();
}

}  // namespace gliders::server
