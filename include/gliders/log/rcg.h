#pragma once
// Game logs (rcg) of rcssserver: the data model and the reader.
//
// One `Game` holds everything a log says, whatever its format (v1/v2/v3 binary, v4/v5/v6
// text, JSON of rcssserver 18/19; plain or gzipped). Coordinates are global, unmirrored,
// in metres; angles in degrees (rcssserver frame: x right, y down, clockwise positive).
// Values are stored as doubles exactly as read (text logs: the printed 4-decimal numbers;
// binary logs: the fixed-point value divided by its scale).
//
// Reading never throws. A truncated or corrupt file gives an Error naming the byte offset of
// the bad record (in the decompressed text) together with everything read before it
// (see `ReadOutcome`).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "gliders/core/player_state.h"
#include "gliders/core/error.h"

namespace gliders::log {

/// The format a log was read from (or is to be written in).
enum class Format : std::uint8_t {
  V1,    ///< binary dispinfo_t records, no header (file starts 00 02)
  V2,    ///< "ULG" + 0x02, binary short_showinfo_t2 / msginfo / playmode / team records
  V3,    ///< "ULG" + 0x03, binary, 32-bit fixed point ×65536, parameter structs
  V4,    ///< "ULG4\n" text: no (fp), no capacity, 11 counters
  V5,    ///< "ULG5\n" text: capacity, no (fp), 11 counters
  V6,    ///< "ULG6\n" text: (fp), capacity, 12 counters
  Json,  ///< "[\n{"version":"19.0.0"}," ... of rcssserver 18/19 (game_log_version -1)
};
std::string_view format_name(Format f);

/// Player state bits (rcg STATE, spec Appendix C).
namespace state = ::gliders::state;  // kStand, kGoalie, ... (core/player_state.h)

/// Play modes with their numeric ids (spec §7.1). 0 = unknown / none.
std::string_view playmode_name(int id);          ///< "" for ids out of range
int playmode_id(std::string_view name);          ///< 0 when unknown
inline constexpr int kPlayModeCount = 52;

/// A parameter record (server_param, player_param, player_type).
struct ParamRecord {
  /// The record as it stood in the log: the whole text line without the newline for text
  /// logs ("(server_param (audio_cut_dist 50)...)"), the JSON object text for JSON logs
  /// ({"server_param":{...}}), empty for binary logs (whose values are decoded below).
  std::string raw;
  /// name → value, in the log's order, values as printed (text: "0.94", "\"\"" for an empty
  /// string keeps its quotes; JSON: the JSON value text, e.g. "true", "0.94", "\"./\"";
  /// binary: numbers printed with 6 significant digits).
  std::vector<std::pair<std::string, std::string>> values;

  const std::string* find(std::string_view name) const;
  std::optional<double> number(std::string_view name) const;  ///< true/false read as 1/0
};

struct Ball {
  double x = 0, y = 0, vx = 0, vy = 0;
  bool operator==(const Ball&) const = default;
};

/// The 12 command counters of a show record, in rcg v6 order (v4/v5 and binary logs
/// have no change_focus: it stays 0).
struct Counters {
  int kick = 0, dash = 0, turn = 0, catch_ = 0, move = 0, turn_neck = 0, change_view = 0,
      say = 0, tackle = 0, pointto = 0, attentionto = 0, change_focus = 0;
  bool operator==(const Counters&) const = default;
};

struct Player {
  char side = 'l';        ///< 'l' or 'r'
  int unum = 0;           ///< 1..11
  int type = 0;           ///< heterogeneous player type id
  std::uint32_t state = 0;  ///< state bits (namespace `state`); 0 = not connected
  double x = 0, y = 0, vx = 0, vy = 0;
  double body = 0;        ///< degrees
  double neck = 0;        ///< degrees, relative to body
  bool pointing = false;  ///< point-to target present (text: two extra numbers after neck)
  double point_x = 0, point_y = 0;  ///< global point-to target
  char view_quality = 'h';  ///< 'h' or 'l'
  double view_width = 90;   ///< degrees (v: 120 normal, 60 narrow, 180 wide; binary: rad→deg)
  bool has_focus_point = false;  ///< (fp FD FA) present (v6, JSON never has it)
  double focus_dist = 0, focus_dir = 0;  ///< (fp FD FA)
  double stamina = 0, effort = 0, recovery = 0;
  double capacity = -1;   ///< -1 when the format has none (v1..v4)
  char focus_side = 0;    ///< attentionto target side 'l'/'r', 0 when none ((f S U))
  int focus_unum = 0;
  Counters counters;
  bool operator==(const Player&) const = default;

