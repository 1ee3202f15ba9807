#pragma once
// Text logs (rcl) of rcssserver: `CYCLE,STOP\tRecv NAME: (cmd)(cmd)...` and
// `CYCLE,STOP\t(referee MODE)` lines (spec §10.2), their model, reader and writer.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/error.h"

namespace gliders::log {

struct RclLine {
  enum class Kind : std::uint8_t {
    Recv,     ///< "Recv NAME: MESSAGE"
    Referee,  ///< "(referee MODE)"
    Other,    ///< any other text (log_times/profile lines); kept verbatim in `message`
  };
  int cycle = 0;
  int stoppage = 0;
  Kind kind = Kind::Recv;
  std::string sender;   ///< Recv: "HELIOS_L_1", "HELIOS_L_Coach", "Coach"
  std::string team;     ///< Recv: "HELIOS_L" ("" for the offline coach "Coach")
  int unum = 0;         ///< Recv: 1..11 for players, 0 for a coach
  bool coach = false;   ///< Recv: sender is a coach (online "TEAM_Coach" or offline "Coach")
  std::string message;  ///< Recv: the raw datagram text; Referee: MODE; Other: whole text
  bool operator==(const RclLine&) const = default;
};

/// Splits a datagram into its top-level S-expressions: "(dash 70 0)(turn 3)(done)" →
/// {"(dash 70 0)", "(turn 3)", "(done)"}. Quoted strings (say messages) may hold parentheses.
/// Text outside any parentheses is ignored.
std::vector<std::string_view> split_commands(std::string_view message);

/// All that was logged at one (cycle, stoppage) time.
struct RclStep {
  int cycle = 0;
  int stoppage = 0;
  /// Commands of each player, index (side=='r')*11 + unum-1; in arrival order, one entry per
  /// top-level command of every datagram.
  std::array<std::vector<std::string>, 22> player;
  std::array<std::vector<std::string>, 2> coach;  ///< online coaches l, r
  std::vector<std::string> offline_coach;
  std::vector<std::string> referee;  ///< referee messages in order
};

struct Rcl {
  std::vector<RclLine> lines;
  std::vector<std::string> warnings;
  /// Team names by side. The left team is the first team whose player or coach sends an
  /// (init NAME ...) (the server gives the first team to connect the left side); callers that
  /// know better (from the rcg's team record) can set these before calling steps().
  std::string team_l, team_r;

  /// Groups the lines by (cycle, stoppage), in file order. Lines of unknown teams are dropped.
  std::vector<RclStep> steps() const;
};

struct RclReadOutcome {
  Rcl rcl;
  std::optional<Error> error;  ///< offset = byte offset of the bad line in the decompressed text
};

/// Reads an rcl from memory (gzip detected by its magic).
RclReadOutcome read_rcl_partial(std::string_view bytes, std::string_view where = "rcl");
Result<Rcl> read_rcl_memory(std::string_view bytes, std::string_view where = "rcl");
Result<Rcl> read_rcl(const std::string& path);

/// The rcl text exactly as the server writes it ("CYCLE,STOP\tTEXT\n" per line).
std::string write_rcl_text(const Rcl& rcl);
/// One line without the newline.
std::string format_rcl_line(const RclLine& line);
/// Writes to `path`; gzip-compressed when `gzip` is true.
Result<void> write_rcl(const Rcl& rcl, const std::string& path, bool gzip = false);

}  // namespace gliders::log
