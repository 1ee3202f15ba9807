// Parser of player datagrams with the grammar of rcssserver 19 (spec §4.1). Tokens follow
// the server's lexer: integers, reals (digits required after the point, optional exponent),
// identifiers [-_a-zA-Z0-9]+ (longest match wins; a number wins a tie), quoted strings.
// Commands are returned in order up to the first syntax error.
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <string>

#include "gliders/sim/commands.h"

namespace gliders::sim {

namespace {

bool is_ident_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
}
bool is_say_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '(' || c == ')' || c == '.' ||
         c == '+' || c == '-' || c == '*' || c == '/' || c == '?' || c == '<' || c == '>' ||
         c == '_' || c == ' ';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }

enum class Tok { End, Open, Close, Int, Real, Ident, String, Bad };

struct Token {
  Tok kind = Tok::End;
  std::string_view text;
  std::size_t offset = 0;
  double number = 0.0;
};

class Lexer {
 public:
  explicit Lexer(std::string_view s) : s_(s) {}

  std::size_t pos() const { return pos_; }
  void set_pos(std::size_t p) { pos_ = p; }
  std::string_view rest() const { return s_.substr(pos_); }
  std::string_view source() const { return s_; }

  void skip_ws() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r'))
      ++pos_;
  }

  Token next() {
    skip_ws();
    Token t;
    t.offset = pos_;
    if (pos_ >= s_.size()) return t;
    const char c = s_[pos_];
    if (c == '(') { ++pos_; t.kind = Tok::Open; t.text = s_.substr(t.offset, 1); return t; }
    if (c == ')') { ++pos_; t.kind = Tok::Close; t.text = s_.substr(t.offset, 1); return t; }
    if (c == '"') {
      std::size_t e = pos_ + 1;
      while (e < s_.size() && s_[e] != '"' && is_say_char(s_[e])) ++e;
      if (e >= s_.size() || s_[e] != '"' || e - pos_ - 1 > 8192) { t.kind = Tok::Bad; return t; }
      t.kind = Tok::String;
      t.text = s_.substr(pos_ + 1, e - pos_ - 1);
      pos_ = e + 1;
      return t;
    }
    const std::size_t id_len = ident_length(pos_);
    bool is_real = false;
    const std::size_t num_len = number_length(pos_, is_real);
    if (num_len == 0 && id_len == 0) { t.kind = Tok::Bad; return t; }
    if (num_len >= id_len) {
      t.kind = is_real ? Tok::Real : Tok::Int;
      t.text = s_.substr(pos_, num_len);
      const std::string tmp(t.text);
      t.number = std::strtod(tmp.c_str(), nullptr);
      pos_ += num_len;
    } else {
      t.kind = Tok::Ident;
      t.text = s_.substr(pos_, id_len);
      pos_ += id_len;
    }
    return t;
  }

 private:
  std::size_t ident_length(std::size_t p) const {
    std::size_t e = p;
    while (e < s_.size() && is_ident_char(s_[e])) ++e;
    return e - p;
  }
  // [+-]?[0-9]+  |  [+-]?[0-9]*\.[0-9]+([eE][+-]?[0-9]+)?   (integers may carry an exponent too)
  std::size_t number_length(std::size_t p, bool& is_real) const {
    std::size_t e = p;
    if (e < s_.size() && (s_[e] == '+' || s_[e] == '-')) ++e;
    const std::size_t d0 = e;
    while (e < s_.size() && is_digit(s_[e])) ++e;
    const bool int_digits = e > d0;
    std::size_t best = int_digits ? e : 0;
    is_real = false;
    if (e < s_.size() && s_[e] == '.') {
      std::size_t f = e + 1;
      const std::size_t f0 = f;
      while (f < s_.size() && is_digit(s_[f])) ++f;
      if (f > f0) { best = f; is_real = true; e = f; }
    }
    if (best == 0) return 0;
    e = best;
    if (e < s_.size() && (s_[e] == 'e' || s_[e] == 'E')) {
      std::size_t x = e + 1;
      if (x < s_.size() && (s_[x] == '+' || s_[x] == '-')) ++x;
      const std::size_t x0 = x;
      while (x < s_.size() && is_digit(s_[x])) ++x;
      if (x > x0) { best = x; is_real = true; }
    }
    return best - p;
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

struct Fail {};

class Parser {
 public:
  explicit Parser(std::string_view s) : lex_(s) {}

  ParsedDatagram run() {
    ParsedDatagram out;
    while (true) {
      lex_.skip_ws();
      if (lex_.rest().empty()) break;
      const std::size_t start = lex_.pos();
      bool ok = true;
      bool stop_after = false;
      try {
        Command c = command(stop_after);
        out.commands.push_back(std::move(c));
      } catch (const Fail&) {
        ok = false;
      }
      if (!ok) {
        out.syntax_error = true;
        out.error_offset = error_offset_ ? error_offset_ : start;
        break;
      }
      if (stop_after) break;
    }
    return out;
  }

 private:
  [[noreturn]] void fail(std::size_t off) {
    error_offset_ = off;
    throw Fail{};
  }
  Token expect(Tok k) {
    Token t = lex_.next();
    if (t.kind != k) fail(t.offset);
    return t;
  }
  double num() {
    Token t = lex_.next();
    if (t.kind != Tok::Int && t.kind != Tok::Real) fail(t.offset);
    return t.number;
  }
  int integer() {
    Token t = lex_.next();
    if (t.kind != Tok::Int) fail(t.offset);
    long v = 0;
    auto txt = t.text;
    if (!txt.empty() && txt[0] == '+') txt.remove_prefix(1);
    auto r = std::from_chars(txt.data(), txt.data() + txt.size(), v);
    if (r.ec != std::errc{}) fail(t.offset);
    return static_cast<int>(v);
  }
  void close() { expect(Tok::Close); }

  static TeamRef side_ref(std::string_view s) {
    if (s == "our") return TeamRef::Our;
    if (s == "opp") return TeamRef::Opp;
    if (s == "l" || s == "left") return TeamRef::Left;
    if (s == "r" || s == "right") return TeamRef::Right;
    return TeamRef::Name;
  }
  static bool is_keyword(std::string_view s) {
    static constexpr std::string_view kw[] = {
        "dash", "turn", "turn_neck", "change_focus", "kick", "long_kick", "catch", "say",
        "sense_body", "score", "move", "change_view", "compression", "bye", "done", "pointto",
        "attentionto", "tackle", "clang", "ear", "synch_see", "gaussian_see", "narrow",
        "normal", "wide", "low", "high", "on", "off", "true", "false", "our", "opp", "left",
        "right", "l", "r", "partial", "complete", "p", "c", "ver"};
    for (auto k : kw) if (k == s) return true;
    return false;
  }

  DashLeg leg_args() {
    DashLeg l;
    l.power = num();
    l.dir = num();
    close();
    return l;
  }

  Command command(bool& stop_after) {
    expect(Tok::Open);
    Token name = lex_.next();
    if (name.kind != Tok::Ident) fail(name.offset);
    const std::string_view n = name.text;
    if (n == "dash") {
      DashCmd d;
      Token t = lex_.next();
      if (t.kind == Tok::Int || t.kind == Tok::Real) {
        DashLeg l{t.number, 0.0};
        Token u = lex_.next();
        if (u.kind == Tok::Int || u.kind == Tok::Real) {
          l.dir = u.number;
          close();
        } else if (u.kind != Tok::Close) {
          fail(u.offset);
        }
        d.left = d.right = l;
        d.legacy = true;
        return d;
      }
      if (t.kind != Tok::Open) fail(t.offset);
      d.legacy = false;
      for (int k = 0; k < 2; ++k) {
        Token leg = lex_.next();
        if (leg.kind != Tok::Ident || (leg.text != "l" && leg.text != "r")) fail(leg.offset);
        const bool left = leg.text == "l";
        if ((left && d.left) || (!left && d.right)) fail(leg.offset);
        (left ? d.left : d.right) = leg_args();
        Token u = lex_.next();
        if (u.kind == Tok::Close) return d;
        if (u.kind != Tok::Open || k == 1) fail(u.offset);
      }
      fail(lex_.pos());
    }
    if (n == "turn") { TurnCmd c{num()}; close(); return c; }
    if (n == "turn_neck") { TurnNeckCmd c{num()}; close(); return c; }
    if (n == "change_focus") { ChangeFocusCmd c; c.dist = num(); c.dir = num(); close(); return c; }
    if (n == "kick") { KickCmd c; c.power = num(); c.dir = num(); close(); return c; }
    if (n == "long_kick") { LongKickCmd c; c.power = num(); c.dir = num(); close(); return c; }
    if (n == "catch") { CatchCmd c{num()}; close(); return c; }
    if (n == "say") return say(stop_after);
    if (n == "sense_body") { close(); return SenseBodyCmd{}; }
    if (n == "score") { close(); return ScoreCmd{}; }
    if (n == "move") { MoveCmd c; c.x = num(); c.y = num(); close(); return c; }
    if (n == "change_view") {
      ChangeViewCmd c;
      Token w = lex_.next();
      if (w.kind != Tok::Ident) fail(w.offset);
      if (w.text == "narrow") c.width = ViewWidthArg::Narrow;
      else if (w.text == "normal") c.width = ViewWidthArg::Normal;
      else if (w.text == "wide") c.width = ViewWidthArg::Wide;
      else fail(w.offset);
      Token q = lex_.next();
      if (q.kind == Tok::Close) return c;
      if (q.kind != Tok::Ident) fail(q.offset);
      if (q.text == "low") c.quality = ViewQualityArg::Low;
      else if (q.text == "high") c.quality = ViewQualityArg::High;
      else fail(q.offset);
      close();
      return c;
    }
    if (n == "compression") { CompressionCmd c{integer()}; close(); return c; }
    if (n == "bye") { close(); return ByeCmd{}; }
    if (n == "done") { close(); return DoneCmd{}; }
    if (n == "pointto") {
      PointToCmd c;
      Token t = lex_.next();
      if (t.kind == Tok::Ident && t.text == "off") { c.off = true; close(); return c; }
      if (t.kind != Tok::Int && t.kind != Tok::Real) fail(t.offset);
      c.dist = t.number;
      c.dir = num();
      close();
      return c;
    }
    if (n == "attentionto") {
      AttentionToCmd c;
      Token t = lex_.next();
      if (t.kind == Tok::Ident && t.text == "off") { c.off = true; close(); return c; }
      if (t.kind == Tok::Ident) {
        c.team = side_ref(t.text);
        if (c.team == TeamRef::Name) {
          if (is_keyword(t.text)) fail(t.offset);
          c.team_name = std::string(t.text);
        }
      } else if (t.kind == Tok::Int) {
        // A purely numeric team name is lexed as a number; the server's grammar rejects it.
        fail(t.offset);
      } else {
        fail(t.offset);
      }
      c.unum = integer();
      close();
      return c;
    }
    if (n == "tackle") {
      TackleCmd c;
      c.power_or_dir = num();
      Token t = lex_.next();
      if (t.kind == Tok::Close) return c;
      if (t.kind != Tok::Ident) fail(t.offset);
      if (t.text == "on" || t.text == "true") c.foul = true;
      else if (t.text == "off" || t.text == "false") c.foul = false;
      else fail(t.offset);
      close();
      return c;
    }
    if (n == "clang") {
      expect(Tok::Open);
      Token v = lex_.next();
      if (v.kind != Tok::Ident || v.text != "ver") fail(v.offset);
      ClangCmd c;
      c.min = integer();
      c.max = integer();
      close();
      close();
      return c;
    }
    if (n == "ear") {
      expect(Tok::Open);
      EarCmd c;
      Token o = lex_.next();
      if (o.kind != Tok::Ident) fail(o.offset);
      if (o.text == "on") c.on = true;
      else if (o.text == "off") c.on = false;
      else fail(o.offset);
      Token t = lex_.next();
      auto mode_of = [](std::string_view s, EarMode& m) {
        if (s == "partial" || s == "p") { m = EarMode::Partial; return true; }
        if (s == "complete" || s == "c") { m = EarMode::Complete; return true; }
        return false;
      };
      if (t.kind == Tok::Close) { close(); return c; }
      if (t.kind != Tok::Ident) fail(t.offset);
      if (mode_of(t.text, c.mode)) { close(); close(); return c; }
      c.team = side_ref(t.text);
      if (c.team == TeamRef::Name) {
        if (is_keyword(t.text)) fail(t.offset);
        c.team_name = std::string(t.text);
      }
      Token m = lex_.next();
      if (m.kind == Tok::Close) { close(); return c; }
      if (m.kind != Tok::Ident || !mode_of(m.text, c.mode)) fail(m.offset);
      close();
      close();
      return c;
    }
    if (n == "synch_see") { close(); return SynchSeeCmd{}; }
    if (n == "gaussian_see") { close(); return GaussianSeeCmd{}; }
    fail(name.offset);
  }

  // say: quoted form, or the lexer's greedy unquoted form that runs to the last ')' of the
  // longest run of say characters and ends the datagram.
  Command say(bool& stop_after) {
    lex_.skip_ws();
    std::string_view rest = lex_.rest();
    if (!rest.empty() && rest[0] == '"') {
      Token t = lex_.next();
      if (t.kind != Tok::String) fail(t.offset);
      close();
      return SayCmd{std::string(t.text), true};
    }
    std::size_t run = 0;
    while (run < rest.size() && is_say_char(rest[run])) ++run;
    const std::size_t last_close = rest.substr(0, run).rfind(')');
    if (last_close == std::string_view::npos || last_close == 0) fail(lex_.pos());
    SayCmd c{std::string(rest.substr(0, last_close)), false};
    lex_.set_pos(lex_.pos() + last_close + 1);
    stop_after = false;
    return c;
  }

  Lexer lex_;
  std::size_t error_offset_ = 0;
};

}  // namespace

ParsedDatagram parse_player_commands(std::string_view text) {
  while (!text.empty() && text.back() == '\0') text.remove_suffix(1);
  return Parser(text).run();
}

std::string_view command_name(const Command& c) {
  static constexpr std::string_view names[] = {
      "dash", "turn", "turn_neck", "change_focus", "kick", "long_kick", "catch", "say",
      "sense_body", "score", "move", "change_view", "compression", "bye", "done", "pointto",
      "attentionto", "tackle", "clang", "ear", "synch_see", "gaussian_see"};
  static_assert(std::variant_size_v<Command> == std::size(names));
  return names[c.index()];
}

}  // namespace gliders::sim
