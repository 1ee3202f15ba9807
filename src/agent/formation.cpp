// Delaunay/static formations, agent2d formation file readers, built-in formations.
#include "gliders/agent/formation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "gliders/core/geometry.h"
#include "gliders/core/voronoi.h"

namespace gliders::agent {

namespace {

std::string type_from_name(const std::string& name) {
  if (name.find("Goalie") != std::string::npos) return "G";
  if (name.find("Back") != std::string::npos) return "DF";
  if (name.find("Half") != std::string::npos) return "MF";
  return "FW";
}

std::string side_from_symmetry(int symmetry) { return symmetry == 0 ? "C" : symmetry < 0 ? "L" : "R"; }

std::vector<std::string> split(std::string_view s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) { out.push_back(cur); cur.clear(); } else if (c != '\r') cur += c;
  }
  out.push_back(cur);
  return out;
}

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\r') {
      if (!cur.empty()) out.push_back(cur), cur.clear();
    } else cur += c;
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool to_double(const std::string& s, double& v) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  while (b < e && *b == ' ') ++b;
  if (b < e && *b == '+') ++b;
  auto r = std::from_chars(b, e, v);
  return r.ec == std::errc() && r.ptr == e && std::isfinite(v);
}
bool to_int(const std::string& s, int& v) {
  auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

struct Lines {
  std::vector<std::pair<std::string, std::size_t>> lines;  // text, byte offset
  explicit Lines(std::string_view text) {
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      std::string line(text.substr(start, end - start));
      while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
      std::size_t lead = line.find_first_not_of(" \t");
      if (lead != std::string::npos && line[lead] != '#') lines.emplace_back(line.substr(lead), start + lead);
      if (end == text.size()) break;
      start = end + 1;
    }
  }
};

Result<Formation> parse_csv(const Lines& L, std::string_view where) {
  auto roles = Formation::default_roles();
  FormationMeta meta;
  meta.format = FormationFormat::Csv;
  std::vector<FormationSample> samples;
  bool in_data = false;
  for (const auto& [line, off] : L.lines) {
    auto f = split(line, ',');
    if (!in_data) {
      if (f[0] == "RoleName") {
        if (f.size() != 12) return fail(std::string(where), off, "RoleName needs 11 names");
        for (int i = 0; i < 11; ++i) roles[static_cast<std::size_t>(i)].name = f[static_cast<std::size_t>(i) + 1];
      } else if (f[0] == "RoleType") {
        if (f.size() != 12) return fail(std::string(where), off, "RoleType needs 11 types");
        for (int i = 0; i < 11; ++i) roles[static_cast<std::size_t>(i)].type = f[static_cast<std::size_t>(i) + 1];
      } else if (f[0] == "SymmetryNumber") {
        if (f.size() != 12) return fail(std::string(where), off, "SymmetryNumber needs 11 numbers");
        for (int i = 0; i < 11; ++i)
          if (!to_int(f[static_cast<std::size_t>(i) + 1], roles[static_cast<std::size_t>(i)].symmetry))
            return fail(std::string(where), off, "bad symmetry number");
      } else if (f[0] == "Marker" || f[0] == "SetplayMarker") {
        (f[0] == "Marker" ? meta.csv_marker : meta.csv_setplay_marker) = line.substr(f[0].size());
      } else if (f[0] == "SampleData") {
        in_data = true;
      } else if (f[0] == "Method") {
        if (f.size() < 2 || f[1] != "DelaunayTriangulation")
          return fail(std::string(where), off, "only the DelaunayTriangulation method is supported");
      }
      continue;
    }
    if (f[0] == "Size" || f[0] == "idx") continue;
    if (f.size() != 25) return fail(std::string(where), off, "a sample needs idx, ball and 11 positions (25 fields)");
    std::array<double, 24> v{};
    for (std::size_t i = 0; i < 24; ++i)
      if (!to_double(f[i + 1], v[i])) return fail(std::string(where), off, "bad number '" + f[i + 1] + "'");
    FormationSample s;
    s.ball = {v[0], v[1]};
    for (std::size_t u = 0; u < 11; ++u) s.players[u] = {v[2 + 2 * u], v[3 + 2 * u]};
    samples.push_back(s);
  }
  if (samples.empty()) return fail(std::string(where), 0, "no samples");
  for (auto& r : roles) {
    if (r.type.empty()) r.type = type_from_name(r.name);
    r.side = side_from_symmetry(r.symmetry);
  }
  auto f = Formation::from_samples(std::move(samples), roles);
  if (f) f->set_meta(std::move(meta));
  return f;
}

