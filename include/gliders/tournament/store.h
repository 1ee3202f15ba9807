#pragma once
// The results of a tournament in SQLite (WAL mode): one `params` table identifying the tournament
// and one `games` row per finished game, written as soon as that game ends, so a killed runner
// loses nothing but its running games, which a rerun plays again.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gliders/core/error.h"

struct sqlite3;

namespace gliders::tournament {

struct GameRecord {
  int index = 0;
  std::uint64_t seed = 0;
  std::string team_a, team_b;
  bool a_left = true;
  int score_a = 0, score_b = 0;  ///< goals of team A and team B
  double duration_s = 0;
  std::string rcg, rcl;
  bool ok = false;
  std::string reason;  ///< why it failed (empty when ok)
  std::string stats;   ///< the game's figures per team, JSON (figures.h); empty when none
  int goal_diff() const { return score_a - score_b; }
};

class Store {
 public:
  /// Opens or creates `path`. If the file already holds a tournament whose parameters differ
  /// from `params`, fails naming the first differing key.
  static Result<std::unique_ptr<Store>> open(const std::string& path, const std::map<std::string, std::string>& params);
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  Result<void> put(const GameRecord& g);  ///< insert or replace game g.index
  Result<std::vector<GameRecord>> games() const;  ///< all recorded games, by index
  std::string journal_mode() const;

 private:
  explicit Store(sqlite3* db) : db_(db) {}
  sqlite3* db_;
};

}  // namespace gliders::tournament
