// Readers of the binary game logs: v1 (dispinfo_t records, no header), v2 ("ULG" 2) and v3
// ("ULG" 3). All integers are big-endian. The C structs the server wrote have natural
// alignment, so padding bytes are part of the layout: showinfo_t 316 bytes, dispinfo_t 2052,
// short_showinfo_t2 1428 (player_t 64), server_params_t 396, player_params_t 132,
// player_type_t 88. Coordinates are scaled by 16 (v1/v2) or 65536 (v3); v3 angles are radians.
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "gliders/core/numfmt.h"
#include "gliders/log/binary_layout.h"
#include "internal.h"

namespace gliders::log::detail {
namespace {

constexpr double kScale1 = 16.0;
constexpr double kScale2 = 65536.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;

enum : int { kNoInfo = 0, kShow = 1, kMsg = 2, kDraw = 3, kBlank = 4, kPlayMode = 5, kTeam = 6,
             kPlayerType = 7, kServerParam = 8, kPlayerParam = 9 };

constexpr std::size_t kTeamSize = 18;        // char name[16], Int16 score
constexpr std::size_t kShowInfoSize = 316;   // pmode, pad, team[2], pos_t[23], time
constexpr std::size_t kDispInfoSize = 2052;  // mode + union (msginfo_t is the largest: 2050)
constexpr std::size_t kDrawInfoSize = 74;
constexpr std::size_t kPlayerTSize = 64;
constexpr std::size_t kShortShow2Size = 1428;  // ball_t 16 + 22 player_t + time + 2 pad

struct Cursor {
  std::string_view d;
  std::size_t base = 0;  // offset of d[0] in the file
  std::size_t end = std::string_view::npos;  // no record starts at or after it
  bool more(std::size_t off) const { return off < d.size() && off < end; }
  bool has(std::size_t off, std::size_t n) const { return off + n <= d.size(); }
  std::int16_t s16(std::size_t off) const {
    return static_cast<std::int16_t>((static_cast<unsigned char>(d[off]) << 8) | static_cast<unsigned char>(d[off + 1]));
  }
  std::int32_t s32(std::size_t off) const {
    const auto b = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(d[off + i])); };
    return static_cast<std::int32_t>((b(0) << 24) | (b(1) << 16) | (b(2) << 8) | b(3));
  }
  std::string cstr(std::size_t off, std::size_t max) const {
    std::string_view s = d.substr(off, max);
    const auto z = s.find('\0');
    return std::string(z == std::string_view::npos ? s : s.substr(0, z));
  }
};

using binary::Field;
using binary::layout;
using binary::player_param_fields;
using binary::player_type_fields;
using binary::server_param_fields;

ParamRecord decode_params(const Cursor& c, std::size_t at, const std::vector<Field>& fields,
                          const std::vector<std::size_t>& offsets) {
  ParamRecord r;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const Field& f = fields[i];
    std::string v;
    if (f.type == 's') {
      append_num(v, static_cast<int>(c.s16(at + offsets[i])));
    } else if (f.type == 'r') {
      append_num(v, static_cast<int>(c.s32(at + offsets[i])));
    } else {
      append_num(v, c.s32(at + offsets[i]) / kScale2);
    }
    r.values.emplace_back(f.name, std::move(v));
  }
  return r;
}

void set_side_unum(Player& p, std::size_t index) {
  p.side = index < 11 ? 'l' : 'r';
  p.unum = static_cast<int>(index % 11) + 1;
}