Result<Formation> parse_text(const Lines& L, std::string_view where) {
  const auto& lines = L.lines;
  auto roles = Formation::default_roles();
  auto head = words(lines[0].first);
  const bool is_static = head.size() >= 2 && head[1] == "Static";
  if (!is_static && !(head.size() >= 2 && head[1] == "DelaunayTriangulation"))
    return fail(std::string(where), lines[0].second, "unknown formation method");
  std::size_t i = 1;
  if (is_static) {
    std::array<Vec2, 11> pos{};
    std::array<bool, 11> seen{};
    for (; i < lines.size(); ++i) {
      auto w = words(lines[i].first);
      if (w[0] == "Begin" || w[0] == "End") continue;
      int u = 0;
      double x = 0, y = 0;
      if (w.size() < 4 || !to_int(w[0], u) || u < 1 || u > 11 || !to_double(w[w.size() - 2], x) ||
          !to_double(w[w.size() - 1], y))
        return fail(std::string(where), lines[i].second, "expected 'unum role x y'");
      pos[static_cast<std::size_t>(u - 1)] = {x, y};
      seen[static_cast<std::size_t>(u - 1)] = true;
      roles[static_cast<std::size_t>(u - 1)] = {w[1], type_from_name(w[1]), 0, "C"};
    }
    for (bool b : seen)
      if (!b) return fail(std::string(where), 0, "static formation lacks a player");
    Formation f = Formation::from_positions(pos, roles);
    FormationMeta meta;
    meta.format = FormationFormat::Static;
    meta.static_method = true;
    f.set_meta(std::move(meta));
    return f;
  }
  std::vector<FormationSample> samples;
  for (; i < lines.size(); ++i) {
    auto w = words(lines[i].first);
    const auto off = lines[i].second;
    if (w[0] == "Begin" && w.size() >= 2 && w[1] == "Roles") {
      for (++i; i < lines.size(); ++i) {
        auto r = words(lines[i].first);
        if (r[0] == "End") break;
        int u = 0, sym = 0;
        if (r.size() < 3 || !to_int(r[0], u) || u < 1 || u > 11 || !to_int(r[2], sym))
          return fail(std::string(where), lines[i].second, "expected 'unum role symmetry'");
        roles[static_cast<std::size_t>(u - 1)] = {r[1], type_from_name(r[1]), sym, side_from_symmetry(sym)};
      }
      continue;
    }
    if (w[0] == "Begin" && w.size() >= 2 && w[1] == "Samples") continue;
    if (w[0] == "End") continue;
    if (w[0] == "-----") {
      FormationSample s;
      std::size_t k = i + 1;
      if (k >= lines.size()) return fail(std::string(where), off, "truncated sample");
      auto b = words(lines[k].first);
      if (b.size() != 3 || b[0] != "Ball" || !to_double(b[1], s.ball.x) || !to_double(b[2], s.ball.y))
        return fail(std::string(where), lines[k].second, "expected 'Ball x y'");
      for (int u = 1; u <= 11; ++u) {
        ++k;
        if (k >= lines.size()) return fail(std::string(where), off, "truncated sample");
        auto p = words(lines[k].first);
        int n = 0;
        Vec2 v;
        if (p.size() != 3 || !to_int(p[0], n) || n != u || !to_double(p[1], v.x) || !to_double(p[2], v.y))
          return fail(std::string(where), lines[k].second, "expected '" + std::to_string(u) + " x y'");
        s.players[static_cast<std::size_t>(u - 1)] = v;
      }
      samples.push_back(s);
      i = k;
      continue;
    }
    return fail(std::string(where), off, "unexpected line '" + lines[i].first + "'");
  }
  if (samples.empty()) return fail(std::string(where), 0, "no samples");
  auto f = Formation::from_samples(std::move(samples), roles);
  if (f) {
    FormationMeta meta;
    meta.format = FormationFormat::TextV2;
    f->set_meta(std::move(meta));
  }
  return f;
}

