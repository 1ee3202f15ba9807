// The compact replay format: round trips, the size bound, the documented worked example, and
// robustness against cut or damaged input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "gliders/log/rcg.h"
#include "gliders/log/replay.h"
#include "test_util.h"

namespace gliders::log {
namespace {

const char* kPhysics = "physics/20261214033454-HELIOS_L_0-vs-HELIOS_R_6.rcg.gz";

class ReplayRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(ReplayRoundTrip, DecodeOfEncodeIsTheQuantisedGame) {
  auto g = read_rcg(fixture(GetParam()));
  ASSERT_TRUE(g) << g.error().to_string();
  const Replay q = make_replay(*g, "x.rcg");
  ASSERT_EQ(q.frames.size(), g->frames.size());
  for (bool compress : {true, false}) {
    const std::string bytes = encode_replay(q, {compress, 9});
    auto back = decode_replay(bytes);
    ASSERT_TRUE(back) << back.error().to_string();
    EXPECT_EQ(back->team_l, q.team_l);
    EXPECT_EQ(back->messages, q.messages);
    EXPECT_EQ(back->header_extra_json, q.header_extra_json);
    ASSERT_EQ(back->frames.size(), q.frames.size());
    for (std::size_t i = 0; i < q.frames.size(); ++i) ASSERT_EQ(back->frames[i], q.frames[i]) << "frame " << i;
    EXPECT_TRUE(*back == q);
  }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, ReplayRoundTrip,
                         ::testing::Values("rcg/v1-binary-short.rcg.gz", "rcg/v3-binary-short.rcg.gz",
                                           "rcg/v4-text-short.rcg.gz", "rcg/json-short.rcg.gz",
                                           "rcg/v6-text-short.rcg.gz"));

TEST(Replay, QuantisationFollowsTheDocument) {
  auto g = read_rcg(fixture("rcg/v6-text-short.rcg.gz"));
  ASSERT_TRUE(g);
  const Replay q = make_replay(*g);
  // Spot checks against the source numbers, for every frame and player.
  for (std::size_t i = 0; i < g->frames.size(); ++i) {
    const Frame& f = g->frames[i];
    const ReplayFrame& r = q.frames[i];
    ASSERT_EQ(r.cycle, f.cycle);
    ASSERT_EQ(r.stoppage, f.stoppage);
    ASSERT_EQ(r.playmode, f.playmode);
    ASSERT_EQ(r.ball_x, std::lround(f.ball.x * 100));
    for (std::size_t k = 0; k < 22; ++k) {
      const Player& p = f.players[k];
      const ReplayPlayer& o = r.players[k];
      ASSERT_LE(std::abs(o.x / 100.0 - p.x), 0.005 + 1e-9);
      ASSERT_LE(std::abs(o.y / 100.0 - p.y), 0.005 + 1e-9);
      const double db = std::remainder(o.body - p.body, 360.0);
      ASSERT_LE(std::abs(db), 0.5 + 1e-9);
      ASSERT_GE(o.body, -180);
      ASSERT_LT(o.body, 180);
      ASSERT_LE(std::abs(o.neck - p.neck), 0.5 + 1e-9);
      ASSERT_LE(std::abs(o.stamina - p.stamina), 0.5 + 1e-9);
      ASSERT_EQ(o.state, p.state);
      ASSERT_EQ(o.view & 1, p.view_quality == 'h' ? 1u : 0u);
      ASSERT_EQ(static_cast<double>(o.view / 2), std::round(p.view_width));
    }
  }
  EXPECT_EQ(replay_cm(0.135), 14);
  EXPECT_EQ(replay_cm(-0.005), -1);
  EXPECT_EQ(replay_cm(-0.0), 0);
  EXPECT_EQ(replay_wrap180(180), -180);
  EXPECT_EQ(replay_wrap180(-181), 179);
  EXPECT_EQ(replay_wrap180(540), -180);
}

TEST(Replay, FullPhysicsMatchIsUnder400KB) {
  const std::string path = fixture(kPhysics);
  auto g = read_rcg(path);
  ASSERT_TRUE(g) << g.error().to_string();
  const std::string bytes = encode_replay(make_replay(*g, "physics.rcg.gz"));
  RecordProperty("replay_bytes", static_cast<int>(bytes.size()));
  std::printf("physics match: %zu frames, rcg.gz %zu bytes, replay %zu bytes\n", g->frames.size(),
              read_bytes(path).size(), bytes.size());
  EXPECT_LT(bytes.size(), 400u * 1024u);
  auto back = decode_replay(bytes);
  ASSERT_TRUE(back) << back.error().to_string();
  EXPECT_EQ(back->frames.size(), 6629u);
}

// docs/replay-format.md §7: the 154-byte body of the worked example, byte for byte.
TEST(Replay, WorkedExampleOfTheDocument) {
  Replay r;
  r.team_l = "A";
  r.team_r = "B";
  r.frames.resize(2);
  for (auto& f : r.frames)
    for (auto& p : f.players) p = ReplayPlayer{};
  r.frames[0].cycle = 1;
  r.frames[1].cycle = 2;
  r.frames[0].playmode = 4;
  r.frames[1].playmode = 3;
  r.frames[1].ball_x = 50;
  r.frames[1].ball_y = -25;
  ReplayPlayer& a = r.frames[0].players[0];
  a.x = replay_cm(-49.2094);
  a.y = replay_cm(0.135);
  a.body = 149;
  a.neck = -90;
  a.stamina = 8000;
  a.state = 9;
  a.view = 361;
  ReplayPlayer& b = r.frames[1].players[0];
  b = a;
  b.x = replay_cm(-49.333);
  b.y = replay_cm(0.2168);
  b.body = 150;
  b.stamina = static_cast<std::int32_t>(std::lround(7995.5));
  r.header_extra_json = "{}";
  const std::string bytes = encode_replay(r, {false, 9});
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("GLRP\x01\x00\x00\x00", 8));
  const std::string body = bytes.substr(8);
  // The example leaves out the other 21 players; our encoder writes every object, so drop the
  // sections of objects 2..22 from our body before comparing.
  std::string filtered;
  {
    std::size_t p = 0;
    const auto uv = [&]() {
      std::uint32_t v = 0;
      for (int sh = 0;; sh += 7) {
        const auto c = static_cast<unsigned char>(body.at(p++));
        v |= static_cast<std::uint32_t>(c & 0x7f) << sh;
        if (!(c & 0x80)) return v;
      }
    };
    const std::uint32_t hl = uv();
    p += hl;
    filtered = body.substr(0, p);
    while (p < body.size()) {
      const std::size_t start = p;
      p += 1;
      const auto obj = static_cast<unsigned char>(body.at(p++));
      const std::uint32_t len = uv();
      p += len;
      if (obj < 2 || obj > 22) filtered += body.substr(start, p - start);
    }
  }
  const unsigned char expect[] = {
      0x4c, 0x7b, 0x22, 0x66, 0x6f, 0x72, 0x6d, 0x61, 0x74, 0x22, 0x3a, 0x22, 0x67, 0x6c, 0x69, 0x64, 0x65, 0x72,
      0x73, 0x2d, 0x72, 0x65, 0x70, 0x6c, 0x61, 0x79, 0x22, 0x2c, 0x22, 0x76, 0x65, 0x72, 0x73, 0x69, 0x6f, 0x6e,
      0x22, 0x3a, 0x31, 0x2c, 0x22, 0x66, 0x72, 0x61, 0x6d, 0x65, 0x73, 0x22, 0x3a, 0x32, 0x2c, 0x22, 0x74, 0x65,
      0x61, 0x6d, 0x73, 0x22, 0x3a, 0x7b, 0x22, 0x6c, 0x22, 0x3a, 0x22, 0x41, 0x22, 0x2c, 0x22, 0x72, 0x22, 0x3a,
      0x22, 0x42, 0x22, 0x7d, 0x7d, 0x01, 0xff, 0x02, 0x02, 0x02, 0x02, 0xff, 0x05, 0x02, 0x00, 0x04, 0x01, 0x03,
      0x03, 0xff, 0x04, 0x01, 0x00, 0x00, 0x00, 0x10, 0x00, 0x02, 0x00, 0x64, 0x10, 0x01, 0x03, 0xf1, 0x4c, 0x17,
      0x11, 0x00, 0x02, 0x00, 0x31, 0x11, 0x01, 0x02, 0x1c, 0x10, 0x12, 0x01, 0x03, 0xaa, 0x02, 0x02, 0x13, 0x01,
      0x02, 0xa6, 0xa6, 0x14, 0x01, 0x03, 0x80, 0x7d, 0x07, 0x15, 0x01, 0x03, 0x01, 0x00, 0x09, 0x16, 0x01, 0x03,
      0x01, 0x00, 0x00, 0x17, 0x01, 0x04, 0x01, 0x00, 0xe9, 0x02, 0x18, 0x01, 0x03, 0x01, 0x00, 0x00, 0x19, 0x01,
      0x03, 0x01, 0x00, 0x00};
  static_assert(sizeof expect == 166);
  EXPECT_EQ(filtered, std::string(reinterpret_cast<const char*>(expect), sizeof expect));
  // The documented body alone (without the other objects) decodes to the same replay.
  const std::string doc_file = std::string("GLRP\x01\x00\x00\x00", 8) + std::string(reinterpret_cast<const char*>(expect), sizeof expect);
  auto from_doc = decode_replay(doc_file);
  ASSERT_TRUE(from_doc) << from_doc.error().to_string();
  auto from_ours = decode_replay(bytes);
  ASSERT_TRUE(from_ours) << from_ours.error().to_string();
  EXPECT_EQ(from_doc->frames, r.frames);
  EXPECT_EQ(from_ours->frames, r.frames);
  EXPECT_EQ(from_doc->frames[1].players[0].x, -4933);
  EXPECT_EQ(from_doc->frames[1].players[0].stamina, 7996);
}

TEST(Replay, DebugOverlayAndUnknownSections) {
  Replay r;
  r.frames.resize(3);
  for (int i = 0; i < 3; ++i) r.frames[static_cast<std::size_t>(i)].cycle = 10 + (i == 2 ? 1 : 0);
  r.frames[1].stoppage = 1;
  r.debug.push_back({0, 3, DebugRecord::Line, 0xff0000, {100, -200, 300, 400}, ""});
  r.debug.push_back({1, 3, DebugRecord::Circle, 0x00ff00, {0, 0, 915}, ""});
  r.debug.push_back({1, 255, DebugRecord::Text, 0xffffff, {}, "role: CB (pass to 9)"});
  r.debug.push_back({2, 4, DebugRecord::TextAt, 0x123456, {-5, 5}, "x"});
  r.debug.push_back({2, 4, DebugRecord::Point, 0x123456, {7, 8}, ""});
  std::string bytes = encode_replay(r, {false, 9});
  auto back = decode_replay(bytes);
  ASSERT_TRUE(back) << back.error().to_string();
  EXPECT_EQ(back->debug, r.debug);
  EXPECT_EQ(back->frames[1].stoppage, 1);
  EXPECT_EQ(back->frames[2].stoppage, 0);
  // An unknown section (tag 0x80, 3 bytes) appended is skipped.
  bytes += std::string("\x80\xff\x03\x01\x02\x03", 6);
  auto skipped = decode_replay(bytes);
  ASSERT_TRUE(skipped) << skipped.error().to_string();
  EXPECT_EQ(skipped->frames, r.frames);
}

TEST(Replay, DamagedInputIsAnErrorNotACrash) {
  auto g = read_rcg(fixture("rcg/v6-text-short.rcg.gz"));
  ASSERT_TRUE(g);
  const Replay q = make_replay(*g);
  for (bool compress : {true, false}) {
    const std::string bytes = encode_replay(q, {compress, 6});
    // Every cut point of the first 2000 bytes and a sample of the rest fails cleanly.
    for (std::size_t cut = 0; cut < bytes.size(); cut += (cut < 2000 ? 1 : 997)) {
      auto r = decode_replay(std::string_view(bytes).substr(0, cut));
      EXPECT_FALSE(r) << "cut at " << cut;
    }
    EXPECT_FALSE(decode_replay("GLRX\x01\x01\x00\x00"));
    std::string v2 = bytes;
    v2[4] = 2;
    EXPECT_FALSE(decode_replay(v2));
  }
}

TEST(Replay, ConvertFile) {
  const std::string out = ::testing::TempDir() + "/gliders_replay_test.glr";
  ASSERT_TRUE(convert_rcg_to_replay(fixture("rcg/v2-binary-short.rcg.gz"), out));
  auto r = decode_replay(read_bytes(out));
  ASSERT_TRUE(r) << r.error().to_string();
  EXPECT_EQ(r->frames.size(), 429u);
  EXPECT_EQ(r->team_r, "HELIOS_R");
  std::remove(out.c_str());
  EXPECT_FALSE(convert_rcg_to_replay(fixture("no-such-file.rcg"), out));
}

}  // namespace
}  // namespace gliders::log
