// The compact replay format (docs/replay-format.md): encoder, decoder, text dump.
#include "gliders/log/replay.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "gliders/log/decision_log.h"
#include "internal.h"

namespace gliders::log {
namespace {

using json = nlohmann::ordered_json;

enum Tag : std::uint8_t {
  kCycles = 0x01, kPlayModes = 0x02, kScores = 0x03, kMessages = 0x04,
  kX = 0x10, kY = 0x11, kBody = 0x12, kNeck = 0x13, kStamina = 0x14, kState = 0x15, kType = 0x16,
  kView = 0x17, kPoint = 0x18, kFocus = 0x19, kDebug = 0x40, kDecisions = 0x41,
};
constexpr std::uint8_t kNoObject = 255;
constexpr char kMagic[4] = {'G', 'L', 'R', 'P'};

// ---- writing ----
struct Out {
  std::string b;
  void u8(std::uint32_t v) { b.push_back(static_cast<char>(v & 0xff)); }
  void uv(std::uint64_t v) {
    while (v >= 0x80) {
      b.push_back(static_cast<char>((v & 0x7f) | 0x80));
      v >>= 7;
    }
    b.push_back(static_cast<char>(v));
  }
  void sv(std::int64_t s) {
    const auto v32 = static_cast<std::int32_t>(s);
    uv((static_cast<std::uint32_t>(v32) << 1) ^ static_cast<std::uint32_t>(v32 >> 31));
  }
  void str(std::string_view s) {
    uv(s.size());
    b.append(s);
  }
};

void section(Out& body, std::uint8_t tag, std::uint8_t object, const Out& payload) {
  body.u8(tag);
  body.u8(object);
  body.uv(payload.b.size());
  body.b += payload.b;
}

// A change list over the frames: `same(i)` tells whether frame i has the value of frame i-1,
// `put(out, i)` writes frame i's value.
template <class Same, class Put>
Out change_list(std::size_t n, Same same, Put put) {
  Out entries;
  std::size_t count = 0, last = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && same(i)) continue;
    entries.uv(i - last);
    put(entries, i);
    last = i;
    ++count;
  }
  Out o;
  o.uv(count);
  o.b += entries.b;
  return o;
}

Out positions(const std::vector<std::int32_t>& q) {
  Out o;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const std::int64_t pred = i == 0 ? 0 : i == 1 ? q[0] : 2 * static_cast<std::int64_t>(q[i - 1]) - q[i - 2];
    o.sv(q[i] - pred);
  }
  return o;
}

// ---- reading ----
struct In {
  std::string_view d;
  std::size_t p = 0;
  std::size_t base = 0;  // body offset of d[0]
  bool bad = false;
  bool done() const { return p >= d.size(); }
  std::uint32_t u8() {
    if (p >= d.size()) {
      bad = true;
      return 0;
    }
    return static_cast<unsigned char>(d[p++]);
  }
  std::uint32_t uv() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 35; shift += 7) {
      if (p >= d.size()) {
        bad = true;
        return 0;
      }
      const auto c = static_cast<unsigned char>(d[p++]);
      v |= static_cast<std::uint64_t>(c & 0x7f) << shift;
      if (!(c & 0x80)) {
        if (v > 0xffffffffu) bad = true;
        return static_cast<std::uint32_t>(v);
      }
    }
    bad = true;
    return 0;
  }
  std::int32_t sv() {
    const std::uint32_t u = uv();
    return static_cast<std::int32_t>((u >> 1) ^ (~(u & 1) + 1));
  }
  std::string str() {
    const std::uint32_t n = uv();
    if (bad || n > d.size() - p) {
      bad = true;
      return {};
    }
    std::string s(d.substr(p, n));
    p += n;
    return s;
  }
};

// Reads a change list, calling `get(in, frame)` for each entry's value.
template <class Get>
bool read_changes(In& in, std::size_t n, Get get) {
  const std::uint32_t count = in.uv();
  std::size_t frame = 0;
  for (std::uint32_t k = 0; k < count && !in.bad; ++k) {
    const std::uint32_t delta = in.uv();
    if (k > 0 && delta == 0) return false;
    frame += delta;
    if (frame >= n) return false;
    get(in, frame);
  }
  return !in.bad;
}

