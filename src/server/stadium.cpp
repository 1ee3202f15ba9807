// The sans-I/O match orchestration: client registry, the timers' schedule in virtual time
// (spec §1.3/§1.4), the receive phase (§1.5a), the sensor phases (§1.5c), connection handling
// (§8.7, §9, §11) and the rcg/rcl logs (§10).
#include "gliders/server/stadium.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include "gliders/core/player_type.h"
#include "gliders/core/rng.h"
#include "gliders/core/sexp.h"
#include "gliders/log/monitor_json.h"
#include "gliders/log/rcg.h"
#include "gliders/log/rcg_writer.h"
#include "gliders/server/binary_monitor.h"
#include "gliders/server/compression.h"
#include "gliders/server/team_graphic.h"
#include "gliders/sim/referee.h"
#include "gliders/sim/sensors.h"
#include "gliders/sim/simulator.h"

namespace gliders::server {

namespace {

using sim::PlayMode;

std::string_view strip_nul(std::string_view t) {
  while (!t.empty() && (t.back() == '\0' || t.back() == '\n' || t.back() == '\r')) t.remove_suffix(1);
  return t;
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

double normalize_deg(double a) {
  while (a >= 180.0) a -= 360.0;
  while (a < -180.0) a += 360.0;
  return a;
}

/// A log file written as it goes: plain stdio or a zlib gz stream.
class LogFile {
 public:
  bool open(const std::string& path, int level) {
    path_ = path;
    if (level > 0) {
      const std::string mode = "wb" + std::to_string(std::min(level, 9));
      gz_ = gzopen(path.c_str(), mode.c_str());
      return gz_ != nullptr;
    }
    f_ = std::fopen(path.c_str(), "wb");
    return f_ != nullptr;
  }
  bool is_open() const { return f_ != nullptr || gz_ != nullptr; }
  void write(std::string_view s) {
    if (f_) std::fwrite(s.data(), 1, s.size(), f_);
    if (gz_) gzwrite(gz_, s.data(), static_cast<unsigned>(s.size()));
  }
  void line(std::string_view s) {
    write(s);
    write("\n");
  }
  void close() {
    if (f_) std::fclose(f_);
    if (gz_) gzclose(gz_);
    f_ = nullptr;
    gz_ = nullptr;
  }
  const std::string& path() const { return path_; }
  ~LogFile() { close(); }

 private:
  std::FILE* f_ = nullptr;
  gzFile gz_ = nullptr;
  std::string path_;
};

std::string join_dir(const std::string& dir, const std::string& name) {
  if (dir.empty()) return name;
  std::string d = dir;
  if (!d.empty() && d[0] == '~') {
    if (const char* home = std::getenv("HOME")) d = std::string(home) + d.substr(1);
  }
  if (d.back() != '/') d += '/';
  return d + name;
}

bool valid_team_char(char c) {
  return (c >= '+' && c <= '_') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

}  // namespace

struct Conn {
  Endpoint ep = 0;
  ClientKind kind = ClientKind::None;
  int slot = 0;          ///< player index, coach side, monitor ordinal
  double version = 0.0;  ///< protocol version (monitors: monitor protocol)
  bool eye = false;      ///< trainer eye
  bool done = false;     ///< coach/trainer (done) since the last step
  bool gone = false;
  int comp_level = -1;   ///< `(compression N)`: zlib level of both directions, -1 = plain
  team_graphic::Store::Sent sent_tiles;  ///< monitors: the team-graphic tiles sent so far
  std::deque<std::string> inbox;  ///< raw datagrams (still compressed if comp_level >= 0)
};

struct Fresh {
  Endpoint ep;
  ServerPort port;
  std::string text;
};

struct QueuedClang {
  int side;
  int received;
  std::string msg;  ///< the CLang text, e.g. "(freeform \"hi\")"
};

/// The address of the offline coach before it connected: its replies are dropped.
constexpr Endpoint kNowhere = ~Endpoint{0};

struct Stadium::Impl {
  Stadium& s;
  explicit Impl(Stadium& st) : s(st), recv_rng(Rng::derive(st.opts_.seed, "server-receive")) {}

  std::map<Endpoint, Conn> conns;
  std::array<std::optional<Endpoint>, sim::kNumPlayers> player_ep{};
  std::array<bool, sim::kNumPlayers> ever_connected{};
  std::array<std::optional<Endpoint>, 2> coach_ep{};
  std::array<std::string, 2> coach_name{};
  std::optional<Endpoint> trainer_ep;
  std::vector<Endpoint> monitors;
  std::set<Endpoint> websockets;  ///< connections of the WebSocket monitor port (mark_websocket)
  std::vector<Fresh> fresh;
  Rng recv_rng;

  LogFile rcg, rcl;
  int last_mode_written = -1;
  std::optional<log::TeamRecord> last_team;
  bool time_over_written = false;
  std::vector<QueuedClang> clang_queue;
  team_graphic::Store tiles;  ///< the coaches' team graphics (Team::M_graphics)
  std::array<int, 2> freeform_left{};
  int consecutive_missed = 0;
  std::vector<int> awaited_players;
  std::vector<Endpoint> awaited_coaches;
  bool synch_see_sent = false;
  std::int64_t last_step_ms = 0;
  double next_async_vis = 0.0;
  bool closed = false;
  LogPaths paths;

  sim::World& w() { return s.w_; }
  const ServerParams& sp() const { return s.w_.sp; }
  int slow() const { return std::max(1, sp().slow_down_factor); }

  // ---------------------------------------------------------------- sending
  void send(Endpoint ep, std::string text, bool from_shared_port = false) {
    auto it = conns.find(ep);
    const int level = it == conns.end() ? -1 : it->second.comp_level;
    s.outgoing_.push_back(Datagram{ep, std::move(text), from_shared_port, level});
  }
  void send_binary(Endpoint ep, std::string bytes) {
    s.outgoing_.push_back(Datagram{.to = ep, .text = std::move(bytes), .binary = true});
  }
  /// Protocols 1 and 2: dispinfo_t / dispinfo_t2 records (binary_monitor.h).
  static bool binary_monitor(const Conn& c) { return c.kind == ClientKind::Monitor && c.version >= 1 && c.version < 3; }
  /// The next command of `c`'s inbox as text: inflated when the client compresses (an
  /// undecodable datagram is dropped, as rcssserver does), trailing NUL/newline removed.
  bool next_command(Conn& c, std::string& text) {
    while (!c.inbox.empty() && !c.gone) {
      std::string raw = std::move(c.inbox.front());
      c.inbox.pop_front();
      if (c.comp_level >= 0) {
        auto plain = decompress_datagram(raw);
        if (!plain) continue;
        raw = std::move(*plain);
      }
      if (s.opts_.warn_unterminated && !raw.empty() && raw.back() != '\0') warn_unterminated(c);
      text = std::string(strip_nul(raw));
      return true;
    }
    return false;
  }
  /// parseMsg of Player / Coach / Monitor for a datagram without its final NUL.
  void warn_unterminated(const Conn& c) {
    static constexpr const char* kWarning = "(warning message_not_null_terminated)";
    if (c.kind == ClientKind::Monitor) {
      if (c.version >= 2) board_to(c.ep, kWarning);
    } else if (c.version >= 8) {
      send(c.ep, kWarning);
    }
  }
  /// Monitor::sendMsg: a board message to this monitor only.
  void board_to(Endpoint m, const std::string& text) {
    const auto it = conns.find(m);
    if (it != conns.end() && json_monitor(it->second))
      send(m, log::monitor_msg_json(w().time, w().stoppage_time, 1, text));
    else if (it != conns.end() && binary_monitor(it->second))
      send_binary(m, it->second.version < 2 ? binary_monitor::msg_v1(binary_monitor::kMsgBoard, text)
                                            : binary_monitor::msg_v2(binary_monitor::kMsgBoard, text));
    else
      send(m, "(msg " + std::to_string(w().time) + " 1 \"" + text + "\")");
  }
  /// The JSON monitor protocol ((dispinit version -1): rcssserver 19 over UDP, 20 over WebSocket).
  static bool json_monitor(const Conn& c) { return c.kind == ClientKind::Monitor && c.version < 0; }
  void send_player(int index, std::string text) {
    if (index < 0 || index >= sim::kNumPlayers) return;
    if (const auto& ep = player_ep[static_cast<std::size_t>(index)]) send(*ep, std::move(text));
  }
  void send_coach(int side, std::string text) {
    if (side < 0 || side > 1) return;
    if (const auto& ep = coach_ep[static_cast<std::size_t>(side)]) send(*ep, std::move(text));
  }
  void send_all(sim::Deliveries&& d) {
    for (auto& x : d) {
      if (x.to == sim::Delivery::To::Player)
        send_player(x.index, std::move(x.text));
      else
        send_coach(x.index, std::move(x.text));
    }
  }
  void board(const std::string& text) {
    for (Endpoint m : monitors) board_to(m, text);
  }

  // ---------------------------------------------------------------- logs
  void rcl_line(int t, int st, std::string_view text) {
    if (!rcl.is_open()) return;
    std::string line = std::to_string(t) + "," + std::to_string(st) + "\t";
    line += text;
    rcl.line(line);
  }
  std::string sender_name(const Conn& c) const {
    const auto& W = s.w_;
    if (c.kind == ClientKind::Player)
      return W.teams[static_cast<std::size_t>(sim::team_of_side(sim::side_of_index(c.slot)))].name + "_" +
             std::to_string(sim::unum_of_index(c.slot));
    if (c.kind == ClientKind::OnlineCoach) return W.teams[static_cast<std::size_t>(c.slot)].name + "_Coach";
    return "Coach";
  }
  void log_recv(const Conn& c, std::string_view text) {
    rcl_line(w().time, w().stoppage_time, "Recv " + sender_name(c) + ": " + std::string(text));
  }

  void open_logs() {
    const ServerParams& p = sp();
    if (!s.opts_.write_logs) return;
    if (p.game_logging) {
      const std::string name = p.game_log_fixed ? p.game_log_fixed_name + ".rcg" : std::string("incomplete.rcg");
      std::error_code ec;
      std::filesystem::create_directories(p.game_log_dir.empty() ? "." : p.game_log_dir, ec);
      if (rcg.open(join_dir(p.game_log_dir, name), p.game_log_compression)) {
        rcg.line("ULG6");
        rcg.line(server_param_message(w().sp, kLogParamVersion));
        rcg.line(player_param_message(w().pp, kLogParamVersion));
        for (int i = 0; i < w().num_types; ++i)
          rcg.line(player_type_message(w().types[static_cast<std::size_t>(i)], kLogParamVersion));
      }
    }
    if (p.text_logging) {
      const std::string name = p.text_log_fixed ? p.text_log_fixed_name + ".rcl" : std::string("incomplete.rcl");
      std::error_code ec;
      std::filesystem::create_directories(p.text_log_dir.empty() ? "." : p.text_log_dir, ec);
      rcl.open(join_dir(p.text_log_dir, name), p.text_log_compression);
    }
  }

  log::Frame frame() const {
    const sim::World& W = s.w_;
    log::Frame f;
    f.cycle = W.time;
    f.stoppage = W.stoppage_time;
    f.playmode = static_cast<int>(W.mode);
    f.score_l = W.teams[0].score;
    f.score_r = W.teams[1].score;
    f.ball = {sim::quantize(W.ball.pos.x, 0.0001), sim::quantize(W.ball.pos.y, 0.0001),
              sim::quantize(W.ball.vel.x, 0.0001), sim::quantize(W.ball.vel.y, 0.0001)};
    for (int i = 0; i < sim::kNumPlayers; ++i) {
      const sim::Player& p = W.player(i);
      log::Player& q = f.players[static_cast<std::size_t>(i)];
      q.side = p.side == sim::kLeft ? 'l' : 'r';
      q.unum = p.unum;
      q.type = p.type;
      q.state = p.shown_state;
      q.x = sim::quantize(p.pos.x, 0.0001);
      q.y = sim::quantize(p.pos.y, 0.0001);
      q.vx = sim::quantize(p.vel.x, 0.0001);
      q.vy = sim::quantize(p.vel.y, 0.0001);
      q.body = sim::quantize(p.body, 0.001);
      q.neck = sim::quantize(p.neck, 0.001);
      if (p.state != 0 && p.pointing(W.sp.point_to_duration)) {
        q.pointing = true;
        q.point_x = sim::quantize(p.arm_target.x, 0.0001);
        q.point_y = sim::quantize(p.arm_target.y, 0.0001);
      }
      q.view_quality = p.view_quality == sim::ViewQuality::High ? 'h' : 'l';
      q.view_width = ever_connected[static_cast<std::size_t>(i)] ? sim::quantize(sim::view_angle_deg(W, p), 0.001) : 90.0;
      q.has_focus_point = true;
      q.focus_dist = sim::quantize(p.focus_dist, 0.0001);
      q.focus_dir = sim::quantize(p.focus_dir, 0.0001);
      q.stamina = p.stamina;
      q.effort = p.effort;
      q.recovery = p.recovery;
      q.capacity = p.capacity;
      if (p.attention_side != sim::kNeutral && p.attention_unum > 0) {
        q.focus_side = p.attention_side == sim::kLeft ? 'l' : 'r';
        q.focus_unum = p.attention_unum;
      }
      const sim::Counters& c = p.counters;
      q.counters = {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view,
                    c.say, c.tackle, c.pointto, c.attentionto, c.change_focus};
    }
    return f;
  }

  log::TeamRecord team_record() const {
    const sim::World& W = s.w_;
    log::TeamRecord t;
    t.cycle = W.time;
    t.name_l = W.teams[0].name.empty() ? "null" : W.teams[0].name;
    t.name_r = W.teams[1].name.empty() ? "null" : W.teams[1].name;
    t.score_l = W.teams[0].score;
    t.score_r = W.teams[1].score;
    const bool pen = W.teams[0].penalty_score + W.teams[0].penalty_miss + W.teams[1].penalty_score +
                         W.teams[1].penalty_miss > 0;
    if (pen) {
      t.has_penalties = true;
      t.pen_score_l = W.teams[0].penalty_score;
      t.pen_miss_l = W.teams[0].penalty_miss;
      t.pen_score_r = W.teams[1].penalty_score;
      t.pen_miss_r = W.teams[1].penalty_miss;
    }
    return t;
  }
  static bool same_team(const log::TeamRecord& a, const log::TeamRecord& b) {
    return a.name_l == b.name_l && a.name_r == b.name_r && a.score_l == b.score_l && a.score_r == b.score_r &&
           a.pen_score_l == b.pen_score_l && a.pen_miss_l == b.pen_miss_l && a.pen_score_r == b.pen_score_r &&
           a.pen_miss_r == b.pen_miss_r;
  }

  /// §10.1 item 5: the records of one step.
  void write_step_records() {
    const sim::World& W = s.w_;
    const bool write = rcg.is_open() && W.mode != PlayMode::BeforeKickOff &&
                       !(W.mode == PlayMode::TimeOver && time_over_written);
    const log::Frame f = frame();
    if (write) {
      if (W.mode == PlayMode::TimeOver) time_over_written = true;
      if (static_cast<int>(W.mode) != last_mode_written) {
        log::PlayModeRecord r;
        r.cycle = W.time;
        r.mode = static_cast<int>(W.mode);
        r.name = std::string(sim::play_mode_name(W.mode));
        rcg.line(log::format_playmode(r));
        last_mode_written = r.mode;
      }
      const log::TeamRecord t = team_record();
      if (!last_team || !same_team(*last_team, t)) {
        rcg.line(log::format_team(t));
        last_team = t;
      }
      rcg.line(log::format_show_v6(f));
    }
    if (!monitors.empty()) send_monitor_show(f);
  }

  void send_monitor_show(const log::Frame& f) {
    const sim::World& W = s.w_;
    std::string json;  // rendered once for every JSON monitor
    for (Endpoint m : monitors) {
      const Conn& c = conns.at(m);
      if (json_monitor(c)) {
        if (json.empty()) json = log::monitor_show_json(f, sim::play_mode_name(W.mode), team_record());
        send(m, json);
        send_due_tiles(conns.at(m));
        continue;
      }
      if (binary_monitor(c)) {
        const int pm = static_cast<int>(W.mode);
        send_binary(m, c.version < 2 ? binary_monitor::show_v1(f, pm, team_record())
                                     : binary_monitor::show_v2(f, pm, team_record()));
        send_due_tiles(conns.at(m));
        continue;
      }
      const int v = c.version >= 5 ? 6 : c.version >= 4 ? 5 : 4;
      std::string show = log::format_show(f, v);
      // "(show T ((b)..." -> "(show T (pm M) (tm L R LS RS) ((b)..."
      const std::size_t at = show.find(" ((b)");
      const log::TeamRecord t = team_record();
      std::string mid = " (pm " + std::to_string(static_cast<int>(W.mode)) + ") (tm " + t.name_l + " " + t.name_r +
                        " " + std::to_string(t.score_l) + " " + std::to_string(t.score_r);
      if (t.has_penalties)
        mid += " " + std::to_string(t.pen_score_l) + " " + std::to_string(t.pen_miss_l) + " " +
               std::to_string(t.pen_score_r) + " " + std::to_string(t.pen_miss_r);
      mid += ")";
      if (at != std::string::npos) show.insert(at, mid);
      send(m, std::move(show));
      send_due_tiles(conns.at(m));
    }
  }

  std::string side_part(int team) const {
    const sim::Team& t = s.w_.teams[static_cast<std::size_t>(team)];
    std::string out = t.name.empty() ? "null" : t.name;
    // += '_' then the part: "_" + string trips g++ 12's -Wrestrict false positive here.
    if (!coach_name[static_cast<std::size_t>(team)].empty()) (out += '_') += coach_name[static_cast<std::size_t>(team)];
    (out += '_') += std::to_string(t.score);
    const sim::Team& o = s.w_.teams[static_cast<std::size_t>(1 - team)];
    if (t.score == o.score && (t.penalty_score + t.penalty_miss) > 0 && (o.penalty_score + o.penalty_miss) > 0)
      (out += '_') += std::to_string(t.penalty_score);
    return out;
  }

  // ---------------------------------------------------------------- outbox
  void handle(sim::Outbox& out) {
    sim::World& W = w();
    std::size_t next_compression = 0;
    for (auto& [i, t] : out.to_player) {
      // Player::clang: after its ok the player's own online coach (v8+) is told the range.
      const bool clang_ok = starts_with(t, "(ok clang (ver ");
      // Player::compression: its ok goes out at the old level, every later message (even a
      // reply to the rest of the same datagram) at the new one; negative = off.
      const bool compression_ok = starts_with(t, "(ok compression ");
      send_player(i, std::move(t));
      if (clang_ok) tell_coach_clang(i);
      if (compression_ok && next_compression < out.compression.size()) {
        const auto [who, level] = out.compression[next_compression++];
        if (const auto& ep = player_ep[static_cast<std::size_t>(who)])
          if (auto it = conns.find(*ep); it != conns.end()) it->second.comp_level = level < 0 ? -1 : level;
      }
    }
    for (auto& [side, t] : out.to_coach) send_coach(side, std::move(t));
    for (const auto& r : out.referee) {
      rcl_line(r.time, r.stoppage_time, "(referee " + r.text + ")");
      // Stamped with the cycle of the call, as the rcl line: a call that ends a stoppage is
      // made before the step moves the clock on (recorded: rcl 66,31 free_kick_r is heard as
      // "(hear 66 referee free_kick_r)", the after-goal kick-off 620,51 as "(hear 620 ...").
      send_all(sim::referee_say(W, r.text, r.time));
      if (sp().send_comms) board("(referee " + r.text + ")");
      if (sp().record_messages && rcg.is_open() && W.mode != PlayMode::BeforeKickOff && W.mode != PlayMode::TimeOver) {
        log::MsgRecord m{r.time, -1, 1, "(referee " + r.text + ")"};
        rcg.line(log::format_msg(m));
      }
    }
    for (const auto& say : out.says) send_all(sim::player_say(W, say.speaker, say.text));
    for (int i : out.substitutions) {
      send_all(sim::change_player_type_notifications(W, i));
      const sim::Player& p = W.player(i);
      board("(change_player_type " + std::string(p.side == sim::kLeft ? "l" : "r") + " " + std::to_string(p.unum) +
            " " + std::to_string(p.type) + ")");
    }
    for (int i : out.sense_body_requests) send_player(i, sim::sense_body_message(W, i));
    for (int i : out.byes) drop_player(i);
    out.clear();
  }

  /// OnlineCoach::sendPlayerClangVer for one player.
  void tell_coach_clang(int index) {
    const sim::World& W = w();
    const sim::Player& p = W.player(index);
    const int side = sim::team_of_side(p.side);
    const auto& cs = W.coach_sensors[static_cast<std::size_t>(side)];
    if (!coach_ep[static_cast<std::size_t>(side)] || !cs.connected || sim::protocol_of(cs.version) < 8) return;
    send_coach(side, "(clang (ver (p \"" + W.teams[static_cast<std::size_t>(side)].name + "\" " + std::to_string(p.unum) +
                         (p.goalie ? " goalie" : "") + ") " + std::to_string(p.clang_min) + " " +
                         std::to_string(p.clang_max) + "))");
  }

  void drop_player(int index) {
    auto& ep = player_ep[static_cast<std::size_t>(index)];
    if (!ep) return;
    auto it = conns.find(*ep);
    if (it != conns.end()) it->second.gone = true;
    ep.reset();
  }

  // ---------------------------------------------------------------- connections
  void accept(Endpoint ep, ClientKind kind, int slot, double version) {
    Conn c;
    c.ep = ep;
    c.kind = kind;
    c.slot = slot;
    c.version = version;
    conns[ep] = std::move(c);
  }

  void player_init(Endpoint ep, std::string_view text) {
    // Team name as parsePlayerInit scans it: up to 15 characters of the set, then a space or
    // a parenthesis (else too long / illegal character); none at all: illegal_teamname.
    std::size_t at = text.find("(init") + 5;
    while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at]))) ++at;
    std::size_t end = at;
    while (end < text.size() && end - at < 15 && valid_team_char(text[end])) ++end;
    if (end == at) return send(ep, "(error illegal_teamname)");
    if (end < text.size() && text[end] != '(' && text[end] != ')' && !std::isspace(static_cast<unsigned char>(text[end])))
      return send(ep, "(error illegal_teamname_or_too_long_teamname)");
    const std::string team(text.substr(at, end - at));
    auto doc = sexp::parse(text);
    if (!doc || doc->size() != 1 || !(*doc)[0].is_list() || (*doc)[0].size() < 2)
      return send(ep, "(error illegal_command_form)");
    const sexp::View v = (*doc)[0];
    double version = 3.0;
    bool goalie = false;
    for (std::size_t i = 2; i < v.size(); ++i) {
      const sexp::View o = v[i];
      if (o.head() == "version" && o.size() == 2 && o[1].as_double()) {
        version = *o[1].as_double();
      } else if (o.head() == "goalie" && o.size() == 1) {
        goalie = true;
      } else {
        return send(ep, "(error illegal_command_form)");
      }
    }
    sim::World& W = w();
    // Stadium::initPlayer: a fixed team name is the name shown to the opponents, so a client
    // may not use it; sides go by arrival (left first), a third name is refused.
    if ((!sp().fixed_teamname_l.empty() && team == sp().fixed_teamname_l) ||
        (!sp().fixed_teamname_r.empty() && team == sp().fixed_teamname_r))
      return send(ep, "(error conflict_with_fixed_teamname)");
    int side = -1;
    if (W.teams[0].name.empty() || W.teams[0].name == team) side = 0;
    else if (W.teams[1].name.empty() || W.teams[1].name == team) side = 1;
    else return send(ep, "(error no_more_team)");
    // The side keeps the name even if this player is refused below (setName comes first).
    W.teams[static_cast<std::size_t>(side)].name = team;
    const int protocol = version >= 1.0 && version < 100.0 ? sim::protocol_of(version) : 0;  // (int) of any double
    if (!sim::sensors_support_player_protocol(protocol))
      return send(ep, "(error no_more_player_or_goalie_or_illegal_client_version)");
    const sim::Side sd = side == 0 ? sim::kLeft : sim::kRight;
    int unum = 0;
    bool have_goalie = false;
    for (int u = 1; u <= sim::kTeamSize; ++u) {
      const int idx = sim::player_index(sd, u);
      if (ever_connected[static_cast<std::size_t>(idx)]) {
        if (W.player(idx).goalie && W.player(idx).enabled) have_goalie = true;
      } else if (unum == 0) {
        unum = u;
      }
    }
    if (unum == 0 || (goalie && have_goalie))
      return send(ep, "(error no_more_player_or_goalie_or_illegal_client_version)");
    const int idx = sim::player_index(sd, unum);
    sim::connect_player(W, idx, goalie, version);
    sim::reset_player_sensors(W, idx);
    ever_connected[static_cast<std::size_t>(idx)] = true;
    accept(ep, ClientKind::Player, idx, version);
    player_ep[static_cast<std::size_t>(idx)] = ep;
    for (auto& m : sim::player_init_replies(W, idx)) send(ep, std::move(m));
    log_recv(conns.at(ep), text);
  }

  void player_reconnect(Endpoint ep, std::string_view text) {
    auto doc = sexp::parse(text);
    if (!doc || doc->size() != 1 || (*doc)[0].size() < 3 || !(*doc)[0][1].is_atom() || !(*doc)[0][2].as_int())
      return send(ep, "(error illegal_command_form)");
    const sexp::View v = (*doc)[0];
    sim::World& W = w();
    if (W.mode == PlayMode::PlayOn) return send(ep, "(error cannot_reconnect_while_playon)");
    const std::string team(v[1].text());
    const long long unum = *v[2].as_int();
    int side = -1;
    for (int t = 0; t < 2; ++t)
      if (!W.teams[static_cast<std::size_t>(t)].name.empty() && W.teams[static_cast<std::size_t>(t)].name == team) side = t;
    if (side < 0 || unum < 1 || unum > sim::kTeamSize) return send(ep, "(error no_such_team_or_player)");
    const int idx = sim::player_index(side == 0 ? sim::kLeft : sim::kRight, static_cast<int>(unum));
    if (!ever_connected[static_cast<std::size_t>(idx)]) return send(ep, "(error no_such_team_or_player)");
    sim::Player& p = W.player(idx);
    if (p.red_card) return send(ep, "(error red_carded_player)");
    drop_player(idx);
    p.connected = true;
    p.enabled = true;
    if (p.state == 0) p.state = sim::state::kStand | (p.goalie ? sim::state::kGoalie : 0u);
    sim::reset_player_sensors(W, idx);
    accept(ep, ClientKind::Player, idx, p.version);
    player_ep[static_cast<std::size_t>(idx)] = ep;
    for (auto& m : sim::player_init_replies(W, idx, true)) send(ep, std::move(m));
    log_recv(conns.at(ep), text);
  }

  /// Stadium::parseMonitorInit: `(dispinit)` (protocol 1) or `(dispinit version V)`; false if
  /// the text is neither (it then goes on as a player init). rcssserver serves protocols 1, 2
  /// (binary, binary_monitor.h), 3-5 (text) and -1 (JSON, over WebSocket here as in rcssserver
  /// 20); any other version is answered as it answers an unknown one.
  bool monitor_init(Endpoint ep, std::string_view text) {
    const std::string msg(text);
    double version = 1.0;
    if (msg.compare(0, 10, "(dispinit)") != 0 && std::sscanf(msg.c_str(), " ( dispinit version %lf ) ", &version) != 1)
      return false;
    if (sp().max_monitors > 0 && static_cast<int>(monitors.size()) >= sp().max_monitors) {
      send(ep, "(error no_more_monitor)");
      return true;
    }
    // -1 is JSON: rcssserver 19.0.0 serves it over UDP too (recorded: "A new (json) monitor
    // connected"), rcssserver 20 over WebSocket.
    const bool ws = websockets.count(ep) != 0;
    const bool json = version == -1.0;
    // the binary protocols (1, 2) over UDP only: a WebSocket monitor is a browser (JSON or text)
    const bool binary = !ws && version >= 1.0 && version < 3.0;
    if (!json && !binary && !(version >= 3.0 && version < 6.0)) {  // NaN fails too
      send(ep, "(error illegal_client_version)");
      return true;
    }
    accept(ep, ClientKind::Monitor, static_cast<int>(monitors.size()), version);
    monitors.push_back(ep);
    if (binary) {
      // v1 gets shows only; v2 the parameter records first (InitSenderMonitorV2).
      if (version >= 2.0) {
        send_binary(ep, binary_monitor::server_params_v2(w().sp));
        send_binary(ep, binary_monitor::player_params_v2(w().pp));
        for (int i = 0; i < w().num_types; ++i)
          send_binary(ep, binary_monitor::player_type_v2(w().types[static_cast<std::size_t>(i)]));
      }
      return true;
    }
    const auto params = [json](std::string message) {
      if (!json) return message;
      auto j = log::param_message_json(message);
      return j ? std::move(*j) : message;
    };
    send(ep, json ? log::server_param_json(w().sp) : server_param_message(w().sp, kLogParamVersion));
    send(ep, json ? log::player_param_json(w().pp) : player_param_message(w().pp, kLogParamVersion));
    for (int i = 0; i < w().num_types; ++i)
      send(ep, params(player_type_message(w().types[static_cast<std::size_t>(i)], kLogParamVersion)));
    return true;
  }

  /// Stadium::parseOnlineCoachInit: `(init TEAM [COACH] [(version V)])`, scanned as the server
  /// scans it (team up to 15 characters, coach name up to 127, anything else after the name
  /// but a version is ignored; a version below 5 is refused before the team is looked up).
  void coach_init(Endpoint ep, std::string_view text) {
    const std::string msg(text);
    if (msg.compare(0, 5, "(init") != 0) return send(ep, "(error illegal_command_form)");
    char team_buf[16] = {};
    int n = 0;
    if (std::sscanf(msg.c_str(), " ( init %15[+-_a-zA-Z0-9] %n ", team_buf, &n) != 1 || n == 0)
      return send(ep, "(error illegal_command_form)");
    const char* m = msg.c_str() + n;
    auto space = [](char ch) { return std::isspace(static_cast<unsigned char>(ch)) != 0; };
    while (*m != '\0' && space(*m)) ++m;
    char coach_buf[128] = {};
    if (*m != '(') {
      int k = 0;
      if (std::sscanf(m, " %127[+-_a-zA-Z0-9] %n ", coach_buf, &k) != 1) return send(ep, "(error illegal_command_form)");
      m += k;
      if (*m != '(' && *m != ')' && !space(*m)) return send(ep, "(error illegal_coachname_or_too_long_coachname)");
    }
    while (*m != '\0' && *m != '(') ++m;
    double version = 5.0;
    if (std::strncmp(m, "(version", 8) == 0) {
      int k = 0;
      if (std::sscanf(m, " ( version %lf ) %n ", &version, &k) != 1 || k == 0) return send(ep, "(error illegal_command_form)");
      m += k;
      if ((*m != '(' && *m != ')' && !space(*m)) || !(version >= 5.0)) return send(ep, "(error illegal_client_version)");
    }
    const std::string team(team_buf);
    const std::string name(coach_buf);
    sim::World& W = w();
    int side = -1;
    for (int t = 0; t < 2; ++t)
      if (!W.teams[static_cast<std::size_t>(t)].name.empty() && W.teams[static_cast<std::size_t>(t)].name == team) side = t;
    if (side < 0) return send(ep, "(error no_such_team)");
    if (coach_ep[static_cast<std::size_t>(side)]) return send(ep, "(error already_have_coach)");
    if (!(version < 20.0)) return send(ep, "(error illegal_client_version)");  // no serializer
    accept(ep, ClientKind::OnlineCoach, side, version);
    coach_ep[static_cast<std::size_t>(side)] = ep;
    coach_name[static_cast<std::size_t>(side)] = name;
    auto& cs = W.coach_sensors[static_cast<std::size_t>(side)];
    cs.connected = true;
    cs.version = version;
    cs.eye_on = false;
    for (auto& reply : sim::online_coach_init_replies(W, side)) send(ep, std::move(reply));
    log_recv(conns.at(ep), text);
  }

  /// Stadium::udp_recv_from_coach / parseCoachInit for a datagram from an unknown address on
  /// the offline-coach port.
  void trainer_init(Endpoint ep, std::string_view text) {
    if (!sp().coach && !sp().coach_w_referee) return send(ep, "(error connected_offline_coach_without_coach_mode)");
    if (trainer_ep) return send(ep, "(error already_have_offline_coach)");
    const std::string msg(text);
    char command[128] = {};
    if (std::sscanf(msg.c_str(), " ( %127[-0-9a-zA-Z.+*/?<>_] ", command) < 1)
      return send(ep, "(error illegal_command_form)");
    if (std::string_view(command) != "init") {
      // Quirk (§1.7): kick-off, then the command is executed by the unconnected offline coach
      // (its replies reach nobody) and logged.
      s.kick_off();
      Conn nobody;
      nobody.ep = kNowhere;
      nobody.kind = ClientKind::Trainer;
      trainer_command(nobody, msg);
      std::erase_if(s.outgoing_, [](const Datagram& d) { return d.to == kNowhere; });
      return;
    }
    double version = 3.0;
    const int n = std::sscanf(msg.c_str(), " ( init ( version %lf ) ) ", &version);
    if ((n != 0 && n != 1) || !(version >= 1.0)) return send(ep, "(error illegal_command_form)");
    accept(ep, ClientKind::Trainer, 0, version);
    trainer_ep = ep;
    send(ep, "(init ok)");
    send(ep, server_param_message(w().sp, std::clamp(sim::protocol_of(version), 8, 19)));
    send(ep, player_param_message(w().pp, std::clamp(sim::protocol_of(version), 8, 19)));
    for (int i = 0; i < w().num_types; ++i)
      send(ep, player_type_message(w().types[static_cast<std::size_t>(i)], std::clamp(sim::protocol_of(version), 8, 19)));
    log_recv(conns.at(ep), text);
  }

  // ---------------------------------------------------------------- coach commands
  std::string team_names_text() const {
    const sim::World& W = s.w_;
    std::string r = "(ok team_names";
    if (!W.teams[0].name.empty()) r += " (team l " + W.teams[0].name + ")";
    if (!W.teams[1].name.empty()) r += " (team r " + W.teams[1].name + ")";
    return r + ")\n";  // Coach::team_names ends its stream with std::endl (recorded: "...))\n\0")
  }
  std::string check_ball_text() const {
    const sim::World& W = s.w_;
    // Position of the ball relative to the field: in_field / goal_l / goal_r / out_of_field.
    const double x = W.ball.pos.x, y = W.ball.pos.y;
    std::string where = "in_field";
    if (std::abs(x) > 52.5 + 0.085 || std::abs(y) > 34.0 + 0.085) {
      where = "out_of_field";
      if (std::abs(y) < W.sp.goal_width / 2 && std::abs(x) < 52.5 + 2.44) where = x < 0 ? "goal_l" : "goal_r";
    }
    return "(ok check_ball " + std::to_string(W.time) + " " + where + ")";
  }

  /// Coach::compression (trainer and online coach): the reply goes out plain, later
  /// datagrams at that level; a level above 9 is an error (players ignore it silently).
  void client_compression(Conn& c, const sexp::View& v) {
    if (v.size() != 2 || !v[1].as_int()) return send(c.ep, "(error illegal_command_form)");
    const long long level = *v[1].as_int();
    if (level > 9) return send(c.ep, "(error illegal_command_form)");
    send(c.ep, "(ok compression " + std::to_string(level) + ")");
    c.comp_level = level < 0 ? -1 : static_cast<int>(level);
  }

  // ---------------------------------------------------------------- substitutions
  // rcssserver's Team keeps two counters per type that the World does not: ptypeCount (players
  // counted under that type: substituted ones, and everybody after the first kick-off's type
  // assignment) and ptypeUsedCount (recounted at that assignment, +1 per substitution made at
  // time > 0, never decremented). Kept here, with Player::substituted() (`sub_flag`), which the
  // assignment also sets for every player whose type it changed.
  std::array<std::array<int, sim::kMaxPlayerTypes>, 2> ptype_used{};
  std::array<bool, sim::kNumPlayers> type_counted{};
  std::array<bool, sim::kNumPlayers> sub_flag{};

  static int team_base(int side) { return side == 0 ? 0 : sim::kTeamSize; }

  int ptype_count(int side, int type) const {
    int n = 0;
    for (int u = 0; u < sim::kTeamSize; ++u) {
      const int i = team_base(side) + u;
      if (ever_connected[static_cast<std::size_t>(i)] && type_counted[static_cast<std::size_t>(i)] && s.w_.player(i).type == type) ++n;
    }
    return n;
  }

  /// Team::assignPlayerTypes' recount, after a kick-off at time 0 (`before` = the types just
  /// before it).
  void recount_after_assignment(const std::array<int, sim::kNumPlayers>& before) {
    const sim::World& W = w();
    const bool skipped = W.pp.allow_mult_default_type || W.sp.nr_normal_halfs + W.sp.nr_extra_halfs == 0;
    for (int side = 0; side < 2; ++side) {
      if (W.teams[static_cast<std::size_t>(side)].name.empty()) continue;
      auto& used = ptype_used[static_cast<std::size_t>(side)];
      used.fill(0);
      for (int u = 0; u < sim::kTeamSize; ++u) {
        const auto i = static_cast<std::size_t>(team_base(side) + u);
        if (!ever_connected[i]) continue;
        if (!skipped) {
          type_counted[i] = true;
          if (W.player(static_cast<int>(i)).type != before[i]) sub_flag[i] = true;
        }
        if (type_counted[i]) ++used[static_cast<std::size_t>(W.player(static_cast<int>(i)).type)];
      }
    }
  }

  std::array<int, sim::kNumPlayers> current_types() const {
    std::array<int, sim::kNumPlayers> t{};
    for (int i = 0; i < sim::kNumPlayers; ++i) t[static_cast<std::size_t>(i)] = s.w_.player(i).type;
    return t;
  }

  /// Stadium::substitute: Team::substitute (counters; a substitution at time > 0 counts
  /// towards subs_max) then broadcastSubstitution (players, coaches, monitors).
  void substitute(int idx, int type) {
    sim::World& W = w();
    const int side = sim::team_of_side(W.player(idx).side);
    sim::substitute_player(W, idx, type);
    W.player(idx).substituted = true;
    sub_flag[static_cast<std::size_t>(idx)] = true;
    type_counted[static_cast<std::size_t>(idx)] = true;
    if (W.time > 0) {
      ++W.teams[static_cast<std::size_t>(side)].subs_used;
      ++ptype_used[static_cast<std::size_t>(side)][static_cast<std::size_t>(type)];
    }
    send_all(sim::change_player_type_notifications(W, idx));
    board("(change_player_type " + std::string(side == 0 ? "l" : "r") + " " + std::to_string(W.player(idx).unum) + " " +
          std::to_string(type) + ")");
  }

  /// OnlineCoach::change_player_type, checks in the server's order.
  void coach_change_type(Conn& c, const sexp::View& v) {
    sim::World& W = w();
    const int side = c.slot;
    const sim::Side sd = side == 0 ? sim::kLeft : sim::kRight;
    if (v.size() != 3 || !v[1].as_int()) return send(c.ep, "(error illegal_command_form)");
    const long long unum = *v[1].as_int();
    if (v[2].is_atom() && starts_with(v[2].text(), "goalie")) return coach_change_to_goalie(c, unum);
    if (!v[2].as_int()) return send(c.ep, "(error illegal_command_form)");
    const long long type = *v[2].as_int();
    if (W.mode == PlayMode::PlayOn) return send(c.ep, "(warning cannot_sub_while_playon)");
    const int total = W.sp.nr_normal_halfs * sim::referee::half_time_cycles(W.sp) +
                      W.sp.nr_extra_halfs * sim::referee::extra_half_time_cycles(W.sp);
    if (W.sp.half_time >= 0 && W.time >= total) return send(c.ep, "(warning cannot_sub_while_penalty_shootouts)");
    if (W.teams[static_cast<std::size_t>(side)].subs_used >= W.pp.subs_max) return send(c.ep, "(warning no_subs_left)");
    if (type < 0 || type >= W.num_types) return send(c.ep, "(error out_of_range_player_type)");
    const int t = static_cast<int>(type);
    const bool unlimited = t == 0 && W.pp.allow_mult_default_type;
    const int used = ptype_used[static_cast<std::size_t>(side)][static_cast<std::size_t>(t)];
    if (used > 0 && !unlimited && used >= W.pp.pt_max) return send(c.ep, "(warning no_left_of_that_type)");
    if (unum < 1 || unum > sim::kTeamSize ||
        !ever_connected[static_cast<std::size_t>(sim::player_index(sd, static_cast<int>(unum)))])
      return send(c.ep, "(warning no_such_player)");
    const int idx = sim::player_index(sd, static_cast<int>(unum));
    // A heterogeneous goalie is allowed (the old cannot_change_goalie check is gone since 2009).
    const bool keeps_own_type = sub_flag[static_cast<std::size_t>(idx)] && W.player(idx).type == t;
    if (!unlimited && ptype_count(side, t) >= W.pp.pt_max && !keeps_own_type)
      return send(c.ep, "(warning max_of_that_type_on_field)");
    substitute(idx, t);
    send(c.ep, "(ok change_player_type " + std::to_string(unum) + " " + std::to_string(t) + ")");
  }

  /// OnlineCoach::change_player_type_goalie + Coach::change_player_type_goalie_impl.
  void coach_change_to_goalie(Conn& c, long long unum) {
    sim::World& W = w();
    const int side = c.slot;
    if (W.mode == PlayMode::PlayOn) return send(c.ep, "(warning cannot_change_goalie_while_playon)");
    if (W.mode == PlayMode::PenaltyReady_l || W.mode == PlayMode::PenaltyReady_r ||
        W.mode == PlayMode::PenaltyTaken_l || W.mode == PlayMode::PenaltyTaken_r)
      return send(c.ep, "(warning cannot_change_goalie_while_penalty_taken)");
    int found = -1;
    for (int u = 1; u <= sim::kTeamSize; ++u) {
      const int i = team_base(side) + u - 1;
      if (!ever_connected[static_cast<std::size_t>(i)] || !W.player(i).enabled) continue;
      if (W.player(i).goalie) return send(c.ep, "(error goalie_already_exists)");
      if (u == unum) found = i;
    }
    if (found < 0) return send(c.ep, "(warning no_such_player)");
    sim::change_to_goalie(W, found);
    // Stadium::broadcastChangePlayerToGoalie: v16+ players and coaches, and the monitors.
    const std::string note = "(change_player_type " + std::string(side == 0 ? "l" : "r") + " " + std::to_string(unum) + " goalie)";
    for (int i = 0; i < sim::kNumPlayers; ++i)
      if (W.player(i).enabled && W.player(i).version >= 16.0) send_player(i, note);
    for (int t = 0; t < 2; ++t) {
      const auto& cs = W.coach_sensors[static_cast<std::size_t>(t)];
      if (cs.connected && cs.version >= 16.0) send_coach(t, note);
    }
    board(note);
    send(c.ep, "(ok change_player_type " + std::to_string(unum) + " goalie)");
  }

  /// OnlineCoach::team_graphic (team_graphic.h): the reply; an accepted tile is kept, written
  /// to the game log at once and sent to each monitor after its next shows.
  void team_graphic(Conn& c, std::string_view text) {
    auto o = team_graphic::handle_command(text, w().mode == PlayMode::BeforeKickOff);
    if (o.at) {
      const char side = c.slot == 0 ? 'l' : 'r';
      std::string logged = team_graphic::board_text(side, *o.at, o.xpm);
      tiles.add(c.slot, *o.at, std::move(o.xpm));
      // Logger::writeTeamGraphic -> DispSenderLoggerV4::sendMsg (newlines become spaces).
      if (rcg.is_open()) {
        std::replace(logged.begin(), logged.end(), '\n', ' ');
        rcg.line(log::format_msg(log::MsgRecord{w().time, -1, 1, std::move(logged)}));
      }
    }
    for (auto& r : o.replies) send(c.ep, std::move(r));
  }

  /// Monitor::sendTeamGraphics: the tiles this monitor has not had yet, within the step's budget.
  void send_due_tiles(Conn& m) {
    const int budget = w().mode == PlayMode::BeforeKickOff ? team_graphic::kTilesPerStepBeforeKickOff
                                                           : team_graphic::kTilesPerStep;
    for (const auto& [side, at] : tiles.take_due(m.sent_tiles, budget)) {
      const team_graphic::Xpm* xpm = tiles.find(side, at);
      if (!xpm) continue;
      const char name = side == 0 ? 'l' : 'r';
      if (json_monitor(m)) send(m.ep, team_graphic::json_message(name, at, *xpm));
      else board_to(m.ep, team_graphic::board_text(name, at, *xpm));
    }
  }

  bool freeform_allowed() const {
    const sim::World& W = s.w_;
    if (W.mode != PlayMode::PlayOn) return true;
    const int since = W.time - W.referee.last_playon_start;
    return since > W.sp.freeform_wait_period && since % W.sp.freeform_wait_period < W.sp.freeform_send_period;
  }

  void online_coach_command(Conn& c, std::string_view text) {
    log_recv(c, text);
    // team_graphic is scanned from the raw text, as the server does (team_graphic.h).
    char head[128] = {};
    if (std::sscanf(std::string(text.substr(0, 256)).c_str(), " ( %127[-0-9a-zA-Z.+*/?<>_]", head) == 1 &&
        std::string_view(head) == "team_graphic")
      return team_graphic(c, text);
    auto doc = sexp::parse(text);
    if (!doc) return send(c.ep, "(error illegal_command_form)");
    sim::World& W = w();
    auto& cs = W.coach_sensors[static_cast<std::size_t>(c.slot)];
    // rcssserver runs only the first command of an online coach's datagram (recorded: "(eye on)
    // (team_names)" gets "(ok eye on)" alone, "(team_names)(eye on)" the team names alone).
    const std::size_t commands = std::min<std::size_t>(doc->size(), 1);
    for (std::size_t k = 0; k < commands; ++k) {
      const sexp::View v = (*doc)[k];
      const std::string_view h = v.head();
      if (h == "done") {
        c.done = true;
      } else if (h == "eye" && v.size() == 2) {
        cs.eye_on = v[1].text() == "on";
        send(c.ep, std::string("(ok eye ") + (cs.eye_on ? "on" : "off") + ")");
      } else if (h == "look") {
        send(c.ep, sim::see_global_message(W, c.slot, true));
      } else if (h == "team_names") {
        send(c.ep, team_names_text());
      } else if (h == "check_ball") {
        send(c.ep, check_ball_text());
      } else if (h == "change_player_type") {
        coach_change_type(c, v);
      } else if (h == "say" && v.size() == 2 && v[1].is_list()) {
        const sexp::View m = v[1];
        const bool freeform = m.head() == "freeform";
        if (freeform) {
          if (!freeform_allowed()) {
            send(c.ep, "(error cannot_say_freeform_while_playon)");
            continue;
          }
          if (W.mode == PlayMode::PlayOn && freeform_left[static_cast<std::size_t>(c.slot)] <= 0) {
            send(c.ep, "(error said_too_many_freeform_messages)");
            continue;
          }
          if (W.mode == PlayMode::PlayOn) --freeform_left[static_cast<std::size_t>(c.slot)];
        }
        clang_queue.push_back(QueuedClang{c.slot, W.time, sexp::to_text(m)});
        send(c.ep, "(ok say)");
      } else if (h == "say") {
        send(c.ep, "(error could_not_parse_say)");
      } else if (h == "bye") {
        coach_ep[static_cast<std::size_t>(c.slot)].reset();
        cs.connected = false;
        cs.eye_on = false;
        c.gone = true;
        return;
      } else if (h == "compression") {
        client_compression(c, v);
      } else {
        send(c.ep, "(error unknown_command)");
      }
    }
  }

  void trainer_command(Conn& c, std::string_view text) {
    log_recv(c, text);
    auto doc = sexp::parse(text);
    if (!doc) return send(c.ep, "(error illegal_command_form)");
    sim::World& W = w();
    for (std::size_t k = 0; k < doc->size(); ++k) {
      const sexp::View v = (*doc)[k];
      const std::string_view h = v.head();
      sim::Outbox out;
      if (h == "done") {
        c.done = true;
      } else if (h == "start") {
        s.kick_off();
        send(c.ep, "(ok start)");
      } else if (h == "change_mode" && v.size() == 2) {
        auto m = sim::play_mode_from_name(v[1].text());
        if (!m) {
          send(c.ep, "(error illegal_mode)");
        } else {
          sim::referee::change_play_mode(W, out, *m);
          send(c.ep, "(ok change_mode)");
        }
      } else if (h == "move") {
        send(c.ep, v.size() >= 2 && v[1].is_list() ? coach_move(v, out) : std::string("(error illegal_object_form)"));
      } else if (h == "look") {
        send(c.ep, sim::see_global_message(W, -1, true));
      } else if (h == "team_names") {
        send(c.ep, team_names_text());
      } else if (h == "recover") {
        for (int i = 0; i < sim::kNumPlayers; ++i)
          if (W.player(i).enabled) sim::recover_all(W, i);
        send(c.ep, "(ok recover)\n");  // Coach::recover: std::endl, as team_names
      } else if (h == "check_ball") {
        send(c.ep, check_ball_text());
      } else if (h == "say" && v.size() >= 2) {
        std::string msg = v[1].is_string() ? std::string(v[1].text()) : sexp::to_text(v[1]);
        if (static_cast<int>(msg.size()) > W.sp.say_coach_msg_size) msg.resize(static_cast<std::size_t>(W.sp.say_coach_msg_size));
        send_all(sim::offline_coach_say(W, msg));
        send(c.ep, "(ok say)");
      } else if (h == "ear" && v.size() == 2) {
        send(c.ep, "(ok ear " + std::string(v[1].text()) + ")");
      } else if (h == "eye" && v.size() == 2) {
        c.eye = v[1].text() == "on";
        send(c.ep, std::string("(ok eye ") + (c.eye ? "on" : "off") + ")");
      } else if (h == "change_player_type") {
        // Coach::change_player_type: no count limits; " ( change_player_type %127s %d %d ) "
        // (the goalie form is compiled out in rcssserver: illegal_command_form).
        if (v.size() != 4 || !v[2].as_int() || !v[3].as_int()) {
          send(c.ep, "(error illegal_command_form)");
          continue;
        }
        int side = -1;
        for (int t = 0; t < 2; ++t)
          if (!W.teams[static_cast<std::size_t>(t)].name.empty() && W.teams[static_cast<std::size_t>(t)].name == v[1].text()) side = t;
        const long long unum = *v[2].as_int();
        const long long type = *v[3].as_int();
        if (side < 0) {
          send(c.ep, "(warning no_team_found)");
        } else if (type < 0 || type >= W.num_types) {
          send(c.ep, "(error out_of_range_player_type)");
        } else if (unum < 1 || unum > 11 || !ever_connected[static_cast<std::size_t>(sim::player_index(side == 0 ? sim::kLeft : sim::kRight, static_cast<int>(unum)))]) {
          send(c.ep, "(warning no_such_player)");
        } else {
          substitute(sim::player_index(side == 0 ? sim::kLeft : sim::kRight, static_cast<int>(unum)), static_cast<int>(type));
          send(c.ep, "(ok change_player_type " + std::string(v[1].text()) + " " + std::to_string(unum) + " " +
                         std::to_string(type) + ")");
        }
      } else if (h == "compression") {
        client_compression(c, v);
      } else if (h == "bye") {
        trainer_ep.reset();
        c.gone = true;
        return;
      } else {
        send(c.ep, "(error unknown_command)");
      }
      handle(out);
    }
  }

  /// Coach::parse_move / Monitor::coach_move: `(move OBJECT X Y [A [VX VY]])`, the reply text.
  std::string coach_move(const sexp::View& v, sim::Outbox& out) {
    sim::World& W = w();
    const sexp::View obj = v[1];
    // sscanf " ( move ( %127[^)] ) %lf %lf %lf %lf %lf ) ": the leading numbers count.
    std::vector<double> nums;
    for (std::size_t i = 2; i < v.size() && nums.size() < 5; ++i) {
      const auto d = v[i].as_double();
      if (!d || std::isnan(*d)) break;
      nums.push_back(*d);
    }
    if (nums.size() < 2) return "(error illegal_object_form)";
    if (nums.size() == 4) return "(error illegal_command_form)";
    if (obj.head() == "ball") {
      W.ball.pos = {nums[0], nums[1]};
      W.ball.vel = nums.size() == 5 ? Vec2{nums[3], nums[4]} : Vec2{0, 0};
      W.ball.acc = {0, 0};
      W.ball_catcher = -1;
      return "(ok move)";
    }
    if (obj.head() != "player" || obj.size() != 3 || !obj[2].as_int()) return "(error illegal_object_form)";
    int side = -1;
    for (int t = 0; t < 2; ++t)
      if (!W.teams[static_cast<std::size_t>(t)].name.empty() && W.teams[static_cast<std::size_t>(t)].name == obj[1].text()) side = t;
    const long long unum = *obj[2].as_int();
    if (unum < 1 || unum > 11) return "(error illegal_object_form)";
    if (side < 0) return "(ok move)";  // Stadium::movePlayer finds nobody; the ok is sent anyway
    sim::Player& p = W.player(sim::player_index(side == 0 ? sim::kLeft : sim::kRight, static_cast<int>(unum)));
    p.pos = {nums[0], nums[1]};
    if (nums.size() >= 3) p.body = p.pending_body = std::clamp(nums[2], -180.0, 180.0);
    if (nums.size() == 5) p.vel = {nums[3], nums[4]};
    sim::resolve_collisions(W, out);
    return "(ok move)";
  }

  /// Monitor side (1 left, -1 right) and unum to a player slot; nullopt otherwise.
  static std::optional<int> monitor_slot(long long side, long long unum) {
    if ((side != 1 && side != -1) || unum < 1 || unum > sim::kTeamSize) return std::nullopt;
    return sim::player_index(side == 1 ? sim::kLeft : sim::kRight, static_cast<int>(unum));
  }

  /// Monitor::parseCommand (rcssserver monitor.cpp): replies are board messages to this
  /// monitor; dispbye/dispstart must be the whole datagram, the others are matched by prefix
  /// and scanned as the server scans them (integers, X Y in 1/16 m).
  void monitor_command(Conn& c, const std::string& msg) {
    sim::World& W = w();
    sim::Outbox out;
    const char* m = msg.c_str();
    long long a = 0, b = 0, x = 0, y = 0, ang = 0;
    char card[8] = {};
    auto bad = [&] { board_to(c.ep, "(error illegal_command_form)"); };
    if (msg == "(dispbye)") {
      monitors.erase(std::remove(monitors.begin(), monitors.end(), c.ep), monitors.end());
      c.gone = true;
    } else if (msg == "(dispstart)") {
      s.kick_off();
    } else if (starts_with(msg, "(dispplayer")) {
      if (std::sscanf(m, " ( dispplayer %lld %lld %lld %lld %lld ) ", &a, &b, &x, &y, &ang) != 5) return bad();
      // Stadium::movePlayer: placed with zero velocity, collisions resolved; no reply.
      if (const auto idx = monitor_slot(a, b)) {
        sim::Player& p = W.player(*idx);
        p.pos = {static_cast<double>(x) / 16.0, static_cast<double>(y) / 16.0};
        p.body = p.pending_body = normalize_deg(static_cast<double>(ang % 360));
        p.vel = {0.0, 0.0};
        sim::resolve_collisions(W, out);
      }
    } else if (starts_with(msg, "(dispdiscard")) {
      if (std::sscanf(m, " ( dispdiscard %lld %lld ) ", &a, &b) != 2) return bad();
      if (const auto idx = monitor_slot(a, b); idx && W.player(*idx).enabled) {
        sim::disable_player(W, *idx);
        W.player(*idx).state |= sim::state::kDiscard;
        drop_player(*idx);
      }
    } else if (starts_with(msg, "(compression")) {
      if (std::sscanf(m, " ( compression %lld ) ", &a) != 1 || a > 9) return bad();
      board_to(c.ep, "(ok compression " + std::to_string(a) + ")");
      c.comp_level = a < 0 ? -1 : static_cast<int>(a);
    } else if (starts_with(msg, "(dispfoul")) {
      if (std::sscanf(m, " ( dispfoul %lld %lld %lld ) ", &x, &y, &a) != 3) return bad();
      const Vec2 pos{static_cast<double>(x) / 16.0, static_cast<double>(y) / 16.0};
      if (a == 0) sim::referee::drop_ball(W, out, pos);
      else sim::referee::call_foul_at(W, out, a == 1 ? 1 : -1, pos);
    } else if (starts_with(msg, "(dispcard")) {
      if (std::sscanf(m, " ( dispcard %lld %lld %7[^)] ) ", &a, &b, card) != 3) return bad();
      const std::string_view kind(card);
      if (kind != "yellow" && kind != "red") return bad();
      if (const auto idx = monitor_slot(a, b)) {
        if (kind == "yellow") sim::referee::give_yellow_card(W, out, *idx);
        else sim::referee::give_red_card(W, out, *idx);
      }
    } else if (sp().coach || sp().coach_w_referee) {
      monitor_coach_command(c, msg, out);
    } else {
      bad();
    }
    handle(out);
  }

  /// The offline-coach commands a monitor may give in coach mode (Monitor::parseCommand).
  void monitor_coach_command(Conn& c, const std::string& msg, sim::Outbox& out) {
    sim::World& W = w();
    const char* m = msg.c_str();
    if (starts_with(msg, "(start)")) {
      s.kick_off();
      board_to(c.ep, "(ok start)");
    } else if (starts_with(msg, "(change_mode")) {
      char mode[128] = {};
      if (std::sscanf(m, " ( change_mode %127[-0-9a-zA-Z.+*/?<>_] ) ", mode) != 1)
        return board_to(c.ep, "(error illegal_command_form)");
      const auto pm = sim::play_mode_from_name(mode);
      if (!pm) return board_to(c.ep, "(error illegal_mode)");
      sim::referee::change_play_mode(W, out, *pm);
      board_to(c.ep, "(ok change_mode)");
    } else if (starts_with(msg, "(move")) {
      auto doc = sexp::parse(msg);
      if (!doc || doc->size() == 0 || (*doc)[0].size() < 2 || !(*doc)[0][1].is_list())
        return board_to(c.ep, "(error illegal_object_form)");
      board_to(c.ep, coach_move((*doc)[0], out));
    } else if (starts_with(msg, "(recover")) {
      for (int i = 0; i < sim::kNumPlayers; ++i)
        if (W.player(i).enabled) sim::recover_all(W, i);
      board_to(c.ep, "(ok recover)");
    } else if (starts_with(msg, "(check_ball")) {
      board_to(c.ep, check_ball_text());
    } else {
      // monitor.cpp's change_player_type test compares the whole text with a bare name and
      // never matches, so it ends here too.
      board_to(c.ep, "(error illegal_command_form)");
    }
  }

  // ---------------------------------------------------------------- receive phase
  void receive_phase() {
    sim::World& W = w();
    // Known players, in a shuffled order, all pending datagrams of one at a time.
    std::vector<Endpoint> players;
    for (int i = 0; i < sim::kNumPlayers; ++i)
      if (const auto& ep = player_ep[static_cast<std::size_t>(i)]; ep && !conns.at(*ep).inbox.empty()) players.push_back(*ep);
    std::shuffle(players.begin(), players.end(), recv_rng.engine());
    sim::Outbox out;
    for (Endpoint ep : players) {
      Conn& c = conns.at(ep);
      std::string text;
      while (next_command(c, text)) {
        log_recv(c, text);
        sim::apply_player_datagram(W, c.slot, text, out);
        handle(out);
      }
    }
    for (Endpoint m : std::vector<Endpoint>(monitors)) {
      Conn& c = conns.at(m);
      std::string text;
      while (next_command(c, text)) {
        monitor_command(c, text);
      }
    }
    process_fresh(ServerPort::Player);
    for (int side = 0; side < 2; ++side)
      if (const auto ep = coach_ep[static_cast<std::size_t>(side)]) {
        Conn& c = conns.at(*ep);
        std::string text;
        while (next_command(c, text)) {
          online_coach_command(c, text);
        }
      }
    process_fresh(ServerPort::OnlineCoach);
    if (trainer_ep) {
      Conn& c = conns.at(*trainer_ep);
      std::string text;
      while (next_command(c, text)) {
        trainer_command(c, text);
      }
    }
    process_fresh(ServerPort::Trainer);
    // Remove gone clients.
    for (auto it = conns.begin(); it != conns.end();) {
      if (it->second.gone && it->second.inbox.empty()) it = conns.erase(it);
      else ++it;
    }
  }

  void process_fresh(ServerPort port) {
    std::vector<Fresh> mine;
    std::vector<Fresh> rest;
    for (auto& f : fresh) (f.port == port ? mine : rest).push_back(std::move(f));
    fresh = std::move(rest);
    for (const Fresh& f : mine) {
      const std::string_view t = strip_nul(f.text);
      auto it = conns.find(f.ep);
      if (it != conns.end() && !it->second.gone) {
        // A known client on the shared port (§1.1): monitors >= 2 and clients >= 8 only on
        // their own port.
        const bool dedicated = it->second.kind == ClientKind::Monitor ? it->second.version >= 2 : it->second.version >= 8;
        if (dedicated) {
          send(f.ep, "(error only_init_allowed_on_init_port)", true);
        } else {
          it->second.inbox.emplace_back(f.text);
        }
        continue;
      }
      if (port == ServerPort::Player) {
        // Stadium::udp_recv_message: a monitor init, else parsePlayerInit.
        if (monitor_init(f.ep, t)) continue;
        if (starts_with(t, "(init ")) player_init(f.ep, t);
        else if (starts_with(t, "(reconnect ")) player_reconnect(f.ep, t);
        else send(f.ep, "(error unknown_command)");
      } else if (port == ServerPort::OnlineCoach) {
        coach_init(f.ep, t);
      } else {
        trainer_init(f.ep, t);
      }
    }
  }

  // ---------------------------------------------------------------- timers
  void release_clang() {
    sim::World& W = w();
    std::vector<QueuedClang> keep;
    for (auto& q : clang_queue) {
      if (W.mode != PlayMode::PlayOn || W.time - q.received >= W.sp.clang_mess_delay)
        send_all(sim::online_coach_message(W, q.side, q.msg, W.time));
      else
        keep.push_back(std::move(q));
    }
    clang_queue = std::move(keep);
  }

  void do_step() {
    sim::World& W = w();
    release_clang();
    for (auto& [ep, c] : conns) c.done = false;
    sim::Outbox out;
    sim::step(W, out);
    handle(out);
    // Freeform allowance refill at every end of a normal half (§1.5b item 5).
    const int ht = W.sp.half_time_cycles();
    if (W.stoppage_time == 0 && W.time > 0 && W.sp.nr_normal_halfs > 0 && ht > 0 &&
        W.time % (W.sp.nr_normal_halfs * ht) == 0)
      for (auto& f : freeform_left)
        if (f > 0) f += W.sp.say_coach_cnt_max;
    write_step_records();
    for (auto& p : W.players) p.done = false;
    if (W.sp.auto_mode) {
      const auto types = current_types();
      const bool at_start = W.time == 0;
      const auto act = sim::referee::auto_mode_after_step(W, out, s.connected_players());
      if (act == sim::referee::AutoAction::KickOff && at_start && W.mode == PlayMode::KickOff_l)
        recount_after_assignment(types);
      handle(out);
      if (act == sim::referee::AutoAction::GameOver) s.finished_ = true;
    } else if (s.opts_.stop_at_time_over && W.mode == PlayMode::TimeOver) {
      s.finished_ = true;
    }
    last_step_ms = s.now_ms_;
    synch_see_sent = false;
  }

  void sense_body() {
    sim::Deliveries d;
    sim::sense_body_phase(w(), d);
    send_all(std::move(d));
  }

  void synch_visuals() {
    sim::Deliveries d;
    sim::synch_visual_phase(w(), d);
    send_all(std::move(d));
  }

  void async_visuals() {
    sim::Deliveries d;
    sim::async_visual_phase(w(), d);
    send_all(std::move(d));
  }

  void coach_visuals() {
    sim::Deliveries d;
    sim::coach_visual_phase(w(), d);
    send_all(std::move(d));
    if (trainer_ep && conns.at(*trainer_ep).eye) send(*trainer_ep, sim::see_global_message(w(), -1));
  }

  void start_think() {
    awaited_players.clear();
    awaited_coaches.clear();
    for (int i = 0; i < sim::kNumPlayers; ++i) {
      const sim::Player& p = w().player(i);
      if (player_ep[static_cast<std::size_t>(i)] && p.connected && p.enabled) {
        awaited_players.push_back(i);
        send_player(i, "(think)");
      }
    }
    for (int side = 0; side < 2; ++side)
      if (coach_ep[static_cast<std::size_t>(side)] && w().coach_sensors[static_cast<std::size_t>(side)].eye_on) {
        awaited_coaches.push_back(*coach_ep[static_cast<std::size_t>(side)]);
        send(*coach_ep[static_cast<std::size_t>(side)], "(think)");
      }
    if (trainer_ep && conns.at(*trainer_ep).eye) {
      awaited_coaches.push_back(*trainer_ep);
      send(*trainer_ep, "(think)");
    }
    s.thinking_ = true;
  }

  bool barrier_met() const {
    for (int i : awaited_players) {
      const sim::Player& p = s.w_.player(i);
      if (!player_ep[static_cast<std::size_t>(i)] || !p.connected || !p.enabled) continue;
      if (!p.done) return false;
    }
    for (Endpoint ep : awaited_coaches) {
      auto it = conns.find(ep);
      if (it == conns.end() || it->second.gone) continue;
      if (!it->second.done) return false;
    }
    return true;
  }
};

