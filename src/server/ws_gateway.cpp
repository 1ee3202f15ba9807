// WebSocket monitor port: Boost.Beast sessions on one I/O thread (see ws_gateway.h).
#include "ws_gateway.h"

#include "gliders/server/udp.h"

#include <sys/eventfd.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

namespace gliders::server {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
using tcp = net::ip::tcp;

std::vector<std::string> split_origins(const std::string& list) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos <= list.size()) {
    std::size_t comma = list.find(',', pos);
    if (comma == std::string::npos) comma = list.size();
    std::string item = list.substr(pos, comma - pos);
    const auto blank = [](char c) { return c == ' ' || c == '\t'; };
    while (!item.empty() && blank(item.back())) item.pop_back();
    std::size_t lead = 0;
    while (lead < item.size() && blank(item[lead])) ++lead;
    item.erase(0, lead);
    if (!item.empty()) out.push_back(std::move(item));
    pos = comma + 1;
  }
  return out;
}

namespace {
bool is_show(const std::string& t) { return t.starts_with("{\"show\"") || t.starts_with("(show "); }
// A queued message: one buffer shared by every connection it goes to.
using Shared = std::shared_ptr<const std::string>;
}  // namespace

struct Session;

struct WsGateway::Impl {
  WsGatewayOptions opt;
  net::io_context io;
  tcp::acceptor acceptor{io};
  std::thread thread;
  Endpoint next_id;
  std::map<Endpoint, std::shared_ptr<Session>> sessions;  // I/O thread only
  std::mutex events_mutex;
  std::vector<WsEvent> events;
  int wake = -1;
  std::atomic<std::uint64_t> sent{0}, dropped{0};
  // Batched connections with messages waiting; one timer writes them all (I/O thread only).
  std::vector<std::weak_ptr<Session>> batch_waiting;
  net::steady_timer batch_timer{io};
  bool batch_armed = false;

  Impl(WsGatewayOptions o, Endpoint first) : opt(std::move(o)), next_id(first) {}

  void batch_later(const std::shared_ptr<Session>& s);
  void batch_flush();

  void push(WsEvent e) {
    {
      std::lock_guard<std::mutex> lock(events_mutex);
      events.push_back(std::move(e));
    }
    const std::uint64_t one = 1;
    [[maybe_unused]] const auto n = ::write(wake, &one, sizeof one);
  }

  void do_accept();
};

struct Session : std::enable_shared_from_this<Session> {
  WsGateway::Impl& g;
  Endpoint id;
  websocket::stream<beast::tcp_stream> ws;
  beast::flat_buffer buf;
  http::request<http::string_body> req;
  http::response<http::string_body> refusal;
  std::deque<Shared> queue;
  std::size_t queued = 0;
  bool writing = false;
  bool batched = false;         // asked for kBatchSubprotocol
  bool batch_waiting = false;   // in Impl::batch_waiting
  std::string batch;            // the message being written (batched connections)
  bool open = false;
  bool closed = false;

  Session(WsGateway::Impl& gw, Endpoint e, tcp::socket s) : g(gw), id(e), ws(std::move(s)) {}

