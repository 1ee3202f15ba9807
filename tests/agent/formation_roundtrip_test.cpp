// Formation writers: every formation file of team/formations and of helios-base loads, saves
// in its own form and loads back with the same samples and roles; the saved text follows the
// form's own rules (as librcsc's readers state them: header lines, versions, role lines, sample
// blocks, written here independently of our reader); JSON gives back the same document.
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "gliders/agent/formation.h"
#include "gliders/core/voronoi.h"

namespace gliders::agent {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path team_dir() { return fs::path(GLIDERS_SOURCE_DIR) / "team" / "formations"; }
fs::path helios_dir() { return fs::path(GLIDERS_FIXTURES).parent_path() / "reference" / "helios-base" / "formations-dt"; }

std::vector<fs::path> conf_files(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".conf") out.push_back(it->path());
  std::sort(out.begin(), out.end());
  return out;
}

// ---------------------------------------------------------------- the forms' own rules

std::vector<std::string> content_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("//", 0) == 0) continue;
    out.push_back(line);
  }
  return out;
}

std::vector<std::string> fields(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

bool is_number(const std::string& s) {
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}
bool is_int(const std::string& s, int want) {
  int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && v == want;
}
bool is_any_int(const std::string& s) {
  int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// librcsc's CSV reader: Method, RoleNumber, RoleName, RoleType, SymmetryNumber, Marker,
// SetplayMarker, SampleData, Size,N (N > 0), the idx header, then N rows numbered 0..N-1.
std::string csv_rule_violation(const std::string& text) {
  const auto L = content_lines(text);
  const char* keys[] = {"Method", "RoleNumber", "RoleName", "RoleType", "SymmetryNumber", "Marker", "SetplayMarker"};
  if (L.size() < 10) return "too few lines";
  for (std::size_t i = 0; i < 7; ++i) {
    const auto f = fields(L[i], ',');
    if (f.empty() || f[0] != keys[i]) return std::string("line ") + std::to_string(i) + " must start with " + keys[i];
    if (i == 0 && (f.size() != 2 || f[1] != "DelaunayTriangulation")) return "bad Method line";
    if (i >= 1 && f.size() != 12) return std::string(keys[i]) + " needs 11 values";
    for (std::size_t k = 1; i >= 1 && k < 12; ++k) {
      if (i == 1 && !is_int(f[k], static_cast<int>(k))) return "RoleNumber must count 1..11";
      if (i == 3 && f[k] != "G" && f[k] != "DF" && f[k] != "MF" && f[k] != "FW") return "bad role type " + f[k];
      if ((i == 4 || i == 5 || i == 6) && !is_any_int(f[k])) return std::string(keys[i]) + " needs integers";
    }
  }
  if (L[7] != "SampleData") return "SampleData expected";
  const auto size = fields(L[8], ',');
  int n = 0;
  if (size.size() != 2 || size[0] != "Size" || std::from_chars(size[1].data(), size[1].data() + size[1].size(), n).ec != std::errc() || n <= 0)
    return "bad Size line";
  if (L[9].rfind("idx", 0) != 0) return "idx header expected";
  if (L.size() != 10 + static_cast<std::size_t>(n)) return "Size does not match the rows";
  for (int i = 0; i < n; ++i) {
    const auto f = fields(L[10 + static_cast<std::size_t>(i)], ',');
    if (f.size() != 25 || !is_int(f[0], i)) return "row " + std::to_string(i) + ": bad index or field count";
    for (std::size_t k = 1; k < 25; ++k)
      if (!is_number(f[k])) return "row " + std::to_string(i) + ": bad number";
  }
  return "";
}

// librcsc's v2 reader: "Formation METHOD 2", Begin Roles, 11 "unum name pair", End Roles,
// "Begin Samples 2 N", then N blocks "----- i -----", "Ball x y", 11 "unum x y".
std::string v2_rule_violation(const std::string& text) {
  const auto L = content_lines(text);
  std::size_t i = 0;
  auto next = [&]() -> std::string { return i < L.size() ? L[i++] : std::string("<end>"); };
  const auto head = words(next());
  if (head.size() != 3 || head[0] != "Formation" || head[2] != "2") return "bad header";
  if (next() != "Begin Roles") return "Begin Roles expected";
  for (int u = 1; u <= 11; ++u) {
    const auto w = words(next());
    if (w.size() != 3 || !is_int(w[0], u) || !is_any_int(w[2])) return "bad role line " + std::to_string(u);
  }
  if (next() != "End Roles") return "End Roles expected";
  const auto sh = words(next());
  int n = 0;
  if (sh.size() != 4 || sh[0] != "Begin" || sh[1] != "Samples" || sh[2] != "2" ||
      std::from_chars(sh[3].data(), sh[3].data() + sh[3].size(), n).ec != std::errc())
    return "bad Begin Samples line";
  for (int k = 0; k < n; ++k) {
    if (next() != "----- " + std::to_string(k) + " -----") return "bad segment line " + std::to_string(k);
    const auto b = words(next());
    if (b.size() != 3 || b[0] != "Ball" || !is_number(b[1]) || !is_number(b[2])) return "bad Ball line";
    for (int u = 1; u <= 11; ++u) {
      const auto p = words(next());
      if (p.size() != 3 || !is_int(p[0], u) || !is_number(p[1]) || !is_number(p[2])) return "bad player line";
    }
  }
  return "";
}

// librcsc's static reader: "Formation Static" and 11 lines "unum name x y".
std::string static_rule_violation(const std::string& text) {
  const auto L = content_lines(text);
  if (L.size() != 12 || L[0] != "Formation Static") return "header and 11 lines expected";
  for (int u = 1; u <= 11; ++u) {
    const auto w = words(L[static_cast<std::size_t>(u)]);
    if (w.size() != 4 || !is_int(w[0], u) || !is_number(w[2]) || !is_number(w[3])) return "bad line " + std::to_string(u);
  }
  return "";
}

// librcsc's JSON reader: "method", 11 roles with number 1..11, name, type, pair; "data" samples
// with ball.x/y and "1".."11" x/y.
std::string json_rule_violation(const std::string& text) {
  const auto doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) return "not a JSON object";
  if (!doc.contains("method") || !doc["method"].is_string()) return "no method";
  const bool is_static = doc["method"] == "Static";
  if (!doc.contains("role") || !doc["role"].is_array() || doc["role"].size() != 11) return "11 roles expected";
  for (const auto& r : doc["role"]) {
    if (!r.contains("number") || !r["number"].is_number_integer() || r["number"] < 1 || r["number"] > 11) return "bad role number";
    if (!r.contains("name") || !r["name"].is_string()) return "role name";
    if (!r.contains("type") || !r["type"].is_string()) return "role type";
    const std::string t = r["type"];
    if (t != "G" && t != "DF" && t != "MF" && t != "FW" && !(is_static && t == "Unknown")) return "bad role type " + t;
    if (!r.contains("pair") || !r["pair"].is_number_integer()) return "role pair";
  }
  if (!doc.contains("data") || !doc["data"].is_array() || doc["data"].empty()) return "no data";
  for (const auto& d : doc["data"]) {
    for (int u = 0; u <= 11; ++u) {
      const std::string key = u == 0 ? "ball" : std::to_string(u);
      if (!d.contains(key) || !d[key].contains("x") || !d[key].contains("y") || !d[key]["x"].is_number() ||
          !d[key]["y"].is_number())
        return "sample lacks " + key;
    }
  }
  return "";
}

std::string rule_violation(FormationFormat f, const std::string& text) {
  switch (f) {
    case FormationFormat::Csv: return csv_rule_violation(text);
    case FormationFormat::TextV2: return v2_rule_violation(text);
    case FormationFormat::Static: return static_rule_violation(text);
    case FormationFormat::Json: return json_rule_violation(text);
  }
  return "unknown format";
}

void expect_same(const Formation& a, const Formation& b, const std::string& where) {
  ASSERT_EQ(a.samples().size(), b.samples().size()) << where;
  for (std::size_t k = 0; k < a.samples().size(); ++k) {
    EXPECT_EQ(a.samples()[k].ball.x, b.samples()[k].ball.x) << where << " sample " << k;
    EXPECT_EQ(a.samples()[k].ball.y, b.samples()[k].ball.y) << where << " sample " << k;
    for (std::size_t u = 0; u < 11; ++u) {
      EXPECT_EQ(a.samples()[k].players[u].x, b.samples()[k].players[u].x) << where << " sample " << k << " player " << u + 1;
      EXPECT_EQ(a.samples()[k].players[u].y, b.samples()[k].players[u].y) << where << " sample " << k << " player " << u + 1;
    }
  }
  for (int u = 1; u <= 11; ++u) {
    EXPECT_EQ(a.role(u).name, b.role(u).name) << where;
    EXPECT_EQ(a.role(u).type, b.role(u).type) << where;
    EXPECT_EQ(a.role(u).symmetry, b.role(u).symmetry) << where;
    EXPECT_EQ(a.role(u).side, b.role(u).side) << where;
    EXPECT_EQ(a.pair_of(u), b.pair_of(u)) << where;
  }
  EXPECT_EQ(a.meta().format, b.meta().format) << where;
  EXPECT_EQ(a.meta().static_method, b.meta().static_method) << where;
  EXPECT_EQ(a.is_static(), b.is_static()) << where;
}

void round_trip_dir(const fs::path& dir, std::set<FormationFormat>& seen) {
  const auto files = conf_files(dir);
  ASSERT_FALSE(files.empty()) << dir;
  for (const auto& file : files) {
    const std::string where = file.string();
    const std::string original = slurp(file);
    auto a = Formation::parse(original, where);
    ASSERT_TRUE(a.has_value()) << a.error().to_string();
    seen.insert(a->meta().format);
    const std::string saved = a->serialize();
    EXPECT_EQ(rule_violation(a->meta().format, saved), "") << where << " saved as " << format_name(a->meta().format) << ":\n" << saved.substr(0, 600);
    auto b = Formation::parse(saved, where + " (saved)");
    ASSERT_TRUE(b.has_value()) << b.error().to_string();
    expect_same(*a, *b, where);
    EXPECT_EQ(b->serialize(), saved) << where << ": saving twice changed the text";
    if (a->meta().format == FormationFormat::Json) {
      EXPECT_EQ(nlohmann::json::parse(original), nlohmann::json::parse(saved)) << where << ": a different JSON document";
    }
    // The triangulation and so the interpolation come back too.
    EXPECT_EQ(a->triangles(), b->triangles()) << where;
  }
}

TEST(FormationRoundTrip, EveryTeamFile) {
  std::set<FormationFormat> seen;
  round_trip_dir(team_dir(), seen);
  EXPECT_TRUE(seen.count(FormationFormat::Csv));
  EXPECT_TRUE(seen.count(FormationFormat::Static));
}

TEST(FormationRoundTrip, EveryHeliosBaseFile) {
  if (!fs::is_directory(helios_dir())) GTEST_SKIP() << "no helios-base formations at " << helios_dir() << " (../shared/reference absent)";
  std::set<FormationFormat> seen;
  round_trip_dir(helios_dir(), seen);
  EXPECT_TRUE(seen.count(FormationFormat::Json));
}

TEST(FormationRoundTrip, EveryFileAsTextV2) {
  // No file of ours is in the v2 form: each Delaunay file converted to it must read back alike.
  std::vector<fs::path> files = conf_files(team_dir());
  for (const auto& f : conf_files(helios_dir())) files.push_back(f);
  for (const auto& file : files) {
    auto a = Formation::load(file.string());
    ASSERT_TRUE(a.has_value()) << a.error().to_string();
    if (a->meta().static_method) continue;
    const Formation original = *a;
    a->convert_to(FormationFormat::TextV2);
    const std::string v2 = a->serialize();
    EXPECT_EQ(v2_rule_violation(v2), "") << file;
    auto b = Formation::parse(v2, file.string() + " (v2)");
    ASSERT_TRUE(b.has_value()) << b.error().to_string();
    expect_same(*a, *b, file.string());
    for (int u = 1; u <= 11; ++u) EXPECT_EQ(b->pair_of(u), original.pair_of(u)) << file << " player " << u;
    // and back to JSON: the pairs of the original
    b->convert_to(FormationFormat::Json);
    for (int u = 1; u <= 11; ++u) EXPECT_EQ(b->pair_of(u), original.pair_of(u)) << file << " player " << u;
  }
}

TEST(FormationRoundTrip, RuleCheckersRejectBrokenText) {
  // The checkers above are not vacuous: each refuses a damaged copy of a good file.
  auto f = Formation::load((team_dir() / "normal.conf").string());
  ASSERT_TRUE(f.has_value());
  const std::string csv = f->to_csv();
  EXPECT_EQ(csv_rule_violation(csv), "");
  std::string no_marker = csv;
  no_marker.erase(no_marker.find("Marker"), no_marker.find('\n', no_marker.find("Marker")) - no_marker.find("Marker") + 1);
  EXPECT_NE(csv_rule_violation(no_marker), "");
  std::string bad_size = csv;
  bad_size.replace(bad_size.find("Size,35"), 7, "Size,36");
  EXPECT_NE(csv_rule_violation(bad_size), "");
  const std::string v2 = f->to_text_v2();
  EXPECT_EQ(v2_rule_violation(v2), "");
  std::string bad_seg = v2;
  bad_seg.replace(bad_seg.find("----- 3 -----"), 13, "----- 4 -----");
  EXPECT_NE(v2_rule_violation(bad_seg), "");
  EXPECT_NE(static_rule_violation("Formation Static\n1 Goalie -50 0\n"), "");
  EXPECT_NE(json_rule_violation("{\"method\": \"DelaunayTriangulation\", \"role\": []}"), "");
}

TEST(FormationRoundTrip, WritersKeepFullPrecisionAndMeta) {
  std::vector<FormationSample> samples(3);
  samples[0].ball = {0.1, -0.0};
  samples[1].ball = {10.123456789, 0};
  samples[2].ball = {0, 1e-7};
  for (auto& s : samples)
    for (std::size_t u = 0; u < 11; ++u) s.players[u] = {s.ball.x + static_cast<double>(u) / 3.0, -1.0 / 7.0};
  auto f = Formation::from_samples(samples);
  ASSERT_TRUE(f.has_value());
  for (FormationFormat fmt : {FormationFormat::Csv, FormationFormat::TextV2, FormationFormat::Json}) {
    FormationMeta meta;
    meta.format = fmt;
    meta.version = "x";
    f->set_meta(meta);
    auto g = Formation::parse(f->serialize(), format_name(fmt));
    ASSERT_TRUE(g.has_value()) << g.error().to_string();
    expect_same(*f, *g, format_name(fmt));
    if (fmt == FormationFormat::Json) {
      EXPECT_EQ(g->meta().version, "x");
    }
  }
}

// The canonical tie rule is what Boost's sweep already gives on every file: the team plays as
// before, and the editor's JavaScript can follow the rule.
TEST(FormationRoundTrip, CanonicalTrianglesAreBoostsOnEveryFile) {
  std::vector<fs::path> files = conf_files(team_dir());
  for (const auto& f : conf_files(helios_dir())) files.push_back(f);
  for (const auto& file : files) {
    auto f = Formation::load(file.string());
    ASSERT_TRUE(f.has_value()) << f.error().to_string();
    if (f->samples().size() < 3) continue;
    std::vector<Vec2> sites;
    for (const auto& s : f->samples()) sites.push_back(s.ball);
    EXPECT_EQ(f->triangles(), delaunay_triangles(sites)) << file;
  }
  const FormationSet builtin = FormationSet::builtin();
  for (const Formation* f : {&builtin.normal, &builtin.offense, &builtin.defense, &builtin.setplay_ours, &builtin.setplay_theirs}) {
    std::vector<Vec2> sites;
    for (const auto& s : f->samples()) sites.push_back(s.ball);
    EXPECT_EQ(f->triangles(), delaunay_triangles(sites)) << "a built-in formation";
  }
}

}  // namespace
}  // namespace gliders::agent