  bool connected() const { return state != 0; }
  bool goalie() const { return (state & state::kGoalie) != 0; }
};

/// One show record.
struct Frame {
  int cycle = 0;
  /// 0 for the first show of a cycle, 1, 2, ... for the repeated records with the same cycle
  /// during a stoppage (text logs carry no counter: it is counted while reading; JSON "stime"
  /// is kept in `stime` as written).
  int stoppage = 0;
  int stime = -1;          ///< JSON "stime" when present, else -1
  int playmode = 0;        ///< play-mode id in force at this frame (from the last playmode record)
  int score_l = 0, score_r = 0;  ///< score in force at this frame (from the last team record)
  Ball ball;
  std::array<Player, 22> players;  ///< l1..l11 then r1..r11
  bool operator==(const Frame&) const = default;

  const Player& player(char side, int unum) const { return players[(side == 'r' ? 11 : 0) + unum - 1]; }
};

struct PlayModeRecord {
  int cycle = 0;
  int stime = -1;          ///< JSON only
  int mode = 0;            ///< id (§7.1); 0 when the name is unknown
  std::string name;        ///< as written ("kick_off_l")
  bool operator==(const PlayModeRecord&) const = default;
};

struct TeamRecord {
  int cycle = 0;
  int stime = -1;          ///< JSON only
  std::string name_l, name_r;  ///< "null" for a missing team (as the server writes)
  int score_l = 0, score_r = 0;
  bool has_penalties = false;  ///< the penalty part was written
  int pen_score_l = 0, pen_miss_l = 0, pen_score_r = 0, pen_miss_r = 0;
  bool operator==(const TeamRecord&) const = default;
};

struct MsgRecord {
  int cycle = 0;
  int stime = -1;          ///< JSON only
  int board = 1;
  std::string text;        ///< the text between the quotes, as written (no unescaping)
  bool operator==(const MsgRecord&) const = default;
};

/// Binary logs (v1/v2) carry drawing records too; they are counted and skipped.
enum class RecordKind : std::uint8_t { ServerParam, PlayerParam, PlayerType, PlayMode, Team, Show, Msg };

/// The order of the records in the file: kind + index into that kind's vector.
struct RecordRef {
  RecordKind kind;
  std::uint32_t index;
  bool operator==(const RecordRef&) const = default;
};

struct Game {
  Format format = Format::V6;
  int version = 6;                  ///< 1..6, or the JSON "version" major (19)
  std::string json_version;         ///< JSON: "19.0.0"
  std::string json_timestamp;       ///< JSON: "2026-12-14T03:24:35+0000"
  std::optional<ParamRecord> server_param;
  std::optional<ParamRecord> player_param;
  std::vector<ParamRecord> player_types;  ///< by id (index = id when complete)
  std::vector<Frame> frames;
  std::vector<PlayModeRecord> playmodes;
  std::vector<TeamRecord> teams;
  std::vector<MsgRecord> msgs;
  std::vector<RecordRef> order;     ///< every record above in file order
  std::vector<std::string> warnings;  ///< unknown or skipped lines ("offset N: ...")

  // Convenience (derived from the records).
  std::string team_l() const;       ///< last team record's left name, "" if none
  std::string team_r() const;
  std::pair<int, int> final_score() const;  ///< last team record's score
  std::size_t repeated_shows() const;       ///< frames with stoppage > 0
  std::vector<int> missing_cycles() const;  ///< cycles between first and last frame with no show
};

/// What a reader gives back: the game read so far and, when the input ended badly,
/// the error (offset = byte offset into the decompressed data).
struct ReadOutcome {
  Game game;
  std::optional<Error> error;
};

/// Reads a log from memory (raw bytes of the file; gzip detected by its magic 1f 8b).
/// `where` names the source in errors and warnings.
ReadOutcome read_rcg_partial(std::string_view bytes, std::string_view where = "rcg");
ReadOutcome read_rcg_file_partial(const std::string& path);

/// As above, failing on any error.
Result<Game> read_rcg_memory(std::string_view bytes, std::string_view where = "rcg");
Result<Game> read_rcg(const std::string& path);

/// Which format the (decompressed) data is in, from its first bytes.
std::optional<Format> detect_format(std::string_view data);

}  // namespace gliders::log
