#pragma once
// Per-client datagram compression of the `(compression N)` command (spec §1.1): rcssserver
// sends every datagram to such a client as one zlib stream (deflate, zlib header) flushed
// with Z_SYNC_FLUSH and reset afterwards, so each datagram inflates on its own (no adler
// trailer, it is never finished); it inflates each datagram from the client the same way.
// Level 0 still wraps the text in zlib stored blocks; only a negative level turns it off.
#include <optional>
#include <string>
#include <string_view>

namespace gliders::server {

/// The bytes rcssserver puts in one datagram for `data` at zlib `level` (0..9).
std::string compress_datagram(std::string_view data, int level);

/// Inflates one such datagram. nullopt when nothing could be inflated (not zlib data): the
/// real server then silently drops the datagram. Output produced before a data error is kept.
std::optional<std::string> decompress_datagram(std::string_view data);

}  // namespace gliders::server
