// The HTTP side of `gliders view` (cpp-httplib).
#include <fmt/core.h>
#include <httplib.h>

#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "gliders/view/decision_tail.h"
#include "gliders/view/live.h"
#include "gliders/view/reports.h"
#include "gliders/view/server.h"
#include "formation_routes.h"
#include "report_routes.h"

namespace gliders::view {

namespace {

const char* kind_name(FileKind k) {
  switch (k) {
    case FileKind::Replay: return "replay";
    case FileKind::Rcg: return "rcg";
    default: return "other";
  }
}

Result<std::string> read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return fail(p.string(), 0, "cannot open");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return fail(p.string(), 0, "read error");
  return std::move(ss).str();
}

const char* mime_type(const fs::path& p) {
  const std::string ext = p.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".json") return "application/json";
  return nullptr;  // anything else is not served from web/
}

// Maps a resolution error to an HTTP status: 403 for refused paths, 404 for missing ones.
int status_of(const Error& e) { return e.what.rfind("forbidden", 0) == 0 ? 403 : 404; }

}  // namespace

struct Server::Impl {
  ServerOptions options;
  Converter converter;
  httplib::Server http;
  std::mutex convert_mutex;  // one conversion at a time: they are CPU-bound and share the cache
  std::mutex stats_mutex;
  std::map<std::string, std::string> stats_cache;  // by cache_path(): a changed log is computed again
  bool bound = false;

  void send_error(httplib::Response& res, int status, const std::string& text) {
    res.status = status;
    res.set_content(text + "\n", "text/plain; charset=utf-8");
  }

  void serve_static(const std::string& rel, httplib::Response& res) {
    auto path = resolve_inside(options.web_dir, rel);
    if (!path) return send_error(res, status_of(path.error()), path.error().what);
    const char* mime = mime_type(*path);
    if (!mime) return send_error(res, 404, "not found");
    auto body = read_file(*path);
    if (!body) return send_error(res, 500, body.error().to_string());
    res.set_header("Cache-Control", "no-cache");
    res.set_content(std::move(*body), mime);
  }

  Result<fs::path> replay_for(const fs::path& file) {
    if (classify(file) == FileKind::Replay) return file;
    const fs::path cached =
        cache_path(options.cache_dir, file, options.conversion_inputs ? options.conversion_inputs(file) : std::vector<fs::path>{});
    std::lock_guard<std::mutex> lock(convert_mutex);
    std::error_code ec;
    if (fs::is_regular_file(cached, ec)) return cached;
    fs::create_directories(options.cache_dir, ec);
    if (ec) return fail(options.cache_dir.string(), 0, "cannot create cache directory: " + ec.message());
    // Write under a temporary name and rename, so a half-written replay is never served.
    const fs::path tmp = cached.string() + ".part";
    auto done = converter(file, tmp);
    if (!done) {
      fs::remove(tmp, ec);
      return tl::unexpected(done.error());
    }
    fs::rename(tmp, cached, ec);
    if (ec) return fail(cached.string(), 0, "cannot store converted replay: " + ec.message());
    return cached;
  }

  void serve_stats(const httplib::Request& req, httplib::Response& res) {
    if (!req.has_param("path")) return send_error(res, 400, "missing ?path=");
    auto file = resolve_inside(options.root, req.get_param_value("path"));
    if (!file) return send_error(res, status_of(file.error()), file.error().what);
    const FileKind kind = classify(*file);
    if (kind == FileKind::Other) return send_error(res, 403, "forbidden: not a replay or rcg log");
    if (kind == FileKind::Replay || !options.stats)
      return send_error(res, 404, "no statistics: they are computed from rcg logs (a replay lacks the counters)");
    const std::string key = cache_path(options.cache_dir, *file).string();
    std::lock_guard<std::mutex> lock(stats_mutex);
    auto it = stats_cache.find(key);
    if (it == stats_cache.end()) {
      auto json = options.stats(*file);
      if (!json) return send_error(res, 500, "statistics failed: " + json.error().to_string());
      it = stats_cache.emplace(key, std::move(*json)).first;
    }
    res.set_header("Cache-Control", "no-store");
    res.set_content(it->second, "application/json");
  }

  void add_live_routes() {
    LiveRelay* live = options.live;
    http.Get("/api/live/events", [live](const httplib::Request&, httplib::Response& res) {
      auto sub = live->subscribe();
      res.set_header("Cache-Control", "no-store");
      res.set_chunked_content_provider("text/event-stream", [live, sub](std::size_t, httplib::DataSink& sink) {
        if (live->stopped()) return false;
        std::string chunk;
        for (const std::string& m : live->next(*sub, std::chrono::milliseconds(500))) chunk += "data: " + m + "\n\n";
        // A comment line when idle: a browser that left is noticed by the failed write.
        if (chunk.empty()) chunk = ": idle\n\n";
        return sink.write(chunk.data(), chunk.size());
      });
    });
    http.Post("/api/live/command", [this, live](const httplib::Request& req, httplib::Response& res) {
      if (!live->command(req.body)) return send_error(res, 400, "not a monitor command");
      res.status = 204;
    });
  }