// helios-base / librcsc 2023+ JSON form: {"method": "DelaunayTriangulation", "role": [{"number",
// "name", "type", "pair"} x11], "data": [{"index", "ball": {"x","y"}, "1": {"x","y"}, ...}]}.
// Errors name the JSON pointer of the offending value (the byte offset only for syntax errors).
Result<Formation> parse_json(std::string_view text, std::string_view where) {
  using nlohmann::json;
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    return fail(std::string(where), e.byte > 0 ? e.byte - 1 : 0, std::string("bad JSON: ") + e.what());
  }
  auto bad = [&](const std::string& at, const std::string& what) { return fail(std::string(where) + " " + at, 0, what); };
  if (!doc.is_object()) return bad("/", "the top level must be an object");
  const auto method = doc.find("method");
  if (method == doc.end() || !method->is_string()) return bad("/method", "missing method name");
  const std::string m = method->get<std::string>();
  if (m != "DelaunayTriangulation" && m != "Static")
    return bad("/method", "unsupported method '" + m + "' (DelaunayTriangulation or Static)");

  auto roles = Formation::default_roles();
  const auto role_array = doc.find("role");
  if (role_array == doc.end() || !role_array->is_array()) return bad("/role", "missing role array");
  std::array<bool, 11> role_seen{};
  for (std::size_t i = 0; i < role_array->size(); ++i) {
    const json& r = (*role_array)[i];
    const std::string at = "/role/" + std::to_string(i);
    if (!r.is_object()) return bad(at, "a role must be an object");
    const auto number = r.find("number"), name = r.find("name"), type = r.find("type"), pair = r.find("pair");
    if (number == r.end() || !number->is_number_integer()) return bad(at + "/number", "missing integer number");
    const int unum = number->get<int>();
    if (unum < 1 || unum > 11) return bad(at + "/number", "number must be 1..11, not " + std::to_string(unum));
    if (name == r.end() || !name->is_string()) return bad(at + "/name", "missing role name");
    if (type == r.end() || !type->is_string()) return bad(at + "/type", "missing role type");
    const std::string t = type->get<std::string>();
    // librcsc writes "Unknown" for the roles of a static formation, where types mean nothing.
    if (t != "G" && t != "DF" && t != "MF" && t != "FW" && !(t == "Unknown" && m == "Static"))
      return bad(at + "/type", "role type must be G, DF, MF or FW, not '" + t + "'");
    if (pair == r.end() || !pair->is_number_integer()) return bad(at + "/pair", "missing integer pair");
    const int sym = pair->get<int>();
    if (sym < -1 || sym > 11) return bad(at + "/pair", "pair must be -1..11");
    const auto u = static_cast<std::size_t>(unum - 1);
    if (role_seen[u]) return bad(at + "/number", "role " + std::to_string(unum) + " given twice");
    role_seen[u] = true;
    // librcsc's own rule when the file has no side: the lower number of a pair is on the left
    std::string side = sym == 0 ? "C" : unum < sym ? "L" : "R";
    if (const auto s = r.find("side"); s != r.end()) {
      if (!s->is_string() || (*s != "C" && *s != "L" && *s != "R")) return bad(at + "/side", "side must be C, L or R");
      side = s->get<std::string>();
    }
    roles[u] = {name->get<std::string>(), t, sym, side};
  }
  for (std::size_t u = 0; u < 11; ++u)
    if (!role_seen[u]) return bad("/role", "no role for player " + std::to_string(u + 1));

  const auto data = doc.find("data");
  if (data == doc.end() || !data->is_array() || data->empty()) return bad("/data", "missing or empty data array");
  auto point = [&](const json& sample, const std::string& key, const std::string& at, Vec2& out) -> Result<bool> {
    const auto p = sample.find(key);
    if (p == sample.end() || !p->is_object()) return bad(at + "/" + key, "missing position");
    const auto x = p->find("x"), y = p->find("y");
    if (x == p->end() || !x->is_number()) return bad(at + "/" + key + "/x", "missing number");
    if (y == p->end() || !y->is_number()) return bad(at + "/" + key + "/y", "missing number");
    out = {x->get<double>(), y->get<double>()};
    if (!std::isfinite(out.x) || !std::isfinite(out.y)) return bad(at + "/" + key, "not a finite position");
    return true;
  };
  std::vector<FormationSample> samples;
  for (std::size_t i = 0; i < data->size(); ++i) {
    const json& d = (*data)[i];
    const std::string at = "/data/" + std::to_string(i);
    if (!d.is_object()) return bad(at, "a sample must be an object");
    FormationSample s;
    if (auto ok = point(d, "ball", at, s.ball); !ok) return tl::unexpected(ok.error());
    for (std::size_t u = 0; u < 11; ++u)
      if (auto ok = point(d, std::to_string(u + 1), at, s.players[u]); !ok) return tl::unexpected(ok.error());
    samples.push_back(s);
  }
  FormationMeta meta;
  meta.format = FormationFormat::Json;
  meta.static_method = m == "Static";
  if (const auto v = doc.find("version"); v != doc.end()) {
    if (!v->is_string()) return bad("/version", "version must be a string");
    meta.version = v->get<std::string>();
  }
  if (m == "Static") {
    Formation f = Formation::from_positions(samples.front().players, roles, samples.front().ball);
    f.set_meta(std::move(meta));
    return f;
  }
  auto f = Formation::from_samples(std::move(samples), roles);
  if (f) f->set_meta(std::move(meta));
  return f;
}

