// The decision debug stream: trace -> JSON line -> record, the field frame of the right team,
// malformed lines, the files of a fast-mode match and their way into a replay.
#include "gliders/agent/debug_stream.h"
#include "gliders/log/rcg_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "gliders/agent/player_agent.h"
#include "gliders/log/decision_log.h"
#include "gliders/log/rcg.h"
#include "gliders/log/replay.h"
#include "gliders/server/match.h"

namespace gliders::agent {
namespace {

namespace fs = std::filesystem;

DecisionTrace sample_trace() {
  DecisionTrace t;
  t.cycle = 120;
  t.unum = 7;
  t.role = "holder";
  t.chosen = {"pass", {20.5, -3.25}, {Tactic::OpenSpace, {22.0, -4.0}, 0.75}, 1.5, 9, 2, ""};
  t.top = {t.chosen, {"dribble", {12.0, 1.0}, {Tactic::Goal, {52.5, 0.0}, 0.0}, 3.25, 0, 1, ""}};
  t.states = {{Tactic::OpenSpace, {22.0, -4.0}, 0.75}, {Tactic::Goal, {52.5, 0.0}, 0.0}};
  t.nodes = 321;
  t.think_us = 812.5;
  return t;
}

TEST(DebugStream, LineRoundTripsInTheLeftFrame) {
  const log::DecisionRecord rec = to_field_record(sample_trace(), Side::Left, "base");
  const std::string line = log::format_decision_line(rec);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  EXPECT_EQ(line.rfind("{\"t\":120,\"side\":\"l\",\"unum\":7,\"team\":\"base\",\"role\":\"holder\"", 0), 0u) << line;
  EXPECT_EQ(line.find("think_us"), std::string::npos) << "wall time only on request";
  auto back = log::parse_decision_line(line);
  ASSERT_TRUE(back) << back.error().to_string();
  EXPECT_EQ(*back, rec);
  EXPECT_EQ(back->chosen.kind, "pass");
  EXPECT_EQ(back->chosen.receiver, 9);
  EXPECT_EQ(back->chosen.depth, 2);
  EXPECT_EQ(back->chosen.state.tactic, "open_space");
  EXPECT_DOUBLE_EQ(back->chosen.x, 20.5);
  ASSERT_EQ(back->top.size(), 2u);
  EXPECT_EQ(back->top[1].state.tactic, "goal");
  ASSERT_EQ(back->states.size(), 2u);
  EXPECT_EQ(back->nodes, 321);
}

TEST(DebugStream, RightTeamIsTurnedIntoTheFieldFrame) {
  const log::DecisionRecord rec = to_field_record(sample_trace(), Side::Right, "opp", true);
  EXPECT_EQ(rec.side, 'r');
  EXPECT_DOUBLE_EQ(rec.chosen.x, -20.5);
  EXPECT_DOUBLE_EQ(rec.chosen.y, 3.25);
  EXPECT_DOUBLE_EQ(rec.chosen.state.x, -22.0);
  EXPECT_DOUBLE_EQ(rec.chosen.state.y, 4.0);
  EXPECT_DOUBLE_EQ(rec.states[1].x, -52.5);  // the right team's goal state is the left goal
  EXPECT_DOUBLE_EQ(rec.chosen.rating, 1.5);  // ratings do not depend on the frame
  ASSERT_TRUE(rec.think_us);
  auto back = log::parse_decision_line(log::format_decision_line(rec));
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, rec);
}

TEST(DebugStream, NumbersAreRoundedAndNeverNegativeZero) {
  DecisionTrace t = sample_trace();
  t.chosen.target = {1.23456, -0.001};
  t.chosen.rating = 0.12345678;
  const std::string line = log::format_decision_line(to_field_record(t, Side::Left, "a"));
  EXPECT_NE(line.find("\"x\":1.23,"), std::string::npos) << line;
  EXPECT_NE(line.find("\"y\":0.0,"), std::string::npos) << line;
  EXPECT_NE(line.find("\"rating\":0.123,"), std::string::npos) << line;
}

TEST(DebugStream, MalformedLinesNameFileAndLineAndAreSkipped) {
  const std::string good = log::format_decision_line(to_field_record(sample_trace(), Side::Left, "a"));
  const std::string text = good + "\n" +
                           "{not json\n" +
                           "\n" +
                           "{\"t\":5,\"side\":\"x\",\"unum\":3,\"role\":\"holder\",\"chosen\":{\"kind\":\"pass\",\"x\":1,\"y\":2}}\n" +
                           "{\"t\":5,\"side\":\"l\",\"unum\":3,\"role\":\"holder\"}\n" +
                           "[1,2]\n" +
                           "{\"t\":\"5\",\"side\":\"l\",\"unum\":3,\"role\":\"h\",\"chosen\":{\"kind\":\"a\",\"x\":1,\"y\":2}}\n" +
                           "{\"t\":5,\"side\":\"l\",\"unum\":12,\"role\":\"h\",\"chosen\":{\"kind\":\"a\",\"x\":1,\"y\":2}}\n" +
                           "{\"t\":5,\"side\":\"l\",\"unum\":3,\"role\":\"h\",\"chosen\":{\"kind\":\"a\",\"x\":1,\"y\":2},\"top\":[{\"kind\":\"b\",\"x\":\"far\",\"y\":0}]}\n" +
                           good;
  const log::DecisionLogRead r = log::read_decision_text(text, "dbg/a-l-7.jsonl");
  EXPECT_EQ(r.records.size(), 2u);
  ASSERT_EQ(r.errors.size(), 7u);
  const auto msg = [&](std::size_t i) { return r.errors[i].to_string(); };
  EXPECT_NE(msg(0).find("dbg/a-l-7.jsonl"), std::string::npos) << msg(0);
  EXPECT_NE(msg(0).find("line 2: not JSON"), std::string::npos) << msg(0);
  EXPECT_NE(msg(1).find("line 4: \"side\""), std::string::npos) << msg(1);
  EXPECT_NE(msg(2).find("line 5: missing \"chosen\""), std::string::npos) << msg(2);
  EXPECT_NE(msg(3).find("line 6: not a JSON object"), std::string::npos) << msg(3);
  EXPECT_NE(msg(4).find("line 7: \"t\" is not an integer"), std::string::npos) << msg(4);
  EXPECT_NE(msg(5).find("line 8: \"unum\" 12"), std::string::npos) << msg(5);
  EXPECT_NE(msg(6).find("line 9: top[0]: \"x\" is not a number"), std::string::npos) << msg(6);
  // Garbage of every kind: never a crash.
  for (std::string_view junk : {"\x01\xff", "{}", "null", "{\"chosen\":[]}", "{\"t\":1e400}"})
    EXPECT_FALSE(log::parse_decision_line(junk));
}

TEST(DebugStream, MissingDirectoryOrFileIsAnErrorNotACrash) {
  const auto r = log::read_decision_logs("/nonexistent/gliders/debug.jsonl");
  EXPECT_TRUE(r.records.empty());
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].to_string().find("/nonexistent/gliders/debug.jsonl"), std::string::npos);
}

