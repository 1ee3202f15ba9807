// The say protocol (world_model.h, namespace say): fixed-point fields in base 64.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "gliders/agent/world_model.h"

namespace gliders::agent::say {
namespace {

constexpr std::string_view kDigits =
    "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz+-";

int digit_value(char c) {
  const auto p = kDigits.find(c);
  return p == std::string_view::npos ? -1 : static_cast<int>(p);
}

std::string to_base64(std::uint64_t v, int chars) {
  std::string s(static_cast<std::size_t>(chars), '0');
  for (int i = chars - 1; i >= 0; --i) {
    s[static_cast<std::size_t>(i)] = kDigits[v % 64];
    v /= 64;
  }
  return s;
}
std::optional<std::uint64_t> from_base64(std::string_view s) {
  std::uint64_t v = 0;
  for (char c : s) {
    const int d = digit_value(c);
    if (d < 0) return std::nullopt;
    v = v * 64 + static_cast<std::uint64_t>(d);
  }
  return v;
}

// value in [lo, lo + step*(n-1)] -> index
std::uint64_t quant(double v, double lo, double step, std::uint64_t n) {
  double i = std::round((v - lo) / step);
  if (!(i >= 0.0)) i = 0.0;
  if (i > static_cast<double>(n - 1)) i = static_cast<double>(n - 1);
  return static_cast<std::uint64_t>(i);
}
double dequant(std::uint64_t i, double lo, double step) { return lo + step * static_cast<double>(i); }

// Field positions: x in [-57.5, 57.5], y in [-39, 39].
constexpr double kBallStep = 0.05, kVelStep = 0.02, kPlayerStep = 0.1;
constexpr std::uint64_t kBallX = 2301, kBallY = 1561, kVel = 301;  // 2301*1561*301*301 < 64^7
constexpr std::uint64_t kPX = 1151, kPY = 781;                      // < 64^4

std::uint64_t pack_pos(Vec2 p, double step, std::uint64_t nx, std::uint64_t ny) {
  return quant(p.x, -57.5, step, nx) * ny + quant(p.y, -39.0, step, ny);
}
Vec2 unpack_pos(std::uint64_t v, double step, std::uint64_t ny) {
  return {dequant(v / ny, -57.5, step), dequant(v % ny, -39.0, step)};
}

}  // namespace

std::string encode_ball(Vec2 pos, Vec2 vel) {
  std::uint64_t v = pack_pos(pos, kBallStep, kBallX, kBallY);
  v = v * kVel + quant(vel.x, -3.0, kVelStep, kVel);
  v = v * kVel + quant(vel.y, -3.0, kVelStep, kVel);
  std::string out(1, 'b');
  out += to_base64(v, 7);
  return out;
}
std::string encode_self(Vec2 pos) {
  std::string out(1, 'p');
  out += to_base64(pack_pos(pos, kPlayerStep, kPX, kPY), 4);
  return out;
}
std::string encode_player(bool teammate, int unum, Vec2 pos) {
  if (unum < 1 || unum > 11) unum = 0;
  std::string out(1, teammate ? 't' : 'o');
  out += kDigits[static_cast<std::size_t>(unum)];
  out += to_base64(pack_pos(pos, kPlayerStep, kPX, kPY), 4);
  return out;
}

std::vector<Decoded> decode(std::string_view text) {
  std::vector<Decoded> out;
  std::size_t i = 0;
  while (i < text.size()) {
    const char k = text[i];
    Decoded d;
    if (k == 'b' && i + 8 <= text.size()) {
      auto v = from_base64(text.substr(i + 1, 7));
      if (!v || *v >= kBallX * kBallY * kVel * kVel) return {};
      std::uint64_t x = *v;
      const double vy = dequant(x % kVel, -3.0, kVelStep);
      x /= kVel;
      const double vx = dequant(x % kVel, -3.0, kVelStep);
      x /= kVel;
      d.kind = Decoded::Kind::Ball;
      d.pos = unpack_pos(x, kBallStep, kBallY);
      d.vel = {vx, vy};
      i += 8;
    } else if (k == 'p' && i + 5 <= text.size()) {
      auto v = from_base64(text.substr(i + 1, 4));
      if (!v || *v >= kPX * kPY) return {};
      d.kind = Decoded::Kind::Self;
      d.pos = unpack_pos(*v, kPlayerStep, kPY);
      i += 5;
    } else if ((k == 't' || k == 'o') && i + 6 <= text.size()) {
      const int u = digit_value(text[i + 1]);
      auto v = from_base64(text.substr(i + 2, 4));
      if (u < 1 || u > 11 || !v || *v >= kPX * kPY) return {};
      d.kind = Decoded::Kind::Player;
      d.teammate = k == 't';
      d.unum = u;
      d.pos = unpack_pos(*v, kPlayerStep, kPY);
      i += 6;
    } else {
      return {};
    }
    out.push_back(d);
  }
  return out;
}

}  // namespace gliders::agent::say
