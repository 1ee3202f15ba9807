#pragma once
// Private to gliders_view: the bounded, root-confined directory walk behind list_logs and
// list_reports.
#include <functional>

#include "gliders/view/server.h"

namespace gliders::view {

/// True when `p` (canonical) is `base` (canonical) or lies below it.
bool is_within(const fs::path& base, const fs::path& p);

struct WalkVisitor {
  /// Whether to go into directory `entry` (its path below the root; the name is what counts).
  std::function<bool(const fs::path& entry)> enter;
  /// A regular file: `entry` as reached from `base` = canonical(root) (links not resolved),
  /// `real` its canonical target.
  std::function<void(const fs::path& base, const fs::path& entry, const fs::path& real)> file;
};

/// Depth-first walk below `root`, at most `max_depth` directory levels deep, calling the
/// visitor; returns canonical(root). Hidden entries (".name") are skipped, and so is `skip` (e.g.
/// the cache). Each entry is resolved before use: dangling links and links leaving the root are
/// left out, and the depth bound stops loops through links. Unreadable subdirectories are
/// skipped, not fatal.
Result<fs::path> walk_inside(const fs::path& root, int max_depth, const fs::path& skip, const WalkVisitor& visit);

}  // namespace gliders::view
