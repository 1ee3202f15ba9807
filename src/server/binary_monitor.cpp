// Binary monitor records (binary_monitor.h). Facts from rcssserver 19 and a recording of it:
// v1 coordinates are rint(x * 16) in Int16; v2 values are Int32 x 65536: shows rint, server
// parameters truncated, player parameters and types (int)(x * 65536 + 0.5); members
// the server leaves unset (spares, the rest of the union) are written as zero here.
#include "gliders/server/binary_monitor.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <variant>

#include "gliders/log/binary_layout.h"

namespace gliders::server::binary_monitor {
namespace {

enum : int { kShowMode = 1, kMsgMode = 2, kPlayerTypeMode = 7, kServerParamMode = 8, kPlayerParamMode = 9 };
constexpr double kScale1 = 16.0, kScale2 = 65536.0;
constexpr double kDegToRad = std::numbers::pi / 180.0;

struct Writer {
  std::string b;
  explicit Writer(std::size_t size) : b(size, '\0') {}
  void s16(std::size_t at, long v) {
    const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(v));
    b[at] = static_cast<char>(u >> 8);
    b[at + 1] = static_cast<char>(u & 0xff);
  }
  void s32(std::size_t at, long long v) {
    const auto u = static_cast<std::uint32_t>(static_cast<std::int32_t>(v));
    for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<char>((u >> (24 - 8 * i)) & 0xff);
  }
  void text(std::size_t at, std::string_view s, std::size_t max) { b.replace(at, std::min(s.size(), max), s.substr(0, max)); }
};

long round16(double x) { return std::lrint(x * kScale1); }
long long fixed_round(double x) { return static_cast<long long>(x * kScale2 + 0.5); }  // roundint
long long fixed_trunc(double x) { return static_cast<long long>(x * kScale2); }
long long fixed_rint(double x) { return std::llrint(x * kScale2); }

// team_t[2]: char name[16], Int16 score (18 bytes each).
void teams_at(Writer& w, std::size_t at, const log::TeamRecord& t) {
  const auto name = [](const std::string& n) { return n == "null" ? std::string() : n; };
  w.text(at, name(t.name_l), 16);
  w.s16(at + 16, t.score_l);
  w.text(at + 18, name(t.name_r), 16);
  w.s16(at + 34, t.score_r);
}

double number(const std::optional<ParamValue>& v) {
  if (!v) return 0.0;
  if (const int* i = std::get_if<int>(&*v)) return *i;
  if (const double* d = std::get_if<double>(&*v)) return *d;
  if (const bool* b = std::get_if<bool>(&*v)) return *b ? 1.0 : 0.0;
  return 0.0;
}

/// server_params_t members without a parameter of their own (ServerParam's derived values).
std::optional<double> derived_server_value(const ServerParams& sp, std::string_view name) {
  if (name == "control_radius_width") return sp.control_radius - sp.player_size;
  if (name == "kickable_area") return sp.kickable_margin + sp.ball_size + sp.player_size;
  if (name == "lcm_step") {
    int l = 1;
    for (int s : {sp.simulator_step, sp.send_step, sp.recv_step, sp.sense_body_step, sp.send_vi_step})
      if (s > 0) l = std::lcm(l, s);
    return l;
  }
  // The per-team quantize steps exist only in NEW_QSTEP builds: the struct carries -1.
  if (name.starts_with("quantize_step_dir") || name.starts_with("quantize_step_dist_")) return -1.0;
  return std::nullopt;
}

template <class Get>
std::string params_record(int mode, const std::vector<log::binary::Field>& fields, std::size_t tail_longs,
                          std::size_t tail_shorts, Get value, bool round) {
  std::vector<std::size_t> off;
  log::binary::layout(fields, off, tail_longs, tail_shorts);
  Writer w(kDispInfoV2Size);
  w.s16(0, mode);
  constexpr std::size_t body = 4;  // Int16 mode, 2 bytes of padding (the union holds Int32s)
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const double v = value(fields[i].name);
    if (fields[i].type == 's') w.s16(body + off[i], std::lrint(v));
    else if (fields[i].type == 'r') w.s32(body + off[i], std::llrint(v));
    else w.s32(body + off[i], round ? fixed_round(v) : fixed_trunc(v));
  }
  return std::move(w.b);
}

}  // namespace

