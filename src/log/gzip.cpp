// gzip in and out with zlib, plus whole-file I/O.
#include <zlib.h>

#include <cstdio>

#include "internal.h"

namespace gliders::log::detail {

Result<std::string> gunzip(std::string_view bytes, std::string_view where, std::string* partial) {
  z_stream zs{};
  // 15 + 32: zlib or gzip header, detected automatically.
  if (inflateInit2(&zs, 15 + 32) != Z_OK) return fail(std::string(where), 0, "zlib init failed");
  std::string out;
  out.reserve(bytes.size() * 8);
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  zs.avail_in = static_cast<uInt>(bytes.size());
  char buf[1 << 16];
  std::string err;
  for (;;) {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof buf;
    const int rc = inflate(&zs, Z_NO_FLUSH);
    out.append(buf, sizeof buf - zs.avail_out);
    if (rc == Z_STREAM_END) {
      // Concatenated members (gzip allows them): go on while input remains.
      if (zs.avail_in == 0) break;
      if (!is_gzip(std::string_view(reinterpret_cast<const char*>(zs.next_in), zs.avail_in))) break;
      inflateReset(&zs);
      continue;
    }
    if (rc == Z_BUF_ERROR && zs.avail_in == 0) {
      err = "truncated gzip data";
      break;
    }
    if (rc != Z_OK) {
      err = std::string("corrupt gzip data: ") + (zs.msg ? zs.msg : "inflate error");
      break;
    }
  }
  const std::size_t consumed = bytes.size() - zs.avail_in;
  inflateEnd(&zs);
  if (!err.empty()) {
    if (partial) *partial = std::move(out);
    return fail(std::string(where), consumed, err + " (after " + std::to_string(consumed) + " compressed bytes)");
  }
  return out;
}

std::string gzip(std::string_view data, int level) {
  z_stream zs{};
  // 15 + 16: gzip wrapper; zlib writes mtime 0 and no name, like gzip -n.
  deflateInit2(&zs, level, Z_DEFLATED, 15 + 16, 9, Z_DEFAULT_STRATEGY);
  std::string out;
  out.resize(deflateBound(&zs, static_cast<uLong>(data.size())) + 32);
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = static_cast<uInt>(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  deflate(&zs, Z_FINISH);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

std::string_view plain_text(std::string_view bytes, std::string_view where, std::string& storage,
                            std::optional<Error>& error) {
  if (!is_gzip(bytes)) return bytes;
  std::string partial;
  auto r = gunzip(bytes, where, &partial);
  if (r) {
    storage = std::move(*r);
  } else {
    error = r.error();
    storage = std::move(partial);
  }
  return storage;
}

}  // namespace gliders::log::detail

namespace gliders::log {

Result<std::string> read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return fail(path, 0, "cannot open file");
  std::string data;
  char buf[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
  const bool err = std::ferror(f) != 0;
  std::fclose(f);
  if (err) return fail(path, data.size(), "read error");
  return data;
}

Result<void> write_file(const std::string& path, std::string_view data) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return fail(path, 0, "cannot create file");
  const std::size_t n = std::fwrite(data.data(), 1, data.size(), f);
  const bool ok = std::fclose(f) == 0 && n == data.size();
  if (!ok) return fail(path, n, "write error");
  return {};
}

}  // namespace gliders::log

