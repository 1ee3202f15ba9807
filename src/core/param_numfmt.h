#pragma once
// Number printing for parameter and player_type messages: std::ostream's default "%g" with 6
// significant digits ("0.94", "1e-05", "-0"). Uses the shared numfmt module; the fallback only
// keeps this library building while numfmt is absent from a checkout.
#if __has_include("gliders/core/numfmt.h")
#include "gliders/core/numfmt.h"
#else
#include <cstdio>
#include <string>
namespace gliders {
inline std::string format_num(double v) {
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%g", v);
  return std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
}
inline void append_num(std::string& out, double v) { out += format_num(v); }
}  // namespace gliders
#endif
