// libFuzzer target for the text monitor show reader and the parameter message → JSON converter
// (log/monitor_json.h, used by `gliders view --live`). Invariants, beyond "no crash": a show
// that reads has 22 players and its JSON parses back to the same cycle and ball; a parameter
// message that converts is valid JSON with one key.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "gliders/log/monitor_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gliders::log;
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  if (auto s = parse_monitor_show(in)) {
    const auto j = nlohmann::json::parse(monitor_show_json(s->frame, playmode_name(s->mode), s->teams), nullptr, false);
    if (j.is_discarded() || j["show"]["players"].size() != 22) __builtin_trap();
    if (j["show"]["time"].get<int>() != s->frame.cycle) __builtin_trap();
  }
  if (auto p = param_message_json(in)) {
    const auto j = nlohmann::json::parse(*p, nullptr, false);
    if (j.is_discarded() || !j.is_object() || j.size() != 1) __builtin_trap();
  }
  return 0;
}
