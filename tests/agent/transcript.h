#pragma once
// Test helper: reads a fixture transcript (<ms>\t<C2S|S2C>\t<message> per line, gzip).
#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

namespace gliders::agent::fixtures {

struct Datagram {
  std::int64_t ms = 0;
  bool s2c = true;
  std::string text;
};

inline std::string fixture(const std::string& rel) { return std::string(GLIDERS_FIXTURES) + "/" + rel; }

inline std::vector<Datagram> read_transcript(const std::string& path) {
  std::vector<Datagram> out;
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) return out;
  std::string data;
  char buf[1 << 16];
  int n;
  while ((n = gzread(f, buf, sizeof buf)) > 0) data.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  std::size_t pos = 0;
  while (pos < data.size()) {
    std::size_t eol = data.find('\n', pos);
    if (eol == std::string::npos) eol = data.size();
    std::string line = data.substr(pos, eol - pos);
    pos = eol + 1;
    std::size_t t1 = line.find('\t');
    std::size_t t2 = line.find('\t', t1 + 1);
    if (t1 == std::string::npos || t2 == std::string::npos) continue;
    Datagram d;
    d.ms = std::stoll(line.substr(0, t1));
    d.s2c = line.compare(t1 + 1, t2 - t1 - 1, "S2C") == 0;
    d.text = line.substr(t2 + 1);
    out.push_back(std::move(d));
  }
  return out;
}

inline std::vector<std::string> transcript_names() {
  std::vector<std::string> v{"player01-goalie.txt.gz"};
  for (int i = 2; i <= 11; ++i) v.push_back((i < 10 ? "player0" : "player") + std::to_string(i) + ".txt.gz");
  v.push_back("coach.txt.gz");
  return v;
}

}  // namespace gliders::agent::fixtures
