// The UDP runner against a tiny fake server on 127.0.0.1: init on the server port, answers from
// a second (per-client) socket, NUL terminators, (think) -> (done), time_over -> (bye).
#include <gtest/gtest.h>

#include <asio.hpp>
#include <thread>

#include "gliders/agent/brain.h"
#include "gliders/agent/player_agent.h"
#include "gliders/agent/udp_runner.h"

using namespace gliders;
using namespace gliders::agent;
using asio::ip::udp;

namespace {
class TurnBrain : public Brain {
 public:
  void think(const WorldModel&, CommandSet& out) override { out.turn(30); }
};

std::string recv_text(udp::socket& s, udp::endpoint& from) {
  std::array<char, 8192> buf{};
  asio::error_code ec;
  const std::size_t n = s.receive_from(asio::buffer(buf), from, 0, ec);
  if (ec) return "<" + ec.message() + ">";
  std::string t(buf.data(), n);
  while (!t.empty() && t.back() == '\0') t.pop_back();
  return t;
}
void send_text(udp::socket& s, const udp::endpoint& to, const std::string& t) {
  std::string b = t;
  b.push_back('\0');
  s.send_to(asio::buffer(b), to);
}
}  // namespace

TEST(UdpRunner, TalksToTheReplyPortAndStopsAtTimeOver) {
  asio::io_context io;
  udp::socket listen(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  udp::socket per_client(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  const int port = listen.local_endpoint().port();

  PlayerConfig cfg;
  cfg.team = "udp";
  cfg.default_say = false;
  PlayerAgent agent(cfg, std::make_unique<TurnBrain>());
  UdpRunnerOptions opt;
  opt.port = port;
  opt.silence_timeout_ms = 3000;
  Result<UdpRunStats> result;
  std::thread client([&] { result = run_udp(agent, opt); });

  udp::endpoint peer;
  EXPECT_EQ(recv_text(listen, peer), "(init udp (version 19))");
  send_text(per_client, peer, "(init l 4 before_kick_off)");
  udp::endpoint peer2;
  EXPECT_EQ(recv_text(per_client, peer2), "(clang (ver 7 8))");  // went to the reply port
  EXPECT_EQ(peer2, peer);
  send_text(per_client, peer, "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0))");
  send_text(per_client, peer, "(think)");
  EXPECT_EQ(recv_text(per_client, peer2), "(turn 30)(done)");
  send_text(per_client, peer, "(hear 0 referee time_over)");
  EXPECT_EQ(recv_text(per_client, peer2), "(bye)");
  client.join();
  ASSERT_TRUE(result.has_value()) << result.error().to_string();
  EXPECT_FALSE(result->timed_out);
  EXPECT_EQ(result->received, 4);
  EXPECT_EQ(result->sent, 4);
  EXPECT_TRUE(agent.finished());
  EXPECT_EQ(agent.world().self().unum, 4);
}

TEST(UdpRunner, GivesUpWhenNobodyAnswers) {
  asio::io_context io;
  udp::socket silent(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  PlayerAgent agent(PlayerConfig{}, std::make_unique<TurnBrain>());
  UdpRunnerOptions opt;
  opt.port = silent.local_endpoint().port();
  opt.init_retry_ms = 50;
  opt.init_attempts = 3;
  auto r = run_udp(agent, opt);
  ASSERT_TRUE(r.has_value());
  EXPECT_TRUE(r->timed_out);
  EXPECT_EQ(r->sent, 3);  // the init, twice resent
  EXPECT_FALSE(agent.connected());
}
