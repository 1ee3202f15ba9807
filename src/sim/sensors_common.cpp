// Shared sensor helpers: number printing (§0.3), the landmark table (§2.2), names, protocols.
#include <cmath>

#include "gliders/core/numfmt.h"
#include "sensors_internal.h"

namespace gliders::sim {

using namespace sensors_detail;

bool sensors_support_player_protocol(int protocol) { return protocol >= 7 && protocol <= 19; }

int protocol_of(double version) { return static_cast<int>(std::floor(version)); }

std::string fmt_num(double v) {
  std::string s;
  gliders::append_num(s, v);
  return s;
}

double quantize(double v, double q) { return gliders::quantize(v, q); }

namespace sensors_detail {

// The core's printer (numfmt.h) is byte-identical to the server's "%.6g".
void append_num(std::string& s, double v) { gliders::append_num(s, v); }

void append_int(std::string& s, int v) { gliders::append_int(s, v); }

const std::array<Landmark, 55>& landmarks() {
  static const std::array<Landmark, 55> table = {{
      {"(f c)", false, {0.0, 0.0}},
      {"(f c t)", false, {0.0, -34.0}},
      {"(f c b)", false, {0.0, 34.0}},
      {"(f r t)", false, {52.5, -34.0}},
      {"(f r b)", false, {52.5, 34.0}},
      {"(f l t)", false, {-52.5, -34.0}},
      {"(f l b)", false, {-52.5, 34.0}},
      {"(f g r b)", false, {52.5, 7.01}},
      {"(g r)", true, {52.5, 0.0}},
      {"(f g r t)", false, {52.5, -7.01}},
      {"(f g l b)", false, {-52.5, 7.01}},
      {"(g l)", true, {-52.5, 0.0}},
      {"(f g l t)", false, {-52.5, -7.01}},
      {"(f p r b)", false, {36.0, 20.16}},
      {"(f p r c)", false, {36.0, 0.0}},
      {"(f p r t)", false, {36.0, -20.16}},
      {"(f p l b)", false, {-36.0, 20.16}},
      {"(f p l c)", false, {-36.0, 0.0}},
      {"(f p l t)", false, {-36.0, -20.16}},
      {"(f t 0)", false, {0.0, -39.0}},
      {"(f t r 10)", false, {10.0, -39.0}},
      {"(f t r 20)", false, {20.0, -39.0}},
      {"(f t r 30)", false, {30.0, -39.0}},
      {"(f t r 40)", false, {40.0, -39.0}},
      {"(f t r 50)", false, {50.0, -39.0}},
      {"(f t l 10)", false, {-10.0, -39.0}},
      {"(f t l 20)", false, {-20.0, -39.0}},
      {"(f t l 30)", false, {-30.0, -39.0}},
      {"(f t l 40)", false, {-40.0, -39.0}},
      {"(f t l 50)", false, {-50.0, -39.0}},
      {"(f b 0)", false, {0.0, 39.0}},
      {"(f b r 10)", false, {10.0, 39.0}},
      {"(f b r 20)", false, {20.0, 39.0}},
      {"(f b r 30)", false, {30.0, 39.0}},
      {"(f b r 40)", false, {40.0, 39.0}},
      {"(f b r 50)", false, {50.0, 39.0}},
      {"(f b l 10)", false, {-10.0, 39.0}},
      {"(f b l 20)", false, {-20.0, 39.0}},
      {"(f b l 30)", false, {-30.0, 39.0}},
      {"(f b l 40)", false, {-40.0, 39.0}},
      {"(f b l 50)", false, {-50.0, 39.0}},
      {"(f r 0)", false, {57.5, 0.0}},
      {"(f r t 10)", false, {57.5, -10.0}},
      {"(f r t 20)", false, {57.5, -20.0}},
      {"(f r t 30)", false, {57.5, -30.0}},
      {"(f r b 10)", false, {57.5, 10.0}},
      {"(f r b 20)", false, {57.5, 20.0}},
      {"(f r b 30)", false, {57.5, 30.0}},
      {"(f l 0)", false, {-57.5, 0.0}},
      {"(f l t 10)", false, {-57.5, -10.0}},
      {"(f l t 20)", false, {-57.5, -20.0}},
      {"(f l t 30)", false, {-57.5, -30.0}},
      {"(f l b 10)", false, {-57.5, 10.0}},
      {"(f l b 20)", false, {-57.5, 20.0}},
      {"(f l b 30)", false, {-57.5, 30.0}},
  }};
  return table;
}

std::string team_name_for(const World& w, const Player& p, Side rx_side) {
  const int t = team_of_side(p.side);
  if (rx_side != kNeutral && rx_side != p.side) {
    const std::string& fixed = p.side == kRight ? w.sp.fixed_teamname_r : w.sp.fixed_teamname_l;
    if (!fixed.empty()) return fixed;
  }
  return w.teams[static_cast<std::size_t>(t)].name;
}

}  // namespace sensors_detail
}  // namespace gliders::sim
