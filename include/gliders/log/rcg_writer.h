#pragma once
// Writing game logs in the real server's rcg v6 text format (spec §10.1), so that a log our
// simulator writes is read by every rcssserver tool, and a v6 log read by read_rcg() writes
// back byte for byte.
#include <string>
#include <string_view>

#include "gliders/core/error.h"
#include "gliders/log/rcg.h"

namespace gliders::log {

/// The v6 text of `game`: "ULG6\n", the parameter records (their `raw` text, or rebuilt from
/// `values` when raw is empty or not S-expression text), then the records in `game.order`
/// (or, when `order` is empty, playmode/team/show/msg merged by cycle in the server's order).
std::string write_rcg_v6_text(const Game& game);

/// The same in text format `version` 4, 5 or 6 (v4: no (fp), no capacity, 11 counters;
/// v5: capacity, no (fp), 11 counters). A v4/v5 log read by read_rcg() writes back byte for byte.
std::string write_rcg_text(const Game& game, int version);

/// One show record line without the newline ("(show 1 ((b) 0 0 0 0) ((l 1) ...) ...)").
std::string format_show_v6(const Frame& frame);
std::string format_show(const Frame& frame, int version);
std::string format_playmode(const PlayModeRecord& r);
std::string format_team(const TeamRecord& r);
std::string format_msg(const MsgRecord& r);

/// Writes the v6 text to `path`, gzip-compressed when `gzip` is true.
Result<void> write_rcg(const Game& game, const std::string& path, bool gzip = false);

/// gzip (RFC 1952, no name, mtime 0) of `data`, as `gzip -n` makes it.
std::string gzip_bytes(std::string_view data, int level = 9);
/// Inflates gzip data (several members allowed).
Result<std::string> gunzip_bytes(std::string_view data);

/// Whole-file read and write, with an Error naming the path (and the offset of a read error).
Result<std::string> read_file(const std::string& path);
Result<void> write_file(const std::string& path, std::string_view data);

}  // namespace gliders::log
