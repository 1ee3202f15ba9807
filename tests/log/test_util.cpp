#include "test_util.h"

#include <cstdio>
#include <stdexcept>

namespace gliders::log {

std::string read_bytes(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw std::runtime_error("cannot open " + path);
  std::string data;
  char buf[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) data.append(buf, n);
  std::fclose(f);
  return data;
}

std::string read_plain(const std::string& path) {
  std::string b = read_bytes(path);
  if (b.size() >= 2 && static_cast<unsigned char>(b[0]) == 0x1f && static_cast<unsigned char>(b[1]) == 0x8b) {
    auto r = gunzip_bytes(b);
    if (!r) throw std::runtime_error(r.error().to_string());
    return *r;
  }
  return b;
}

}  // namespace gliders::log
