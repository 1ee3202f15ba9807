#pragma once
// Test helper: the parameter and player_type records of every recorded game in the fixtures.
// Text rcg logs (ULG4/5/6, gzipped or not) carry them as lines 2..21; transcripts as the first
// S2C datagrams of each client; the JSON log as {"server_param":{...}} objects.
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace gliders::testing {

namespace fs = std::filesystem;

inline const fs::path kFixtures = GLIDERS_FIXTURES;

/// Decompressed content (up to about `limit` bytes) of a gzip or plain file; empty when
/// unreadable.
inline std::string read_gz(const fs::path& p, std::size_t limit = std::string::npos) {
  std::string out;
  gzFile f = gzopen(p.c_str(), "rb");
  if (f == nullptr) return out;
  char buf[1 << 16];
  int n = 0;
  while (out.size() < limit && (n = gzread(f, buf, sizeof buf)) > 0)
    out.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return out;
}

/// The parameter records of one recorded game (one "source": a log or one client's transcript).
struct GameParams {
  std::string source;                     ///< file (and client) name
  int protocol = 0;                       ///< 18 for transcripts, 999 for logs
  std::string server_param;               ///< exact message text
  std::string player_param;
  std::vector<std::string> player_types;  ///< in the recorded order
};

inline std::vector<std::string> split_lines(const std::string& text, std::size_t max_lines) {
  std::vector<std::string> lines;
  std::size_t pos = 0;
  while (pos < text.size() && lines.size() < max_lines) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    pos = end + 1;
  }
  return lines;
}

/// std::ostream's default double format (printf "%g"), written independently of numfmt.
inline std::string g6(double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%g", v);
  return std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
}

inline bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

inline void take_record(GameParams& g, const std::string& msg) {
  if (starts_with(msg, "(server_param ")) g.server_param = msg;
  else if (starts_with(msg, "(player_param ")) g.player_param = msg;
  else if (starts_with(msg, "(player_type ")) g.player_types.push_back(msg);
}

/// Every text rcg (rcg/, physics/, transcripts/; binary ones are skipped) and every transcript.
inline const std::vector<GameParams>& recorded_games() {
  static const std::vector<GameParams> games = [] {
    std::vector<GameParams> out;
    std::vector<fs::path> logs;
    for (const char* dir : {"rcg", "physics", "transcripts"})
      for (const auto& e : fs::directory_iterator(kFixtures / dir))
        if (e.path().string().find(".rcg") != std::string::npos) logs.push_back(e.path());
    std::sort(logs.begin(), logs.end());
    for (const auto& p : logs) {
      std::string text = read_gz(p, 1 << 16);
      if (!starts_with(text, "ULG4") && !starts_with(text, "ULG5") && !starts_with(text, "ULG6")) continue;
      GameParams g;
      g.source = p.filename().string();
      g.protocol = 999;
      for (const auto& line : split_lines(text, 25)) take_record(g, line);
      out.push_back(std::move(g));
    }
    std::vector<fs::path> transcripts;
    for (const auto& e : fs::directory_iterator(kFixtures / "transcripts"))
      if (e.path().filename().string().find(".txt.gz") != std::string::npos) transcripts.push_back(e.path());
    std::sort(transcripts.begin(), transcripts.end());
    for (const auto& p : transcripts) {
      GameParams g;
      g.source = p.filename().string();
      g.protocol = 18;
      for (const auto& line : split_lines(read_gz(p, 1 << 17), 40)) {
        auto t1 = line.find('\t');
        if (t1 == std::string::npos) continue;
        auto t2 = line.find('\t', t1 + 1);
        if (t2 == std::string::npos || line.compare(t1 + 1, t2 - t1 - 1, "S2C") != 0) continue;
        take_record(g, line.substr(t2 + 1));
      }
      out.push_back(std::move(g));
    }
    return out;
  }();
  return games;
}

/// Flat JSON object members "name":value of one {"head":{...}} line (numbers and strings only).
inline std::map<std::string, std::string> json_members(std::string_view line, std::string_view head) {
  std::map<std::string, std::string> out;
  const std::string key = "{\"" + std::string(head) + "\":{";
  auto pos = line.find(key);
  if (pos == std::string_view::npos) return out;
  pos += key.size();
  while (pos < line.size() && line[pos] != '}') {
    if (line[pos] != '"') break;
    auto name_end = line.find('"', pos + 1);
    std::string name(line.substr(pos + 1, name_end - pos - 1));
    pos = name_end + 2;  // skip '":'
    std::size_t end = pos;
    if (line[pos] == '"') {
      end = line.find('"', pos + 1) + 1;
    } else {
      while (end < line.size() && line[end] != ',' && line[end] != '}') ++end;
    }
    out[name] = std::string(line.substr(pos, end - pos));
    pos = end;
    if (pos < line.size() && line[pos] == ',') ++pos;
  }
  return out;
}

}  // namespace gliders::testing
