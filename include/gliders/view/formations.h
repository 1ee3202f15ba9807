#pragma once
// The formation editor's side of `gliders view` (/formation, /api/formations, /api/formation):
// the formation files below the served directory and below the team's formation directory,
// each as a JSON document for the editor (web/src/formation/), and saving one back in its own
// form. Writes stay inside those two directories (paths resolved as for the logs, resolve_inside),
// go to a temporary file that is renamed over the target, and keep the previous file as NAME.bak.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "gliders/agent/formation.h"
#include "gliders/core/error.h"

namespace gliders::view {

namespace fs = std::filesystem;

struct FormationEntry {
  std::string path;   ///< relative to its root, '/'-separated
  std::string format; ///< format_name() of what it holds
  std::uintmax_t bytes = 0;
};

/// Every file below `root` (at most `max_depth` levels, `skip` left out) that our reader accepts
/// as a formation: names ending in .conf or .json, at most 4 MiB. Sorted by path.
Result<std::vector<FormationEntry>> list_formations(const fs::path& root, int max_depth, const fs::path& skip = {});

/// The editor's document of a formation: format, method, version, CSV marker lines, roles
/// (number, name, type, side, pair, symmetry), samples ({ball: [x, y], players: [[x, y] x11]})
/// and the triangulation (sample indices).
nlohmann::json formation_document(const agent::Formation& f);

/// The formation an editor document describes (the inverse of formation_document, the
/// triangulation recomputed); errors name the document path of what is wrong.
Result<agent::Formation> formation_from_document(const nlohmann::json& doc);

/// Replaces `target` by `text` atomically: written to a temporary file beside it, flushed and
/// renamed over it; the previous content is kept as `target` + ".bak" first. Nothing is
/// changed when a step fails (a stale temporary file is removed).
Result<void> save_atomically(const fs::path& target, const std::string& text);

/// `<log name>.formations.json` next to a log (`x.rcg`, `x.rcg.gz`, `x.glr` → `x.formations.json`):
/// `gliders match --formations` writes there which directories the sides played with,
/// {"l": DIR or null, "r": DIR or null} (null: the built-in formations).
fs::path formation_source_file(const fs::path& log);

/// Where the team's formation files are: $GLIDERS_FORMATIONS_DIR when set, else
/// `<exe dir>/team/formations` or `<exe dir>/../../team/formations` (an installed team or a
/// build/release tree) when it exists, else the source tree's team/formations compiled in.
fs::path default_formations_dir(const fs::path& executable);

}  // namespace gliders::view
