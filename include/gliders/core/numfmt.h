#pragma once
// Number printing byte-identical to rcssserver, and its rounding helpers (spec §0.3, §10.1).
//
// The server writes every double with `std::ostream << double` under the default flags, i.e.
// printf "%g" with 6 significant digits: trailing zeros and a trailing point removed, exponent
// form when the decimal exponent (after rounding to 6 digits) is < -4 or >= 6, with at least two
// exponent digits ("1e-05", "1.5e+06"), and a negative zero printed as "-0". Show records in the
// text rcg first Quantize positions to 0.0001 and angles to 0.001, which is why they show at most
// 4 (or 3) decimals; the printing itself is the same "%g".
//
// All append_* functions append to a std::string without locale or stream overhead.
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

#include "gliders/core/vec2.h"

namespace gliders {

/// rcssserver Quantize: rint(v / q) * q (rint: round half to even in the default FP mode);
/// v unchanged when q < 1e-10. Note quantize(-0.2, 1) is -0.0.
inline double quantize(double v, double q) { return q < kEps ? v : std::rint(v / q) * q; }

/// rcssserver Rad2IDeg: radians to whole degrees, truncated towards zero.
inline int rad2ideg(double rad) { return static_cast<int>(rad * kRad2Deg); }
/// rcssserver Rad2IDegRound: radians to whole degrees, rounded half to even.
inline int rad2ideg_round(double rad) { return static_cast<int>(std::rint(rad * kRad2Deg)); }

/// Precisions used by the text show records (SerializerMonitor PREC / DPREC).
inline constexpr double kShowPosPrec = 0.0001;  ///< positions and velocities, metres
inline constexpr double kShowDirPrec = 0.001;   ///< body, neck and view angles, degrees

/// Appends `v` as `std::ostream << v` prints it by default ("%.6g"; "-0", "1e-05", "inf", "nan").
void append_num(std::string& out, double v);
/// Same with `precision` significant digits (as after std::setprecision(precision)); 0 acts as 1.
void append_num(std::string& out, double v, int precision);
/// Integers print plainly; bool prints as 0 / 1 like the server's streams.
void append_int(std::string& out, std::int64_t v);
void append_uint(std::string& out, std::uint64_t v);
template <std::integral T>
void append_num(std::string& out, T v) {
  if constexpr (std::is_signed_v<T>)
    append_int(out, static_cast<std::int64_t>(v));
  else
    append_uint(out, static_cast<std::uint64_t>(v));
}
/// Appends quantize(v, q) in the default format.
inline void append_quantized(std::string& out, double v, double q) { append_num(out, quantize(v, q)); }
/// `std::hex << std::showbase` as the server prints player state flags: "0x441", but "0" for 0.
void append_hex_showbase(std::string& out, std::uint64_t v);

/// Convenience forms returning a new string (slower; for tests and rare paths).
std::string format_num(double v);
std::string format_num(double v, int precision);

/// Writes `v` in the default "%.6g" form into buf (no terminator) and returns the length.
/// `buf` must hold at least kNumBufSize chars.
inline constexpr std::size_t kNumBufSize = 32;
std::size_t format_num_to(char* buf, double v);

}  // namespace gliders