// Spreads change-list values: each holds until the next entry.
template <class T>
void fill_forward(std::vector<T>& v, const std::vector<bool>& set, T def) {
  T cur = def;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (set[i]) cur = v[i];
    v[i] = cur;
  }
}

// JSON text of `j`; invalid UTF-8 (binary logs can hold any bytes in names) becomes U+FFFD.
std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

// A team name as it survives the header JSON.
std::string utf8_clean(const std::string& s) { return json::parse(dump(json(s))).get<std::string>(); }

std::uint32_t view_code(const Player& p) {
  const long w = std::lround(p.view_width);
  return static_cast<std::uint32_t>(std::max(0L, w)) * 2 + (p.view_quality == 'h' ? 1u : 0u);
}

void add_param(json& params, const ParamRecord& r, const char* name) {
  if (auto v = r.number(name)) params[name] = *v;
}

}  // namespace

std::int32_t replay_cm(double metres) { return static_cast<std::int32_t>(std::lround(metres * 100.0)); }

std::int32_t replay_wrap180(std::int64_t deg) {
  return static_cast<std::int32_t>(((deg + 180) % 360 + 360) % 360 - 180);
}

Replay make_replay(const Game& game, std::string_view source_name) {
  Replay r;
  r.team_l = game.team_l() == "null" ? "" : utf8_clean(game.team_l());
  r.team_r = game.team_r() == "null" ? "" : utf8_clean(game.team_r());
  r.frames.reserve(game.frames.size());
  for (const Frame& f : game.frames) {
    ReplayFrame q;
    q.cycle = f.cycle;
    q.stoppage = f.stoppage;
    q.playmode = f.playmode & 0xff;
    q.score_l = std::max(0, f.score_l);
    q.score_r = std::max(0, f.score_r);
    q.ball_x = replay_cm(f.ball.x);
    q.ball_y = replay_cm(f.ball.y);
    for (std::size_t i = 0; i < 22; ++i) {
      const Player& p = f.players[i];
      ReplayPlayer& o = q.players[i];
      o.x = replay_cm(p.x);
      o.y = replay_cm(p.y);
      o.body = replay_wrap180(std::lround(p.body));
      o.neck = static_cast<std::int32_t>(std::clamp(std::lround(p.neck), -128L, 127L));
      o.stamina = static_cast<std::int32_t>(std::lround(p.stamina));
      o.state = p.state;
      o.type = static_cast<std::uint32_t>(std::max(0, p.type));
      o.view = view_code(p);
      o.pointing = p.pointing;
      if (p.pointing) {
        o.point_x = replay_cm(p.point_x);
        o.point_y = replay_cm(p.point_y);
      }
      if ((p.focus_side == 'l' || p.focus_side == 'r') && p.focus_unum >= 1 && p.focus_unum <= 11)
        o.focus = static_cast<std::uint32_t>((p.focus_side == 'r' ? 11 : 0) + p.focus_unum);
    }
    r.frames.push_back(q);
  }
  // A message belongs to the show that follows it in the file (the last one at the end).
  const std::uint32_t last = r.frames.empty() ? 0 : static_cast<std::uint32_t>(r.frames.size() - 1);
  std::uint32_t shows = 0;
  for (const RecordRef& ref : game.order) {
    if (ref.kind == RecordKind::Show) ++shows;
    if (ref.kind != RecordKind::Msg || ref.index >= game.msgs.size() || r.frames.empty()) continue;
    const MsgRecord& m = game.msgs[ref.index];
    r.messages.push_back({std::min(shows, last), static_cast<std::uint32_t>(std::max(0, m.board)), m.text});
  }
  json extra = json::object();
  extra["source"] = {{"format", std::string(format_name(game.format))}, {"name", std::string(source_name)}};
  const auto [sl, sr] = game.final_score();
  extra["final_score"] = {sl, sr};
  json modes = json::array();
  for (int i = 0; i < kPlayModeCount; ++i) modes.push_back(std::string(playmode_name(i)));
  extra["playmodes"] = modes;
  if (game.server_param) {
    json params = json::object();
    for (const char* n : {"ball_size", "goal_width", "player_size", "kickable_margin", "catchable_area_l",
                          "catchable_area_w", "visible_distance", "half_time", "stamina_max"})
      add_param(params, *game.server_param, n);
    extra["params"] = params;
  }
  if (!game.player_types.empty()) {
    json types = json::array();
    for (const ParamRecord& t : game.player_types) {
      json o = json::object();
      for (const char* n : {"id", "player_size", "kickable_margin", "player_speed_max", "stamina_inc_max",
                            "player_decay", "dash_power_rate", "inertia_moment", "extra_stamina", "effort_max",
                            "catchable_area_l_stretch"})
        add_param(o, t, n);
      types.push_back(o);
    }
    extra["player_types"] = types;
  }
  r.header_extra_json = dump(extra);
  return r;
}