/// Nearest point to p on triangle (a, b, c) and whether p is inside.
Vec2 nearest_on_triangle(Vec2 p, Vec2 a, Vec2 b, Vec2 c) {
  const double s1 = (b - a).cross(p - a), s2 = (c - b).cross(p - b), s3 = (a - c).cross(p - c);
  if ((s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0)) return p;
  Vec2 best = Segment(a, b).nearest_point(p);
  for (Vec2 q : {Segment(b, c).nearest_point(p), Segment(c, a).nearest_point(p)})
    if (q.dist2(p) < best.dist2(p)) best = q;
  return best;
}

}  // namespace

std::array<FormationRole, 11> Formation::default_roles() {
  return {{{"Goalie", "G", 0, "C"}, {"CenterBack", "DF", -1, "L"}, {"CenterBack", "DF", 2, "R"},
           {"SideBack", "DF", -1, "L"}, {"SideBack", "DF", 4, "R"}, {"DefensiveHalf", "MF", 0, "C"},
           {"OffensiveHalf", "MF", -1, "L"}, {"OffensiveHalf", "MF", 7, "R"}, {"SideForward", "FW", -1, "L"},
           {"SideForward", "FW", 9, "R"}, {"CenterForward", "FW", 0, "C"}}};
}

Result<Formation> Formation::from_samples(std::vector<FormationSample> samples,
                                          std::array<FormationRole, 11> roles) {
  if (samples.empty()) return fail("formation", 0, "no samples");
  Formation f;
  f.roles_ = std::move(roles);
  f.samples_ = std::move(samples);
  for (const auto& s : f.samples_) f.sites_.push_back(s.ball);
  // Ties resolved by a stated rule, so that the editor's JavaScript finds the same triangles.
  if (f.samples_.size() >= 3) f.triangles_ = canonical_delaunay_triangles(f.sites_);
  return f;
}

Formation Formation::from_positions(const std::array<Vec2, 11>& positions, std::array<FormationRole, 11> roles,
                                    Vec2 ball) {
  Formation f;
  f.roles_ = std::move(roles);
  f.samples_.push_back({ball, positions});
  f.sites_.push_back(ball);
  f.meta_.static_method = true;
  f.meta_.format = FormationFormat::Static;
  return f;
}

Result<Formation> Formation::parse(std::string_view text, std::string_view where) {
  const auto lead = text.find_first_not_of(" \t\r\n");
  if (lead != std::string_view::npos && (text[lead] == '{' || text[lead] == '[')) return parse_json(text, where);
  Lines L(text);
  if (L.lines.empty()) return fail(std::string(where), 0, "empty formation file");
  const std::string& first = L.lines[0].first;
  if (first.rfind("Formation", 0) == 0) return parse_text(L, where);
  if (first.find(',') != std::string::npos) return parse_csv(L, where);
  return fail(std::string(where), L.lines[0].second, "unknown formation format");
}

