#pragma once
// Formations: where each player stands as a function of the ball position.
//
// A Delaunay formation holds sample ball positions, each with the 11 player positions; the
// samples' ball positions are triangulated (core/voronoi.h) and a ball inside a triangle gives
// the barycentric blend of the triangle's three samples (so a sample's own positions come back
// exactly at its ball position). A ball outside the triangulation is first moved to the nearest
// point of it. A static formation has one position per player (before kick-off).
//
// Readers (agent2d/helios-base formation files, team frame: our goal at x = -52.5):
//   * CSV form:   "Method,DelaunayTriangulation" / "RoleNumber,..." / "RoleName,..." /
//                 "SampleData" / "Size,N" / header / "idx,ballX,ballY,1X,1Y,...,11X,11Y"
//   * text v2:    "Formation DelaunayTriangulation 2" / "Begin Roles" ... "End Roles" /
//                 "Begin Samples 2 N" / "----- k -----" / "Ball X Y" / "U X Y" x11 ... "End Samples"
//   * static:     "Formation Static" / lines "U RoleName X Y"
//   * JSON (librcsc 2023+): {"method": "DelaunayTriangulation" | "Static", "role": [{"number": U,
//                 "name", "type": "G|DF|MF|FW", "pair"} x11], "data": [{"ball": {"x","y"},
//                 "1": {"x","y"}, ..., "11": {...}}, ...]}; errors name the JSON path
// '#' starts a comment line in all forms.
//
// Writers: each form above has one (to_csv, to_text_v2, to_static_text, to_json), and
// serialize() writes a formation in the form it was read from, so that an unedited file loads
// back with the same samples and roles (for JSON: the same document, key order aside). The
// CSV writer adds the Marker/SetplayMarker lines that librcsc's reader requires.
#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/core/vec2.h"

namespace gliders::agent {

struct FormationRole {
  std::string name;    ///< "Goalie", "CenterBack", ...
  std::string type;    ///< "G", "DF", "MF", "FW" (derived from the name when the file has none;
                       ///< "Unknown" only in a static JSON formation, as librcsc writes them)
  /// CSV/v2: agent2d's pairing, unum of the mirrored role, 0 none, -1 original (mirrored by
  /// another). JSON: the "pair", the partner's unum both ways, 0 none.
  int symmetry = -1;
  std::string side;    ///< "C", "L", "R" (JSON "side"; else derived from the symmetry)
};

/// The form a formation was read from (and is written back in).
enum class FormationFormat { Csv, TextV2, Static, Json };

/// "csv", "v2", "static", "json".
const char* format_name(FormationFormat f);

/// What a file holds besides samples and roles, kept so that saving writes it back.
struct FormationMeta {
  FormationFormat format = FormationFormat::Csv;
  bool static_method = false;   ///< method Static (one sample, the ball ignored)
  std::optional<std::string> version;  ///< JSON "version" (absent: not written)
  std::string csv_marker;       ///< CSV "Marker" values after the key (",0,1,..."), verbatim
  std::string csv_setplay_marker;
};

struct FormationSample {
  Vec2 ball;
  std::array<Vec2, 11> players{};  ///< index unum-1
};

class Formation {
 public:
  /// A Delaunay formation from samples (at least one); roles default to agent2d's 4-3-3 names.
  static Result<Formation> from_samples(std::vector<FormationSample> samples,
                                        std::array<FormationRole, 11> roles = default_roles());
  /// A static formation.
  static Formation from_positions(const std::array<Vec2, 11>& positions,
                                  std::array<FormationRole, 11> roles = default_roles(), Vec2 ball = {});
  /// Parses any of the forms above; `where` names the file in errors.
  static Result<Formation> parse(std::string_view text, std::string_view where = "formation");
  /// Reads a file (I/O adapter around parse()).
  static Result<Formation> load(const std::string& path);
  /// Writes the CSV form (readable by parse() and by helios-base).
  std::string to_csv() const;
  /// "Formation DelaunayTriangulation 2" with Begin/End Roles and Samples blocks.
  std::string to_text_v2() const;
  /// "Formation Static" and one "unum role x y" line per player (the first sample).
  std::string to_static_text() const;
  /// librcsc's JSON (method Static when static_method).
  std::string to_json() const;
  /// In meta().format.
  std::string serialize() const;

  const FormationMeta& meta() const { return meta_; }
  void set_meta(FormationMeta meta) { meta_ = std::move(meta); }
  /// Writes in form `to` from now on; the roles' symmetry numbers change convention between
  /// JSON (pairs both ways) and CSV/v2 (the lower number of a pair the original, -1).
  void convert_to(FormationFormat to);
  const std::array<FormationRole, 11>& roles() const { return roles_; }
  /// The partner of `unum` (mirrored in y), 0 for none, whatever the form's convention.
  int pair_of(int unum) const;

  static std::array<FormationRole, 11> default_roles();

  /// Position of player `unum` (1..11) for the ball at `ball`.
  Vec2 position(int unum, Vec2 ball) const;
  std::array<Vec2, 11> positions(Vec2 ball) const;

  const FormationRole& role(int unum) const { return roles_[static_cast<std::size_t>(std::clamp(unum, 1, 11) - 1)]; }
  const std::vector<FormationSample>& samples() const { return samples_; }
  const std::vector<std::array<int, 3>>& triangles() const { return triangles_; }
  bool is_static() const { return samples_.size() == 1; }

 private:
  std::vector<FormationSample> samples_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<Vec2> sites_;
  std::array<FormationRole, 11> roles_;
  FormationMeta meta_;
};

/// The team's formations (normal play, offense, defense, set plays, before kick-off).
struct FormationSet {
  Formation normal, offense, defense, setplay_ours, setplay_theirs, before_kick_off;
  /// Reads <dir>/{normal,offense,defense,setplay-our,setplay-opp,before-kick-off}.conf; a missing
  /// file falls back to the built-in formation of that kind. Fails when `dir` is not a
  /// directory or holds none of these files, and on the first file our reader refuses.
  static Result<FormationSet> load(const std::string& dir);
  /// Built-in formations (used when no files are given; tests).
  static FormationSet builtin();
};

}  // namespace gliders::agent