// ---- section 0x41: traced decisions (§5.1) ----
// Kind, tactic and role names go into one table at the start of the payload; records refer
// to them by index (a full match repeats a handful of names ~10^5 times).
struct NameTable {
  std::vector<std::string> names;
  std::uint32_t index(const std::string& n) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return static_cast<std::uint32_t>(i);
    names.push_back(n);
    return static_cast<std::uint32_t>(names.size() - 1);
  }
};

void put_decision_state(Out& o, NameTable& t, const ReplayDecisionState& s) {
  o.uv(t.index(s.tactic));
  o.sv(s.x);
  o.sv(s.y);
  o.sv(s.value);
}

void put_decision_candidate(Out& o, NameTable& t, const ReplayDecisionCandidate& c) {
  o.uv(t.index(c.kind));
  o.sv(c.x);
  o.sv(c.y);
  o.sv(c.rating);
  o.uv(c.receiver);
  o.uv(c.depth);
  put_decision_state(o, t, c.state);
}

Out decisions_payload(const std::vector<ReplayDecision>& decisions) {
  NameTable names;
  Out recs;
  std::uint32_t last = 0;
  for (const ReplayDecision& d : decisions) {
    recs.uv(d.frame - last);
    last = d.frame;
    recs.u8(d.object);
    recs.uv(names.index(d.role));
    recs.uv(d.nodes);
    put_decision_candidate(recs, names, d.chosen);
    recs.uv(d.top.size());
    for (const auto& c : d.top) put_decision_candidate(recs, names, c);
    recs.uv(d.states.size());
    for (const auto& st : d.states) put_decision_state(recs, names, st);
  }
  Out o;
  o.uv(names.names.size());
  for (const auto& n : names.names) o.str(n);
  o.uv(decisions.size());
  o.b += recs.b;
  return o;
}


