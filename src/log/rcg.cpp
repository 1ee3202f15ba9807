// Format detection, dispatch to the per-format readers, and the Game helpers.
#include "gliders/log/rcg.h"

#include <algorithm>
#include <array>
#include <charconv>

#include "internal.h"

namespace gliders::log {

namespace {
// Play-mode names by id (spec §7.1, rcssserver types.h order).
constexpr std::array<std::string_view, kPlayModeCount> kPlayModes = {
    "",                  "before_kick_off",    "time_over",         "play_on",
    "kick_off_l",        "kick_off_r",         "kick_in_l",         "kick_in_r",
    "free_kick_l",       "free_kick_r",        "corner_kick_l",     "corner_kick_r",
    "goal_kick_l",       "goal_kick_r",        "goal_l",            "goal_r",
    "drop_ball",         "offside_l",          "offside_r",         "penalty_kick_l",
    "penalty_kick_r",    "first_half_over",    "pause",             "human_judge",
    "foul_charge_l",     "foul_charge_r",      "foul_push_l",       "foul_push_r",
    "foul_multiple_attack_l", "foul_multiple_attack_r", "foul_ballout_l", "foul_ballout_r",
    "back_pass_l",       "back_pass_r",        "free_kick_fault_l", "free_kick_fault_r",
    "catch_fault_l",     "catch_fault_r",      "indirect_free_kick_l", "indirect_free_kick_r",
    "penalty_setup_l",   "penalty_setup_r",    "penalty_ready_l",   "penalty_ready_r",
    "penalty_taken_l",   "penalty_taken_r",    "penalty_miss_l",    "penalty_miss_r",
    "penalty_score_l",   "penalty_score_r",    "illegal_defense_l", "illegal_defense_r",
};
}  // namespace

std::string_view format_name(Format f) {
  switch (f) {
    case Format::V1: return "v1";
    case Format::V2: return "v2";
    case Format::V3: return "v3";
    case Format::V4: return "v4";
    case Format::V5: return "v5";
    case Format::V6: return "v6";
    case Format::Json: return "json";
  }
  return "?";
}

std::string_view playmode_name(int id) {
  return id >= 0 && id < kPlayModeCount ? kPlayModes[static_cast<std::size_t>(id)] : std::string_view{};
}

int playmode_id(std::string_view name) {
  if (name.empty()) return 0;
  for (int i = 1; i < kPlayModeCount; ++i)
    if (kPlayModes[static_cast<std::size_t>(i)] == name) return i;
  return 0;
}

const std::string* ParamRecord::find(std::string_view name) const {
  for (const auto& [k, v] : values)
    if (k == name) return &v;
  return nullptr;
}

std::optional<double> ParamRecord::number(std::string_view name) const {
  const std::string* v = find(name);
  if (!v) return std::nullopt;
  if (*v == "true") return 1.0;
  if (*v == "false") return 0.0;
  double d = 0;
  const auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), d);
  if (ec != std::errc() || p != v->data() + v->size()) return std::nullopt;
  return d;
}

std::string Game::team_l() const { return teams.empty() ? std::string() : teams.back().name_l; }
std::string Game::team_r() const { return teams.empty() ? std::string() : teams.back().name_r; }
std::pair<int, int> Game::final_score() const {
  return teams.empty() ? std::pair<int, int>{0, 0} : std::pair<int, int>{teams.back().score_l, teams.back().score_r};
}
std::size_t Game::repeated_shows() const {
  return static_cast<std::size_t>(std::count_if(frames.begin(), frames.end(), [](const Frame& f) { return f.stoppage > 0; }));
}
std::vector<int> Game::missing_cycles() const {
  std::vector<int> out;
  for (std::size_t i = 1; i < frames.size(); ++i)
    for (int c = frames[i - 1].cycle + 1; c < frames[i].cycle; ++c) out.push_back(c);
  return out;
}

std::optional<Format> detect_format(std::string_view d) {
  if (d.size() >= 4 && d.substr(0, 3) == "ULG") {
    switch (d[3]) {
      case 2: return Format::V2;
      case 3: return Format::V3;
      case '4': return Format::V4;
      case '5': return Format::V5;
      case '6': return Format::V6;
      default: return std::nullopt;
    }
  }
  // JSON: '[' then optional white space then '{'.
  std::size_t i = 0;
  while (i < d.size() && (d[i] == ' ' || d[i] == '\n' || d[i] == '\r' || d[i] == '\t')) ++i;
  if (i < d.size() && d[i] == '[') return Format::Json;
  // v1: a stream of big-endian dispinfo_t records; the mode of the first is 1..3 (show, msg, draw).
  if (d.size() >= 2 && d[0] == 0 && (d[1] == 1 || d[1] == 2 || d[1] == 3)) return Format::V1;
  return std::nullopt;
}

