#pragma once
// Reading scripts/record_binary_monitor.py's files and comparing binary monitor records where
// rcssserver defines their bytes (it leaves padding, spare members, the rest of the union and
// a message buffer's last byte uninitialised). Shared by the unit and the real-server test.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "gliders/log/binary_layout.h"
#include "gliders/log/rcg_writer.h"

namespace gliders::server::binary_monitor_test {

struct Record {
  int protocol = 0;
  std::string bytes;
  int mode() const { return bytes.size() >= 2 ? (static_cast<unsigned char>(bytes[0]) << 8) | static_cast<unsigned char>(bytes[1]) : -1; }
};

/// A file of scripts/record_binary_monitor.py (plain or gzip): protocol byte, length, bytes.
inline std::vector<Record> read_recording(const std::string& path) {
  auto data = log::read_file(path);
  std::vector<Record> out;
  if (!data) return out;
  auto plain = data->size() > 2 && (*data)[0] == '\x1f' ? log::gunzip_bytes(*data) : Result<std::string>(*data);
  if (!plain) return out;
  const std::string& d = *plain;
  for (std::size_t i = 0; i + 5 <= d.size();) {
    std::size_t n = 0;
    for (int k = 1; k <= 4; ++k) n = (n << 8) | static_cast<unsigned char>(d[i + static_cast<std::size_t>(k)]);
    if (i + 5 + n > d.size()) break;
    out.push_back({d[i], d.substr(i + 5, n)});
    i += 5 + n;
  }
  return out;
}

/// The byte ranges [from, to) of a record that the real server defines.
inline std::vector<std::pair<std::size_t, std::size_t>> defined(const Record& r) {
  const std::size_t size = r.bytes.size();
  const auto fields = [](const std::vector<log::binary::Field>& f, std::size_t longs, std::size_t shorts,
                         const char* unset) {
    std::vector<std::size_t> off;
    log::binary::layout(f, off, longs, shorts);
    std::vector<std::pair<std::size_t, std::size_t>> out = {{0, 2}};  // the mode
    for (std::size_t i = 0; i < f.size(); ++i)
      if (std::string(f[i].name) != unset) out.push_back({4 + off[i], 4 + off[i] + (f[i].type == 's' ? 2 : 4)});
    return out;
  };
  switch (r.mode()) {
    case 2: return {{0, size - (r.protocol == 1 ? 1 : 3)}};  // msg: all but the buffer's last byte (+ pad)
    case 7: return fields(log::binary::player_type_fields(), 7, 0, "");
    case 8: return fields(log::binary::server_param_fields(), 0, 0, "");
    case 9: return fields(log::binary::player_param_fields(), 0, 9, "sparelong10");  // never set
    default: return {{0, size}};
  }
}

inline void expect_same(const Record& real, const std::string& ours, const std::string& what) {
  ASSERT_EQ(ours.size(), real.bytes.size()) << what;
  for (const auto& [from, to] : defined(real))
    for (std::size_t i = from; i < to; ++i)
      ASSERT_EQ(static_cast<int>(static_cast<unsigned char>(ours[i])),
                static_cast<int>(static_cast<unsigned char>(real.bytes[i])))
          << what << ": byte " << i;
}

}  // namespace gliders::server::binary_monitor_test
