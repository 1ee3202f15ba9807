// libFuzzer target for the formation readers (agent2d CSV, v2, static, librcsc JSON) and their
// writers. Invariants beyond "no crash, no sanitizer report": a text that reads saves (in its
// own form) to a text that reads again, and saving that again gives the same text; the
// interpolation at any ball is finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "gliders/agent/formation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using gliders::agent::Formation;
  if (size > 1 << 17) return 0;  // formation files are tens of kB
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  auto f = Formation::parse(in, "fuzz");
  if (!f) return 0;
  const std::string once = f->serialize();
  auto again = Formation::parse(once, "fuzz-again");
  if (!again) __builtin_trap();
  if (again->serialize() != once) __builtin_trap();
  if (again->samples().size() != f->samples().size() && !f->meta().static_method) __builtin_trap();
  for (const gliders::Vec2 ball : {gliders::Vec2{0, 0}, gliders::Vec2{30.5, -20.25}, gliders::Vec2{-70, 50}})
    for (const auto& p : f->positions(ball))
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) __builtin_trap();
  return 0;
}
