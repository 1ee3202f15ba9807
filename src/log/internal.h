#pragma once
// Private helpers shared by the gliders_log sources.
#include <cstdint>
#include <string>
#include <string_view>

#include "gliders/core/error.h"
#include "gliders/log/rcg.h"

#include <optional>

#include "gliders/log/rcg_writer.h"

namespace gliders::log::detail {

inline bool is_gzip(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

/// Inflates one or more concatenated gzip members. A truncated or corrupt stream gives an Error
/// whose offset is the compressed byte offset; `partial` then holds what was inflated.
Result<std::string> gunzip(std::string_view bytes, std::string_view where, std::string* partial = nullptr);
/// `bytes` as plain text: inflated into `storage` when it is gzip. A truncated or corrupt stream
/// keeps what was inflated and sets `error` (the format reader then stops at the cut record).
std::string_view plain_text(std::string_view bytes, std::string_view where, std::string& storage,
                            std::optional<Error>& error);
/// gzip (RFC 1952) of `data` at `level` (0-9), no file name, mtime 0 (like gzip -n).
std::string gzip(std::string_view data, int level = 9);

using log::read_file;   // public in rcg_writer.h
using log::write_file;

/// Readers per format family. `data` is decompressed; they fill `out.game` and set out.error
/// on the first bad record.
/// `records_end`: no record starts at or after it (a trailing NUL run); the default is the end.
void read_binary(std::string_view data, Format format, std::string_view where, ReadOutcome& out,
                 std::size_t records_end = std::string_view::npos);
void read_text(std::string_view data, Format format, std::string_view where, ReadOutcome& out);
void read_json(std::string_view data, std::string_view where, ReadOutcome& out);

/// Counting the stoppage index and the mode/score in force, shared by all readers.
struct FrameTracker {
  bool any = false;
  int last_cycle = 0;
  int stoppage = 0;
  int playmode = 0;
  int score_l = 0, score_r = 0;
  void place(Frame& f) {
    if (any && f.cycle == last_cycle) {
      ++stoppage;
    } else {
      stoppage = 0;
      last_cycle = f.cycle;
      any = true;
    }
    f.stoppage = stoppage;
    f.playmode = playmode;
    f.score_l = score_l;
    f.score_r = score_r;
  }
};

void add_playmode(Game& g, FrameTracker& t, PlayModeRecord r);
void add_team(Game& g, FrameTracker& t, TeamRecord r);
void add_frame(Game& g, FrameTracker& t, Frame f);
void add_msg(Game& g, MsgRecord r);

}  // namespace gliders::log::detail
