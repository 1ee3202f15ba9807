// Path handling of the view server: classifying files, listing logs, resolving client paths
// safely inside the served directory, and naming cache entries.
#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <system_error>

#include "gliders/view/server.h"
#include "paths.h"

namespace gliders::view {

const std::vector<std::string> kReplayExtensions = {".glr"};

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool is_hex(char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }

}  // namespace

FileKind classify(const fs::path& name) {
  const std::string n = lower(name.filename().string());
  if (ends_with(n, ".rcg") || ends_with(n, ".rcg.gz")) return FileKind::Rcg;
  for (const auto& ext : kReplayExtensions)
    if (ends_with(n, ext)) return FileKind::Replay;
  return FileKind::Other;
}

bool is_within(const fs::path& base, const fs::path& p) {
  auto b = base.begin();
  auto q = p.begin();
  for (; b != base.end(); ++b, ++q) {
    if (q == p.end() || *b != *q) return false;
  }
  return true;
}

Result<fs::path> walk_inside(const fs::path& root, int max_depth, const fs::path& skip, const WalkVisitor& visit) {
  std::error_code ec;
  const fs::path base = fs::canonical(root, ec);
  if (ec) return fail(root.string(), 0, "cannot open directory: " + ec.message());
  if (!fs::is_directory(base, ec)) return fail(root.string(), 0, "not a directory");
  fs::path skip_canonical;
  if (!skip.empty()) skip_canonical = fs::weakly_canonical(skip, ec);
  // Depth-first walk by hand so that each symlinked directory can be checked against `base`
  // before it is entered, and loops through links cannot run away (depth bound).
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
      const std::string fname = entry.filename().string();
      if (!fname.empty() && fname[0] == '.') continue;  // hidden files and caches
      std::error_code ec2;
      const fs::path real = fs::canonical(entry, ec2);
      if (ec2 || !is_within(base, real)) continue;  // dangling link or link out of root
      if (!skip_canonical.empty() && is_within(skip_canonical, real)) continue;
      if (fs::is_directory(real, ec2)) {
        if (dir.depth + 1 < max_depth && (!visit.enter || visit.enter(entry))) todo.push_back({entry, dir.depth + 1});
        continue;
      }
      if (fs::is_regular_file(real, ec2) && visit.file) visit.file(base, entry, real);
    }
  }
  return base;
}

Result<std::vector<LogEntry>> list_logs(const fs::path& root, int max_depth, const fs::path& skip) {
  std::vector<LogEntry> out;
  WalkVisitor visit;
  visit.file = [&](const fs::path& base, const fs::path& entry, const fs::path& real) {
    const FileKind kind = classify(entry);
    if (kind == FileKind::Other) return;
    std::error_code ec;
    LogEntry e;
    e.path = fs::relative(entry, base, ec).generic_string();
    if (ec || e.path.empty()) e.path = entry.lexically_relative(base).generic_string();
    e.kind = kind;
    e.bytes = fs::file_size(real, ec);
    if (ec) e.bytes = 0;
    out.push_back(std::move(e));
  };
  auto walked = walk_inside(root, max_depth, skip, visit);
  if (!walked) return tl::unexpected(walked.error());
  std::sort(out.begin(), out.end(), [](const LogEntry& a, const LogEntry& b) { return a.path < b.path; });
  return out;
}

Result<fs::path> resolve_inside(const fs::path& root, const std::string& relative) {
  const auto forbidden = [&](const std::string& why) {
    return fail(relative, 0, "forbidden: " + why);
  };
  if (relative.empty()) return forbidden("empty path");
  if (relative.find('\0') != std::string::npos) return forbidden("NUL byte");
  if (relative.find('\\') != std::string::npos) return forbidden("backslash");
  if (relative.front() == '/' || relative.front() == '~') return forbidden("absolute path");
  for (std::size_t i = 0; i + 2 < relative.size(); ++i)
    if (relative[i] == '%' && is_hex(relative[i + 1]) && is_hex(relative[i + 2]))
      return forbidden("percent-encoded twice");
  const fs::path rel(relative);
  if (rel.is_absolute() || rel.has_root_name()) return forbidden("absolute path");
  for (const auto& part : rel)
    if (part == "..") return forbidden("'..' component");

  std::error_code ec;
  const fs::path base = fs::canonical(root, ec);
  if (ec) return fail(root.string(), 0, "not found: served directory is missing");
  const fs::path joined = base / rel;
  if (!fs::exists(fs::symlink_status(joined, ec))) return fail(relative, 0, "not found");
  const fs::path real = fs::canonical(joined, ec);
  if (ec) return fail(relative, 0, "not found");  // e.g. a dangling link
  if (!is_within(base, real)) return forbidden("outside the served directory");
  if (!fs::is_regular_file(real, ec)) return fail(relative, 0, "not found: not a regular file");
  return real;
}

namespace {

// "path size mtime" of a file; a directory adds one such line per file in it, in name order
// (the debug stream is a flat directory of .jsonl files); nothing for a missing path.
void append_file_state(std::string& key, const fs::path& p) {
  std::error_code size_ec, time_ec;
  const auto size = fs::file_size(p, size_ec);
  const auto mtime = fs::last_write_time(p, time_ec).time_since_epoch().count();
  key += fmt::format("{}\n{}\n{}\n", p.string(), size_ec ? 0 : size, time_ec ? 0 : mtime);
}

void append_input_state(std::string& key, const fs::path& input) {
  std::error_code ec;
  if (!fs::is_directory(input, ec)) {
    if (fs::exists(input, ec)) append_file_state(key, input);
    return;
  }
  std::vector<fs::path> files;
  for (fs::directory_iterator it(input, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec)) files.push_back(it->path());
  std::sort(files.begin(), files.end());
  key += input.string() + "/\n";
  for (const auto& f : files) append_file_state(key, f);
}

}  // namespace

fs::path cache_path(const fs::path& cache_dir, const fs::path& rcg, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  fs::path real = fs::canonical(rcg, ec);
  if (ec) real = rcg;
  std::error_code size_ec, time_ec;
  const auto size = fs::file_size(real, size_ec);
  const auto mtime = fs::last_write_time(real, time_ec).time_since_epoch().count();
  std::string key = fmt::format("{}\n{}\n{}", real.string(), size_ec ? 0 : size, time_ec ? 0 : mtime);
  // Without inputs the key (and so the cache name) is what it was before inputs existed.
  for (const auto& input : inputs) append_input_state(key, input);
  // FNV-1a 64: stable across builds and runs, unlike std::hash.
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : key) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::string stem = real.filename().string();
  for (const char* ext : {".gz", ".rcg"})
    if (ends_with(lower(stem), ext)) stem.resize(stem.size() - std::string(ext).size());
  return cache_dir / fmt::format("{}-{:016x}{}", stem, h, kReplayExtensions.front());
}

fs::path default_cache_dir() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "gliders" / "view";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "gliders" / "view";
  std::error_code ec;
  return fs::temp_directory_path(ec) / "gliders-view-cache";
}

fs::path default_web_dir(const fs::path& executable) {
  if (const char* env = std::getenv("GLIDERS_WEB_DIR"); env && *env) return fs::path(env);
  std::error_code ec;
  if (!executable.empty()) {
    const fs::path exe = fs::weakly_canonical(executable, ec);
    const fs::path beside = exe.parent_path() / "web";
    if (fs::exists(beside / "index.html", ec)) return beside;
  }
  return fs::path(GLIDERS_WEB_SOURCE_DIR);
}

}  // namespace gliders::view