std::string encode_replay(const Replay& r, const EncodeOptions& opt) {
  const std::size_t n = r.frames.size();
  const auto& F = r.frames;
  Out body;
  {
    json h = json::object();
    h["format"] = "gliders-replay";
    h["version"] = kReplayVersion;
    h["frames"] = n;
    h["teams"] = {{"l", r.team_l}, {"r", r.team_r}};
    json extra = json::parse(r.header_extra_json, nullptr, false);
    if (extra.is_object())
      for (auto it = extra.begin(); it != extra.end(); ++it)
        if (!h.contains(it.key())) h[it.key()] = it.value();
    body.str(dump(h));
  }
  {
    Out o;
    int prev = 0;
    for (const ReplayFrame& f : F) {
      o.sv(static_cast<std::int64_t>(f.cycle) - prev);
      prev = f.cycle;
    }
    section(body, kCycles, kNoObject, o);
  }
  section(body, kPlayModes, kNoObject,
          change_list(n, [&](std::size_t i) { return F[i].playmode == F[i - 1].playmode; },
                      [&](Out& o, std::size_t i) { o.u8(static_cast<std::uint32_t>(F[i].playmode)); }));
  section(body, kScores, kNoObject,
          change_list(
              n, [&](std::size_t i) { return F[i].score_l == F[i - 1].score_l && F[i].score_r == F[i - 1].score_r; },
              [&](Out& o, std::size_t i) {
                o.uv(static_cast<std::uint32_t>(F[i].score_l));
                o.uv(static_cast<std::uint32_t>(F[i].score_r));
              }));
  if (!r.messages.empty()) {
    Out o;
    o.uv(r.messages.size());
    std::uint32_t last = 0;
    for (const ReplayMessage& m : r.messages) {
      o.uv(m.frame - last);
      last = m.frame;
      o.uv(m.board);
      o.str(m.text);
    }
    section(body, kMessages, kNoObject, o);
  }
  // Sections are written field by field (all X, then all Y, ...): deflate compresses a run of
  // like data better than the fields of one object interleaved (354 vs 382 KB on the full match).
  std::vector<std::pair<std::uint8_t, std::pair<std::uint8_t, Out>>> per_object;
  const auto put = [&](std::uint8_t tag, std::uint8_t obj, Out o) { per_object.push_back({tag, {obj, std::move(o)}}); };
  std::vector<std::int32_t> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = F[i].ball_x;
  put(kX, 0, positions(q));
  for (std::size_t i = 0; i < n; ++i) q[i] = F[i].ball_y;
  put(kY, 0, positions(q));
  for (std::size_t k = 0; k < 22; ++k) {
    const auto obj = static_cast<std::uint8_t>(k + 1);
    const auto P = [&](std::size_t i) -> const ReplayPlayer& { return F[i].players[k]; };
    for (std::size_t i = 0; i < n; ++i) q[i] = P(i).x;
    put(kX, obj, positions(q));
    for (std::size_t i = 0; i < n; ++i) q[i] = P(i).y;
    put(kY, obj, positions(q));
    Out o;
    for (std::size_t i = 0; i < n; ++i) o.sv(replay_wrap180(static_cast<std::int64_t>(P(i).body) - (i ? P(i - 1).body : 0)));
    put(kBody, obj, o);
    o.b.clear();
    for (std::size_t i = 0; i < n; ++i) o.u8(static_cast<std::uint32_t>(static_cast<std::uint8_t>(static_cast<std::int8_t>(P(i).neck))));
    put(kNeck, obj, o);
    o.b.clear();
    for (std::size_t i = 0; i < n; ++i) o.sv(static_cast<std::int64_t>(P(i).stamina) - (i ? P(i - 1).stamina : 0));
    put(kStamina, obj, o);
    put(kState, obj,
            change_list(n, [&](std::size_t i) { return P(i).state == P(i - 1).state; },
                        [&](Out& w, std::size_t i) { w.uv(P(i).state); }));
    put(kType, obj,
            change_list(n, [&](std::size_t i) { return P(i).type == P(i - 1).type; },
                        [&](Out& w, std::size_t i) { w.uv(P(i).type); }));
    put(kView, obj,
            change_list(n, [&](std::size_t i) { return P(i).view == P(i - 1).view; },
                        [&](Out& w, std::size_t i) { w.uv(P(i).view); }));
    put(kPoint, obj,
            change_list(
                n,
                [&](std::size_t i) {
                  return P(i).pointing == P(i - 1).pointing &&
                         (!P(i).pointing || (P(i).point_x == P(i - 1).point_x && P(i).point_y == P(i - 1).point_y));
                },
                [&](Out& w, std::size_t i) {
                  w.u8(P(i).pointing ? 1 : 0);
                  if (P(i).pointing) {
                    w.sv(P(i).point_x);
                    w.sv(P(i).point_y);
                  }
                }));
    put(kFocus, obj,
            change_list(n, [&](std::size_t i) { return P(i).focus == P(i - 1).focus; },
                        [&](Out& w, std::size_t i) { w.uv(P(i).focus); }));
  }
  std::stable_sort(per_object.begin(), per_object.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [tag, rest] : per_object) section(body, tag, rest.first, rest.second);
  if (!r.debug.empty()) {
    Out o;
    o.uv(r.debug.size());
    std::uint32_t last = 0;
    for (const DebugRecord& d : r.debug) {
      o.uv(d.frame - last);
      last = d.frame;
      o.u8(d.object);
      o.u8(d.kind);
      o.uv(d.colour);
      const std::size_t nc = d.kind == DebugRecord::Point ? 2 : d.kind == DebugRecord::Line ? 4
                             : d.kind == DebugRecord::Circle ? 3 : d.kind == DebugRecord::TextAt ? 2 : 0;
      for (std::size_t c = 0; c < nc; ++c) {
        const std::int32_t v = c < d.coords.size() ? d.coords[c] : 0;
        if (d.kind == DebugRecord::Circle && c == 2) o.uv(static_cast<std::uint32_t>(std::max(0, v)));
        else o.sv(v);
      }
      if (d.kind == DebugRecord::TextAt || d.kind == DebugRecord::Text) o.str(d.text);
    }
    section(body, kDebug, kNoObject, o);
  }
  if (!r.decisions.empty()) section(body, kDecisions, kNoObject, decisions_payload(r.decisions));
  std::string out(kMagic, 4);
  out.push_back(static_cast<char>(kReplayVersion));
  out.push_back(opt.compress ? 1 : 0);
  out.push_back(0);
  out.push_back(0);
  out += opt.compress ? detail::gzip(body.b, opt.level) : body.b;
  return out;
}