// pos_t: enable, side, unum, angle (degrees), x, y (×16).
void decode_pos_t(const Cursor& c, std::size_t at, Frame& f) {
  f.ball.x = c.s16(at + 8) / kScale1;
  f.ball.y = c.s16(at + 10) / kScale1;
  for (std::size_t i = 0; i < 22; ++i) {
    const std::size_t o = at + 12 * (i + 1);
    Player& p = f.players[i];
    set_side_unum(p, i);
    const int side = c.s16(o + 2), unum = c.s16(o + 4);
    // Trust the record's own side/unum when they make sense (they always do in real logs).
    if ((side == 1 || side == -1) && unum >= 1 && unum <= 11) {
      const std::size_t slot = (side == -1 ? 11u : 0u) + static_cast<std::size_t>(unum - 1);
      if (slot != i) {
        Player& q = f.players[slot];
        set_side_unum(q, slot);
        q.state = static_cast<std::uint16_t>(c.s16(o));
        q.body = c.s16(o + 6);
        q.x = c.s16(o + 8) / kScale1;
        q.y = c.s16(o + 10) / kScale1;
        continue;
      }
    }
    p.state = static_cast<std::uint16_t>(c.s16(o));
    p.body = c.s16(o + 6);
    p.x = c.s16(o + 8) / kScale1;
    p.y = c.s16(o + 10) / kScale1;
  }
}

TeamRecord decode_teams(const Cursor& c, std::size_t at, int cycle) {
  TeamRecord t;
  t.cycle = cycle;
  t.name_l = c.cstr(at, 16);
  t.score_l = c.s16(at + 16);
  t.name_r = c.cstr(at + kTeamSize, 16);
  t.score_r = c.s16(at + kTeamSize + 16);
  if (t.name_l.empty()) t.name_l = "null";
  if (t.name_r.empty()) t.name_r = "null";
  return t;
}

// State shared by the three readers: records without a time of their own (binary playmode,
// team and msg records) take the cycle of the next show (as text logs write it).
struct Builder {
  Game& g;
  FrameTracker t;
  std::vector<RecordRef> pending;
  std::string last_team_key;
  int last_pmode = -1;

  explicit Builder(Game& game) : g(game) {}

  void fix_pending(int cycle) {
    for (const RecordRef& r : pending) {
      if (r.kind == RecordKind::PlayMode) g.playmodes[r.index].cycle = cycle;
      if (r.kind == RecordKind::Team) g.teams[r.index].cycle = cycle;
      if (r.kind == RecordKind::Msg) g.msgs[r.index].cycle = cycle;
    }
    pending.clear();
  }
  void playmode(int id) {
    PlayModeRecord r;
    r.mode = id;
    r.name = std::string(playmode_name(id));
    add_playmode(g, t, std::move(r));
    pending.push_back(g.order.back());
    last_pmode = id;
  }
  void team(TeamRecord r) {
    last_team_key = r.name_l + '\n' + r.name_r + '\n' + std::to_string(r.score_l) + ':' + std::to_string(r.score_r);
    add_team(g, t, std::move(r));
    pending.push_back(g.order.back());
  }
  void msg(int board, std::string text) {
    MsgRecord m;
    m.board = board;
    m.text = std::move(text);
    add_msg(g, std::move(m));
    pending.push_back(g.order.back());
  }
  // v1/v2 shows carry mode and teams: turn changes into records before the show.
  void show_with_header(Frame f, int pmode, TeamRecord team_rec) {
    if (pmode != last_pmode) playmode(pmode);
    const std::string key = team_rec.name_l + '\n' + team_rec.name_r + '\n' + std::to_string(team_rec.score_l) +
                            ':' + std::to_string(team_rec.score_r);
    if (key != last_team_key) team(std::move(team_rec));
    show(std::move(f));
  }
  void show(Frame f) {
    fix_pending(f.cycle);
    add_frame(g, t, std::move(f));
  }
  void finish() {
    if (!g.frames.empty()) fix_pending(g.frames.back().cycle);
    pending.clear();
  }
};

Frame decode_showinfo(const Cursor& c, std::size_t at, int& pmode, TeamRecord& teams) {
  Frame f;
  pmode = static_cast<unsigned char>(c.d[at]);
  f.cycle = c.s16(at + 314);
  teams = decode_teams(c, at + 2, f.cycle);
  decode_pos_t(c, at + 38, f);
  return f;
}