std::string show_v1(const log::Frame& f, int playmode, const log::TeamRecord& teams) {
  // dispinfo_t: Int16 mode; showinfo_t { char pmode; team_t team[2]; pos_t pos[23]; Int16 time; }
  Writer w(kDispInfoV1Size);
  w.s16(0, kShowMode);
  w.b[2] = static_cast<char>(playmode);
  teams_at(w, 4, teams);
  // pos_t: enable, side, unum, angle, x, y; pos[0] is the ball (position only).
  w.s16(40 + 8, round16(f.ball.x));
  w.s16(40 + 10, round16(f.ball.y));
  for (std::size_t i = 0; i < 22; ++i) {
    const log::Player& p = f.players[i];
    const std::size_t o = 40 + 12 * (i + 1);
    w.s16(o, static_cast<long>(p.state & 0xffff));
    w.s16(o + 2, p.side == 'r' ? -1 : 1);
    w.s16(o + 4, p.unum);
    w.s16(o + 6, std::lrint(p.body));
    w.s16(o + 8, round16(p.x));
    w.s16(o + 10, round16(p.y));
  }
  w.s16(40 + 12 * 23, f.cycle);
  return std::move(w.b);
}

std::string show_v2(const log::Frame& f, int playmode, const log::TeamRecord& teams) {
  // dispinfo_t2: Int16 mode, pad; showinfo_t2 { char pmode; team_t team[2]; ball_t ball;
  // player_t pos[22]; Int16 time; }
  Writer w(kDispInfoV2Size);
  w.s16(0, kShowMode);
  constexpr std::size_t s = 4;
  w.b[s] = static_cast<char>(playmode);
  teams_at(w, s + 2, teams);
  const std::size_t ball = s + 40;  // after pmode, pad, 36 bytes of teams: Int32 alignment
  w.s32(ball, fixed_rint(f.ball.x));
  w.s32(ball + 4, fixed_rint(f.ball.y));
  w.s32(ball + 8, fixed_rint(f.ball.vx));
  w.s32(ball + 12, fixed_rint(f.ball.vy));
  for (std::size_t i = 0; i < 22; ++i) {
    const log::Player& p = f.players[i];
    const std::size_t o = ball + 16 + 64 * i;
    w.s16(o, static_cast<long>(p.state & 0xffff));
    w.s16(o + 2, p.type);
    w.s32(o + 4, fixed_rint(p.x));
    w.s32(o + 8, fixed_rint(p.y));
    w.s32(o + 12, fixed_rint(p.vx));
    w.s32(o + 16, fixed_rint(p.vy));
    w.s32(o + 20, fixed_rint(p.body * kDegToRad));
    w.s32(o + 24, fixed_rint(p.neck * kDegToRad));
    w.s32(o + 28, fixed_rint(p.view_width * kDegToRad));
    w.s16(o + 32, p.view_quality == 'l' ? 0 : 1);
    w.s32(o + 36, fixed_rint(p.stamina));
    w.s32(o + 40, fixed_rint(p.effort));
    w.s32(o + 44, fixed_rint(p.recovery));
    const log::Counters& c = p.counters;
    const int counts[8] = {c.kick, c.dash, c.turn, c.say, c.turn_neck, c.catch_, c.move, c.change_view};
    for (std::size_t k = 0; k < 8; ++k) w.s16(o + 48 + 2 * k, counts[k]);
  }
  w.s16(ball + 16 + 64 * 22, f.cycle);
  return std::move(w.b);
}

std::string msg_v1(int board, std::string_view text) {
  Writer w(kDispInfoV1Size);
  w.s16(0, kMsgMode);
  w.s16(2, board);
  w.text(4, text, 2047);
  return std::move(w.b);
}

std::string msg_v2(int board, std::string_view text) {
  Writer w(kDispInfoV2Size);
  w.s16(0, kMsgMode);
  w.s16(4, board);
  w.text(6, text, 2047);
  return std::move(w.b);
}

std::string server_params_v2(const ServerParams& sp) {
  return params_record(
      kServerParamMode, log::binary::server_param_fields(), log::binary::kServerParamTailLongs,
      log::binary::kServerParamTailShorts,
      [&sp](std::string_view name) {
        if (auto d = derived_server_value(sp, name)) return *d;
        return number(sp.get(name));
      },
      false);
}

std::string player_params_v2(const PlayerParams& pp) {
  return params_record(
      kPlayerParamMode, log::binary::player_param_fields(), log::binary::kPlayerParamTailLongs,
      log::binary::kPlayerParamTailShorts, [&pp](std::string_view name) { return number(pp.get(name)); }, true);
}

std::string player_type_v2(const PlayerType& t) {
  return params_record(
      kPlayerTypeMode, log::binary::player_type_fields(), log::binary::kPlayerTypeTailLongs,
      log::binary::kPlayerTypeTailShorts,
      [&t](std::string_view name) -> double {
        if (name == "id") return t.id;
#define GLIDERS_PT_VALUE(field, ver) \
  if (name == #field) return t.field;
        GLIDERS_PLAYER_TYPE_FIELDS(GLIDERS_PT_VALUE)
#undef GLIDERS_PT_VALUE
        return 0.0;
      },
      true);
}

}  // namespace gliders::server::binary_monitor
