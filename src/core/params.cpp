// Parameter tables, lookup and value conversion; message/conf/option reading and writing.
// Everything here is generated from the X-macro tables in params.h.
#include "gliders/core/params.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <system_error>
#include <utility>

#include "gliders/core/sexp.h"
#include "param_numfmt.h"

namespace gliders {

namespace {

template <class P>
using Member = std::variant<int P::*, double P::*, bool P::*, std::string P::*>;

template <class P>
struct Row {
  ParamInfo info;
  Member<P> member;
};

constexpr ParamType type_tag(const char* t) {
  return t[0] == 'I' ? ParamType::Int
         : t[0] == 'D' ? ParamType::Double
         : t[0] == 'B' ? ParamType::Bool
                       : ParamType::String;
}

std::string text_of(const ParamValue& v) {
  switch (v.index()) {
    case 0: return std::to_string(std::get<int>(v));
    case 1: return format_num(std::get<double>(v));
    case 2: return std::get<bool>(v) ? "1" : "0";
    default: return "\"" + std::get<std::string>(v) + "\"";
  }
}

template <class P>
ParamValue value_of(const P& p, const Member<P>& m) {
  return std::visit([&](auto ptr) -> ParamValue { return ParamValue(p.*ptr); }, m);
}

// Built once and immutable afterwards. `infos` parallels `rows` (for the public span);
// default_text is printed from a default-constructed struct, exactly as the writers print it.
template <class P>
struct Table {
  std::vector<Row<P>> rows;
  std::vector<ParamInfo> infos;
  std::vector<std::string> default_texts;
};

#define GLIDERS_SERVER_ROW(name, type, def, ver, doc) \
  Row<ServerParams>{ParamInfo{#name, type_tag(#type), {}, ver, doc}, &ServerParams::name},
#define GLIDERS_PLAYER_ROW(name, type, def, ver, doc) \
  Row<PlayerParams>{ParamInfo{#name, type_tag(#type), {}, ver, doc}, &PlayerParams::name},

template <class P>
Table<P> make_table(std::vector<Row<P>> rows) {
  Table<P> t;
  t.rows = std::move(rows);
  std::sort(t.rows.begin(), t.rows.end(),
            [](const Row<P>& a, const Row<P>& b) { return a.info.name < b.info.name; });
  const P defaults = P::defaults();
  t.default_texts.reserve(t.rows.size());
  for (auto& r : t.rows) t.default_texts.push_back(text_of(value_of(defaults, r.member)));
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    t.rows[i].info.default_text = t.default_texts[i];
    t.infos.push_back(t.rows[i].info);
  }
  return t;
}

const Table<ServerParams>& server_table() {
  static const Table<ServerParams> t =
      make_table<ServerParams>({GLIDERS_SERVER_PARAMS(GLIDERS_SERVER_ROW)});
  return t;
}
const Table<PlayerParams>& player_table() {
  static const Table<PlayerParams> t =
      make_table<PlayerParams>({GLIDERS_PLAYER_PARAMS(GLIDERS_PLAYER_ROW)});
  return t;
}
#undef GLIDERS_SERVER_ROW
#undef GLIDERS_PLAYER_ROW

template <class P>
const Table<P>& table_for();
template <>
const Table<ServerParams>& table_for<ServerParams>() {
  return server_table();
}
template <>
const Table<PlayerParams>& table_for<PlayerParams>() {
  return player_table();
}

template <class P>
const Row<P>* find_row(std::string_view name) {
  const auto& rows = table_for<P>().rows;
  auto it = std::lower_bound(rows.begin(), rows.end(), name,
                             [](const Row<P>& r, std::string_view n) { return r.info.name < n; });
  if (it == rows.end() || it->info.name != name) return nullptr;
  return &*it;
}

template <class P>
const ParamInfo* find_info(std::string_view name) {
  const Row<P>* r = find_row<P>(name);
  if (!r) return nullptr;
  const auto& t = table_for<P>();
  return &t.infos[static_cast<std::size_t>(r - t.rows.data())];
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::optional<double> to_double(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  if (auto v = sexp::parse_double(s)) return v;
  double v = 0.0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<int> to_int(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  long long v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc() && p == s.data() + s.size()) {
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
      return std::nullopt;
    return static_cast<int>(v);
  }
  // A double that is exactly an integer ("6.0", "1e3") is accepted for an int parameter.
  if (auto d = to_double(s); d && std::isfinite(*d) && std::floor(*d) == *d &&
                             std::fabs(*d) <= std::numeric_limits<int>::max())
    return static_cast<int>(*d);
  return std::nullopt;
}

std::optional<bool> to_bool(std::string_view s) {
  const std::string l = lower(s);
  if (l == "1" || l == "true" || l == "on") return true;
  if (l == "0" || l == "false" || l == "off") return false;
  return std::nullopt;
}

std::string_view unquote(std::string_view s) {
  if (s.size() >= 2 && ((s.front() == '"' && s.back() == '"') || (s.front() == '\'' && s.back() == '\'')))
    return s.substr(1, s.size() - 2);
  return s;
}

template <class P>
Result<void> set_value(P& p, std::string_view name, const ParamValue& value) {
  const Row<P>* r = find_row<P>(name);
  if (!r) return fail(std::string(name), 0, "unknown parameter '" + std::string(name) + "'");
  return std::visit(
      [&](auto ptr) -> Result<void> {
        using T = std::remove_reference_t<decltype(p.*ptr)>;
        if (const T* v = std::get_if<T>(&value)) {
          p.*ptr = *v;
          return {};
        }
        if constexpr (std::is_same_v<T, double>) {
          if (const int* iv = std::get_if<int>(&value)) {
            p.*ptr = *iv;
            return {};
          }
        }
        return fail(std::string(name), 0,
                    "parameter " + std::string(name) + " needs a " +
                        std::string(param_type_name(r->info.type)) + " value, got " + text_of(value));
      },
      r->member);
}

template <class P>
Result<void> set_from_text(P& p, std::string_view name, std::string_view text) {
  const Row<P>* r = find_row<P>(name);
  if (!r) return fail(std::string(name), 0, "unknown parameter '" + std::string(name) + "'");
  auto bad = [&]() {
    return fail(std::string(name), 0,
                "parameter " + std::string(name) + ": bad " +
                    std::string(param_type_name(r->info.type)) + " value '" + std::string(text) + "'");
  };
  switch (r->info.type) {
    case ParamType::Int: {
      auto v = to_int(unquote(text));
      if (!v) return bad();
      p.*std::get<int P::*>(r->member) = *v;
      return {};
    }
    case ParamType::Double: {
      auto v = to_double(unquote(text));
      if (!v) return bad();
      p.*std::get<double P::*>(r->member) = *v;
      return {};
    }
    case ParamType::Bool: {
      auto v = to_bool(unquote(text));
      if (!v) return bad();
      p.*std::get<bool P::*>(r->member) = *v;
      return {};
    }
    case ParamType::String:
      p.*std::get<std::string P::*>(r->member) = std::string(unquote(text));
      return {};
  }
  return bad();
}

template <class P>
std::string param_message(const P& p, std::string_view head, int protocol) {
  std::string out;
  out.reserve(6000);
  out += '(';
  out += head;
  out += ' ';
  for (const auto& r : table_for<P>().rows) {
    if (r.info.version > protocol) continue;
    out += '(';
    out += r.info.name;
    out += ' ';
    out += text_of(value_of(p, r.member));
    out += ')';
  }
  out += ')';
  return out;
}

template <class P>
Result<Warnings> apply_message(std::string_view message, std::string_view head, P& p) {
  const std::string where = std::string(head) + " message";
  auto doc = sexp::parse(message, where);
  if (!doc) return tl::unexpected(doc.error());
  if (doc->size() != 1) return fail(where, 0, "expected exactly one expression, got " + std::to_string(doc->size()));
  const sexp::View top = (*doc)[0];
  if (!top.is_list() || top.head() != head)
    return fail(where, top.offset(), "expected (" + std::string(head) + " ...)");
  Warnings warnings;
  bool first = true;
  for (sexp::View item : top) {
    if (first) {  // the head atom
      first = false;
      continue;
    }
    if (!item.is_list() || item.size() != 2 || !item[0].is_atom())
      return fail(where, item.offset(), "expected (NAME VALUE)");
    const std::string_view name = item[0].text();
    const Row<P>* r = find_row<P>(name);
    if (!r) {
      warnings.push_back(where + ": unknown parameter '" + std::string(name) + "' ignored");
      continue;
    }
    const sexp::View val = item[1];
    Result<void> res;
    if (val.is_string()) {
      if (r->info.type != ParamType::String)
        return fail(where, val.offset(),
                    "parameter " + std::string(name) + ": bad " +
                        std::string(param_type_name(r->info.type)) + " value \"" +
                        std::string(val.text()) + "\"");
      res = set_value(p, name, ParamValue(val.unescaped()));
    } else if (val.is_atom()) {
      res = set_from_text(p, name, val.text());
    } else {
      return fail(where, val.offset(), "parameter " + std::string(name) + ": value is a list");
    }
    if (!res) return fail(where, val.offset(), res.error().what);
  }
  return warnings;
}

// Splits "ns::name" into (ns, name); ns empty when there is no "::".
std::pair<std::string_view, std::string_view> split_ns(std::string_view full) {
  auto pos = full.find("::");
  if (pos == std::string_view::npos) return {{}, full};
  return {full.substr(0, pos), full.substr(pos + 2)};
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Applies name (possibly namespaced) = value. `where` prefixes warnings and errors.
Result<Warnings> apply_assignment(std::string_view full_name, std::string_view value,
                                  const std::string& where, std::size_t offset, ServerParams& sp,
                                  PlayerParams& pp) {
  Warnings w;
  auto [ns, name] = split_ns(full_name);
  if (name == "version") return w;  // the stamp of the writing server version, in every module
  Result<void> res;
  if (ns == "server" || (ns.empty() && find_row<ServerParams>(name))) {
    if (!find_row<ServerParams>(name)) {
      w.push_back(where + ": unknown parameter 'server::" + std::string(name) + "' ignored");
      return w;
    }
    res = set_from_text(sp, name, value);
  } else if (ns == "player" || (ns.empty() && find_row<PlayerParams>(name))) {
    if (!find_row<PlayerParams>(name)) {
      w.push_back(where + ": unknown parameter 'player::" + std::string(name) + "' ignored");
      return w;
    }
    res = set_from_text(pp, name, value);
  } else {
    w.push_back(where + ": unknown parameter '" + std::string(full_name) + "' ignored");
    return w;
  }
  if (!res) return fail(where, offset, res.error().what);
  return w;
}

template <class P>
std::string conf_text(const P& p, std::string_view ns) {
  // rcssserver writes the conf file grouped by type (int, bool, double, string), each group in
  // alphabetical order, after a version stamp.
  std::string out = "/* " + std::string(ns) + " Configuration file */\n";
  out += "\n# " + std::string(ns) + "::version\n" + std::string(ns) + "::version = '19.0.0'\n";
  for (ParamType t : {ParamType::Int, ParamType::Bool, ParamType::Double, ParamType::String}) {
    for (const auto& r : table_for<P>().rows) {
      if (r.info.type != t) continue;
      const ParamValue v = value_of(p, r.member);
      std::string text;
      switch (t) {
        case ParamType::Bool: text = std::get<bool>(v) ? "true" : "false"; break;
        case ParamType::String: text = "'" + std::get<std::string>(v) + "'"; break;
        default: text = text_of(v); break;
      }
      out += "\n# " + std::string(ns) + "::" + std::string(r.info.name) + "\n";
      out += std::string(ns) + "::" + std::string(r.info.name) + " = " + text + "\n";
    }
  }
  out += '\n';
  return out;
}

}  // namespace

std::string_view param_type_name(ParamType t) {
  switch (t) {
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::Bool: return "bool";
    case ParamType::String: return "string";
  }
  return "?";
}

// ---- ServerParams / PlayerParams members ----------------------------------------------------

std::span<const ParamInfo> ServerParams::table() { return server_table().infos; }
std::span<const ParamInfo> PlayerParams::table() { return player_table().infos; }
const ParamInfo* ServerParams::find(std::string_view name) { return find_info<ServerParams>(name); }
const ParamInfo* PlayerParams::find(std::string_view name) { return find_info<PlayerParams>(name); }

std::optional<ParamValue> ServerParams::get(std::string_view name) const {
  const auto* r = find_row<ServerParams>(name);
  if (!r) return std::nullopt;
  return value_of(*this, r->member);
}
std::optional<ParamValue> PlayerParams::get(std::string_view name) const {
  const auto* r = find_row<PlayerParams>(name);
  if (!r) return std::nullopt;
  return value_of(*this, r->member);
}
std::optional<std::string> ServerParams::get_text(std::string_view name) const {
  auto v = get(name);
  if (!v) return std::nullopt;
  return text_of(*v);
}
std::optional<std::string> PlayerParams::get_text(std::string_view name) const {
  auto v = get(name);
  if (!v) return std::nullopt;
  return text_of(*v);
}
Result<void> ServerParams::set(std::string_view name, const ParamValue& value) {
  return set_value(*this, name, value);
}
Result<void> PlayerParams::set(std::string_view name, const ParamValue& value) {
  return set_value(*this, name, value);
}
Result<void> ServerParams::set_text(std::string_view name, std::string_view text) {
  return set_from_text(*this, name, text);
}
Result<void> PlayerParams::set_text(std::string_view name, std::string_view text) {
  return set_from_text(*this, name, text);
}

// ---- messages -------------------------------------------------------------------------------

std::string server_param_message(const ServerParams& sp, int protocol) {
  return param_message(sp, "server_param", protocol);
}
std::string player_param_message(const PlayerParams& pp, int protocol) {
  return param_message(pp, "player_param", protocol);
}

Result<Warnings> apply_server_param_message(std::string_view message, ServerParams& sp) {
  return apply_message(message, "server_param", sp);
}
Result<Warnings> apply_player_param_message(std::string_view message, PlayerParams& pp) {
  return apply_message(message, "player_param", pp);
}

Result<ServerParams> parse_server_param_message(std::string_view message, Warnings* warnings) {
  ServerParams sp;
  auto w = apply_server_param_message(message, sp);
  if (!w) return tl::unexpected(w.error());
  if (warnings) warnings->insert(warnings->end(), w->begin(), w->end());
  return sp;
}
Result<PlayerParams> parse_player_param_message(std::string_view message, Warnings* warnings) {
  PlayerParams pp;
  auto w = apply_player_param_message(message, pp);
  if (!w) return tl::unexpected(w.error());
  if (warnings) warnings->insert(warnings->end(), w->begin(), w->end());
  return pp;
}

// ---- options and conf files -----------------------------------------------------------------

Result<Warnings> apply_option(std::string_view option, ServerParams& sp, PlayerParams& pp) {
  const std::string where = "option '" + std::string(option) + "'";
  std::string_view o = trim(option);
  while (!o.empty() && o.front() == '-') o.remove_prefix(1);
  std::size_t sep = o.find('=');
  if (sep == std::string_view::npos) sep = o.find_first_of(" \t");
  if (sep == std::string_view::npos) return fail(where, 0, "expected NAMESPACE::NAME=VALUE");
  const std::string_view name = trim(o.substr(0, sep));
  const std::string_view value = trim(o.substr(sep + 1));
  if (name.empty()) return fail(where, 0, "missing parameter name");
  if (name == "include") return Warnings{where + ": include of " + std::string(value) + " not followed"};
  return apply_assignment(name, value, where, 0, sp, pp);
}

Result<Warnings> apply_options(std::span<const std::string> options, ServerParams& sp, PlayerParams& pp) {
  Warnings all;
  for (const auto& o : options) {
    auto w = apply_option(o, sp, pp);
    if (!w) return w;
    all.insert(all.end(), w->begin(), w->end());
  }
  return all;
}

Result<Warnings> apply_conf(std::string_view text, std::string_view where, ServerParams& sp,
                            PlayerParams& pp) {
  Warnings all;
  const std::string w_name(where);
  std::size_t pos = 0;
  std::size_t line_no = 0;
  bool in_comment = false;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::size_t line_offset = pos;
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    // Strip /* ... */ comments, which may span lines.
    std::string buf;
    std::size_t i = 0;
    while (i < line.size()) {
      if (in_comment) {
        auto close = line.find("*/", i);
        if (close == std::string_view::npos) {
          i = line.size();
        } else {
          in_comment = false;
          i = close + 2;
        }
      } else {
        auto open = line.find("/*", i);
        if (open == std::string_view::npos) {
          buf.append(line.substr(i));
          i = line.size();
        } else {
          buf.append(line.substr(i, open - i));
          in_comment = true;
          i = open + 2;
        }
      }
    }
    std::string_view l = trim(buf);
    if (l.empty() || l.front() == '#') continue;
    const std::string where_line = w_name + ":" + std::to_string(line_no);
    std::size_t sep = l.find('=');
    if (sep == std::string_view::npos) sep = l.find_first_of(" \t");
    if (sep == std::string_view::npos) {
      all.push_back(where_line + ": line without a value ignored: " + std::string(l));
      continue;
    }
    const std::string_view name = trim(l.substr(0, sep));
    const std::string_view value = trim(l.substr(sep + 1));
    if (name == "include") {
      all.push_back(where_line + ": include of " + std::string(value) + " not followed");
      continue;
    }
    auto w = apply_assignment(name, value, where_line, line_offset, sp, pp);
    if (!w) return fail(w_name, line_offset, "line " + std::to_string(line_no) + ": " + w.error().what);
    all.insert(all.end(), w->begin(), w->end());
  }
  if (in_comment) all.push_back(w_name + ": unterminated /* comment at end of file");
  return all;
}

std::string server_conf_text(const ServerParams& sp) { return conf_text(sp, "server"); }
std::string player_conf_text(const PlayerParams& pp) { return conf_text(pp, "player"); }

}  // namespace gliders
