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
#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "gliders/core/error.h"
#include "gliders/core/vec2.h"

namespace gliders::agent {

struct FormationRole {
  std::string name;    ///< "Goalie", "CenterBack", ...
  std::string type;    ///< "G", "DF", "MF", "FW" (derived from the name when the file has none)
  int symmetry = -1;   ///< agent2d's pairing: unum of the mirrored role, 0 none, -1 original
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
                                  std::array<FormationRole, 11> roles = default_roles());
  /// Parses any of the forms above; `where` names the file in errors.
  static Result<Formation> parse(std::string_view text, std::string_view where = "formation");
  /// Reads a file (I/O adapter around parse()).
  static Result<Formation> load(const std::string& path);
  /// Writes the CSV form (readable by parse() and by helios-base).
  std::string to_csv() const;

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
};

/// The team's formations (normal play, offense, defense, set plays, before kick-off).
struct FormationSet {
  Formation normal, offense, defense, setplay_ours, setplay_theirs, before_kick_off;
  /// Reads <dir>/{normal,offense,defense,setplay-our,setplay-opp,before-kick-off}.conf; a missing
  /// file falls back to the built-in formation of that kind.
  static Result<FormationSet> load(const std::string& dir);
  /// Built-in formations (used when no files are given; tests).
  static FormationSet builtin();
};

}  // namespace gliders::agent