// ==================================================================================== Stadium

Stadium::Stadium(StadiumOptions opts) : opts_(std::move(opts)) {
  sim::init_world(w_, opts_.sp, opts_.pp, nullptr, opts_.seed);
  sim::referee::init(w_);
  w_.teams[0].score = w_.sp.start_goal_l;
  w_.teams[1].score = w_.sp.start_goal_r;
  impl_ = std::make_unique<Impl>(*this);
  impl_->freeform_left = {w_.sp.say_coach_cnt_max, w_.sp.say_coach_cnt_max};
  // The first asynchronous visual is due at send_step/4 (the timer's counter starts at 1).
  impl_->next_async_vis = w_.sp.send_step * impl_->slow() * 0.25;
  impl_->open_logs();
}

Stadium::~Stadium() { close(); }

void Stadium::receive(Endpoint from, ServerPort port, bool own_socket, std::string_view text) {
  // Kept raw: a client that asked for compression is inflated when its datagram is executed
  // (the level may change in between, as in rcssserver where each datagram is parsed at once).
  if (own_socket) {
    auto it = impl_->conns.find(from);
    if (it != impl_->conns.end() && !it->second.gone) {
      it->second.inbox.emplace_back(text);
      return;
    }
  }
  impl_->fresh.push_back(Fresh{from, port, std::string(text)});
}