Result<Formation> Formation::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail(path, 0, "cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

namespace {

// Shortest text that reads back as the same double; "-0" is written as "0".
std::string number(double v) {
  if (v == 0.0) return "0";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

const char* format_name(FormationFormat f) {
  switch (f) {
    case FormationFormat::Csv: return "csv";
    case FormationFormat::TextV2: return "v2";
    case FormationFormat::Static: return "static";
    case FormationFormat::Json: return "json";
  }
  return "csv";
}

int Formation::pair_of(int unum) const {
  const int u = std::clamp(unum, 1, 11);
  const int sym = roles_[static_cast<std::size_t>(u - 1)].symmetry;
  if (meta_.format == FormationFormat::Json) return sym > 0 && sym <= 11 && sym != u ? sym : 0;
  if (sym > 0 && sym <= 11 && sym != u) return sym;
  if (sym == -1)  // the original of a pair: its partner names it
    for (int v = 1; v <= 11; ++v)
      if (v != u && roles_[static_cast<std::size_t>(v - 1)].symmetry == u) return v;
  return 0;
}

void Formation::convert_to(FormationFormat to) {
  const bool was_json = meta_.format == FormationFormat::Json, is_json = to == FormationFormat::Json;
  if (was_json != is_json) {
    std::array<int, 11> pairs{};
    for (int u = 1; u <= 11; ++u) pairs[static_cast<std::size_t>(u - 1)] = pair_of(u);
    for (int u = 1; u <= 11; ++u) {
      const int p = pairs[static_cast<std::size_t>(u - 1)];
      auto& r = roles_[static_cast<std::size_t>(u - 1)];
      r.symmetry = is_json || p == 0 ? p : u < p ? -1 : p;
      if (!is_json) r.side = side_from_symmetry(r.symmetry);  // CSV and v2 keep no side of their own
    }
  }
  meta_.format = to;
}

std::string Formation::to_csv() const {
  std::ostringstream o;
  o << "Method,DelaunayTriangulation\nRoleNumber";
  for (int i = 1; i <= 11; ++i) o << ',' << i;
  o << "\nRoleName";
  for (const auto& r : roles_) o << ',' << r.name;
  o << "\nRoleType";
  for (const auto& r : roles_) o << ',' << r.type;
  o << "\nSymmetryNumber";
  for (const auto& r : roles_) o << ',' << r.symmetry;
  // librcsc's reader needs both marker lines; agent2d's default marks nobody.
  const std::string no_marks = ",0,0,0,0,0,0,0,0,0,0,0";
  o << "\nMarker" << (meta_.csv_marker.empty() ? no_marks : meta_.csv_marker);
  o << "\nSetplayMarker" << (meta_.csv_setplay_marker.empty() ? no_marks : meta_.csv_setplay_marker);
  o << "\nSampleData\nSize," << samples_.size() << "\nidx,ballX,ballY";
  for (int i = 1; i <= 11; ++i) o << ',' << i << "X," << i << 'Y';
  o << '\n';
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    o << k << ',' << number(samples_[k].ball.x) << ',' << number(samples_[k].ball.y);
    for (const auto& p : samples_[k].players) o << ',' << number(p.x) << ',' << number(p.y);
    o << '\n';
  }
  return o.str();
}

std::string Formation::to_text_v2() const {
  std::ostringstream o;
  o << "Formation DelaunayTriangulation 2\nBegin Roles\n";
  for (int u = 1; u <= 11; ++u) {
    const auto& r = roles_[static_cast<std::size_t>(u - 1)];
    o << u << ' ' << r.name << ' ' << r.symmetry << '\n';
  }
  o << "End Roles\nBegin Samples 2 " << samples_.size() << '\n';
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    o << "----- " << k << " -----\nBall " << number(samples_[k].ball.x) << ' ' << number(samples_[k].ball.y) << '\n';
    for (std::size_t u = 0; u < 11; ++u)
      o << u + 1 << ' ' << number(samples_[k].players[u].x) << ' ' << number(samples_[k].players[u].y) << '\n';
  }
  o << "End Samples\n";
  return o.str();
}

std::string Formation::to_static_text() const {
  std::ostringstream o;
  o << "Formation Static\n";
  for (std::size_t u = 0; u < 11; ++u)
    o << u + 1 << ' ' << roles_[u].name << ' ' << number(samples_[0].players[u].x) << ' '
      << number(samples_[0].players[u].y) << '\n';
  return o.str();
}

std::string Formation::to_json() const {
  using nlohmann::ordered_json;
  ordered_json doc;
  if (meta_.version) doc["version"] = *meta_.version;
  doc["method"] = meta_.static_method ? "Static" : "DelaunayTriangulation";
  doc["role"] = ordered_json::array();
  for (int u = 1; u <= 11; ++u) {
    const auto& r = roles_[static_cast<std::size_t>(u - 1)];
    ordered_json role;
    role["number"] = u;
    role["name"] = r.name;
    role["type"] = r.type;
    role["side"] = r.side.empty() ? "C" : r.side;
    role["pair"] = r.symmetry;
    doc["role"].push_back(std::move(role));
  }
  doc["data"] = ordered_json::array();
  const auto xy = [](Vec2 p) {
    ordered_json j;
    j["x"] = p.x;
    j["y"] = p.y;
    return j;
  };
  const std::size_t n = meta_.static_method ? 1 : samples_.size();
  for (std::size_t k = 0; k < n; ++k) {
    ordered_json d;
    d["index"] = k;
    d["ball"] = xy(samples_[k].ball);
    for (std::size_t u = 0; u < 11; ++u) d[std::to_string(u + 1)] = xy(samples_[k].players[u]);
    doc["data"].push_back(std::move(d));
  }
  return doc.dump(2) + "\n";
}

std::string Formation::serialize() const {
  switch (meta_.format) {
    case FormationFormat::TextV2: return to_text_v2();
    case FormationFormat::Static: return to_static_text();
    case FormationFormat::Json: return to_json();
    case FormationFormat::Csv: break;
  }
  return to_csv();
}

std::array<Vec2, 11> Formation::positions(Vec2 ball) const {
  // a lost ball estimate (NaN) falls in no triangle and is nearest to none: use the centre
  if (!std::isfinite(ball.x) || !std::isfinite(ball.y)) ball = Vec2{};
  if (samples_.size() == 1) return samples_[0].players;
  if (triangles_.empty()) {
    // fewer than 3 (or collinear) samples: nearest sample
    std::size_t best = 0;
    for (std::size_t k = 1; k < samples_.size(); ++k)
      if (samples_[k].ball.dist2(ball) < samples_[best].ball.dist2(ball)) best = k;
    return samples_[best].players;
  }
  // triangle holding the ball, or the one nearest to it (ball moved onto it)
  int tri = find_triangle(sites_, triangles_, ball);
  Vec2 p = ball;
  if (tri < 0) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
      const auto& T = triangles_[t];
      const Vec2 q = nearest_on_triangle(ball, sites_[static_cast<std::size_t>(T[0])],
                                         sites_[static_cast<std::size_t>(T[1])], sites_[static_cast<std::size_t>(T[2])]);
      if (q.dist2(ball) < best) { best = q.dist2(ball); tri = static_cast<int>(t); p = q; }
    }
  }
  const auto& T = triangles_[static_cast<std::size_t>(tri)];
  const Vec2 a = sites_[static_cast<std::size_t>(T[0])], b = sites_[static_cast<std::size_t>(T[1])],
             c = sites_[static_cast<std::size_t>(T[2])];
  const double area = (b - a).cross(c - a);
  double wa = (b - p).cross(c - p) / area, wb = (c - p).cross(a - p) / area;
  wa = std::clamp(wa, 0.0, 1.0);
  wb = std::clamp(wb, 0.0, 1.0 - wa);
  const double wc = 1.0 - wa - wb;
  std::array<Vec2, 11> out{};
  const auto& A = samples_[static_cast<std::size_t>(T[0])].players;
  const auto& B = samples_[static_cast<std::size_t>(T[1])].players;
  const auto& C = samples_[static_cast<std::size_t>(T[2])].players;
  for (std::size_t u = 0; u < 11; ++u) out[u] = A[u] * wa + B[u] * wb + C[u] * wc;
  return out;
}