  void add_decision_route() {
    DecisionTail* tail = options.decisions;
    http.Get("/api/live/decisions", [tail](const httplib::Request&, httplib::Response& res) {
      auto sub = tail->subscribe();
      res.set_header("Cache-Control", "no-store");
      res.set_chunked_content_provider("text/event-stream", [tail, sub](std::size_t, httplib::DataSink& sink) {
        if (tail->stopped()) return false;
        std::string chunk;
        for (const std::string& m : tail->next(*sub, std::chrono::milliseconds(500))) chunk += "data: " + m + "\n\n";
        if (chunk.empty()) chunk = ": idle\n\n";
        return sink.write(chunk.data(), chunk.size());
      });
    });
  }

  void setup_routes() {
    add_report_routes(http, options);  // /reports, /report/... (reports.h)
    add_formation_routes(http, options);  // /api/formation... (formations.h)
    http.Get("/formation", [this](const httplib::Request&, httplib::Response& res) { serve_static("formation.html", res); });
    http.Get("/", [this](const httplib::Request& req, httplib::Response& res) {
      if (!options.open_replay.empty() && req.params.empty()) return res.set_redirect(player_url(options.open_replay), 302);
      serve_static("index.html", res);
    });
    http.Get("/index.html", [this](const httplib::Request&, httplib::Response& res) { serve_static("index.html", res); });
    http.Get(R"(/((?:src|css)/.+))", [this](const httplib::Request& req, httplib::Response& res) {
      serve_static(req.matches[1].str(), res);
    });
    if (options.live) add_live_routes();
    if (options.decisions) add_decision_route();
    http.Get("/api/list", [this](const httplib::Request&, httplib::Response& res) {
      auto logs = list_logs(options.root, options.max_depth, options.cache_dir);
      if (!logs) return send_error(res, 500, logs.error().to_string());
      nlohmann::json j;
      std::error_code ec;
      j["root"] = fs::weakly_canonical(options.root, ec).filename().string();
      j["logs"] = nlohmann::json::array();
      for (const auto& e : *logs)
        j["logs"].push_back({{"path", e.path}, {"kind", kind_name(e.kind)}, {"bytes", e.bytes}});
      res.set_header("Cache-Control", "no-store");
      res.set_content(j.dump(), "application/json");
    });
    http.Get("/api/stats", [this](const httplib::Request& req, httplib::Response& res) { serve_stats(req, res); });
    http.Get("/api/replay", [this](const httplib::Request& req, httplib::Response& res) {
      if (!req.has_param("path")) return send_error(res, 400, "missing ?path=");
      auto file = resolve_inside(options.root, req.get_param_value("path"));
      if (!file) return send_error(res, status_of(file.error()), file.error().what);
      if (classify(*file) == FileKind::Other) return send_error(res, 403, "forbidden: not a replay or rcg log");
      auto replay = replay_for(*file);
      if (!replay) return send_error(res, 500, "conversion failed: " + replay.error().to_string());
      auto body = read_file(*replay);
      if (!body) return send_error(res, 500, body.error().to_string());
      res.set_header("Cache-Control", "no-store");
      res.set_content(std::move(*body), "application/octet-stream");
    });
  }
};

Server::Server(ServerOptions options, Converter converter) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->converter = std::move(converter);
  impl_->setup_routes();
}

Server::~Server() { stop(); }

Result<int> Server::bind() {
  std::error_code ec;
  if (!fs::is_directory(impl_->options.root, ec))
    return fail(impl_->options.root.string(), 0, "not a directory");
  if (!fs::exists(impl_->options.web_dir / "index.html", ec))
    return fail(impl_->options.web_dir.string(), 0, "player files (index.html) not found");
  const int port = impl_->options.port == 0
                       ? impl_->http.bind_to_any_port(impl_->options.host)
                       : (impl_->http.bind_to_port(impl_->options.host, impl_->options.port) ? impl_->options.port : -1);
  if (port < 0)
    return fail(fmt::format("{}:{}", impl_->options.host, impl_->options.port), 0, "cannot bind");
  impl_->bound = true;
  return port;
}

Result<void> Server::run() {
  if (!impl_->bound) return fail("view server", 0, "run() before bind()");
  if (!impl_->http.listen_after_bind()) return fail("view server", 0, "listen failed");
  return {};
}

void Server::stop() { impl_->http.stop(); }

}  // namespace gliders::view
