// The formation editor's files and routes in the view server (formations.h).
#include "gliders/view/formations.h"

#include "gliders/log/rcg_writer.h"

#include <fmt/core.h>
#include <httplib.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "formation_routes.h"
#include "paths.h"

namespace gliders::view {

namespace {

using nlohmann::json;
using agent::Formation;
using agent::FormationFormat;

constexpr std::uintmax_t kMaxFormationBytes = 4u << 20;

bool formation_name(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext == ".conf" || ext == ".json";
}


Result<FormationFormat> format_of(const std::string& name) {
  for (FormationFormat f : {FormationFormat::Csv, FormationFormat::TextV2, FormationFormat::Static, FormationFormat::Json})
    if (name == agent::format_name(f)) return f;
  return fail("/format", 0, "unknown format '" + name + "' (csv, v2, static, json)");
}

}  // namespace

Result<std::vector<FormationEntry>> list_formations(const fs::path& root, int max_depth, const fs::path& skip) {
  std::vector<FormationEntry> out;
  WalkVisitor visit;
  visit.enter = [](const fs::path& dir) { return dir.filename() != "games"; };
  visit.file = [&](const fs::path& base, const fs::path& entry, const fs::path& real) {
    if (!formation_name(entry)) return;
    std::error_code ec;
    const auto bytes = fs::file_size(real, ec);
    if (ec || bytes > kMaxFormationBytes) return;
    auto text = log::read_file(real.string());
    if (!text) return;
    auto f = Formation::parse(*text, entry.string());
    if (!f) return;  // some other .conf/.json file
    out.push_back({entry.lexically_relative(base).generic_string(), agent::format_name(f->meta().format), bytes});
  };
  auto walked = walk_inside(root, max_depth, skip, visit);
  if (!walked) return tl::unexpected(walked.error());
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.path < b.path; });
  return out;
}

json formation_document(const Formation& f) {
  json d;
  d["format"] = agent::format_name(f.meta().format);
  d["method"] = f.meta().static_method ? "Static" : "DelaunayTriangulation";
  d["version"] = f.meta().version ? json(*f.meta().version) : json(nullptr);
  d["marker"] = f.meta().csv_marker;
  d["setplay_marker"] = f.meta().csv_setplay_marker;
  d["roles"] = json::array();
  for (int u = 1; u <= 11; ++u) {
    const auto& r = f.role(u);
    d["roles"].push_back({{"number", u}, {"name", r.name}, {"type", r.type}, {"side", r.side},
                          {"pair", f.pair_of(u)}, {"symmetry", r.symmetry}});
  }
  d["samples"] = json::array();
  for (const auto& s : f.samples()) {
    json players = json::array();
    for (const auto& p : s.players) players.push_back({p.x, p.y});
    d["samples"].push_back({{"ball", {s.ball.x, s.ball.y}}, {"players", std::move(players)}});
  }
  d["triangles"] = json::array();
  for (const auto& t : f.triangles()) {
    json tri = json::array();
    for (int v : t) tri.push_back(v);
    d["triangles"].push_back(std::move(tri));
  }
  return d;
}

