#pragma once
// The compact replay format of the HTML5 player (docs/replay-format.md, version 1): what the
// player shows of a game, quantised (positions to 1 cm, angles to 1 degree, stamina to 1),
// delta/zigzag/varint coded per object and field, gzip-compressed as a whole.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/log/rcg.h"

namespace gliders::log {

inline constexpr std::uint8_t kReplayVersion = 1;

/// One player in one frame, in the units of the file.
struct ReplayPlayer {
  std::int32_t x = 0, y = 0;   ///< centimetres
  std::int32_t body = 0;       ///< degrees in [-180, 180)
  std::int32_t neck = 0;       ///< degrees, [-128, 127]
  std::int32_t stamina = 0;
  std::uint32_t state = 0;     ///< rcg state bits
  std::uint32_t type = 0;
  std::uint32_t view = 0;      ///< width_degrees * 2 + (high quality ? 1 : 0)
  bool pointing = false;
  std::int32_t point_x = 0, point_y = 0;  ///< centimetres, when pointing
  std::uint32_t focus = 0;     ///< attention-to target object 1..22, 0 = none
  bool operator==(const ReplayPlayer&) const = default;
};

struct ReplayFrame {
  int cycle = 0;
  int stoppage = 0;
  int playmode = 0;
  int score_l = 0, score_r = 0;
  std::int32_t ball_x = 0, ball_y = 0;  ///< centimetres
  std::array<ReplayPlayer, 22> players;  ///< object 1..22 = index 0..21
  bool operator==(const ReplayFrame&) const = default;
};

struct ReplayMessage {
  std::uint32_t frame = 0;
  std::uint32_t board = 1;
  std::string text;
  bool operator==(const ReplayMessage&) const = default;
};

/// One decision-overlay record (section 0x40).
struct DebugRecord {
  enum Kind : std::uint8_t { Point = 1, Line = 2, Circle = 3, TextAt = 4, Text = 5 };
  std::uint32_t frame = 0;
  std::uint8_t object = 255;  ///< player 1..22, or 255
  Kind kind = Text;
  std::uint32_t colour = 0xffffff;  ///< 0xRRGGBB
  std::vector<std::int32_t> coords;  ///< cm: point x,y; line x1,y1,x2,y2; circle x,y,r; text-at x,y
  std::string text;
  bool operator==(const DebugRecord&) const = default;
};

/// One traced decision of one player (section 0x41, docs/replay-format.md §5.1), quantised:
/// coordinates in cm (field frame), ratings and values in thousandths.
struct ReplayDecisionState {
  std::string tactic;
  std::int32_t x = 0, y = 0;
  std::int32_t value = 0;
  bool operator==(const ReplayDecisionState&) const = default;
};
struct ReplayDecisionCandidate {
  std::string kind;
  std::int32_t x = 0, y = 0;
  std::int32_t rating = 0;
  std::uint32_t receiver = 0, depth = 1;
  ReplayDecisionState state;
  bool operator==(const ReplayDecisionCandidate&) const = default;
};
struct ReplayDecision {
  std::uint32_t frame = 0;
  std::uint8_t object = 1;  ///< player 1..22
  std::string role;
  std::uint32_t nodes = 0;
  ReplayDecisionCandidate chosen;
  std::vector<ReplayDecisionCandidate> top;
  std::vector<ReplayDecisionState> states;
  bool operator==(const ReplayDecision&) const = default;
};

struct Replay {
  std::string team_l, team_r;
  std::vector<ReplayFrame> frames;
  std::vector<ReplayMessage> messages;
  std::vector<DebugRecord> debug;
  std::vector<ReplayDecision> decisions;  ///< sorted by frame, then object
  /// Extra header keys written verbatim into the header JSON object (a JSON object text such
  /// as {"source":{...},"params":{...}}); filled by make_replay, kept by decode_replay.
  std::string header_extra_json = "{}";
  bool operator==(const Replay&) const = default;
};

/// The game as a replay: every show record quantised as the format says, play modes, scores,
/// message-board records; the header gets final score, play-mode names, drawing parameters and
/// player types from the log.
Replay make_replay(const Game& game, std::string_view source_name = {});

struct EncodeOptions {
  bool compress = true;  ///< gzip the body (prefix byte 5 = 1); false only for debugging
  int level = 9;
};

/// The .glr bytes.
std::string encode_replay(const Replay& replay, const EncodeOptions& options = {});
/// Reads .glr bytes; any truncation or inconsistency is an Error with the body offset.
Result<Replay> decode_replay(std::string_view bytes);

/// A readable dump (one line per frame) for debugging.
std::string replay_to_text(const Replay& replay);

/// Reads an rcg (any format, plain or gzip) and writes its replay to `out`. The decision debug
/// stream is attached (section 0x41) from `decisions` (a .jsonl file or a directory of them)
/// or, when that is empty, from the stream next to the rcg (decision_log.h); bad debug lines
/// are skipped and reported in `warnings` (may be null), with the reader's warnings (such as a
/// log cut by a crashed server: its complete part is converted).
Result<void> convert_rcg_to_replay(const std::string& in, const std::string& out,
                                   const std::string& decisions = {}, std::vector<Error>* warnings = nullptr);

/// rcssserver angle helpers used by the quantisation (exposed for tests).
std::int32_t replay_cm(double metres);      ///< lround(v * 100)
std::int32_t replay_wrap180(std::int64_t deg);  ///< into [-180, 180)

}  // namespace gliders::log
