#include "gliders/core/numfmt.h"

#include <charconv>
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

std::size_t write_general(char* buf, double v, int precision) {
  long long iv = 0;
  if (precision >= 6 && small_integral(v, iv)) {
    char* p = buf;
    if (iv == 0 && std::signbit(v)) *p++ = '-';
    return static_cast<std::size_t>(std::to_chars(p, buf + kNumBufSize, iv).ptr - buf);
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

void append_num(std::string& out, std::int64_t v) {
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