// A policy that stands still and traces a fixed decision around its own position: enough to
// see the stream's plumbing (hook, files, sides, frames) without the real search.
class TracingBrain : public Brain {
 public:
  void think(const WorldModel& world, CommandSet& out) override {
    (void)out;
    trace_.clear();
    trace_.cycle = world.cycle();
    trace_.unum = world.self().unum;
    trace_.role = world.self().unum == 10 ? "holder" : "position";
    const Vec2 me = world.self().pos;
    trace_.chosen = {"home", me + Vec2{5.0, 1.0}, {Tactic::Home, me + Vec2{5.0, 0.0}, 0.5}, 1.0, 0, 1, ""};
    trace_.top = {trace_.chosen, {"mark", me + Vec2{-2.0, 3.0}, {Tactic::Mark, me, 0.0}, 4.0, 0, 1, ""}};
    trace_.states = {trace_.chosen.state, {Tactic::Goal, {52.5, 0.0}, 0.0}};
    trace_.nodes = 2;
  }
  const DecisionTrace* trace() const override { return &trace_; }

 private:
  DecisionTrace trace_;
};

server::TeamRegistry tracing_registry() {
  server::TeamRegistry reg;
  server::TeamEntry e;
  e.name = "tracer";
  e.description = "test";
  e.make_player = [](const server::MemberSpec& m) -> std::unique_ptr<Client> {
    PlayerConfig cfg;
    cfg.team = m.team_name;
    cfg.goalie = m.goalie;
    if (!m.debug_dir.empty()) cfg.on_trace = make_debug_file_sink(m.debug_dir);
    return std::make_unique<PlayerAgent>(cfg, std::make_unique<TracingBrain>());
  };
  reg.add(std::move(e));
  return reg;
}

struct MatchOutput {
  std::map<std::string, std::string> files;  // name -> bytes
  std::string rcg;
};

// MatchConfig::threads arrives with the threaded fast mode; until then both runs use one thread.
template <class Config>
void set_threads(Config& cfg, int threads) {
  if constexpr (requires { cfg.threads; }) cfg.threads = threads;
}

MatchOutput play(const fs::path& dir, int threads) {
  const server::TeamRegistry reg = tracing_registry();
  server::MatchConfig cfg = server::MatchConfig::defaults();
  cfg.seed = 3;
  set_threads(cfg, threads);
  cfg.sp.half_time = 3;  // 30 cycles per half
  cfg.sp.kick_off_wait = 20;  // short wait at cycle 0 (the sanitizer build runs this test too)
  cfg.sp.nr_extra_halfs = 0;
  cfg.sp.penalty_shoot_outs = false;
  cfg.sp.game_log_dir = dir.string();
  cfg.sp.text_log_dir = dir.string();
  cfg.debug_dir = (dir / "debug-tmp").string();
  fs::remove_all(cfg.debug_dir);
  auto r = server::run_team_match(cfg, reg, "tracer", "tracer");
  MatchOutput out;
  EXPECT_TRUE(r) << r.error().to_string();
  if (!r) return out;
  out.rcg = r->logs.rcg;
  auto moved = log::move_decision_dir(cfg.debug_dir, r->logs.rcg);
  EXPECT_TRUE(moved) << moved.error().to_string();
  if (!moved) return out;
  EXPECT_EQ(*moved, log::decision_logs_next_to(r->logs.rcg));
  for (const auto& f : fs::directory_iterator(*moved))
    out.files[f.path().filename().string()] = log::read_file(f.path().string()).value();
  return out;
}

