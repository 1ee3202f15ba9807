#include "gliders/core/numfmt.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>

namespace gliders {

namespace {

// Integral doubles below 1e6 print exactly as the integer ("%g" never uses an exponent there and
// has nothing after the point). This is the common case (0, -0, 90, 8000, ...) and skips the
// general formatter. -0.0 must keep its sign.
inline bool small_integral(double v, long long& iv) {
  if (!(v > -1e6 && v < 1e6)) return false;
  const auto i = static_cast<long long>(v);
  if (static_cast<double>(i) != v) return false;
  iv = i;
  return true;
}

// Fast exact "%.6g" for 1e-4 <= |v| < 999999 away from rounding ties and decade edges, which is
// nearly every number the server prints. Scales |v| into [1e5, 1e6) by an exact power of ten
// (one rounding, error < 1.2e-10) and takes the 6 digits. Returns 0 when it cannot decide, and
// the caller then uses std::to_chars.
std::size_t fast_g6(char* buf, double v) {
  static constexpr double kLower[10] = {1e-4, 1e-3, 1e-2, 1e-1, 1e0, 1e1, 1e2, 1e3, 1e4, 1e5};
  static constexpr double kScale[10] = {1e9, 1e8, 1e7, 1e6, 1e5, 1e4, 1e3, 1e2, 1e1, 1e0};
  const double a = std::fabs(v);
  if (!(a >= 1e-4 && a < 999999.0)) return 0;
  int k = 9;
  while (a < kLower[k]) --k;  // decade: 10^(k-4) <= a, up to inexact negative powers (guarded)
  const double scaled = a * kScale[k];
  if (!(scaled >= 100000.5 && scaled <= 999999.4)) return 0;  // near a decade edge
  const double fl = std::floor(scaled);
  if (std::fabs(scaled - fl - 0.5) < 1e-6) return 0;  // near a tie: needs the exact value
  auto n = static_cast<std::uint32_t>(scaled - fl > 0.5 ? fl + 1.0 : fl);
  char digits[6];
  for (int i = 5; i >= 0; --i) {
    digits[i] = static_cast<char>('0' + n % 10);
    n /= 10;
  }
  int nd = 6;
  while (digits[nd - 1] == '0') --nd;  // digits[0] is never 0
  const int e = k - 4;                  // decimal exponent of the leading digit
  char* p = buf;
  if (v < 0.0) *p++ = '-';
  if (e >= 0) {
    for (int i = 0; i <= e; ++i) *p++ = digits[i];
    if (nd > e + 1) {
      *p++ = '.';
      for (int i = e + 1; i < nd; ++i) *p++ = digits[i];
    }
  } else {
    *p++ = '0';
    *p++ = '.';
    for (int i = -1; i > e; --i) *p++ = '0';
    for (int i = 0; i < nd; ++i) *p++ = digits[i];
  }
  return static_cast<std::size_t>(p - buf);
}

std::size_t write_general(char* buf, double v, int precision) {
  long long iv = 0;
  if (precision >= 6 && small_integral(v, iv)) {
    char* p = buf;
    if (iv == 0 && std::signbit(v)) *p++ = '-';
    return static_cast<std::size_t>(std::to_chars(p, buf + kNumBufSize, iv).ptr - buf);
  }
  if (precision == 6) {
    if (const std::size_t n = fast_g6(buf, v)) return n;
  }
  // std::to_chars with an explicit precision is specified to match printf("%.*g").
  const auto r = std::to_chars(buf, buf + kNumBufSize, v, std::chars_format::general, precision);
  return static_cast<std::size_t>(r.ptr - buf);
}

}  // namespace

std::size_t format_num_to(char* buf, double v) { return write_general(buf, v, 6); }

void append_num(std::string& out, double v) {
  char buf[kNumBufSize];
  out.append(buf, write_general(buf, v, 6));
}

void append_num(std::string& out, double v, int precision) {
  if (precision < 1) precision = 1;
  if (precision > 300) precision = 300;
  if (precision > 17) {  // longer forms need a bigger buffer
    char big[400];
    const auto r = std::to_chars(big, big + sizeof big, v, std::chars_format::general, precision);
    if (r.ec == std::errc{}) out.append(big, r.ptr);
    return;
  }
  char buf[kNumBufSize];
  out.append(buf, write_general(buf, v, precision));
}

void append_int(std::string& out, std::int64_t v) {
  char buf[24];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

void append_uint(std::string& out, std::uint64_t v) {
  char buf[24];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

void append_hex_showbase(std::string& out, std::uint64_t v) {
  if (v == 0) {
    out.push_back('0');
    return;
  }
  char buf[24];
  buf[0] = '0';
  buf[1] = 'x';
  out.append(buf, std::to_chars(buf + 2, buf + sizeof buf, v, 16).ptr);
}

std::string format_num(double v) {
  std::string s;
  append_num(s, v);
  return s;
}

std::string format_num(double v, int precision) {
  std::string s;
  append_num(s, v, precision);
  return s;
}

}  // namespace gliders