void read_v1(const Cursor& c, std::string_view where, ReadOutcome& out) {
  Builder b(out.game);
  std::size_t off = 0;
  for (; off + kDispInfoSize <= c.d.size() && c.more(off); off += kDispInfoSize) {
    const int mode = c.s16(off);
    if (mode == kShow) {
      int pm = 0;
      TeamRecord t;
      Frame f = decode_showinfo(c, off + 2, pm, t);
      b.show_with_header(std::move(f), pm, std::move(t));
    } else if (mode == kMsg) {
      b.msg(c.s16(off + 2), c.cstr(off + 4, 2048));
    } else if (mode == kDraw || mode == kBlank || mode == kNoInfo) {
      // drawing records and fillers: nothing to keep
    } else {
      out.game.warnings.push_back(std::string(where) + ":" + std::to_string(off) + ": unknown dispinfo mode " +
                                  std::to_string(mode) + ", record skipped");
    }
  }
  b.finish();
  if (c.more(off))
    out.error = Error{std::string(where), off,
                      "truncated dispinfo record (" + std::to_string(c.d.size() - off) + " of 2052 bytes)"};
}

void read_v2_v3(const Cursor& c, int version, std::string_view where, ReadOutcome& out) {
  Game& g = out.game;
  Builder b(g);
  std::vector<std::size_t> sp_off, pp_off, pt_off;
  const std::size_t sp_size = layout(server_param_fields(), sp_off, binary::kServerParamTailLongs, binary::kServerParamTailShorts);
  const std::size_t pp_size = layout(player_param_fields(), pp_off, binary::kPlayerParamTailLongs, binary::kPlayerParamTailShorts);
  const std::size_t pt_size = layout(player_type_fields(), pt_off, binary::kPlayerTypeTailLongs, binary::kPlayerTypeTailShorts);
  std::size_t off = 4;
  const auto truncated = [&](std::size_t at, const char* what) {
    out.error = Error{std::string(where), at, std::string("truncated ") + what + " record"};
  };
  while (c.more(off)) {
    const std::size_t rec = off;
    if (!c.has(off, 2)) {
      truncated(rec, "mode");
      break;
    }
    const int mode = c.s16(off);
    off += 2;
    if (mode == kNoInfo) continue;
    if (mode == kShow && version == 2) {
      if (!c.has(off, kShowInfoSize)) { truncated(rec, "show"); break; }
      int pm = 0;
      TeamRecord t;
      Frame f = decode_showinfo(c, off, pm, t);
      b.show_with_header(std::move(f), pm, std::move(t));
      off += kShowInfoSize;
    } else if (mode == kShow) {
      if (!c.has(off, kShortShow2Size)) { truncated(rec, "show"); break; }
      Frame f;
      f.ball.x = c.s32(off) / kScale2;
      f.ball.y = c.s32(off + 4) / kScale2;
      f.ball.vx = c.s32(off + 8) / kScale2;
      f.ball.vy = c.s32(off + 12) / kScale2;
      for (std::size_t i = 0; i < 22; ++i) {
        const std::size_t o = off + 16 + kPlayerTSize * i;
        Player& p = f.players[i];
        set_side_unum(p, i);
        p.state = static_cast<std::uint16_t>(c.s16(o));
        p.type = c.s16(o + 2);
        p.x = c.s32(o + 4) / kScale2;
        p.y = c.s32(o + 8) / kScale2;
        p.vx = c.s32(o + 12) / kScale2;
        p.vy = c.s32(o + 16) / kScale2;
        p.body = c.s32(o + 20) / kScale2 * kRadToDeg;
        p.neck = c.s32(o + 24) / kScale2 * kRadToDeg;
        p.view_width = c.s32(o + 28) / kScale2 * kRadToDeg;
        p.view_quality = c.s16(o + 32) ? 'h' : 'l';
        p.stamina = c.s32(o + 36) / kScale2;
        p.effort = c.s32(o + 40) / kScale2;
        p.recovery = c.s32(o + 44) / kScale2;
        p.counters.kick = static_cast<std::uint16_t>(c.s16(o + 48));
        p.counters.dash = static_cast<std::uint16_t>(c.s16(o + 50));
        p.counters.turn = static_cast<std::uint16_t>(c.s16(o + 52));
        p.counters.say = static_cast<std::uint16_t>(c.s16(o + 54));
        p.counters.turn_neck = static_cast<std::uint16_t>(c.s16(o + 56));
        p.counters.catch_ = static_cast<std::uint16_t>(c.s16(o + 58));
        p.counters.move = static_cast<std::uint16_t>(c.s16(o + 60));
        p.counters.change_view = static_cast<std::uint16_t>(c.s16(o + 62));
      }
      f.cycle = c.s16(off + 16 + kPlayerTSize * 22);
      b.show(std::move(f));
      off += kShortShow2Size;
    } else if (mode == kMsg) {
      if (!c.has(off, 4)) { truncated(rec, "msg"); break; }
      const int board = c.s16(off);
      const int len = c.s16(off + 2);
      if (len < 0 || !c.has(off + 4, static_cast<std::size_t>(len))) { truncated(rec, "msg"); break; }
      b.msg(board, c.cstr(off + 4, static_cast<std::size_t>(len)));
      off += 4 + static_cast<std::size_t>(len);
    } else if (mode == kDraw && version == 2) {
      if (!c.has(off, kDrawInfoSize)) { truncated(rec, "draw"); break; }
      off += kDrawInfoSize;
    } else if (mode == kPlayMode && version == 3) {
      if (!c.has(off, 1)) { truncated(rec, "playmode"); break; }
      b.playmode(static_cast<unsigned char>(c.d[off]));
      off += 1;
    } else if (mode == kTeam && version == 3) {
      if (!c.has(off, 2 * kTeamSize)) { truncated(rec, "team"); break; }
      b.team(decode_teams(c, off, g.frames.empty() ? 0 : g.frames.back().cycle));
      off += 2 * kTeamSize;
    } else if (mode == kServerParam && version == 3) {
      if (!c.has(off, sp_size)) { truncated(rec, "server_param"); break; }
      g.server_param = decode_params(c, off, server_param_fields(), sp_off);
      g.order.push_back({RecordKind::ServerParam, 0});
      off += sp_size;
    } else if (mode == kPlayerParam && version == 3) {
      if (!c.has(off, pp_size)) { truncated(rec, "player_param"); break; }
      g.player_param = decode_params(c, off, player_param_fields(), pp_off);
      g.order.push_back({RecordKind::PlayerParam, 0});
      off += pp_size;
    } else if (mode == kPlayerType && version == 3) {
      if (!c.has(off, pt_size)) { truncated(rec, "player_type"); break; }
      g.order.push_back({RecordKind::PlayerType, static_cast<std::uint32_t>(g.player_types.size())});
      g.player_types.push_back(decode_params(c, off, player_type_fields(), pt_off));
      off += pt_size;
    } else {
      // The record length is unknown, so nothing after it can be read.
      out.error = Error{std::string(where), rec, "unknown record mode " + std::to_string(mode)};
      break;
    }
  }
  b.finish();
}

}  // namespace