TEST(DebugStream, FastMatchWritesOneDeterministicFilePerPlayer) {
  const fs::path dir = fs::temp_directory_path() / ("gliders_debug_stream_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const MatchOutput one = play(dir, 1);
  ASSERT_EQ(one.files.size(), 22u);
  EXPECT_TRUE(one.files.count("tracer-l-1.jsonl"));
  EXPECT_TRUE(one.files.count("tracer_2-r-11.jsonl"));
  const MatchOutput two = play(dir, 2);
  EXPECT_TRUE(one.files == two.files) << "the stream depends on the thread count";

  // Every line parses; the right team's records are in the field frame (the chosen point lies
  // 1 m to the team frame's +y of its state, so -y on the field), and the records land on
  // frames of the replay.
  const log::DecisionLogRead read = log::read_decision_logs(log::decision_logs_next_to(one.rcg));
  EXPECT_TRUE(read.errors.empty()) << read.errors.front().to_string();
  ASSERT_GT(read.records.size(), 22u * 50u);
  int right = 0;
  for (const auto& rec : read.records)
    if (rec.side == 'r') {
      ++right;
      EXPECT_NEAR(rec.chosen.y - rec.chosen.state.y, -1.0, 0.02);
      EXPECT_DOUBLE_EQ(rec.states[1].x, -52.5);
    } else {
      EXPECT_NEAR(rec.chosen.y - rec.chosen.state.y, 1.0, 0.02);
      EXPECT_DOUBLE_EQ(rec.states[1].x, 52.5);
    }
  EXPECT_GT(right, 0);

  auto game = log::read_rcg(one.rcg);
  ASSERT_TRUE(game) << game.error().to_string();
  log::Replay replay = log::make_replay(*game, "x.rcg");
  const std::size_t dropped = log::attach_decisions(replay, read.records);
  EXPECT_EQ(dropped + replay.decisions.size(), read.records.size());
  // Before the kick-off the cycle stays 0 for many steps, with fewer shows than thinks: those
  // records have no frame. Every cycle of play has one per player.
  EXPECT_GE(replay.decisions.size(), 22u * 55u);
  for (std::size_t i = 1; i < replay.decisions.size(); ++i)
    ASSERT_LE(replay.decisions[i - 1].frame, replay.decisions[i].frame);
  std::map<int, int> per_cycle;
  for (const auto& d : replay.decisions) ++per_cycle[replay.frames[d.frame].cycle];
  for (int cycle = 1; cycle <= 59; ++cycle) {
    if (cycle == 30) continue;  // the half-time break: its show count differs
    EXPECT_EQ(per_cycle[cycle], 22) << "cycle " << cycle;
  }
  auto decoded = log::decode_replay(log::encode_replay(replay));
  ASSERT_TRUE(decoded) << decoded.error().to_string();
  EXPECT_TRUE(decoded->decisions == replay.decisions);

  // The converter finds the stream next to the rcg by itself.
  const std::string glr = (dir / "x.glr").string();
  std::vector<Error> warnings;
  ASSERT_TRUE(log::convert_rcg_to_replay(one.rcg, glr, {}, &warnings));
  EXPECT_TRUE(warnings.empty());
  auto converted = log::decode_replay(log::read_file(glr).value());
  ASSERT_TRUE(converted);
  EXPECT_EQ(converted->decisions.size(), replay.decisions.size());
  fs::remove_all(dir);
}

TEST(DebugStream, ReplayWithoutDecisionsIsUnchangedAndTruncatedSectionIsAnError) {
  log::Replay r;
  r.team_l = "A";
  r.team_r = "B";
  r.frames.resize(3);
  for (int i = 0; i < 3; ++i) r.frames[i].cycle = i + 1;
  auto none = log::decode_replay(log::encode_replay(r));
  ASSERT_TRUE(none);
  EXPECT_TRUE(none->decisions.empty());
  log::DecisionRecord rec = to_field_record(sample_trace(), Side::Left, "A");
  rec.cycle = 2;
  EXPECT_EQ(log::attach_decisions(r, {rec, rec}), 1u);  // a second record of cycle 2 has no frame
  ASSERT_EQ(r.decisions.size(), 1u);
  EXPECT_EQ(r.decisions[0].frame, 1u);
  EXPECT_EQ(r.decisions[0].object, 7u);
  const std::string with = log::encode_replay(r, {false, 9});
  auto back = log::decode_replay(with);
  ASSERT_TRUE(back);
  EXPECT_EQ(*back, r);
  // Cut the 0x41 section's payload short (it is the last section).
  std::string cut = with;
  cut.resize(cut.size() - 3);
  const auto bad = log::decode_replay(cut);
  EXPECT_FALSE(bad);
}

}  // namespace
}  // namespace gliders::agent
