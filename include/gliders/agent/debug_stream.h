#pragma once
// The debug stream of the decisions (docs/debug-format.md): each cycle a player's Brain traces
// what it chose (DecisionTrace, team frame); the stream writes it as one JSON line in the FIELD
// frame into the player's own file DIR/<team>-<side>-<unum>.jsonl. One file per player: no
// shared state between players (the fast mode may run agents on several threads) and the same
// seed gives byte-identical files (the wall-clock think time is left out unless asked for).
//
// The only file I/O of the agent module besides the UDP runner; it is off unless a
// PlayerConfig::on_trace hook is set (make_debug_file_sink).
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "gliders/agent/decision_trace.h"
#include "gliders/agent/percept.h"
#include "gliders/log/decision_log.h"

namespace gliders::agent {

class WorldModel;

/// Team frame -> field frame: the right team's frame is the field turned by 180 degrees.
Vec2 team_to_field(Vec2 p, Side side);

/// The trace as a field-frame record of `team`'s player on `side`.
log::DecisionRecord to_field_record(const DecisionTrace& trace, Side side, std::string_view team,
                                    bool with_think_time = false);

/// The hook PlayerAgent calls after each think() that produced a trace of the current cycle.
using TraceSink = std::function<void(const DecisionTrace&, const WorldModel&)>;

struct DebugStreamOptions {
  bool think_time = false;  ///< add "think_us" (wall time: breaks byte-identical output)
};

/// A sink that appends to DIR/<team>-<side>-<unum>.jsonl, the file opened (truncated) at the
/// first trace, when the side and unum are known. DIR is created if missing. A file that cannot
/// be written is reported once on stderr and the stream stops; the player plays on.
TraceSink make_debug_file_sink(std::string dir, DebugStreamOptions options = {});

/// The file name of a player's stream inside the directory.
std::string debug_file_name(std::string_view team, Side side, int unum);

}  // namespace gliders::agent