namespace {
// A server that dies leaves its log padded with NUL bytes (the file system had reserved the
// blocks, the data never came): the log ends where that run starts. NULs never occur in text
// or JSON logs; in binary ones they are the filler records of mode 0.
std::size_t nul_run_start(std::string_view d) {
  const std::size_t last = d.find_last_not_of('\0');
  return last == std::string_view::npos ? 0 : last + 1;
}

std::string nul_note(std::string_view where, std::size_t at, std::size_t count, std::string_view what) {
  return std::string(where) + ":" + std::to_string(at) + ": " + std::string(what) + " ends in " + std::to_string(count) +
         " NUL bytes (a server that stopped without closing its log); the complete part before them is read";
}
}  // namespace

ReadOutcome read_rcg_partial(std::string_view bytes, std::string_view where) {
  ReadOutcome out;
  std::string inflated;
  std::optional<Error> gz_error;
  std::optional<std::string> cut_note;  // set when the input is cut by a run of NULs
  std::string_view data = bytes;
  if (detail::is_gzip(bytes)) {
    auto r = detail::gunzip(bytes, where, &inflated);
    if (r) {
      inflated = std::move(*r);
    } else if (const std::size_t z = nul_run_start(bytes); z < bytes.size()) {
      // The compressed stream itself is cut by the NUL run. Inflating the NULs may make up
      // bytes before zlib notices, so only what comes before them is inflated.
      (void)detail::gunzip(bytes.substr(0, z), where, &inflated);
      cut_note = nul_note(where, z, bytes.size() - z, "the gzip stream") + " (" + std::to_string(inflated.size()) +
                 " bytes inflated)";
    } else {
      gz_error = r.error();
    }
    data = inflated;
  }
  const auto fmt = detect_format(data);
  if (!fmt) {
    out.error = gz_error ? *gz_error : Error{std::string(where), 0, "unknown game log format (not ULG2-6, v1 binary or JSON)"};
    return out;
  }
  out.game.format = *fmt;
  const bool binary = *fmt == Format::V1 || *fmt == Format::V2 || *fmt == Format::V3;
  std::size_t records_end = data.size();
  if (const std::size_t z = nul_run_start(data); z < data.size()) {
    if (!cut_note) cut_note = nul_note(where, z, data.size() - z, "the log");
    if (binary)
      records_end = z;  // the record reaching into the run is read; none starts inside it
    else
      data = data.substr(0, z);
  }
  switch (*fmt) {
    case Format::V1:
    case Format::V2:
    case Format::V3: detail::read_binary(data, *fmt, where, out, records_end); break;
    case Format::V4:
    case Format::V5:
    case Format::V6: detail::read_text(data, *fmt, where, out); break;
    case Format::Json: detail::read_json(data, where, out); break;
  }
  if (cut_note) {
    // Only the record that the cut went through may be bad: the last line of a text or JSON
    // log, a record running past the end of a binary one. Anything earlier stays an error.
    const std::size_t last_line = data.empty() ? 0 : data.rfind('\n', data.size() - 1);
    const std::size_t tail_from = binary || last_line == std::string_view::npos ? 0 : last_line + 1;
    if (out.error && (binary ? out.error->what.starts_with("truncated") : out.error->offset >= tail_from)) {
      if (out.error->offset < data.size())
        *cut_note += "; the record cut at offset " + std::to_string(out.error->offset) + " is dropped";
      out.error.reset();
    }
    out.game.warnings.push_back(std::move(*cut_note));
  }
  // A gzip error is the root cause; report it first, naming the record error too.
  if (gz_error) {
    Error e = *gz_error;
    if (out.error) e.what += "; then " + out.error->to_string();
    out.error = e;
  }
  return out;
}

ReadOutcome read_rcg_file_partial(const std::string& path) {
  auto bytes = detail::read_file(path);
  if (!bytes) {
    ReadOutcome out;
    out.error = bytes.error();
    return out;
  }
  return read_rcg_partial(*bytes, path);
}

Result<Game> read_rcg_memory(std::string_view bytes, std::string_view where) {
  auto r = read_rcg_partial(bytes, where);
  if (r.error) return tl::unexpected(*r.error);
  return std::move(r.game);
}

Result<Game> read_rcg(const std::string& path) {
  auto r = read_rcg_file_partial(path);
  if (r.error) return tl::unexpected(*r.error);
  return std::move(r.game);
}

namespace detail {

void add_playmode(Game& g, FrameTracker& t, PlayModeRecord r) {
  t.playmode = r.mode;
  g.order.push_back({RecordKind::PlayMode, static_cast<std::uint32_t>(g.playmodes.size())});
  g.playmodes.push_back(std::move(r));
}

void add_team(Game& g, FrameTracker& t, TeamRecord r) {
  t.score_l = r.score_l;
  t.score_r = r.score_r;
  g.order.push_back({RecordKind::Team, static_cast<std::uint32_t>(g.teams.size())});
  g.teams.push_back(std::move(r));
}

void add_frame(Game& g, FrameTracker& t, Frame f) {
  t.place(f);
  g.order.push_back({RecordKind::Show, static_cast<std::uint32_t>(g.frames.size())});
  g.frames.push_back(std::move(f));
}

void add_msg(Game& g, MsgRecord r) {
  g.order.push_back({RecordKind::Msg, static_cast<std::uint32_t>(g.msgs.size())});
  g.msgs.push_back(std::move(r));
}

}  // namespace detail
}  // namespace gliders::log