Result<Formation> formation_from_document(const json& doc) {
  const auto bad = [](const std::string& at, const std::string& what) { return fail("formation document " + at, 0, what); };
  if (!doc.is_object()) return bad("/", "must be an object");
  auto fmt_name = doc.value("format", std::string("csv"));
  auto format = format_of(fmt_name);
  if (!format) return bad("/format", format.error().what);
  const bool is_static = doc.value("method", std::string("DelaunayTriangulation")) == "Static";
  const auto point = [&](const json& p, const std::string& at) -> Result<Vec2> {
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) return bad(at, "expected [x, y]");
    const Vec2 v{p[0].get<double>(), p[1].get<double>()};
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || std::fabs(v.x) > 1000 || std::fabs(v.y) > 1000)
      return bad(at, "not a position on the field");
    return v;
  };
  auto roles = Formation::default_roles();
  if (!doc.contains("roles") || !doc["roles"].is_array() || doc["roles"].size() != 11) return bad("/roles", "11 roles expected");
  for (std::size_t i = 0; i < 11; ++i) {
    const json& r = doc["roles"][i];
    const std::string at = "/roles/" + std::to_string(i);
    if (!r.is_object() || r.value("number", 0) != static_cast<int>(i) + 1) return bad(at + "/number", "roles must be numbered 1..11 in order");
    if (!r.contains("name") || !r["name"].is_string()) return bad(at + "/name", "missing name");
    const std::string name = r["name"];
    if (name.empty() || name.find_first_of(" \t\r\n,\"") != std::string::npos) return bad(at + "/name", "a role name is one word without commas or quotes");
    const std::string type = r.value("type", std::string());
    if (type != "G" && type != "DF" && type != "MF" && type != "FW" && !(type == "Unknown" && is_static))
      return bad(at + "/type", "type must be G, DF, MF or FW");
    const std::string side = r.value("side", std::string("C"));
    if (side != "C" && side != "L" && side != "R") return bad(at + "/side", "side must be C, L or R");
    if (!r.contains("symmetry") || !r["symmetry"].is_number_integer()) return bad(at + "/symmetry", "missing integer symmetry");
    const int sym = r["symmetry"];
    if (sym < -1 || sym > 11) return bad(at + "/symmetry", "symmetry must be -1..11");
    roles[i] = {name, type, sym, side};
  }
  if (!doc.contains("samples") || !doc["samples"].is_array() || doc["samples"].empty()) return bad("/samples", "at least one sample");
  std::vector<agent::FormationSample> samples;
  for (std::size_t k = 0; k < doc["samples"].size(); ++k) {
    const json& s = doc["samples"][k];
    const std::string at = "/samples/" + std::to_string(k);
    if (!s.is_object() || !s.contains("ball") || !s.contains("players") || !s["players"].is_array() || s["players"].size() != 11)
      return bad(at, "a sample is {ball, players[11]}");
    agent::FormationSample smp;
    auto b = point(s["ball"], at + "/ball");
    if (!b) return tl::unexpected(b.error());
    smp.ball = *b;
    for (std::size_t u = 0; u < 11; ++u) {
      auto p = point(s["players"][u], at + "/players/" + std::to_string(u));
      if (!p) return tl::unexpected(p.error());
      smp.players[u] = *p;
    }
    samples.push_back(smp);
  }
  agent::FormationMeta meta;
  meta.format = *format;
  meta.static_method = is_static;
  if (doc.contains("version") && doc["version"].is_string()) meta.version = doc["version"].get<std::string>();
  meta.csv_marker = doc.value("marker", std::string());
  meta.csv_setplay_marker = doc.value("setplay_marker", std::string());
  for (const std::string* m : {&meta.csv_marker, &meta.csv_setplay_marker})
    if (m->find_first_of("\r\n") != std::string::npos) return bad("/marker", "one line");
  if (is_static) {
    Formation f = Formation::from_positions(samples.front().players, roles, samples.front().ball);
    f.set_meta(std::move(meta));
    return f;
  }
  auto f = Formation::from_samples(std::move(samples), roles);
  if (!f) return tl::unexpected(f.error());
  f->set_meta(std::move(meta));
  return f;
}

Result<void> save_atomically(const fs::path& target, const std::string& text) {
  // A name of our own beside the target (same file system, so rename is atomic).
  static std::atomic<unsigned> counter{0};
  const fs::path dir = target.parent_path();
  const std::string stem = fmt::format(".{}", target.filename().string());
  const fs::path tmp = dir / fmt::format("{}.tmp-{}-{}", stem, ::getpid(), counter++);
  const fs::path bak = target.string() + ".bak";
  const fs::path bak_tmp = dir / fmt::format("{}.bak-tmp-{}-{}", stem, ::getpid(), counter++);
  std::error_code ec;
  const auto cleanup = [&] {
    std::error_code e2;
    fs::remove(tmp, e2);
    fs::remove(bak_tmp, e2);
  };
  {
    std::FILE* out = std::fopen(tmp.c_str(), "wb");
    if (!out) return fail(tmp.string(), 0, "cannot create the temporary file");
    const bool wrote = std::fwrite(text.data(), 1, text.size(), out) == text.size() && std::fflush(out) == 0 &&
                       ::fsync(::fileno(out)) == 0;
    if (std::fclose(out) != 0 || !wrote) {
      cleanup();
      return fail(tmp.string(), 0, "write failed");
    }
  }
  if (fs::exists(target, ec)) {
    // The backup is replaced atomically too: a crash leaves the old backup or the new one.
    fs::copy_file(target, bak_tmp, fs::copy_options::overwrite_existing, ec);
    if (!ec) fs::rename(bak_tmp, bak, ec);
    if (ec) {
      cleanup();
      return fail(bak.string(), 0, "cannot keep the backup: " + ec.message());
    }
  }
  fs::rename(tmp, target, ec);
  if (ec) {
    cleanup();
    return fail(target.string(), 0, "cannot replace: " + ec.message());
  }
  return {};
}

