// The decision debug stream: trace -> field-frame JSON line -> the player's own file.
#include "gliders/agent/debug_stream.h"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "gliders/agent/world_model.h"

namespace gliders::agent {
namespace {

log::DecisionState field_state(const DesirableState& s, Side side) {
  const Vec2 p = team_to_field(s.point, side);
  return {std::string(tactic_name(s.tactic)), p.x, p.y, s.value};
}

log::DecisionCandidate field_candidate(const TraceCandidate& c, Side side) {
  log::DecisionCandidate out;
  out.kind = c.kind;
  const Vec2 p = team_to_field(c.target, side);
  out.x = p.x;
  out.y = p.y;
  out.rating = c.rating;
  out.receiver = c.receiver;
  out.depth = c.depth;
  out.state = field_state(c.state, side);
  if (!c.tactic.empty()) out.state.tactic = c.tactic;
  return out;
}

// One player's open file; lives as long as the sink (the agent's config).
class DebugFile {
 public:
  DebugFile(std::string dir, DebugStreamOptions options) : dir_(std::move(dir)), options_(options) {}
  ~DebugFile() {
    if (file_) std::fclose(file_);
  }
  DebugFile(const DebugFile&) = delete;
  DebugFile& operator=(const DebugFile&) = delete;

  void write(const DecisionTrace& trace, const WorldModel& world) {
    if (failed_) return;
    const Side side = world.our_side();
    if (!file_ && !open(world.team_name(), side, trace.unum > 0 ? trace.unum : world.self().unum)) return;
    log::DecisionRecord record = to_field_record(trace, side, world.team_name(), options_.think_time);
    if (record.unum <= 0) record.unum = world.self().unum;
    std::string line = log::format_decision_line(record);
    line += '\n';
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size()) {
      fmt::print(stderr, "debug stream {}: write failed, stream stopped\n", path_);
      failed_ = true;
    }
  }

 private:
  bool open(const std::string& team, Side side, int unum) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    path_ = (std::filesystem::path(dir_) / debug_file_name(team, side, unum)).string();
    file_ = std::fopen(path_.c_str(), "wb");
    if (!file_) {
      fmt::print(stderr, "debug stream: cannot write {}{}\n", path_, ec ? " (" + ec.message() + ")" : "");
      failed_ = true;
    }
    return file_ != nullptr;
  }

  std::string dir_, path_;
  DebugStreamOptions options_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

}  // namespace

Vec2 team_to_field(Vec2 p, Side side) { return side == Side::Right ? -p : p; }

log::DecisionRecord to_field_record(const DecisionTrace& trace, Side side, std::string_view team,
                                    bool with_think_time) {
  log::DecisionRecord r;
  r.cycle = trace.cycle;
  r.side = side == Side::Right ? 'r' : 'l';
  r.unum = trace.unum;
  r.team = std::string(team);
  r.role = trace.role;
  r.chosen = field_candidate(trace.chosen, side);
  for (const auto& c : trace.top) r.top.push_back(field_candidate(c, side));
  for (const auto& s : trace.states) r.states.push_back(field_state(s, side));
  r.nodes = trace.nodes;
  if (with_think_time) r.think_us = trace.think_us;
  return r;
}

std::string debug_file_name(std::string_view team, Side side, int unum) {
  return fmt::format("{}-{}-{}.jsonl", team, side == Side::Right ? 'r' : 'l', unum);
}

TraceSink make_debug_file_sink(std::string dir, DebugStreamOptions options) {
  auto file = std::make_shared<DebugFile>(std::move(dir), options);
  return [file](const DecisionTrace& trace, const WorldModel& world) { file->write(trace, world); };
}

}  // namespace gliders::agent