void Stadium::receive_phase() { impl_->receive_phase(); }

void Stadium::mark_websocket(Endpoint ep) { impl_->websockets.insert(ep); }

void Stadium::disconnect(Endpoint ep) {
  impl_->websockets.erase(ep);
  auto it = impl_->conns.find(ep);
  if (it == impl_->conns.end()) return;
  Conn& c = it->second;
  if (c.kind == ClientKind::Player) {
    sim::disable_player(w_, c.slot);
    impl_->drop_player(c.slot);
  } else if (c.kind == ClientKind::OnlineCoach) {
    impl_->coach_ep[static_cast<std::size_t>(c.slot)].reset();
    w_.coach_sensors[static_cast<std::size_t>(c.slot)].connected = false;
  } else if (c.kind == ClientKind::Trainer) {
    impl_->trainer_ep.reset();
  } else if (c.kind == ClientKind::Monitor) {
    auto& m = impl_->monitors;
    m.erase(std::remove(m.begin(), m.end(), ep), m.end());
  }
  impl_->conns.erase(it);
}

void Stadium::tick() {
  if (finished_ || thinking_) return;
  Impl& I = *impl_;
  const ServerParams& p = w_.sp;
  const int f = I.slow();
  now_ms_ += 10;
  const std::int64_t t = now_ms_;
  const std::int64_t sim_step = static_cast<std::int64_t>(p.simulator_step) * f;
  if (!p.synch_mode && t % std::max(1, p.recv_step) == 0) I.receive_phase();
  if (sim_step > 0 && t % sim_step == 0) I.do_step();
  if (finished_) return;
  const std::int64_t sb = static_cast<std::int64_t>(p.sense_body_step) * f;
  if (sb > 0 && t % sb == 0) I.sense_body();
  const double vis = p.send_step * f * 0.25;
  if (vis > 0 && static_cast<double>(t) >= I.next_async_vis) {
    I.async_visuals();
    I.next_async_vis = (std::floor(static_cast<double>(t) / vis) + 1.0) * vis;
  }
  if (!I.synch_see_sent && t >= I.last_step_ms + static_cast<std::int64_t>(p.synch_see_offset) * f) {
    I.synch_visuals();
    I.synch_see_sent = true;
  }
  const std::int64_t cv = static_cast<std::int64_t>(p.send_vi_step) * f;
  if (cv > 0 && t % cv == 0) I.coach_visuals();
  if (p.synch_mode && sim_step > 0 && t % sim_step == (static_cast<std::int64_t>(p.synch_offset) * f) % sim_step)
    I.start_think();
}