fs::path formation_source_file(const fs::path& log) {
  std::string name = log.filename().string();
  for (const char* ext : {".gz", ".rcg", ".glr"})
    if (name.size() > std::strlen(ext) && name.compare(name.size() - std::strlen(ext), std::strlen(ext), ext) == 0)
      name.resize(name.size() - std::strlen(ext));
  return log.parent_path() / (name + ".formations.json");
}

fs::path default_formations_dir(const fs::path& executable) {
  if (const char* env = std::getenv("GLIDERS_FORMATIONS_DIR"); env && *env) return fs::path(env);
  std::error_code ec;
  if (!executable.empty()) {
    const fs::path exe_dir = fs::weakly_canonical(executable, ec).parent_path();
    for (const fs::path& c : {exe_dir / "team" / "formations", exe_dir / ".." / ".." / "team" / "formations"})
      if (fs::is_directory(c, ec)) return fs::weakly_canonical(c, ec);
  }
  return fs::path(GLIDERS_SOURCE_DIR) / "team" / "formations";
}

// ---------------------------------------------------------------------------- routes

namespace {

void send_text(httplib::Response& res, int status, const std::string& text) {
  res.status = status;
  res.set_content(text + "\n", "text/plain; charset=utf-8");
}

struct Roots {
  const ServerOptions& options;
  /// The directory behind a root id, or empty for an unknown id.
  fs::path dir(const std::string& id) const {
    if (id == "served") return options.root;
    if (id == "team" && !options.formations_dir.empty()) return options.formations_dir;
    return {};
  }
};

}  // namespace

