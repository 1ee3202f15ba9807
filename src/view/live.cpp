// The live relay of `gliders view --live`: a UDP monitor thread and the fan-out to browsers.
// asio's inlined scheduler code trips -Wnull-dereference under -O3 (not our code).
#pragma GCC diagnostic ignored "-Wnull-dereference"
#include "gliders/view/live.h"

#include <poll.h>

#include <asio.hpp>
#include <atomic>
#include <deque>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "gliders/core/params.h"
#include "gliders/core/sexp.h"
#include "gliders/log/monitor_json.h"
#include "gliders/log/rcg.h"
#include "fanout.h"

namespace gliders::view {

namespace {

using asio::ip::udp;
using Clock = std::chrono::steady_clock;

// "(msg T B \"TEXT\")" → T, B, TEXT (the text may hold quotes: up to the last quote).
bool split_msg(std::string_view m, int& time, int& board, std::string_view& text) {
  int n = 0;
  if (std::sscanf(std::string(m.substr(0, 40)).c_str(), "(msg %d %d %n", &time, &board, &n) != 2 || n == 0) return false;
  std::string_view rest = m.substr(static_cast<std::size_t>(n));
  const std::size_t last = rest.rfind('"');
  if (rest.empty() || rest.front() != '"' || last == 0 || last == std::string_view::npos) return false;
  text = rest.substr(1, last - 1);
  return true;
}

// "(team_graphic_l (X Y \"xpm line\" ...))" → {"team_graphic":{...}}; "" when malformed.
std::string team_graphic_json(std::string_view text) {
  const char side = text.size() > 14 ? text[14] : '?';
  if (side != 'l' && side != 'r') return {};
  int x = 0, y = 0, n = 0;
  if (std::sscanf(std::string(text.substr(15, 40)).c_str(), " (%d %d %n", &x, &y, &n) != 2) return {};
  nlohmann::json xpm = nlohmann::json::array();
  std::string_view rest = text.substr(15 + static_cast<std::size_t>(n));
  for (;;) {
    const std::size_t a = rest.find('"');
    if (a == std::string_view::npos) break;
    const std::size_t b = rest.find('"', a + 1);
    if (b == std::string_view::npos) break;
    xpm.push_back(std::string(rest.substr(a + 1, b - a - 1)));
    rest = rest.substr(b + 1);
  }
  nlohmann::json j = {{"team_graphic", {{"side", std::string(1, side)}, {"x", x}, {"y", y}, {"xpm", xpm}}}};
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

bool is_show(const std::string& m) { return m.starts_with("{\"show\""); }

}  // namespace

std::string monitor_text_to_json(std::string_view text, ShowCounter* counter) {
  while (!text.empty() && (text.back() == '\0' || text.back() == '\n')) text.remove_suffix(1);
  if (text.starts_with("(show ")) {
    auto s = log::parse_monitor_show(text);
    if (!s) return {};
    if (counter) {
      counter->repeats = s->frame.cycle == counter->last_cycle ? counter->repeats + 1 : 0;
      counter->last_cycle = s->frame.cycle;
      s->frame.stoppage = counter->repeats;
    }
    return log::monitor_show_json(s->frame, log::playmode_name(s->mode), s->teams);
  }
  if (text.starts_with("(server_param ")) {
    if (auto sp = parse_server_param_message(text)) return log::server_param_json(*sp);
  }
  if (text.starts_with("(player_param ")) {
    if (auto pp = parse_player_param_message(text)) return log::player_param_json(*pp);
  }
  if (text.starts_with("(server_param ") || text.starts_with("(player_param ") || text.starts_with("(player_type ")) {
    auto j = log::param_message_json(text);
    return j ? *j : std::string();
  }
  if (text.starts_with("(msg ")) {
    int time = 0, board = 0;
    std::string_view body;
    if (!split_msg(text, time, board, body)) return {};
    if (body.starts_with("(team_graphic_")) return team_graphic_json(body);
    return log::monitor_msg_json(time, 0, board, body);
  }
  return std::string(text);
}

struct LiveRelay::Subscriber {
  std::deque<std::string> queue;
};

struct LiveRelay::Impl {
  LiveRelayOptions opt;
  asio::io_context io;
  udp::socket sock{io};
  udp::endpoint server_shared;  // HOST:PORT
  udp::endpoint server_reply;   // the monitor's own port on the server, once it answered
  std::thread thread;
  std::atomic<bool> stopping{false};
  std::atomic<std::uint64_t> received{0};
  std::atomic<bool> connected{false};