  void start() {
    // rcssserver's limit: the upgrade and the dispinit within 10 s of the connection.
    beast::get_lowest_layer(ws).expires_after(std::chrono::seconds(10));
    http::async_read(ws.next_layer(), buf, req, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return;
      self->on_request();
    });
  }

  std::string refusal_reason() const {
    if (!websocket::is_upgrade(req)) return "400";
    if (req.target() != "/monitor") return "404";
    const auto origin = req.find(http::field::origin);
    if (origin != req.end() && !g.opt.allowed_origins.empty() &&
        std::find(g.opt.allowed_origins.begin(), g.opt.allowed_origins.end(), std::string(origin->value())) ==
            g.opt.allowed_origins.end())
      return "403";
    return "";
  }

  void on_request() {
    const std::string why = refusal_reason();
    if (!why.empty()) {
      const auto status = why == "400" ? http::status::bad_request : why == "404" ? http::status::not_found
                                                                                  : http::status::forbidden;
      refusal = http::response<http::string_body>(status, req.version());
      refusal.set(http::field::content_type, "text/plain");
      refusal.body() = why == "400" ? "a WebSocket upgrade is expected\n"
                       : why == "404" ? "unknown path (monitors connect to /monitor)\n"
                                      : "origin not allowed (server::ws_allowed_origins)\n";
      refusal.keep_alive(false);
      refusal.prepare_payload();
      http::async_write(ws.next_layer(), refusal, [self = shared_from_this()](beast::error_code, std::size_t) {
        beast::error_code ignored;
        beast::get_lowest_layer(self->ws).socket().shutdown(tcp::socket::shutdown_both, ignored);
      });
      return;
    }
    // Our player asks for the batched framing; anything else gets the plain protocol.
    const auto offered = req.find(http::field::sec_websocket_protocol);
    if (offered != req.end()) {
      for (const std::string& p : split_origins(std::string(offered->value())))
        if (p == kBatchSubprotocol) batched = true;
    }
    if (batched)
      ws.set_option(websocket::stream_base::decorator(
          [](websocket::response_type& res) { res.set(http::field::sec_websocket_protocol, kBatchSubprotocol); }));
    ws.async_accept(req, [self = shared_from_this()](beast::error_code ec) {
      if (ec) return;
      self->on_open();
    });
  }

  void on_open() {
    beast::get_lowest_layer(ws).expires_never();
    ws.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws.read_message_max(8192);  // rcssserver's limit for a client message
    ws.text(true);
    open = true;
    g.sessions[id] = shared_from_this();
    g.push({WsEvent::Kind::Opened, id, {}});
    buf.clear();
    do_read();
  }

  void do_read() {
    ws.async_read(buf, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (ec) return self->close();
      std::string text = beast::buffers_to_string(self->buf.data());
      self->buf.consume(self->buf.size());
      while (!text.empty() && (text.back() == '\0' || text.back() == '\n' || text.back() == '\r')) text.pop_back();
      self->g.push({WsEvent::Kind::Text, self->id, std::move(text)});
      self->do_read();
    });
  }

  void enqueue(const Shared& text) {
    if (closed) return;
    if (queued + text->size() > g.opt.close_above) return close();
    if (is_show(*text) && queued > g.opt.drop_shows_above) {
      g.dropped.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    queued += text->size();
    queue.push_back(text);
    if (batched) {
      // A reader that keeps up must not lose shows to the pacing: half the drop threshold
      // waiting goes out at once.
      if (!writing && queued >= g.opt.drop_shows_above / 2) write_batch();
      else if (!writing && !batch_waiting) g.batch_later(shared_from_this());
    } else if (!writing) {
      do_write();
    }
  }

  /// Batched connections: everything queued as one message, the parts joined by '\n'.
  void write_batch() {
    batch_waiting = false;  // (a timer that still holds it finds nothing to do, or the next batch)
    if (closed || writing || queue.empty()) return;
    writing = true;
    batch.clear();
    const std::size_t parts = queue.size();
    for (const Shared& m : queue) {
      if (!batch.empty()) batch.push_back('\n');
      batch += *m;
    }
    queue.clear();
    const std::size_t bytes = queued;
    ws.async_write(net::buffer(batch), [self = shared_from_this(), parts, bytes](beast::error_code ec, std::size_t) {
      self->queued -= std::min(bytes, self->queued);
      self->writing = false;
      if (ec) return self->close();
      self->g.sent.fetch_add(parts, std::memory_order_relaxed);
      if (!self->queue.empty() && !self->batch_waiting) self->g.batch_later(self);
    });
  }

  void do_write() {
    writing = true;
    ws.async_write(net::buffer(*queue.front()), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->queued -= self->queue.front()->size();
      self->queue.pop_front();
      if (ec) return self->close();
      self->g.sent.fetch_add(1, std::memory_order_relaxed);
      if (self->queue.empty()) self->writing = false;
      else self->do_write();
    });
  }

  void close() {
    if (closed) return;
    closed = true;
    beast::error_code ignored;
    beast::get_lowest_layer(ws).socket().close(ignored);
    if (open) {
      g.sessions.erase(id);
      g.push({WsEvent::Kind::Closed, id, {}});
    }
  }
};