// Reads section 0x41 (§5.1); false when it is truncated or refers to a name it does not have.
bool read_decisions(In& s, std::vector<ReplayDecision>& out) {
  std::vector<std::string> names;
  const std::uint32_t nn = s.uv();
  if (s.bad || nn > s.d.size()) return false;
  for (std::uint32_t i = 0; i < nn && !s.bad; ++i) names.push_back(s.str());
  const auto name = [&]() -> std::string {
    const std::uint32_t k = s.uv();
    if (k >= names.size()) {
      s.bad = true;
      return {};
    }
    return names[k];
  };
  const auto state = [&]() {
    ReplayDecisionState st;
    st.tactic = name();
    st.x = s.sv();
    st.y = s.sv();
    st.value = s.sv();
    return st;
  };
  const auto candidate = [&]() {
    ReplayDecisionCandidate c;
    c.kind = name();
    c.x = s.sv();
    c.y = s.sv();
    c.rating = s.sv();
    c.receiver = s.uv();
    c.depth = s.uv();
    c.state = state();
    return c;
  };
  // Each entry takes at least one byte, so a count beyond the bytes left is corrupt.
  const auto count = [&]() {
    const std::uint32_t c = s.uv();
    if (c > s.d.size() - std::min(s.p, s.d.size())) s.bad = true;
    return s.bad ? 0u : c;
  };
  const std::uint32_t n = count();
  std::uint32_t frame = 0;
  for (std::uint32_t m = 0; m < n && !s.bad; ++m) {
    ReplayDecision d;
    frame += s.uv();
    d.frame = frame;
    d.object = static_cast<std::uint8_t>(s.u8());
    d.role = name();
    d.nodes = s.uv();
    d.chosen = candidate();
    const std::uint32_t nt = count();
    for (std::uint32_t i = 0; i < nt && !s.bad; ++i) d.top.push_back(candidate());
    const std::uint32_t ns = count();
    for (std::uint32_t i = 0; i < ns && !s.bad; ++i) d.states.push_back(state());
    if (!s.bad) out.push_back(std::move(d));
  }
  return !s.bad;
}

