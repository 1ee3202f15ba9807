#pragma once
// The decision debug stream as files (docs/debug-format.md): one JSON line per traced decision
// of one player, in the FIELD frame of rcssserver (x right, y down, metres). The agents write it
// (agent/debug_stream.h); the converter and `gliders view` read it and attach it to a replay
// (section 0x41, docs/replay-format.md §5.1).
//
// Lives in the log module because both the writers (agents) and the readers (replay converter)
// need it, and the log module must not depend on the agent.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/error.h"

namespace gliders::log {

struct Replay;

struct DecisionState {
  std::string tactic;      ///< "goal", "open_space", "wing", "home", "mobility", "block", "mark", ...
  double x = 0.0, y = 0.0; ///< field frame, metres
  double value = 0.0;      ///< the state's own quality
  bool operator==(const DecisionState&) const = default;
};

struct DecisionCandidate {
  std::string kind;        ///< "pass", "dribble", "shoot", "hold", "home", "mark", ...
  double x = 0.0, y = 0.0; ///< target of the action (ball or player), field frame
  double rating = 0.0;     ///< lower is better
  int receiver = 0;        ///< pass receiver unum, 0 = none
  int depth = 1;           ///< chain length
  DecisionState state;     ///< the candidate's desirable state
  bool operator==(const DecisionCandidate&) const = default;
};

struct DecisionRecord {
  int cycle = 0;
  char side = 'l';         ///< 'l' or 'r'
  int unum = 0;            ///< 1..11
  std::string team;
  std::string role;        ///< "holder" or "position"
  DecisionCandidate chosen;
  std::vector<DecisionCandidate> top;   ///< best first
  std::vector<DecisionState> states;    ///< the states on offer
  int nodes = 0;
  std::optional<double> think_us;       ///< wall time: only when asked for (not deterministic)
  bool operator==(const DecisionRecord&) const = default;
};

/// Rounds a record to what a line keeps: coordinates to 1 cm, ratings/values/think_us to 0.001.
DecisionRecord round_decision(const DecisionRecord& r);

/// One JSON line (no newline), fixed key order, numbers rounded as round_decision does; a
/// number that is not finite is written as null.
std::string format_decision_line(const DecisionRecord& r);

/// Parses one line. `where` and `line_no` name it in the error ("FILE:OFFSET: line N: what").
Result<DecisionRecord> parse_decision_line(std::string_view line, std::string_view where = "debug",
                                           std::size_t line_no = 1, std::size_t offset = 0);

struct DecisionLogRead {
  std::vector<DecisionRecord> records;  ///< good lines, in file order
  std::vector<Error> errors;            ///< one per bad line (skipped) or unreadable file
};

/// Every non-blank line of `text`; bad lines go to `errors` and are skipped.
DecisionLogRead read_decision_text(std::string_view text, std::string_view where);
/// A .jsonl file, or a directory: its *.jsonl files in name order.
DecisionLogRead read_decision_logs(const std::string& path);

/// The debug stream that belongs to an rcg: `<stem>.debug` (a directory) or `<stem>.debug.jsonl`
/// next to it, stem = the path without .rcg / .rcg.gz; empty when there is none.
std::string decision_logs_next_to(const std::string& rcg_path);
/// `<stem>.debug`: the directory name decision_logs_next_to() looks for first.
std::string decision_dir_for(const std::string& rcg_path);
/// Moves the directory `written` (filled during a match whose log name was not known yet) to
/// decision_dir_for(rcg_path), replacing an older one; returns the new path.
Result<std::string> move_decision_dir(const std::string& written, const std::string& rcg_path);

/// Puts the records into `replay.decisions`. A record of cycle t goes to the k-th frame with
/// cycle t, where k counts the earlier records of the same player and cycle (stoppages repeat
/// a cycle and the agents think in each). Returns how many records found no frame (dropped).
std::size_t attach_decisions(Replay& replay, const std::vector<DecisionRecord>& records);

}  // namespace gliders::log
