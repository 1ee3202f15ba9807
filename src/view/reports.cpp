// Tournament reports in the view server: listing, the /reports page and the /report/ routes.
#include "gliders/view/reports.h"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "gliders/core/web_text.h"
#include "report_routes.h"

namespace gliders::view {

namespace {

bool is_within(const fs::path& base, const fs::path& p) {
  auto b = base.begin();
  auto q = p.begin();
  for (; b != base.end(); ++b, ++q)
    if (q == p.end() || *b != *q) return false;
  return true;
}

void send_text(httplib::Response& res, int status, const std::string& text) {
  res.status = status;
  res.set_content(text + "\n", "text/plain; charset=utf-8");
}

}  // namespace

Result<std::vector<std::string>> list_reports(const fs::path& root, int max_depth, const fs::path& skip) {
  std::error_code ec;
  const fs::path base = fs::canonical(root, ec);
  if (ec) return fail(root.string(), 0, "cannot open directory: " + ec.message());
  fs::path skip_canonical;
  if (!skip.empty()) skip_canonical = fs::weakly_canonical(skip, ec);
  std::vector<std::string> out;
  struct Dir { fs::path path; int depth; };
  std::vector<Dir> todo{{base, 0}};
  while (!todo.empty()) {
    const Dir dir = todo.back();
    todo.pop_back();
    fs::directory_iterator it(dir.path, fs::directory_options::skip_permission_denied, ec);
    if (ec) continue;
    for (; it != fs::directory_iterator(); it.increment(ec)) {
      if (ec) break;
      const fs::path entry = it->path();
      const std::string name = entry.filename().string();
      if (!name.empty() && name[0] == '.') continue;
      std::error_code ec2;
      const fs::path real = fs::canonical(entry, ec2);
      if (ec2 || !is_within(base, real)) continue;
      if (!skip_canonical.empty() && is_within(skip_canonical, real)) continue;
      if (fs::is_directory(real, ec2)) {
        // A tournament's games/ directory holds hundreds of game directories and no report.
        if (dir.depth + 1 < max_depth && name != "games") todo.push_back({entry, dir.depth + 1});
        continue;
      }
      if (name == kReportName && fs::is_regular_file(real, ec2))
        out.push_back(entry.lexically_relative(base).generic_string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string player_url(const std::string& relative) { return "/?replay=" + percent_encode(relative, false); }

std::string reports_index_html(const std::vector<std::string>& reports) {
  std::string h =
      "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Tournament reports</title>\n"
      "<style>body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em auto; max-width: 800px; }</style>\n"
      "</head>\n<body>\n<h1>Tournament reports</h1>\n<p><a href=\"/\">log player</a></p>\n";
  if (reports.empty()) h += "<p id=\"no-reports\">No report.html below the served directory.</p>\n";
  h += "<ul id=\"reports\">\n";
  for (const auto& r : reports)
    h += fmt::format("<li><a href=\"/report/{}\">{}</a></li>\n", html_escape(percent_encode(r, true)), html_escape(r));
  h += "</ul>\n</body>\n</html>\n";
  return h;
}

void add_report_routes(httplib::Server& http, const ServerOptions& options) {
  http.Get("/reports", [options](const httplib::Request&, httplib::Response& res) {
    auto reports = list_reports(options.root, options.max_depth, options.cache_dir);
    if (!reports) return send_text(res, 500, reports.error().to_string());
    res.set_header("Cache-Control", "no-store");
    res.set_content(reports_index_html(*reports), "text/html; charset=utf-8");
  });
  // httplib has percent-decoded the path once; resolve_inside refuses what is left encoded.
  http.Get(R"(/report/(.+))", [options](const httplib::Request& req, httplib::Response& res) {
    const std::string rel = req.matches[1].str();
    auto file = resolve_inside(options.root, rel);
    if (!file) return send_text(res, file.error().what.rfind("forbidden", 0) == 0 ? 403 : 404, file.error().what);
    if (classify(*file) != FileKind::Other) {
      // A replay link of a report: the player on that log.
      res.set_redirect(player_url(rel), 302);
      return;
    }
    if (file->filename() != kReportName) return send_text(res, 403, "forbidden: only report.html pages and logs");
    std::ifstream in(*file, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    if (!in) return send_text(res, 500, "cannot read " + rel);
    res.set_header("Cache-Control", "no-cache");
    res.set_content(std::move(ss).str(), "text/html; charset=utf-8");
  });
}

}  // namespace gliders::view