Result<Replay> decode_replay(std::string_view bytes) {
  const std::string where = "replay";
  if (bytes.size() < 8 || bytes.substr(0, 4) != std::string_view(kMagic, 4))
    return fail(where, 0, "not a gliders replay (magic GLRP missing)");
  if (static_cast<unsigned char>(bytes[4]) != kReplayVersion)
    return fail(where, 4, "unsupported replay version " + std::to_string(static_cast<unsigned char>(bytes[4])));
  const auto comp = static_cast<unsigned char>(bytes[5]);
  std::string inflated;
  std::string_view data = bytes.substr(8);
  if (comp == 1) {
    auto r = detail::gunzip(data, where);
    if (!r) return fail(where, 8 + r.error().offset, r.error().what);
    inflated = std::move(*r);
    data = inflated;
  } else if (comp != 0) {
    return fail(where, 5, "unknown compression " + std::to_string(comp));
  }
  In in{data};
  const std::string header_text = in.str();
  if (in.bad) return fail("replay body", 0, "truncated header");
  const json h = json::parse(header_text, nullptr, false);
  if (h.is_discarded() || !h.is_object() || !h.contains("frames") || !h["frames"].is_number_unsigned())
    return fail("replay body", 0, "bad header JSON");
  const std::size_t n = h["frames"].get<std::size_t>();
  if (n > data.size()) return fail("replay body", 0, "frame count larger than the data");  // ≥1 byte per frame
  Replay r;
  if (h.contains("teams") && h["teams"].is_object()) {
    const json& t = h["teams"];
    if (t.contains("l") && t["l"].is_string()) r.team_l = t["l"].get<std::string>();
    if (t.contains("r") && t["r"].is_string()) r.team_r = t["r"].get<std::string>();
  }
  json extra = json::object();
  for (auto it = h.begin(); it != h.end(); ++it)
    if (it.key() != "format" && it.key() != "version" && it.key() != "frames" && it.key() != "teams")
      extra[it.key()] = it.value();
  r.header_extra_json = dump(extra);
  r.frames.resize(n);
  bool have_cycles = false;
  while (!in.done()) {
    const std::size_t at = in.p;
    const std::uint32_t tag = in.u8();
    const std::uint32_t obj = in.u8();
    const std::uint32_t len = in.uv();
    if (in.bad || len > data.size() - in.p) return fail("replay body", at, "truncated section header");
    In s{data.substr(in.p, len)};
    in.p += len;
    const auto bad = [&](const char* what) {
      return fail("replay body", at, fmt::format("section {:#04x}/{}: {}", tag, obj, what));
    };
    const bool player = obj >= 1 && obj <= 22;
    const std::size_t k = player ? obj - 1 : 0;
    switch (tag) {
      case kCycles: {
        std::int32_t c = 0;
        for (std::size_t i = 0; i < n; ++i) {
          // Modular like the encoder's 32-bit deltas (no signed overflow on hostile input).
          c = static_cast<std::int32_t>(static_cast<std::uint32_t>(c) + static_cast<std::uint32_t>(s.sv()));
          r.frames[i].cycle = c;
        }
        if (s.bad) return bad("truncated");
        have_cycles = true;
        break;
      }
      case kPlayModes:
      case kScores:
      case kState:
      case kType:
      case kView:
      case kFocus:
      case kPoint: {
        if (tag >= kX && !player) return bad("not a player object");
        std::vector<bool> set(n, false);
        std::vector<ReplayPlayer> pv(n);
        std::vector<std::array<int, 3>> gv(n);
        const bool ok = read_changes(s, n, [&](In& v, std::size_t f) {
          set[f] = true;
          switch (tag) {
            case kPlayModes: gv[f][0] = static_cast<int>(v.u8()); break;
            case kScores:
              gv[f][0] = static_cast<int>(v.uv());
              gv[f][1] = static_cast<int>(v.uv());
              break;
            case kState: pv[f].state = v.uv(); break;
            case kType: pv[f].type = v.uv(); break;
            case kView: pv[f].view = v.uv(); break;
            case kFocus: pv[f].focus = v.uv(); break;
            case kPoint:
              pv[f].pointing = v.u8() != 0;
              if (pv[f].pointing) {
                pv[f].point_x = v.sv();
                pv[f].point_y = v.sv();
              }
              break;
            default: break;
          }
        });
        if (!ok) return bad("bad change list");
        if (tag < kX) {
          fill_forward(gv, set, std::array<int, 3>{0, 0, 0});
          for (std::size_t i = 0; i < n; ++i) {
            if (tag == kPlayModes) r.frames[i].playmode = gv[i][0];
            else {
              r.frames[i].score_l = gv[i][0];
              r.frames[i].score_r = gv[i][1];
            }
          }
        } else {
          fill_forward(pv, set, ReplayPlayer{});
          for (std::size_t i = 0; i < n; ++i) {
            ReplayPlayer& p = r.frames[i].players[k];
            switch (tag) {
              case kState: p.state = pv[i].state; break;
              case kType: p.type = pv[i].type; break;
              case kView: p.view = pv[i].view; break;
              case kFocus: p.focus = pv[i].focus; break;
              default:
                p.pointing = pv[i].pointing;
                p.point_x = pv[i].point_x;
                p.point_y = pv[i].point_y;
                break;
            }
          }
        }
        break;
      }
      case kMessages: {
        const std::uint32_t count = s.uv();
        std::uint32_t frame = 0;
        for (std::uint32_t m = 0; m < count && !s.bad; ++m) {
          frame += s.uv();
          ReplayMessage msg;
          msg.frame = frame;
          msg.board = s.uv();
          msg.text = s.str();
          if (frame >= n) return bad("message after the last frame");
          r.messages.push_back(std::move(msg));
        }
        if (s.bad) return bad("truncated");
        break;
      }
      case kX:
      case kY: {
        if (obj > 22) return bad("bad object");
        std::int64_t q1 = 0, q2 = 0;  // q(i-1), q(i-2)
        for (std::size_t i = 0; i < n; ++i) {
          const std::int64_t pred = i == 0 ? 0 : i == 1 ? q1 : 2 * q1 - q2;
          const auto v = static_cast<std::int32_t>(pred + s.sv());
          q2 = q1;
          q1 = v;
          ReplayFrame& f = r.frames[i];
          if (obj == 0) (tag == kX ? f.ball_x : f.ball_y) = v;
          else (tag == kX ? f.players[k].x : f.players[k].y) = v;
        }
        if (s.bad) return bad("truncated");
        break;
      }
      case kBody:
      case kStamina: {
        if (!player) return bad("not a player object");
        std::int64_t v = 0;
        for (std::size_t i = 0; i < n; ++i) {
          v = tag == kBody ? replay_wrap180(v + s.sv()) : v + s.sv();
          (tag == kBody ? r.frames[i].players[k].body : r.frames[i].players[k].stamina) = static_cast<std::int32_t>(v);
        }
        if (s.bad) return bad("truncated");
        break;
      }
      case kNeck: {
        if (!player) return bad("not a player object");
        if (s.d.size() < n) return bad("truncated");
        for (std::size_t i = 0; i < n; ++i)
          r.frames[i].players[k].neck = static_cast<std::int8_t>(static_cast<unsigned char>(s.d[i]));
        break;
      }
      case kDebug: {
        const std::uint32_t count = s.uv();
        std::uint32_t frame = 0;
        for (std::uint32_t m = 0; m < count && !s.bad; ++m) {
          DebugRecord d;
          frame += s.uv();
          d.frame = frame;
          d.object = static_cast<std::uint8_t>(s.u8());
          const std::uint32_t kind = s.u8();
          if (kind < 1 || kind > 5) break;  // unknown kind: the rest of the section is skipped
          d.kind = static_cast<DebugRecord::Kind>(kind);
          d.colour = s.uv();
          const std::size_t nc = kind == 1 ? 2 : kind == 2 ? 4 : kind == 3 ? 3 : kind == 4 ? 2 : 0;
          for (std::size_t c = 0; c < nc; ++c)
            d.coords.push_back(kind == 3 && c == 2 ? static_cast<std::int32_t>(s.uv()) : s.sv());
          if (kind >= 4) d.text = s.str();
          if (s.bad) break;
          r.debug.push_back(std::move(d));
        }
        if (s.bad) return bad("truncated");
        break;
      }
      case kDecisions:
        if (!read_decisions(s, r.decisions)) return bad("truncated or bad name index");
        break;
      default: break;  // unknown section: skipped (extension mechanism)
    }
  }
  if (!have_cycles && n > 0) return fail("replay body", data.size(), "no CYCLES section");
  for (std::size_t i = 1; i < n; ++i)
    r.frames[i].stoppage = r.frames[i].cycle == r.frames[i - 1].cycle ? r.frames[i - 1].stoppage + 1 : 0;
  return r;
}