void WsGateway::Impl::batch_later(const std::shared_ptr<Session>& s) {
  s->batch_waiting = true;
  batch_waiting.push_back(s);
  if (batch_armed) return;
  batch_armed = true;
  batch_timer.expires_after(std::chrono::milliseconds(std::max(1, opt.batch_interval_ms)));
  batch_timer.async_wait([this](beast::error_code ec) {
    batch_armed = false;
    if (!ec) batch_flush();
  });
}

void WsGateway::Impl::batch_flush() {
  for (const auto& w : std::exchange(batch_waiting, {}))
    if (auto s = w.lock()) s->write_batch();
}

void WsGateway::Impl::do_accept() {
  acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec) return;  // the acceptor was closed
    socket.set_option(tcp::no_delay(true));
    std::make_shared<Session>(*this, next_id++, std::move(socket))->start();
    do_accept();
  });
}

WsGateway::WsGateway(WsGatewayOptions options, Endpoint first_id)
    : impl_(std::make_unique<Impl>(std::move(options), first_id)), first_id_(first_id) {
  impl_->wake = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
}

WsGateway::~WsGateway() {
  Impl& I = *impl_;
  if (I.thread.joinable()) {
    net::post(I.io, [&I] {
      beast::error_code ignored;
      I.acceptor.close(ignored);
      I.batch_timer.cancel();
      for (auto& [id, s] : std::map<Endpoint, std::shared_ptr<Session>>(I.sessions)) s->close();
      I.io.stop();
    });
    I.thread.join();
  }
  if (I.wake >= 0) ::close(I.wake);
}

Result<int> WsGateway::start() {
  Impl& I = *impl_;
  if (I.wake < 0) return fail("ws_port", 0, "eventfd failed");
  beast::error_code ec;
  const auto ip = net::ip::make_address(I.opt.address, ec);
  if (ec) return fail("ws_port", 0, I.opt.address + ": " + ec.message());
  const tcp::endpoint at(ip, static_cast<unsigned short>(I.opt.port));
  I.acceptor.open(at.protocol(), ec);
  if (!ec) I.acceptor.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) I.acceptor.bind(at, ec);
  if (!ec) I.acceptor.listen(net::socket_base::max_listen_connections, ec);
  if (ec) return fail("ws_port", 0, I.opt.address + ":" + std::to_string(I.opt.port) + ": " + ec.message());
  const int port = I.acceptor.local_endpoint().port();
  I.do_accept();
  I.thread = std::thread([&I] { I.io.run(); });
  return port;
}

int WsGateway::wake_fd() const { return impl_->wake; }

std::vector<WsEvent> WsGateway::take_events() {
  std::uint64_t n = 0;
  [[maybe_unused]] const auto r = ::read(impl_->wake, &n, sizeof n);
  std::lock_guard<std::mutex> lock(impl_->events_mutex);
  return std::exchange(impl_->events, {});
}

namespace {
void stamp(std::string& text) {
  if (!text.starts_with("{\"show\":") || !text.ends_with("}}")) return;
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  const double ms = static_cast<double>(std::chrono::duration_cast<std::chrono::microseconds>(now).count()) / 1000.0;
  text.insert(text.size() - 2, ",\"sent_at\":" + std::to_string(ms));
}
}  // namespace

void WsGateway::send(Endpoint ep, std::string text) {
  std::vector<Broadcast> one;
  one.push_back({{ep}, std::move(text)});
  send(std::move(one));
}

void WsGateway::send(std::vector<Broadcast> batch) {
  Impl& I = *impl_;
  if (batch.empty()) return;
  // The simulation thread only moves buffers and posts once per flush: the per-connection
  // work (queues, frames, socket writes) is the I/O thread's.
  struct Item {
    std::vector<Endpoint> to;
    Shared text;
  };
  std::vector<Item> items;
  items.reserve(batch.size());
  for (Broadcast& b : batch) {
    if (I.opt.stamp_shows) stamp(b.text);
    items.push_back({std::move(b.to), std::make_shared<const std::string>(std::move(b.text))});
  }
  net::post(I.io, [&I, items = std::move(items)] {
    for (const Item& item : items)
      for (const Endpoint ep : item.to) {
        const auto it = I.sessions.find(ep);
        if (it != I.sessions.end()) it->second->enqueue(item.text);
      }
  });
}

WsStats WsGateway::stats() const { return {impl_->sent.load(), impl_->dropped.load()}; }

}  // namespace gliders::server