bool Stadium::barrier_met() const { return impl_->barrier_met(); }

void Stadium::end_think(bool timed_out) {
  if (!thinking_) return;
  thinking_ = false;
  if (timed_out && !impl_->barrier_met()) {
    ++missed_total_;
    if (++impl_->consecutive_missed > 20 && w_.time > 0) finished_ = true;
  } else {
    impl_->consecutive_missed = 0;
  }
}

void Stadium::kick_off() {
  sim::Outbox out;
  const auto types = impl_->current_types();
  const bool at_start = w_.time == 0;
  sim::referee::kick_off(w_, out);
  // The type assignment of the first kick-off (Stadium::kickOff at time 0).
  if (at_start && w_.mode == sim::PlayMode::KickOff_l) impl_->recount_after_assignment(types);
  impl_->handle(out);
}

std::vector<Datagram> Stadium::take_outgoing() {
  std::vector<Datagram> out;
  out.swap(outgoing_);
  return out;
}

ClientKind Stadium::kind_of(Endpoint ep) const {
  auto it = impl_->conns.find(ep);
  return it == impl_->conns.end() || it->second.gone ? ClientKind::None : it->second.kind;
}

int Stadium::connected_players() const {
  int n = 0;
  for (int i = 0; i < sim::kNumPlayers; ++i)
    if (impl_->player_ep[static_cast<std::size_t>(i)] && w_.player(i).connected) ++n;
  return n;
}

