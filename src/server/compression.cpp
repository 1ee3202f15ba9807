// zlib framing of compressed client datagrams (compression.h).
#include "gliders/server/compression.h"

#include <zlib.h>

#include <algorithm>

namespace gliders::server {

std::string compress_datagram(std::string_view data, int level) {
  z_stream z{};
  if (deflateInit(&z, std::clamp(level, 0, 9)) != Z_OK) return std::string(data);
  std::string out;
  // Sync flush: the data plus an empty stored block, no stream end (rcss::gz::gzstreambuf).
  out.resize(deflateBound(&z, static_cast<uLong>(data.size())) + 16);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  for (;;) {
    z.next_out = reinterpret_cast<Bytef*>(out.data() + z.total_out);
    z.avail_out = static_cast<uInt>(out.size() - z.total_out);
    const int err = deflate(&z, Z_SYNC_FLUSH);
    if ((err != Z_OK && err != Z_BUF_ERROR) || (z.avail_in == 0 && z.avail_out > 0)) break;
    out.resize(out.size() * 2);
  }
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

std::optional<std::string> decompress_datagram(std::string_view data) {
  z_stream z{};
  if (inflateInit(&z) != Z_OK) return std::nullopt;
  std::string out(std::max<std::size_t>(64, data.size() * 4), '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  z.avail_in = static_cast<uInt>(data.size());
  for (;;) {
    z.next_out = reinterpret_cast<Bytef*>(out.data() + z.total_out);
    z.avail_out = static_cast<uInt>(out.size() - z.total_out);
    const int err = inflate(&z, Z_SYNC_FLUSH);
    if (err != Z_OK || z.avail_in == 0) {
      if (err == Z_OK && z.avail_out == 0) {  // input consumed exactly as the buffer filled up
        out.resize(out.size() * 2);
        continue;
      }
      break;
    }
    if (z.avail_out == 0) out.resize(out.size() * 2);
  }
  const std::size_t n = z.total_out;
  inflateEnd(&z);
  if (n == 0) return std::nullopt;
  out.resize(n);
  return out;
}

}  // namespace gliders::server