void add_formation_routes(httplib::Server& http, const ServerOptions& options) {
  http.Get("/api/formations", [options](const httplib::Request&, httplib::Response& res) {
    json j;
    j["roots"] = json::array();
    j["files"] = json::array();
    std::error_code ec;
    for (const std::string id : {"served", "team"}) {
      const fs::path dir = Roots{options}.dir(id);
      if (dir.empty() || !fs::is_directory(dir, ec)) continue;
      j["roots"].push_back({{"id", id}, {"dir", fs::weakly_canonical(dir, ec).string()}});
      auto files = list_formations(dir, options.max_depth, options.cache_dir);
      if (!files) continue;
      for (const auto& f : *files) j["files"].push_back({{"root", id}, {"path", f.path}, {"format", f.format}, {"bytes", f.bytes}});
    }
    res.set_header("Cache-Control", "no-store");
    res.set_content(j.dump(), "application/json");
  });

  // Resolves ?root=ID&path=REL to an existing formation file inside that root.
  const auto locate = [options](const httplib::Request& req, httplib::Response& res) -> std::optional<fs::path> {
    if (!req.has_param("path") || !req.has_param("root")) {
      send_text(res, 400, "missing ?root=&path=");
      return std::nullopt;
    }
    const fs::path dir = Roots{options}.dir(req.get_param_value("root"));
    if (dir.empty()) {
      send_text(res, 403, "forbidden: unknown root (served or team)");
      return std::nullopt;
    }
    auto file = resolve_inside(dir, req.get_param_value("path"));
    if (!file) {
      send_text(res, file.error().what.rfind("forbidden", 0) == 0 ? 403 : 404, file.error().what);
      return std::nullopt;
    }
    if (!formation_name(*file)) {
      send_text(res, 403, "forbidden: not a formation file (.conf or .json)");
      return std::nullopt;
    }
    return *file;
  };
  const auto load = [](const fs::path& file, httplib::Response& res) -> std::optional<Formation> {
    auto text = log::read_file(file.string());
    if (!text) {
      send_text(res, 500, text.error().to_string());
      return std::nullopt;
    }
    auto f = Formation::parse(*text, file.filename().string());
    if (!f) {
      send_text(res, 422, f.error().to_string());
      return std::nullopt;
    }
    return std::move(*f);
  };

  http.Get("/api/formation", [locate, load](const httplib::Request& req, httplib::Response& res) {
    auto file = locate(req, res);
    if (!file) return;
    auto f = load(*file, res);
    if (!f) return;
    json d = formation_document(*f);
    d["root"] = req.get_param_value("root");
    d["path"] = req.get_param_value("path");
    res.set_header("Cache-Control", "no-store");
    res.set_content(d.dump(), "application/json");
  });

  // C++'s own interpolation (Formation::positions) for balls given as ?ball=x,y;x,y;...
  http.Get("/api/formation/positions", [locate, load](const httplib::Request& req, httplib::Response& res) {
    auto file = locate(req, res);
    if (!file) return;
    auto f = load(*file, res);
    if (!f) return;
    json out = json::array();
    std::istringstream in(req.get_param_value("ball"));
    for (std::string item; std::getline(in, item, ';');) {
      double x = 0, y = 0;
      char comma = 0;
      std::istringstream p(item);
      if (!(p >> x >> comma >> y) || comma != ',') return send_text(res, 400, "ball must be x,y;x,y;...");
      json players = json::array();
      for (const Vec2 v : f->positions({x, y})) players.push_back({v.x, v.y});
      out.push_back({{"ball", {x, y}}, {"players", std::move(players)}});
    }
    res.set_header("Cache-Control", "no-store");
    res.set_content(out.dump(), "application/json");
  });

  const auto save = [locate, load](const httplib::Request& req, httplib::Response& res) {
    auto file = locate(req, res);
    if (!file) return;
    const json body = json::parse(req.body, nullptr, false);
    if (body.is_discarded()) return send_text(res, 400, "the body is not JSON");
    auto f = formation_from_document(body);
    if (!f) return send_text(res, 400, f.error().to_string());
    const std::string text = f->serialize();
    // Never write what our own reader would refuse.
    if (auto check = Formation::parse(text, "saved formation"); !check)
      return send_text(res, 500, "refusing to save: " + check.error().to_string());
    if (auto saved = save_atomically(*file, text); !saved) return send_text(res, 500, saved.error().to_string());
    auto again = load(*file, res);
    if (!again) return;
    json d = formation_document(*again);
    d["root"] = req.get_param_value("root");
    d["path"] = req.get_param_value("path");
    res.set_header("Cache-Control", "no-store");
    res.set_content(d.dump(), "application/json");
  };
  // The formation file side l|r of log ?replay=REL played with: {root, path} of its normal.conf
  // when the log's formations.json names a directory inside one of the roots, else the team's.
  http.Get("/api/formation-source", [options](const httplib::Request& req, httplib::Response& res) {
    json out = {{"root", "team"}, {"path", "normal.conf"}, {"dir", nullptr}};
    const std::string side = req.has_param("side") ? req.get_param_value("side") : "l";
    if (side != "l" && side != "r") return send_text(res, 400, "side must be l or r");
    if (req.has_param("replay") && !req.get_param_value("replay").empty()) {
      auto log = resolve_inside(options.root, req.get_param_value("replay"));
      if (!log) return send_text(res, log.error().what.rfind("forbidden", 0) == 0 ? 403 : 404, log.error().what);
      std::error_code ec;
      const fs::path source = formation_source_file(*log);
      if (fs::is_regular_file(source, ec)) {
        auto text = log::read_file(source.string());
        const json j = text ? json::parse(*text, nullptr, false) : json();
        if (j.is_object() && j.contains(side) && j[side].is_string()) {
          const fs::path dir = fs::weakly_canonical(j[side].get<std::string>(), ec);
          out["dir"] = dir.string();
          for (const std::string id : {"served", "team"}) {
            const fs::path root_dir = Roots{options}.dir(id);
            if (root_dir.empty()) continue;
            const fs::path base = fs::weakly_canonical(root_dir, ec);
            if (is_within(base, dir)) {
              const fs::path rel = dir.lexically_relative(base) / "normal.conf";
              out["root"] = id;
              out["path"] = rel.lexically_normal().generic_string();
              break;
            }
          }
        }
      }
    }
    res.set_header("Cache-Control", "no-store");
    res.set_content(out.dump(), "application/json");
  });
  http.Put("/api/formation", save);
  http.Post("/api/formation", save);
}

}  // namespace gliders::view