  std::mutex mutex;  // commands
  std::deque<std::string> commands;
  // server_param, player_param and the player types of this connection are kept for later browsers
  Fanout<Subscriber> fan;
  ShowCounter shows;  // monitor thread only

  explicit Impl(LiveRelayOptions o) : opt(std::move(o)), fan(opt.max_queued, std::numeric_limits<std::size_t>::max()) {}

  void publish(std::string msg) {
    using Keep = Fanout<Subscriber>::Keep;
    const Keep keep = msg.starts_with("{\"server_param\"") ? Keep::Restart
                      : msg.starts_with("{\"player_param\"") || msg.starts_with("{\"player_type\"") ? Keep::Append
                                                                                                    : Keep::No;
    const bool show = is_show(msg);
    fan.publish(std::move(msg), show, keep);
  }

  void send_to(const udp::endpoint& to, std::string text) {
    text.push_back('\0');
    asio::error_code ec;
    sock.send_to(asio::buffer(text), to, 0, ec);
  }

  void run() {
    std::vector<char> buf(65536);
    auto last_heard = Clock::now() - std::chrono::hours(1);
    auto last_init = Clock::now() - std::chrono::hours(1);
    const std::string dispinit = "(dispinit version " + std::to_string(opt.version) + ")";
    while (!stopping.load()) {
      const auto now = Clock::now();
      if (now - last_heard > std::chrono::seconds(3) && now - last_init > std::chrono::seconds(2)) {
        // Not (or no longer) answered: a server that started later or again.
        connected = false;
        server_reply = server_shared;
        send_to(server_shared, dispinit);
        last_init = now;
      }
      std::deque<std::string> out;
      {
        std::lock_guard<std::mutex> lock(mutex);
        out.swap(commands);
      }
      for (auto& c : out) send_to(server_reply, std::move(c));
      pollfd fd{sock.native_handle(), POLLIN, 0};
      ::poll(&fd, 1, 50);
      for (;;) {
        udp::endpoint from;
        asio::error_code ec;
        const std::size_t n = sock.receive_from(asio::buffer(buf), from, 0, ec);
        if (ec) break;
        received.fetch_add(1);
        last_heard = Clock::now();
        if (!connected.exchange(true)) server_reply = from;
        std::string msg = monitor_text_to_json(std::string_view(buf.data(), n), &shows);
        if (!msg.empty()) publish(std::move(msg));
      }
    }
  }
};

LiveRelay::LiveRelay(LiveRelayOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
LiveRelay::~LiveRelay() { stop(); }

Result<void> LiveRelay::start() {
  Impl& I = *impl_;
  if (I.opt.version < 3 || I.opt.version > 5) return fail("--live", 0, "monitor protocol 3..5 only");
  asio::error_code ec;
  udp::resolver resolver(I.io);
  const auto found = resolver.resolve(udp::v4(), I.opt.host, std::to_string(I.opt.port), ec);
  if (ec || found.empty()) return fail("--live", 0, I.opt.host + ":" + std::to_string(I.opt.port) + ": " + ec.message());
  I.server_shared = *found.begin();
  I.server_reply = I.server_shared;
  I.sock.open(udp::v4(), ec);
  if (!ec) I.sock.bind(udp::endpoint(udp::v4(), 0), ec);
  if (!ec) I.sock.non_blocking(true);
  if (ec) return fail("--live", 0, "UDP socket: " + ec.message());
  I.thread = std::thread([&I] { I.run(); });
  return {};
}

void LiveRelay::stop() {
  Impl& I = *impl_;
  if (I.stopping.exchange(true)) return;
  if (I.thread.joinable()) {
    I.thread.join();
    if (I.connected) I.send_to(I.server_reply, "(dispbye)");
  }
  I.fan.close();
}

bool LiveRelay::stopped() const { return impl_->stopping.load(); }

std::shared_ptr<LiveRelay::Subscriber> LiveRelay::subscribe() { return impl_->fan.subscribe(); }

std::vector<std::string> LiveRelay::next(Subscriber& s, std::chrono::milliseconds wait) {
  return impl_->fan.next(s, wait);
}

bool LiveRelay::command(const std::string& text) {
  // A monitor command: one S-expression, and not a second dispinit.
  if (text.size() < 3 || text.size() > 8191 || text.front() != '(' || text.back() != ')' ||
      text.starts_with("(dispinit") || text.find('\0') != std::string::npos)
    return false;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->commands.push_back(text);
  return true;
}

LiveRelay::Counts LiveRelay::counts() const {
  return {impl_->received.load(), impl_->fan.dropped(), impl_->connected.load()};
}

}  // namespace gliders::view
