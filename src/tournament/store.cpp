#include "gliders/tournament/store.h"

#include <sqlite3.h>

namespace gliders::tournament {

namespace {
Result<void> exec(sqlite3* db, const std::string& path, const char* sql) {
  char* msg = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &msg) != SQLITE_OK) {
    std::string m = msg ? msg : "unknown error";
    sqlite3_free(msg);
    return fail(path, 0, m);
  }
  return {};
}

// A prepared statement that finalizes itself.
struct Stmt {
  sqlite3_stmt* s = nullptr;
  Stmt(sqlite3* db, const char* sql) { sqlite3_prepare_v2(db, sql, -1, &s, nullptr); }
  ~Stmt() { sqlite3_finalize(s); }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  void text(int i, const std::string& v) { sqlite3_bind_text(s, i, v.c_str(), -1, SQLITE_TRANSIENT); }
  std::string col_text(int i) const {
    const unsigned char* t = sqlite3_column_text(s, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
};
}  // namespace

Result<std::unique_ptr<Store>> Store::open(const std::string& path, const std::map<std::string, std::string>& params) {
  sqlite3* db = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) {
    std::string m = db ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close(db);
    return fail(path, 0, m);
  }
  std::unique_ptr<Store> store(new Store(db));
  sqlite3_busy_timeout(db, 5000);
  if (auto r = exec(db, path, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;"
                              "CREATE TABLE IF NOT EXISTS params(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
                              "CREATE TABLE IF NOT EXISTS games(idx INTEGER PRIMARY KEY, seed INTEGER, team_a TEXT,"
                              " team_b TEXT, a_left INTEGER, score_a INTEGER, score_b INTEGER, goal_diff INTEGER,"
                              " duration_s REAL, rcg TEXT, rcl TEXT, status TEXT, reason TEXT);");
      !r)
    return tl::unexpected(r.error());
  // Stores written before the match figures existed get their column (the old rows have none).
  bool has_stats = false;
  {
    Stmt cols(db, "PRAGMA table_info(games)");
    while (sqlite3_step(cols.s) == SQLITE_ROW) has_stats = has_stats || cols.col_text(1) == "stats";
  }
  if (!has_stats)
    if (auto r = exec(db, path, "ALTER TABLE games ADD COLUMN stats TEXT"); !r) return tl::unexpected(r.error());
  std::map<std::string, std::string> stored;
  {
    Stmt q(db, "SELECT key, value FROM params");
    while (sqlite3_step(q.s) == SQLITE_ROW) stored[q.col_text(0)] = q.col_text(1);
  }
  if (stored.empty()) {
    if (auto r = exec(db, path, "BEGIN"); !r) return tl::unexpected(r.error());
    for (const auto& [k, v] : params) {
      Stmt ins(db, "INSERT INTO params(key, value) VALUES(?, ?)");
      ins.text(1, k);
      ins.text(2, v);
      if (sqlite3_step(ins.s) != SQLITE_DONE) return fail(path, 0, sqlite3_errmsg(db));
    }
    if (auto r = exec(db, path, "COMMIT"); !r) return tl::unexpected(r.error());
    return store;
  }
  for (const auto& [k, v] : params) {
    auto it = stored.find(k);
    const std::string old = it == stored.end() ? "(unset)" : it->second;
    if (old != v)
      return fail(path, 0,
                  "this directory holds a different tournament: " + k + " was '" + old + "', now '" + v +
                      "' (use another --out or the same parameters)");
  }
  for (const auto& [k, v] : stored)
    if (!params.count(k))
      return fail(path, 0, "this directory holds a different tournament: parameter " + k + " = '" + v + "' is not set now");
  return store;
}

Store::~Store() { sqlite3_close(db_); }

Result<void> Store::put(const GameRecord& g) {
  Stmt q(db_,
         "INSERT OR REPLACE INTO games(idx, seed, team_a, team_b, a_left, score_a, score_b, goal_diff, duration_s,"
         " rcg, rcl, status, reason, stats) VALUES(?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
  sqlite3_bind_int(q.s, 1, g.index);
  sqlite3_bind_int64(q.s, 2, static_cast<sqlite3_int64>(g.seed));
  q.text(3, g.team_a);
  q.text(4, g.team_b);
  sqlite3_bind_int(q.s, 5, g.a_left ? 1 : 0);
  sqlite3_bind_int(q.s, 6, g.score_a);
  sqlite3_bind_int(q.s, 7, g.score_b);
  sqlite3_bind_int(q.s, 8, g.goal_diff());
  sqlite3_bind_double(q.s, 9, g.duration_s);
  q.text(10, g.rcg);
  q.text(11, g.rcl);
  q.text(12, g.ok ? "ok" : "failed");
  q.text(13, g.reason);
  if (g.stats.empty())
    sqlite3_bind_null(q.s, 14);
  else
    q.text(14, g.stats);
  if (sqlite3_step(q.s) != SQLITE_DONE) return fail("results.sqlite", 0, sqlite3_errmsg(db_));
  return {};
}

Result<std::vector<GameRecord>> Store::games() const {
  Stmt q(db_,
         "SELECT idx, seed, team_a, team_b, a_left, score_a, score_b, duration_s, rcg, rcl, status, reason,"
         " stats FROM games ORDER BY idx");
  std::vector<GameRecord> out;
  int rc;
  while ((rc = sqlite3_step(q.s)) == SQLITE_ROW) {
    GameRecord g;
    g.index = sqlite3_column_int(q.s, 0);
    g.seed = static_cast<std::uint64_t>(sqlite3_column_int64(q.s, 1));
    g.team_a = q.col_text(2);
    g.team_b = q.col_text(3);
    g.a_left = sqlite3_column_int(q.s, 4) != 0;
    g.score_a = sqlite3_column_int(q.s, 5);
    g.score_b = sqlite3_column_int(q.s, 6);
    g.duration_s = sqlite3_column_double(q.s, 7);
    g.rcg = q.col_text(8);
    g.rcl = q.col_text(9);
    g.ok = q.col_text(10) == "ok";
    g.reason = q.col_text(11);
    g.stats = q.col_text(12);
    out.push_back(std::move(g));
  }
  if (rc != SQLITE_DONE) return fail("results.sqlite", 0, sqlite3_errmsg(db_));
  return out;
}

std::string Store::journal_mode() const {
  Stmt q(db_, "PRAGMA journal_mode");
  return sqlite3_step(q.s) == SQLITE_ROW ? q.col_text(0) : "";
}

}  // namespace gliders::tournament