std::optional<Endpoint> Stadium::player_endpoint(int index) const {
  if (index < 0 || index >= sim::kNumPlayers) return std::nullopt;
  return impl_->player_ep[static_cast<std::size_t>(index)];
}

LogPaths Stadium::close() {
  Impl& I = *impl_;
  if (I.closed) return I.paths;
  I.closed = true;
  const ServerParams& p = w_.sp;
  const std::string match = I.side_part(0) + "-vs-" + I.side_part(1);
  if (I.rcg.is_open()) {
    log::MsgRecord m{w_.time, -1, 1, "(result " + opts_.result_date + " " + match + ")"};
    I.rcg.line(log::format_msg(m));
    I.rcg.line(log::format_team(I.team_record()));
    const std::string from = I.rcg.path();
    I.rcg.close();
    std::string to = from;
    if (!p.game_log_fixed) {
      to = join_dir(p.game_log_dir, (p.game_log_dated ? opts_.log_date : std::string()) + match + ".rcg" +
                                        (p.game_log_compression > 0 ? ".gz" : ""));
      std::error_code ec;
      std::filesystem::rename(from, to, ec);
      if (ec) to = from;
    }
    I.paths.rcg = to;
  }
  if (I.rcl.is_open()) {
    const std::string from = I.rcl.path();
    I.rcl.close();
    std::string to = from;
    if (!p.text_log_fixed) {
      to = join_dir(p.text_log_dir, (p.text_log_dated ? opts_.log_date : std::string()) + match + ".rcl" +
                                        (p.text_log_compression > 0 ? ".gz" : ""));
      std::error_code ec;
      std::filesystem::rename(from, to, ec);
      if (ec) to = from;
    }
    I.paths.rcl = to;
  }
  return I.paths;
}

}  // namespace gliders::server
