// libFuzzer target for the game-log readers (every rcg format, plain or gzip), the rcl reader and
// the replay decoder. Invariants checked, beyond "no crash, no sanitizer report":
//  * a text log that reads without error writes back to v6/v5/v4 text that reads again, and
//    writing that again gives the same text (write ∘ read is idempotent after one round);
//  * decode_replay(encode_replay(make_replay(game))) == make_replay(game) for whatever was read;
//  * an rcl that reads writes back to text that reads to the same lines.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "gliders/log/rcg.h"
#include "gliders/log/rcg_writer.h"
#include "gliders/log/rcl.h"
#include "gliders/log/replay.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gliders::log;
  const std::string_view in(reinterpret_cast<const char*>(data), size);

  const ReadOutcome r = read_rcg_partial(in, "fuzz");
  const Format f = r.game.format;
  if (!r.error && (f == Format::V4 || f == Format::V5 || f == Format::V6)) {
    const std::string once = write_rcg_text(r.game, r.game.version);
    const ReadOutcome again = read_rcg_partial(once, "fuzz-again");
    if (again.error) __builtin_trap();
    if (write_rcg_text(again.game, again.game.version) != once) __builtin_trap();
  }
  if (r.game.frames.size() < 2000) {
    const Replay q = make_replay(r.game, "fuzz");
    auto back = decode_replay(encode_replay(q, {false, 0}));
    if (!back || !(*back == q)) __builtin_trap();
  }

  const RclReadOutcome l = read_rcl_partial(in, "fuzz");
  if (!l.error) {
    auto again = read_rcl_memory(write_rcl_text(l.rcl), "fuzz-again");
    if (!again || again->lines != l.rcl.lines) __builtin_trap();
  }

  (void)decode_replay(in);
  return 0;
}
