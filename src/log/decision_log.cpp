// The decision debug stream files (docs/debug-format.md): JSON lines <-> records, reading a
// directory of them, attaching them to a replay.
#include "gliders/log/decision_log.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "gliders/log/replay.h"
#include "internal.h"

namespace gliders::log {
namespace {

using json = nlohmann::ordered_json;
namespace fs = std::filesystem;

double round_to(double v, double scale) {
  if (!std::isfinite(v)) return v;
  return std::round(v * scale) / scale + 0.0;  // + 0.0: no "-0.0" in the text
}
double cm(double v) { return round_to(v, 100.0); }
double milli(double v) { return round_to(v, 1000.0); }

DecisionState round_state(DecisionState s) {
  s.x = cm(s.x);
  s.y = cm(s.y);
  s.value = milli(s.value);
  return s;
}

DecisionCandidate round_candidate(DecisionCandidate c) {
  c.x = cm(c.x);
  c.y = cm(c.y);
  c.rating = milli(c.rating);
  c.state = round_state(c.state);
  return c;
}

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json state_json(const DecisionState& s) {
  json j = json::object();
  j["tactic"] = s.tactic;
  j["x"] = number(s.x);
  j["y"] = number(s.y);
  j["value"] = number(s.value);
  return j;
}

json candidate_json(const DecisionCandidate& c) {
  json j = json::object();
  j["kind"] = c.kind;
  j["x"] = number(c.x);
  j["y"] = number(c.y);
  j["rating"] = number(c.rating);
  if (c.receiver) j["receiver"] = c.receiver;
  if (c.depth != 1) j["depth"] = c.depth;
  j["state"] = state_json(c.state);
  return j;
}

// ---- parsing: each helper sets `err` (the first problem) and returns a default ----
struct Reader {
  std::string err;
  void fail(std::string what) {
    if (err.empty()) err = std::move(what);
  }
  const json* member(const json& o, const char* key, const std::string& ctx, bool required) {
    if (!o.is_object()) {
      fail(ctx + " is not an object");
      return nullptr;
    }
    auto it = o.find(key);
    if (it == o.end()) {
      if (required) fail(fmt::format("{}missing \"{}\"", ctx.empty() ? "" : ctx + ": ", key));
      return nullptr;
    }
    return &*it;
  }
  double num(const json& o, const char* key, const std::string& ctx, bool required, double dflt = 0.0) {
    const json* v = member(o, key, ctx, required);
    if (!v) return dflt;
    if (v->is_null()) return std::numeric_limits<double>::quiet_NaN();
    if (!v->is_number()) {
      fail(fmt::format("{}\"{}\" is not a number", ctx.empty() ? "" : ctx + ": ", key));
      return dflt;
    }
    return v->get<double>();
  }
  int integer(const json& o, const char* key, const std::string& ctx, bool required, int dflt = 0) {
    const json* v = member(o, key, ctx, required);
    if (!v) return dflt;
    if (!v->is_number_integer() || v->get<std::int64_t>() < std::numeric_limits<int>::min() ||
        v->get<std::int64_t>() > std::numeric_limits<int>::max()) {
      fail(fmt::format("{}\"{}\" is not an integer", ctx.empty() ? "" : ctx + ": ", key));
      return dflt;
    }
    return v->get<int>();
  }
  std::string str(const json& o, const char* key, const std::string& ctx, bool required) {
    const json* v = member(o, key, ctx, required);
    if (!v) return {};
    if (!v->is_string()) {
      fail(fmt::format("{}\"{}\" is not a string", ctx.empty() ? "" : ctx + ": ", key));
      return {};
    }
    return v->get<std::string>();
  }
  DecisionState state(const json& o, const std::string& ctx) {
    DecisionState s;
    s.tactic = str(o, "tactic", ctx, true);
    s.x = num(o, "x", ctx, true);
    s.y = num(o, "y", ctx, true);
    s.value = num(o, "value", ctx, false);
    return s;
  }
  DecisionCandidate candidate(const json& o, const std::string& ctx) {
    DecisionCandidate c;
    c.kind = str(o, "kind", ctx, true);
    c.x = num(o, "x", ctx, true);
    c.y = num(o, "y", ctx, true);
    c.rating = num(o, "rating", ctx, false);
    c.receiver = integer(o, "receiver", ctx, false);
    c.depth = integer(o, "depth", ctx, false, 1);
    if (const json* s = member(o, "state", ctx, false)) c.state = state(*s, ctx + ".state");
    return c;
  }
  template <class T, class F>
  std::vector<T> list(const json& o, const char* key, F each) {
    std::vector<T> out;
    const json* v = member(o, key, "", false);
    if (!v) return out;
    if (!v->is_array()) {
      fail(fmt::format("\"{}\" is not an array", key));
      return out;
    }
    for (std::size_t i = 0; i < v->size(); ++i) out.push_back(each((*v)[i], fmt::format("{}[{}]", key, i)));
    return out;
  }
};

std::int32_t quantise(double v, double scale) {
  // Out-of-range and non-finite values are clamped (NaN to the top: "unknown" rates worst).
  constexpr double kLimit = 1e9;
  if (std::isnan(v)) return static_cast<std::int32_t>(kLimit);
  return static_cast<std::int32_t>(std::lround(std::clamp(v * scale, -kLimit, kLimit)));
}

ReplayDecisionState replay_state(const DecisionState& s) {
  return {s.tactic, quantise(s.x, 100.0), quantise(s.y, 100.0), quantise(s.value, 1000.0)};
}

ReplayDecisionCandidate replay_candidate(const DecisionCandidate& c) {
  ReplayDecisionCandidate r;
  r.kind = c.kind;
  r.x = quantise(c.x, 100.0);
  r.y = quantise(c.y, 100.0);
  r.rating = quantise(c.rating, 1000.0);
  r.receiver = static_cast<std::uint32_t>(std::max(0, c.receiver));
  r.depth = static_cast<std::uint32_t>(std::max(0, c.depth));
  r.state = replay_state(c.state);
  return r;
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

DecisionRecord round_decision(const DecisionRecord& in) {
  DecisionRecord r = in;
  r.chosen = round_candidate(r.chosen);
  for (auto& c : r.top) c = round_candidate(c);
  for (auto& s : r.states) s = round_state(s);
  if (r.think_us) r.think_us = milli(*r.think_us);
  return r;
}

std::string format_decision_line(const DecisionRecord& in) {
  const DecisionRecord r = round_decision(in);
  json j = json::object();
  j["t"] = r.cycle;
  j["side"] = std::string(1, r.side);
  j["unum"] = r.unum;
  j["team"] = r.team;
  j["role"] = r.role;
  j["nodes"] = r.nodes;
  j["chosen"] = candidate_json(r.chosen);
  json top = json::array();
  for (const auto& c : r.top) top.push_back(candidate_json(c));
  j["top"] = std::move(top);
  json states = json::array();
  for (const auto& s : r.states) states.push_back(state_json(s));
  j["states"] = std::move(states);
  if (r.think_us) j["think_us"] = number(*r.think_us);
  // Invalid UTF-8 in a name is replaced, not thrown about.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

Result<DecisionRecord> parse_decision_line(std::string_view line, std::string_view where, std::size_t line_no,
                                           std::size_t offset) {
  const auto bad = [&](const std::string& what) {
    return fail(std::string(where), offset, fmt::format("line {}: {}", line_no, what));
  };
  const json j = json::parse(line, nullptr, false);
  if (j.is_discarded()) return bad("not JSON");
  if (!j.is_object()) return bad("not a JSON object");
  Reader rd;
  DecisionRecord r;
  r.cycle = rd.integer(j, "t", "", true);
  const std::string side = rd.str(j, "side", "", true);
  if (rd.err.empty() && side != "l" && side != "r") rd.fail("\"side\" is not \"l\" or \"r\"");
  r.side = side.empty() ? 'l' : side[0];
  r.unum = rd.integer(j, "unum", "", true);
  if (rd.err.empty() && (r.unum < 1 || r.unum > 11)) rd.fail(fmt::format("\"unum\" {} is not 1..11", r.unum));
  r.team = rd.str(j, "team", "", false);
  r.role = rd.str(j, "role", "", true);
  r.nodes = rd.integer(j, "nodes", "", false);
  if (const json* c = rd.member(j, "chosen", "", true)) r.chosen = rd.candidate(*c, "chosen");
  r.top = rd.list<DecisionCandidate>(j, "top", [&](const json& o, const std::string& ctx) { return rd.candidate(o, ctx); });
  r.states = rd.list<DecisionState>(j, "states", [&](const json& o, const std::string& ctx) { return rd.state(o, ctx); });
  if (j.contains("think_us")) r.think_us = rd.num(j, "think_us", "", false);
  if (!rd.err.empty()) return bad(rd.err);
  return r;
}

DecisionLogRead read_decision_text(std::string_view text, std::string_view where) {
  DecisionLogRead out;
  std::size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ++line_no;
    std::string_view line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") != std::string_view::npos) {
      auto r = parse_decision_line(line, where, line_no, pos);
      if (r) out.records.push_back(std::move(*r));
      else out.errors.push_back(r.error());
    }
    pos = end + 1;
  }
  return out;
}

DecisionLogRead read_decision_logs(const std::string& path) {
  DecisionLogRead out;
  std::error_code ec;
  std::vector<std::string> files;
  if (fs::is_directory(path, ec)) {
    for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
      if (it->is_regular_file(ec) && ends_with(it->path().filename().string(), ".jsonl"))
        files.push_back(it->path().string());
    if (ec) out.errors.push_back(Error{path, 0, "cannot list the directory: " + ec.message()});
    std::sort(files.begin(), files.end());  // name order: the result does not depend on the file system
  } else {
    files.push_back(path);
  }
  for (const std::string& f : files) {
    auto text = read_file(f);
    if (!text) {
      out.errors.push_back(text.error());
      continue;
    }
    DecisionLogRead one = read_decision_text(*text, f);
    out.records.insert(out.records.end(), std::make_move_iterator(one.records.begin()),
                       std::make_move_iterator(one.records.end()));
    out.errors.insert(out.errors.end(), one.errors.begin(), one.errors.end());
  }
  return out;
}

namespace {

std::string rcg_stem(std::string stem) {
  for (std::string_view ext : {".rcg.gz", ".rcg"})
    if (ends_with(stem, ext)) {
      stem.resize(stem.size() - ext.size());
      break;
    }
  return stem;
}

}  // namespace

std::string decision_dir_for(const std::string& rcg_path) { return rcg_stem(rcg_path) + ".debug"; }

Result<std::string> move_decision_dir(const std::string& written, const std::string& rcg_path) {
  const std::string target = decision_dir_for(rcg_path);
  std::error_code ec;
  if (!fs::is_directory(written, ec)) return fail(written, 0, "no debug stream was written (no traced decision)");
  fs::remove_all(target, ec);
  if (ec) return fail(target, 0, "cannot remove the old debug stream: " + ec.message());
  fs::rename(written, target, ec);
  if (ec) return fail(target, 0, "cannot move the debug stream here: " + ec.message());
  return target;
}

std::string decision_logs_next_to(const std::string& rcg_path) {
  const std::string stem = rcg_stem(rcg_path);
  std::error_code ec;
  if (fs::is_directory(stem + ".debug", ec)) return stem + ".debug";
  if (fs::is_regular_file(stem + ".debug.jsonl", ec)) return stem + ".debug.jsonl";
  return {};
}

std::size_t attach_decisions(Replay& replay, const std::vector<DecisionRecord>& records) {
  std::map<int, std::vector<std::uint32_t>> frames_of_cycle;
  for (std::size_t i = 0; i < replay.frames.size(); ++i)
    frames_of_cycle[replay.frames[i].cycle].push_back(static_cast<std::uint32_t>(i));
  std::map<std::pair<int, int>, std::size_t> seen;  // (cycle, object) -> records so far
  std::size_t dropped = 0;
  std::vector<ReplayDecision> out;
  for (const DecisionRecord& r : records) {
    const int object = (r.side == 'r' ? 11 : 0) + r.unum;
    auto f = frames_of_cycle.find(r.cycle);
    const std::size_t k = seen[{r.cycle, object}]++;
    if (object < 1 || object > 22 || f == frames_of_cycle.end() || k >= f->second.size()) {
      ++dropped;
      continue;
    }
    ReplayDecision d;
    d.frame = f->second[k];
    d.object = static_cast<std::uint8_t>(object);
    d.role = r.role;
    d.nodes = static_cast<std::uint32_t>(std::max(0, r.nodes));
    d.chosen = replay_candidate(r.chosen);
    for (const auto& c : r.top) d.top.push_back(replay_candidate(c));
    for (const auto& s : r.states) d.states.push_back(replay_state(s));
    out.push_back(std::move(d));
  }
  std::stable_sort(out.begin(), out.end(), [](const ReplayDecision& a, const ReplayDecision& b) {
    return a.frame != b.frame ? a.frame < b.frame : a.object < b.object;
  });
  replay.decisions = std::move(out);
  return dropped;
}

}  // namespace gliders::log