void read_binary(std::string_view data, Format format, std::string_view where, ReadOutcome& out,
                 std::size_t records_end) {
  Cursor c{data, 0, records_end};
  switch (format) {
    case Format::V1:
      out.game.version = 1;
      read_v1(c, where, out);
      break;
    case Format::V2:
      out.game.version = 2;
      read_v2_v3(c, 2, where, out);
      break;
    default:
      out.game.version = 3;
      read_v2_v3(c, 3, where, out);
      break;
  }
}

}  // namespace gliders::log::detail

namespace gliders::log::binary {

// server_params_t of rcssserver's v3 log, in struct order. Names are the server's parameter
// names where the struct member has a plain counterpart.
const std::vector<Field>& server_param_fields() {
  static const std::vector<Field> f = {
      {"goal_width", 'i'}, {"inertia_moment", 'i'}, {"player_size", 'i'}, {"player_decay", 'i'},
      {"player_rand", 'i'}, {"player_weight", 'i'}, {"player_speed_max", 'i'}, {"player_accel_max", 'i'},
      {"stamina_max", 'i'}, {"stamina_inc_max", 'i'}, {"recover_init", 'i'}, {"recover_dec_thr", 'i'},
      {"recover_min", 'i'}, {"recover_dec", 'i'}, {"effort_init", 'i'}, {"effort_dec_thr", 'i'},
      {"effort_min", 'i'}, {"effort_dec", 'i'}, {"effort_inc_thr", 'i'}, {"effort_inc", 'i'},
      {"kick_rand", 'i'}, {"team_actuator_noise", 's'}, {"prand_factor_l", 'i'}, {"prand_factor_r", 'i'},
      {"kick_rand_factor_l", 'i'}, {"kick_rand_factor_r", 'i'}, {"ball_size", 'i'}, {"ball_decay", 'i'},
      {"ball_rand", 'i'}, {"ball_weight", 'i'}, {"ball_speed_max", 'i'}, {"ball_accel_max", 'i'},
      {"dash_power_rate", 'i'}, {"kick_power_rate", 'i'}, {"kickable_margin", 'i'}, {"control_radius", 'i'},
      {"control_radius_width", 'i'}, {"maxpower", 'i'}, {"minpower", 'i'}, {"maxmoment", 'i'},
      {"minmoment", 'i'}, {"maxneckmoment", 'i'}, {"minneckmoment", 'i'}, {"maxneckang", 'i'},
      {"minneckang", 'i'}, {"visible_angle", 'i'}, {"visible_distance", 'i'}, {"wind_dir", 'i'},
      {"wind_force", 'i'}, {"wind_ang", 'i'}, {"wind_rand", 'i'}, {"kickable_area", 'i'},
      {"catchable_area_l", 'i'}, {"catchable_area_w", 'i'}, {"catch_probability", 'i'},
      {"goalie_max_moves", 's'}, {"ckick_margin", 'i'}, {"offside_active_area_size", 'i'},
      {"wind_none", 's'}, {"wind_random", 's'}, {"say_coach_cnt_max", 's'}, {"say_coach_msg_size", 's'},
      {"clang_win_size", 's'}, {"clang_define_win", 's'}, {"clang_meta_win", 's'}, {"clang_advice_win", 's'},
      {"clang_info_win", 's'}, {"clang_mess_delay", 's'}, {"clang_mess_per_cycle", 's'}, {"half_time", 's'},
      {"simulator_step", 's'}, {"send_step", 's'}, {"recv_step", 's'}, {"sense_body_step", 's'},
      {"lcm_step", 's'}, {"say_msg_size", 's'}, {"hear_max", 's'}, {"hear_inc", 's'},
      {"hear_decay", 's'}, {"catch_ban_cycle", 's'}, {"slow_down_factor", 's'}, {"use_offside", 's'},
      {"forbid_kick_off_offside", 's'}, {"offside_kick_margin", 'i'}, {"audio_cut_dist", 'i'},
      {"quantize_step", 'i'}, {"quantize_step_l", 'i'}, {"quantize_step_dir", 'i'},
      {"quantize_step_dist_team_l", 'i'}, {"quantize_step_dist_team_r", 'i'},
      {"quantize_step_dist_l_team_l", 'i'}, {"quantize_step_dist_l_team_r", 'i'},
      {"quantize_step_dir_team_l", 'i'}, {"quantize_step_dir_team_r", 'i'}, {"coach", 's'},
      {"coach_w_referee", 's'}, {"old_coach_hear", 's'}, {"send_vi_step", 's'},
      {"slowness_on_top_for_left_team", 'i'}, {"slowness_on_top_for_right_team", 'i'},
      {"keepaway_length", 'i'}, {"keepaway_width", 'i'}, {"ball_stuck_area", 'i'},
      {"max_tackle_power", 'i'}, {"max_back_tackle_power", 'i'}, {"tackle_dist", 'i'},
      {"tackle_back_dist", 'i'}, {"tackle_width", 'i'}, {"start_goal_l", 's'}, {"start_goal_r", 's'},
      {"fullstate_l", 's'}, {"fullstate_r", 's'}, {"drop_ball_time", 's'}, {"synch_mode", 's'},
      {"synch_offset", 's'}, {"synch_micro_sleep", 's'}, {"point_to_ban", 's'}, {"point_to_duration", 's'},
  };
  return f;
}

const std::vector<Field>& player_param_fields() {
  static const std::vector<Field> f = {
      {"player_types", 's'}, {"subs_max", 's'}, {"pt_max", 's'},
      {"player_speed_max_delta_min", 'i'}, {"player_speed_max_delta_max", 'i'},
      {"stamina_inc_max_delta_factor", 'i'}, {"player_decay_delta_min", 'i'},
      {"player_decay_delta_max", 'i'}, {"inertia_moment_delta_factor", 'i'},
      {"dash_power_rate_delta_min", 'i'}, {"dash_power_rate_delta_max", 'i'},
      {"player_size_delta_factor", 'i'}, {"kickable_margin_delta_min", 'i'},
      {"kickable_margin_delta_max", 'i'}, {"kick_rand_delta_factor", 'i'},
      {"extra_stamina_delta_min", 'i'}, {"extra_stamina_delta_max", 'i'},
      {"effort_max_delta_factor", 'i'}, {"effort_min_delta_factor", 'i'}, {"random_seed", 'r'},
      {"new_dash_power_rate_delta_min", 'i'}, {"new_dash_power_rate_delta_max", 'i'},
      {"new_stamina_inc_max_delta_factor", 'i'}, {"kick_power_rate_delta_min", 'i'},
      {"kick_power_rate_delta_max", 'i'}, {"foul_detect_probability_delta_factor", 'i'},
      {"catchable_area_l_stretch_min", 'i'}, {"catchable_area_l_stretch_max", 'i'},
      {"sparelong10", 'i'}, {"allow_mult_default_type", 's'},
  };
  return f;
}

const std::vector<Field>& player_type_fields() {
  static const std::vector<Field> f = {
      {"id", 's'}, {"player_speed_max", 'i'}, {"stamina_inc_max", 'i'}, {"player_decay", 'i'},
      {"inertia_moment", 'i'}, {"dash_power_rate", 'i'}, {"player_size", 'i'},
      {"kickable_margin", 'i'}, {"kick_rand", 'i'}, {"extra_stamina", 'i'}, {"effort_max", 'i'},
      {"effort_min", 'i'}, {"kick_power_rate", 'i'}, {"foul_detect_probability", 'i'},
      {"catchable_area_l_stretch", 'i'},
  };
  return f;
}

// Size of a struct made of `fields` followed by `tail_shorts` unnamed Int16 and `tail_longs`
// unnamed Int32, with natural alignment; fills the offset of each field.
std::size_t layout(const std::vector<Field>& fields, std::vector<std::size_t>& offsets, std::size_t tail_longs,
                   std::size_t tail_shorts) {
  std::size_t off = 0;
  offsets.clear();
  for (const Field& f : fields) {
    const std::size_t sz = f.type == 's' ? 2 : 4;
    off = (off + sz - 1) / sz * sz;
    offsets.push_back(off);
    off += sz;
  }
  if (tail_longs) off = (off + 3) / 4 * 4 + 4 * tail_longs;
  off += 2 * tail_shorts;
  return (off + 3) / 4 * 4;  // struct alignment is 4 (it holds Int32 members)
}

}  // namespace gliders::log::binary