Vec2 Formation::position(int unum, Vec2 ball) const {
  return positions(ball)[static_cast<std::size_t>(std::clamp(unum, 1, 11) - 1)];
}

// ------------------------------------------------------------------------------------------
namespace {

// A 4-3-3 built from a rule: base positions (ball at the centre spot) shifted with the ball.
struct Rule {
  double shift_x;    ///< added to every base x
  double spread_y;   ///< scales the base y
  double follow_x[4];  ///< per line (G, DF, MF, FW): fraction of ball.x followed
  double follow_y[4];
};

constexpr std::array<Vec2, 11> kBase{{{-50, 0}, {-14, -5}, {-14, 5}, {-12, -17}, {-12, 17}, {-6, 0},
                                      {1, -10}, {1, 10}, {10, -20}, {10, 20}, {12, 0}}};
constexpr std::array<int, 11> kLine{0, 1, 1, 1, 1, 2, 2, 2, 3, 3, 3};

/// m the defenders keep goal side of the ball (ball x in our half): 3 at midfield and up to
/// x = -18, growing to 8 at the penalty area's line.
double defender_gap(double bx) { return 3.0 + 5.0 * std::clamp((-bx - 18.0) / 18.0, 0.0, 1.0); }

Formation from_rule(const Rule& r) {
  std::vector<FormationSample> samples;
  for (double bx : {-52.5, -36.0, -18.0, 0.0, 18.0, 36.0, 52.5})
    for (double by : {-34.0, -17.0, 0.0, 17.0, 34.0}) {
      FormationSample s;
      s.ball = {bx, by};
      for (std::size_t u = 0; u < 11; ++u) {
        const int line = kLine[u];
        Vec2 p;
        if (line == 0) {
          p = {-50.0 + std::max(0.0, (bx + 52.5) * 0.02), std::clamp(by * 0.12, -4.0, 4.0)};
        } else {
          p.x = kBase[u].x + r.shift_x + bx * r.follow_x[line];
          p.y = kBase[u].y * r.spread_y + by * r.follow_y[line];
          // defenders stay goal-side of a ball in our half, the deeper the ball the wider the
          // gap: near our box an attacker behind the line is one pass from a shot
          if (line == 1 && bx < 0.0) p.x = std::min(p.x, bx - defender_gap(bx));
          // midfielders close to a ball deep in our half, to screen the box
          if (line == 2 && bx < -20.0) p.x = std::min(p.x, bx + 4.0);
          // the forwards come back to pick up what the box spills out
          if (line == 3 && bx < -20.0) p.x = std::min(p.x, bx + 12.0);
          p.x = std::clamp(p.x, line == 1 ? -48.0 : -45.0, line == 3 ? 44.0 : 38.0);
          p.y = std::clamp(p.y, -31.0, 31.0);
        }
        s.players[u] = p;
      }
      samples.push_back(s);
    }
  return *Formation::from_samples(std::move(samples));
}

}  // namespace

