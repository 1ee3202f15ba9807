// `gliders formation FILE [--grid] [--ball X,Y ...] [--format F -o OUT]`: reads a formation file
// (any form our team reads) and prints, as JSON, its form, roles, samples, the triangulation
// and C++'s interpolation (Formation::positions) at the balls asked for; --grid adds a fixed
// grid of balls over the field and beyond (what the editor's JavaScript is compared with).
// With -o it writes the formation in its own form (or --format's) instead.
#include <fmt/core.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "gliders/agent/formation.h"
#include "gliders/view/formations.h"

namespace gliders::app {

namespace {

/// Balls on a grid a little wider than the field, at offsets that fall on no sample grid line.
std::vector<Vec2> formation_grid_balls() {
  std::vector<Vec2> out;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 28; ++j) out.push_back({-58.31 + 2.917 * i, -39.77 + 2.843 * j});
  return out;
}

}  // namespace

Run add_formation(CLI::App& app) {
  struct Options {
    std::string file;
    bool grid = false;
    std::vector<std::string> balls;
    std::string format;
    std::string out;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("formation", "Read a formation file and print it with C++'s interpolation as JSON, or save it (-o)");
  sub->add_option("file", opt->file, "formation file (agent2d CSV, v2, static, or librcsc JSON)")->required();
  sub->add_flag("--grid", opt->grid, "add the positions at a fixed grid of balls (the editor's test compares them)");
  sub->add_option("--ball", opt->balls, "a ball position X,Y to interpolate at (repeatable)");
  sub->add_option("--format", opt->format, "with -o: the form to write (csv, v2, static, json; default: the file's)");
  sub->add_option("-o,--out", opt->out, "write the formation to this file instead of printing JSON");
  return [opt]() -> int {
    auto f = agent::Formation::load(opt->file);
    if (!f) {
      fmt::print(stderr, "gliders formation: {}\n", f.error().to_string());
      return 1;
    }
    if (!opt->out.empty()) {
      if (!opt->format.empty()) {
        bool known = false;
        for (auto k : {agent::FormationFormat::Csv, agent::FormationFormat::TextV2, agent::FormationFormat::Static,
                       agent::FormationFormat::Json})
          if (opt->format == agent::format_name(k)) {
            f->convert_to(k);
            known = true;
          }
        if (!known) {
          fmt::print(stderr, "gliders formation: unknown --format '{}' (csv, v2, static, json)\n", opt->format);
          return 2;
        }
      }
      std::ofstream out(opt->out, std::ios::binary);
      out << f->serialize();
      if (!out) {
        fmt::print(stderr, "gliders formation: cannot write {}\n", opt->out);
        return 1;
      }
      return 0;
    }
    std::vector<Vec2> balls;
    for (const auto& b : opt->balls) {
      double x = 0, y = 0;
      char comma = 0;
      std::istringstream in(b);
      if (!(in >> x >> comma >> y) || comma != ',') {
        fmt::print(stderr, "gliders formation: --ball wants X,Y, not '{}'\n", b);
        return 2;
      }
      balls.push_back({x, y});
    }
    if (opt->grid)
      for (Vec2 b : formation_grid_balls()) balls.push_back(b);
    nlohmann::json doc = view::formation_document(*f);
    nlohmann::json pos = nlohmann::json::array();
    for (Vec2 b : balls) {
      nlohmann::json players = nlohmann::json::array();
      for (Vec2 p : f->positions(b)) players.push_back({p.x, p.y});
      pos.push_back({{"ball", {b.x, b.y}}, {"players", std::move(players)}});
    }
    doc["positions"] = std::move(pos);
    fmt::print("{}\n", doc.dump());
    return 0;
  };
}

}  // namespace gliders::app
