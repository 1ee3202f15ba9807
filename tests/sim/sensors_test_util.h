#pragma once
// Helpers for the sensor tests: fixture access (transcripts, rcg) and small World builders.
#include <zlib.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gliders/log/rcg.h"
#include "gliders/sim/sensors.h"
#include "gliders/sim/world.h"

namespace gliders::sim::test {

inline std::string fixture(const std::string& rel) { return std::string(GLIDERS_FIXTURES) + "/" + rel; }
inline std::string transcripts_dir() { return fixture("transcripts"); }
inline std::string game_rcg() { return transcripts_dir() + "/20261214033839-HELIOS_A_0-vs-HELIOS_B_0.rcg.gz"; }

inline std::string read_gz(const std::string& path) {
  std::string out;
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) return out;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  gzclose(f);
  return out;
}

/// The S2C messages of a transcript file, in order.
inline std::vector<std::string> server_messages(const std::string& file) {
  const std::string text = read_gz(transcripts_dir() + "/" + file);
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = text.find('\n', i);
    if (j == std::string::npos) j = text.size();
    const std::string line = text.substr(i, j - i);
    i = j + 1;
    const std::size_t a = line.find('\t');
    const std::size_t b = a == std::string::npos ? a : line.find('\t', a + 1);
    if (b == std::string::npos || line.compare(a + 1, b - a - 1, "S2C") != 0) continue;
    out.push_back(line.substr(b + 1));
  }
  return out;
}

/// Index of the show record (cycle, stoppage) in `g`, or -1.
inline long frame_index(const log::Game& g, int cycle, int stoppage = 0) {
  for (std::size_t i = 0; i < g.frames.size(); ++i)
    if (g.frames[i].cycle == cycle && g.frames[i].stoppage == stoppage) return static_cast<long>(i);
  return -1;
}

/// A World with default parameters, 18 default player types, team names, before kick-off.
inline World basic_world(const std::string& left = "HELIOS_A", const std::string& right = "HELIOS_B") {
  World w;
  for (int t = 0; t < kMaxPlayerTypes; ++t) {
    PlayerType& pt = w.types[static_cast<std::size_t>(t)];
    pt.id = t;
    pt.unum_far_length = 20;
    pt.unum_too_far_length = 40;
    pt.team_far_length = 125.096;
    pt.team_too_far_length = 125.096;
    pt.player_max_observation_length = 125.096;
    pt.ball_vel_far_length = 20;
    pt.ball_vel_too_far_length = 40;
    pt.ball_max_observation_length = 125.096;
    pt.flag_chg_far_length = 20;
    pt.flag_chg_too_far_length = 40;
    pt.flag_max_observation_length = 125.096;
    pt.dist_noise_rate = 0.0125;
    pt.focus_dist_noise_rate = 0.0125;
    pt.land_dist_noise_rate = 0.00125;
    pt.land_focus_dist_noise_rate = 0.00125;
  }
  w.teams[0].name = left;
  w.teams[1].name = right;
  w.rng_sensor = Rng(12345);
  w.rng_shuffle = Rng(678);
  return w;
}

/// Connects slot `index` at `pos` with body `body` (degrees), protocol 18, sensors reset.
inline Player& put(World& w, int index, Vec2 pos, double body = 0.0, double neck = 0.0) {
  Player& p = w.player(index);
  p = Player{};
  p.connected = p.enabled = true;
  p.side = side_of_index(index);
  p.unum = unum_of_index(index);
  p.pos = pos;
  p.body = body;
  p.neck = neck;
  p.state = state::kStand;
  reset_player_sensors(w, index);
  return p;
}

}  // namespace gliders::sim::test