FormationSet FormationSet::builtin() {
  FormationSet f;
  f.normal = from_rule({0.0, 1.0, {0, 0.55, 0.65, 0.7}, {0, 0.3, 0.4, 0.45}});
  f.offense = from_rule({4.0, 1.1, {0, 0.6, 0.7, 0.6}, {0, 0.3, 0.45, 0.45}});
  f.defense = from_rule({-5.0, 0.8, {0, 0.5, 0.6, 0.65}, {0, 0.35, 0.45, 0.4}});
  f.setplay_ours = from_rule({2.0, 1.1, {0, 0.55, 0.65, 0.6}, {0, 0.3, 0.4, 0.4}});
  f.setplay_theirs = from_rule({-4.0, 0.85, {0, 0.5, 0.6, 0.65}, {0, 0.35, 0.45, 0.4}});
  f.before_kick_off = Formation::from_positions({{{-50, 0}, {-14, -5}, {-14, 5}, {-13, -17}, {-13, 17},
                                                  {-11, 0}, {-4, -11}, {-4, 11}, {-1, -22}, {-1, 22},
                                                  {-9.6, 0}}});
  return f;
}

Result<FormationSet> FormationSet::load(const std::string& dir) {
  FormationSet f = builtin();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return fail(dir, 0, "formation directory not found");
  int found = 0;
  const std::pair<const char*, Formation*> files[] = {
      {"normal", &f.normal}, {"offense", &f.offense}, {"defense", &f.defense},
      {"setplay-our", &f.setplay_ours}, {"setplay-opp", &f.setplay_theirs},
      {"before-kick-off", &f.before_kick_off}};
  for (const auto& [name, slot] : files) {
    const std::string path = dir + "/" + name + ".conf";
    std::ifstream probe(path);
    if (!probe) continue;
    auto r = Formation::load(path);
    if (!r) return tl::unexpected(r.error());
    *slot = std::move(*r);
    ++found;
  }
  if (found == 0)
    return fail(dir, 0, "no formation file (normal.conf, offense.conf, defense.conf, setplay-our.conf, setplay-opp.conf, before-kick-off.conf)");
  return f;
}

}  // namespace gliders::agent