std::string replay_to_text(const Replay& r) {
  std::string s = fmt::format("replay v{} teams {} vs {}, {} frames\nheader {}\n", kReplayVersion, r.team_l, r.team_r,
                              r.frames.size(), r.header_extra_json);
  std::size_t m = 0;
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const ReplayFrame& f = r.frames[i];
    for (; m < r.messages.size() && r.messages[m].frame <= i; ++m)
      s += fmt::format("msg {} board {} \"{}\"\n", r.messages[m].frame, r.messages[m].board, r.messages[m].text);
    s += fmt::format("frame {} cycle {} stop {} mode {} score {}-{} ball {:.2f} {:.2f}", i, f.cycle, f.stoppage,
                     playmode_name(f.playmode), f.score_l, f.score_r, f.ball_x / 100.0, f.ball_y / 100.0);
    for (std::size_t k = 0; k < 22; ++k) {
      const ReplayPlayer& p = f.players[k];
      s += fmt::format(" | {}{} {:.2f} {:.2f} b{} n{} s{} st{:#x} t{} v{}{}", k < 11 ? 'l' : 'r', k % 11 + 1,
                       p.x / 100.0, p.y / 100.0, p.body, p.neck, p.stamina, p.state, p.type, p.view / 2,
                       (p.view & 1) ? 'h' : 'l');
      if (p.pointing) s += fmt::format(" pt{:.2f},{:.2f}", p.point_x / 100.0, p.point_y / 100.0);
      if (p.focus) s += fmt::format(" f{}", p.focus);
    }
    s += '\n';
  }
  for (const DebugRecord& d : r.debug) {
    s += fmt::format("debug frame {} obj {} kind {} colour {:06x}", d.frame, d.object, static_cast<int>(d.kind), d.colour);
    for (std::int32_t c : d.coords) s += fmt::format(" {}", c);
    if (!d.text.empty()) s += fmt::format(" \"{}\"", d.text);
    s += '\n';
  }
  for (const ReplayDecision& d : r.decisions) {
    s += fmt::format("decision frame {} obj {} {} nodes {} chosen {} {:.2f} {:.2f} r{:.3f} {}", d.frame, d.object,
                     d.role, d.nodes, d.chosen.kind, d.chosen.x / 100.0, d.chosen.y / 100.0, d.chosen.rating / 1000.0,
                     d.chosen.state.tactic);
    for (const auto& c : d.top) s += fmt::format(" | {} {:.2f} {:.2f} r{:.3f}", c.kind, c.x / 100.0, c.y / 100.0, c.rating / 1000.0);
    for (const auto& st : d.states) s += fmt::format(" | state {} {:.2f} {:.2f}", st.tactic, st.x / 100.0, st.y / 100.0);
    s += '\n';
  }
  return s;
}

Result<void> convert_rcg_to_replay(const std::string& in, const std::string& out, const std::string& decisions,
                                   std::vector<Error>* warnings) {
  auto g = read_rcg(in);
  if (!g) return tl::unexpected(g.error());
  // The reader's warnings (e.g. a log cut by a crash) name their own place: file and offset.
  if (warnings)
    for (const std::string& w : g->warnings) warnings->push_back(Error{"", 0, w});
  const auto slash = in.find_last_of('/');
  const std::string name = slash == std::string::npos ? in : in.substr(slash + 1);
  Replay replay = make_replay(*g, name);
  const std::string source = decisions.empty() ? decision_logs_next_to(in) : decisions;
  if (!source.empty()) {
    DecisionLogRead d = read_decision_logs(source);
    attach_decisions(replay, d.records);
    if (warnings) warnings->insert(warnings->end(), d.errors.begin(), d.errors.end());
  }
  return detail::write_file(out, encode_replay(replay));
}

}  // namespace gliders::log
