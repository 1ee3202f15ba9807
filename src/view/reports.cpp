// Tournament reports in the view server: listing, the /reports page and the /report/ routes.
#include "gliders/view/reports.h"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "gliders/core/web_text.h"
#include "paths.h"
#include "report_routes.h"

namespace gliders::view {

namespace {

void send_text(httplib::Response& res, int status, const std::string& text) {
  res.status = status;
  res.set_content(text + "\n", "text/plain; charset=utf-8");
}

}  // namespace

Result<std::vector<std::string>> list_reports(const fs::path& root, int max_depth, const fs::path& skip) {
  std::vector<std::string> out;
  WalkVisitor visit;
  // A tournament's games/ directory holds hundreds of game directories and no report.
  visit.enter = [](const fs::path& dir) { return dir.filename() != "games"; };
  visit.file = [&](const fs::path& base, const fs::path& entry, const fs::path&) {
    if (entry.filename() == kReportName) out.push_back(entry.lexically_relative(base).generic_string());
  };
  auto walked = walk_inside(root, max_depth, skip, visit);
  if (!walked) return tl::unexpected(walked.error());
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
