#include "gliders/tournament/report.h"

#include <fmt/core.h>
#include <sqlite3.h>

#include <algorithm>
#include <limits>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "gliders/core/web_text.h"
#include "gliders/tournament/figures.h"
#include "gliders/tournament/runner.h"
#include "gliders/tournament/stats.h"

namespace gliders::tournament {

namespace fs = std::filesystem;

namespace {

std::string param(const ReportData& d, const std::string& key, const std::string& fallback = "?") {
  auto it = d.params.find(key);
  return it == d.params.end() || it->second.empty() ? fallback : it->second;
}

std::string signed_num(double v, int digits = 2) {
  if (std::fabs(v) < 0.5 * std::pow(10.0, -digits)) v = 0;  // no "-0.00"
  return fmt::format("{:+.{}f}", v, digits);
}

// The goal differences (team A's view) of the finished games, in game order.
std::vector<double> finished_goal_diffs(const std::vector<GameRecord>& games) {
  std::vector<double> gd;
  for (const auto& g : games)
    if (g.ok) gd.push_back(g.goal_diff());
  return gd;
}

struct Plot {
  double width = 640, height = 220, left = 48, right = 12, top = 12, bottom = 32;
  double inner_w() const { return width - left - right; }
  double inner_h() const { return height - top - bottom; }
};

std::string histogram_svg(const std::vector<double>& gd) {
  int lo = 0, hi = 0;
  for (double v : gd) {
    lo = std::min(lo, static_cast<int>(v));
    hi = std::max(hi, static_cast<int>(v));
  }
  std::vector<int> count(static_cast<std::size_t>(hi - lo + 1), 0);
  int peak = 1;
  for (double v : gd) peak = std::max(peak, ++count[static_cast<std::size_t>(static_cast<int>(v) - lo)]);
  Plot p;
  const double bin_w = std::min(60.0, p.inner_w() / static_cast<double>(count.size()));
  std::string s = fmt::format(
      "<svg id=\"histogram\" class=\"chart\" viewBox=\"0 0 {} {}\" role=\"img\" aria-label=\"histogram of goal "
      "differences\">\n",
      p.width, p.height);
  s += fmt::format("<line class=\"axis\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>\n", p.left, p.top + p.inner_h(),
                   p.left + bin_w * static_cast<double>(count.size()), p.top + p.inner_h());
  s += fmt::format("<text class=\"label\" x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", p.left - 6,
                   p.top + 4, peak);
  for (std::size_t i = 0; i < count.size(); ++i) {
    const int value = lo + static_cast<int>(i);
    const double h = p.inner_h() * count[i] / peak;
    const double x = p.left + bin_w * static_cast<double>(i);
    s += fmt::format(
        "<rect class=\"bar{}\" data-gd=\"{}\" data-count=\"{}\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" "
        "height=\"{:.1f}\"><title>goal difference {:+d}: {} game{}</title></rect>\n",
        value > 0 ? " win" : value < 0 ? " loss" : " draw", value, count[i], x + 1, p.top + p.inner_h() - h,
        std::max(1.0, bin_w - 2), h, value, count[i], count[i] == 1 ? "" : "s");
    s += fmt::format("<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                     x + bin_w / 2, p.top + p.inner_h() + 16, value == 0 ? "0" : fmt::format("{:+d}", value));
    if (count[i] > 0)
      s += fmt::format("<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                       x + bin_w / 2, p.top + p.inner_h() - h - 3, count[i]);
  }
  s += fmt::format("<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">goal difference ({})</text>\n",
                   p.left + bin_w * static_cast<double>(count.size()) / 2, p.height - 2, "team A − team B");
  s += "</svg>\n";
  return s;
}

// The mean goal difference after each finished game with its 95% CI band (from the 2nd game on).
std::string running_mean_svg(const std::vector<double>& gd) {
  std::vector<MeanCi> run;
  std::vector<double> prefix;
  for (double v : gd) {
    prefix.push_back(v);
    run.push_back(mean_ci(prefix));
  }
  double lo = 0, hi = 0;
  for (const auto& m : run) {
    lo = std::min({lo, m.low, m.mean});
    hi = std::max({hi, m.high, m.mean});
  }
  if (hi - lo < 1) hi = lo + 1;
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  Plot p;
  const double n = static_cast<double>(run.size());
  const auto x_of = [&](std::size_t k) { return p.left + (n <= 1 ? 0.5 : static_cast<double>(k) / (n - 1)) * p.inner_w(); };
  const auto y_of = [&](double v) { return p.top + (hi - v) / (hi - lo) * p.inner_h(); };
  std::string s = fmt::format(
      "<svg id=\"running-mean\" class=\"chart\" viewBox=\"0 0 {} {}\" role=\"img\" aria-label=\"running mean goal "
      "difference with its 95% confidence interval\">\n",
      p.width, p.height);
  std::string band;
  for (std::size_t k = 1; k < run.size(); ++k) band += fmt::format("{:.1f},{:.1f} ", x_of(k), y_of(run[k].high));
  for (std::size_t k = run.size(); k-- > 1;) band += fmt::format("{:.1f},{:.1f} ", x_of(k), y_of(run[k].low));
  if (run.size() >= 3) s += fmt::format("<polygon class=\"band\" points=\"{}\"/>\n", band);
  s += fmt::format("<line class=\"zero\" x1=\"{}\" y1=\"{:.1f}\" x2=\"{}\" y2=\"{:.1f}\"/>\n", p.left, y_of(0),
                   p.left + p.inner_w(), y_of(0));
  std::string line;
  for (std::size_t k = 0; k < run.size(); ++k) line += fmt::format("{:.1f},{:.1f} ", x_of(k), y_of(run[k].mean));
  s += fmt::format("<polyline class=\"mean\" points=\"{}\"/>\n", line);
  if (run.size() == 1) s += fmt::format("<circle class=\"mean\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\"/>\n", x_of(0), y_of(run[0].mean));
  for (double v : {hi - pad, 0.0, lo + pad})
    s += fmt::format("<text class=\"label\" x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", p.left - 6,
                     y_of(v) + 4, signed_num(v, 1));
  s += fmt::format("<text class=\"label\" x=\"{}\" y=\"{:.1f}\">1</text>\n", p.left, p.height - 14);
  s += fmt::format("<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n",
                   p.left + p.inner_w(), p.height - 14, run.size());
  s += fmt::format("<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">finished games</text>\n",
                   p.left + p.inner_w() / 2, p.height - 2);
  s += "</svg>\n";
  return s;
}

std::string summary_html(const ReportData& d, const Summary& s) {
  std::string h = "<table class=\"summary\">\n";
  const auto row = [&](const std::string& k, const std::string& v, const std::string& id) {
    h += fmt::format("<tr><th>{}</th><td id=\"{}\">{}</td></tr>\n", k, id, v);
  };
  row("games", fmt::format("{} finished, {} failed, {} planned", s.games, s.failed, param(d, "games")), "games");
  row("W / D / L", fmt::format("{} / {} / {}", s.wins, s.draws, s.losses), "wdl");
  row("points", fmt::format("{} (3 per win, 1 per draw)", s.points), "points");
  row("goals for : against", fmt::format("{} : {}", s.goals_for, s.goals_against), "goals");
  std::string mean;
  if (s.gd.n >= 2)
    mean = fmt::format("{} ± {:.2f} (95% CI [{}, {}], n = {}, sd {:.2f})", signed_num(s.gd.mean),
                       (s.gd.high - s.gd.low) / 2, signed_num(s.gd.low), signed_num(s.gd.high), s.gd.n, s.gd.stddev);
  else
    mean = fmt::format("{} (n = {}: no confidence interval before 2 games)", signed_num(s.gd.mean), s.gd.n);
  row("mean goal difference", mean, "mean-gd");
  const std::string sprt_text = param(d, "sprt", "none");
  if (sprt_text != "none") {
    SprtParams sp;
    std::istringstream in(sprt_text);
    if (in >> sp.elo0 >> sp.elo1 >> sp.alpha >> sp.beta) {
      const SprtResult r = sprt(s.wins, s.draws, s.losses, sp);
      row("SPRT", fmt::format("elo0 {} elo1 {} α {} β {}: LLR {:.3f} in [{:.3f}, {:.3f}] → {}", sp.elo0, sp.elo1,
                              sp.alpha, sp.beta, r.llr, r.lower, r.upper, to_string(r.decision)),
          "sprt");
    }
  }
  if (param(d, "options", "") != "") row("options", html_escape(param(d, "options")), "options");
  h += "</table>\n";
  return h;
}

std::string games_table_html(const std::vector<GameRecord>& games, const fs::path& dir) {
  std::string h =
      "<table id=\"games\" class=\"games\">\n<thead><tr><th>#</th><th>seed</th><th>left</th><th>right</th>"
      "<th>score</th><th>gd (A)</th><th>duration</th><th>status</th><th>replay</th></tr></thead>\n<tbody>\n";
  for (const auto& g : games) {
    const std::string& left = g.a_left ? g.team_a : g.team_b;
    const std::string& right = g.a_left ? g.team_b : g.team_a;
    const int sl = g.a_left ? g.score_a : g.score_b, sr = g.a_left ? g.score_b : g.score_a;
    const std::string link = game_log_link(dir, g);
    const std::string cls = !g.ok ? "failed" : g.goal_diff() > 0 ? "win" : g.goal_diff() < 0 ? "loss" : "draw";
    h += fmt::format("<tr class=\"game {}\" data-index=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td>", cls,
                     g.index, g.index, g.seed, html_escape(left), html_escape(right));
    if (g.ok)
      h += fmt::format("<td>{} – {}</td><td>{:+d}</td>", sl, sr, g.goal_diff());
    else
      h += "<td>–</td><td>–</td>";
    h += fmt::format("<td>{:.1f} s</td><td>{}</td>", g.duration_s, g.ok ? "ok" : "failed: " + html_escape(g.reason));
    if (link.empty())
      h += "<td>(no log)</td>";
    else
      h += fmt::format("<td><a class=\"replay\" href=\"{}\">watch</a></td>", html_escape(percent_encode(link, true)));
    h += "</tr>\n";
  }
  h += "</tbody>\n</table>\n";
  return h;
}


// ------------------------------------------------------------------ match figures (figures.h)

struct Series {
  std::string name, cls;
  std::vector<double> values;
};

// The `ref` of lines_svg for no reference line (a double NaN: the NAN macro is a float).
constexpr double kNoReference = std::numeric_limits<double>::quiet_NaN();

// Lines over x = 0..n-1 between y_lo and y_hi; `ref` draws a dashed reference line (NaN: none).
std::string lines_svg(const std::string& id, const std::string& aria, const std::vector<Series>& series, double y_lo,
                      double y_hi, double ref, const std::string& x_first, const std::string& x_last,
                      const std::string& x_label) {
  Plot p;
  std::size_t n = 0;
  for (const auto& sr : series) n = std::max(n, sr.values.size());
  const auto x_of = [&](std::size_t k) {
    return p.left + (n <= 1 ? 0.5 : static_cast<double>(k) / static_cast<double>(n - 1)) * p.inner_w();
  };
  const auto y_of = [&](double v) { return p.top + (y_hi - v) / (y_hi - y_lo) * p.inner_h(); };
  std::string s = fmt::format("<svg id=\"{}\" class=\"chart\" viewBox=\"0 0 {} {}\" role=\"img\" aria-label=\"{}\">\n", id,
                              p.width, p.height, aria);
  s += fmt::format("<line class=\"axis\" x1=\"{}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\"/>\n", p.left, y_of(y_lo),
                   p.left + p.inner_w(), y_of(y_lo));
  if (!std::isnan(ref))
    s += fmt::format("<line class=\"zero\" x1=\"{}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\"/>\n", p.left, y_of(ref),
                     p.left + p.inner_w(), y_of(ref));
  for (double v : {y_lo, y_hi})
    s += fmt::format("<text class=\"label\" x=\"{}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", p.left - 6, y_of(v) + 4,
                     y_hi <= 1.0 ? fmt::format("{:.1f}", v) : fmt::format("{:.0f}", v));
  double legend_x = p.left + 8;
  for (const auto& sr : series) {
    std::string pts;
    for (std::size_t k = 0; k < sr.values.size(); ++k) pts += fmt::format("{:.1f},{:.1f} ", x_of(k), y_of(sr.values[k]));
    s += fmt::format("<polyline class=\"series {}\" data-name=\"{}\" data-points=\"{}\" points=\"{}\"/>\n", sr.cls,
                     html_escape(sr.name), sr.values.size(), pts);
    if (sr.values.size() == 1)
      s += fmt::format("<circle class=\"series {}\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\"/>\n", sr.cls, x_of(0),
                       y_of(sr.values[0]));
    s += fmt::format("<text class=\"legend {}\" x=\"{:.1f}\" y=\"{:.1f}\">{}</text>\n", sr.cls, legend_x, p.top + 10,
                     html_escape(sr.name));
    legend_x += 14 + 7.0 * static_cast<double>(sr.name.size());
  }
  s += fmt::format("<text class=\"label\" x=\"{}\" y=\"{:.1f}\">{}</text>\n", p.left, p.height - 14, html_escape(x_first));
  s += fmt::format("<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"end\">{}</text>\n", p.left + p.inner_w(),
                   p.height - 14, html_escape(x_last));
  s += fmt::format("<text class=\"label\" x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                   p.left + p.inner_w() / 2, p.height - 2, html_escape(x_label));
  s += "</svg>\n";
  return s;
}

std::string mean_ci_text(const MeanCi& m, bool share) {
  const auto v = [&](double x) { return share ? fmt::format("{:.3f}", x) : fmt::format("{:.1f}", x); };
  if (m.n < 2) return v(m.mean);
  return fmt::format("{} [{}, {}]", v(m.mean), v(m.low), v(m.high));
}

bool is_share(const std::string& name) {
  return name == "possession" || name == "pass_completion" || name.find("third") != std::string::npos;
}

// The figures shown first; the rest are behind a <details>.
bool is_key_figure(const std::string& name) {
  static const char* const kKey[] = {"goals",     "shots",           "shots_on_target", "possession",
                                     "passes",    "pass_completion", "interceptions",   "dribbles",
                                     "tackles",   "tackles_won",     "fouls",           "stamina_end_mean",
                                     "below_recovery_cycles", "distance_total"};
  for (const char* k : kKey)
    if (name == k) return true;
  return false;
}

// The per-team means with their CIs: shown next to the goal difference.
std::string figures_tables_html(const ReportData& d) {
  const auto means = figure_means(d.games);
  const int games = means.empty() ? 0 : means.front().a.n;
  if (games == 0) return "<p id=\"no-figures\">No match figures yet (they come from the games' rcg logs).</p>\n";
  const std::string a = html_escape(param(d, "team_a")), b = html_escape(param(d, "team_b"));
  const auto table = [&](bool key) {
    std::string t = fmt::format("<table class=\"figures\" id=\"{}\">\n<thead><tr><th>figure</th><th>A: {}</th><th>B: {}</th>"
                                "</tr></thead>\n<tbody>\n",
                                key ? "figures" : "figures-all", a, b);
    for (const auto& m : means) {
      if (is_key_figure(m.name) != key) continue;
      t += fmt::format("<tr data-figure=\"{}\"><th>{}</th><td>{}</td><td>{}</td></tr>\n", m.name, m.name,
                       mean_ci_text(m.a, is_share(m.name)), mean_ci_text(m.b, is_share(m.name)));
    }
    return t + "</tbody>\n</table>\n";
  };
  return fmt::format(
             "<p>Per game, mean with its 95% confidence interval over {} game{} (docs/stats.md defines each figure).</p>\n",
             games, games == 1 ? "" : "s") +
         table(true) + "<details><summary>all figures</summary>\n" + table(false) + "</details>\n";
}

// Possession and stamina over the games and over match time.
std::string figures_plots_html(const ReportData& d) {
  const SliceCurves curves = slice_curves(d.games);
  if (curves.games == 0) return "";
  const auto poss = per_game(d.games, "possession");
  const auto stam = per_game(d.games, "stamina_end_mean");
  Series pa{"A possession", "team-a", {}}, sa{"A", "team-a", {}}, sb{"B", "team-b", {}};
  for (const auto& g : poss) pa.values.push_back(g.a);
  for (const auto& g : stam) {
    sa.values.push_back(g.a);
    sb.values.push_back(g.b);
  }
  const std::string first = poss.empty() ? "" : fmt::format("game {}", poss.front().index);
  const std::string last = poss.empty() ? "" : fmt::format("game {}", poss.back().index);
  std::string h = "<h2>Possession over the games (team A's share)</h2>\n" +
                  lines_svg("possession-games", "team A's possession share per game", {pa}, 0, 1, 0.5, first, last, "games");
  h += "<h2>Stamina at the end of each game (team mean)</h2>\n" +
       lines_svg("stamina-games", "mean stamina at the end of each game", {sa, sb}, 0, 8000, kNoReference, first, last, "games");
  h += "<h2>Stamina over match time (team mean, 10 slices per half, mean over the games)</h2>\n" +
       lines_svg("stamina-time", "mean stamina over match time", {{"A", "team-a", curves.stamina_a}, {"B", "team-b", curves.stamina_b}},
                 0, 8000, kNoReference, "kick-off", "end", "match time");
  h += "<h2>Possession over match time (team A's share, mean over the games)</h2>\n" +
       lines_svg("possession-time", "team A's possession share over match time", {{"A possession", "team-a", curves.possession_a}},
                 0, 1, 0.5, "kick-off", "end", "match time");
  return h;
}

constexpr const char* kStyle = R"(<style>
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em auto; max-width: 980px; color: #222; }
h1 { font-size: 1.4em; } h2 { font-size: 1.1em; margin-top: 1.6em; }
table { border-collapse: collapse; } th, td { padding: 2px 8px; text-align: left; }
table.summary th { font-weight: 600; padding-right: 1.5em; }
table.games th { border-bottom: 1px solid #888; } table.games td { border-bottom: 1px solid #eee; }
tr.win td:nth-child(6) { color: #1a7f37; } tr.loss td:nth-child(6) { color: #c62828; }
tr.failed { background: #fff0f0; }
.chart { width: 100%; max-width: 640px; height: auto; display: block; }
.axis, .zero { stroke: #888; stroke-width: 1; } .zero { stroke-dasharray: 4 3; }
.bar { fill: #9e9e9e; } .bar.win { fill: #4caf50; } .bar.loss { fill: #e57373; }
.band { fill: #90caf9; opacity: 0.5; stroke: none; }
polyline.mean { fill: none; stroke: #1565c0; stroke-width: 2; } circle.mean { fill: #1565c0; }
.label { font-size: 11px; fill: #555; }
polyline.series { fill: none; stroke-width: 2; } .team-a { stroke: #1565c0; fill: #1565c0; } .team-b { stroke: #ef6c00; fill: #ef6c00; }
text.legend { font-size: 11px; stroke: none; }
table.figures td { font-variant-numeric: tabular-nums; }
</style>
)";

}  // namespace

std::string game_log_link(const fs::path& dir, const GameRecord& g) {
  if (g.rcg.empty()) return {};
  std::error_code ec;
  const fs::path own = fs::path("games") / fmt::format("game_{:04d}", g.index) / fs::path(g.rcg).filename();
  if (fs::is_regular_file(dir / own, ec)) return own.generic_string();
  // Elsewhere: only when it exists and lies inside the tournament directory.
  const fs::path base = fs::weakly_canonical(dir, ec);
  const fs::path log = fs::weakly_canonical(g.rcg, ec);
  if (ec || !fs::is_regular_file(log, ec)) return {};
  const fs::path rel = log.lexically_relative(base);
  if (rel.empty() || *rel.begin() == "..") return {};
  return rel.generic_string();
}

std::string render_report(const ReportData& data, const fs::path& dir) {
  const TournamentResult r = evaluate(data.games, std::nullopt);
  const Summary& s = r.summary;
  const std::string a = html_escape(param(data, "team_a")), b = html_escape(param(data, "team_b"));
  const std::vector<double> gd = finished_goal_diffs(data.games);
  std::string h = "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += fmt::format("<title>Tournament {} vs {}</title>\n", a, b);
  h += kStyle;
  h += "</head>\n<body>\n";
  h += fmt::format("<h1>Tournament: {} (team A) vs {} (team B)</h1>\n", a, b);
  h += fmt::format(
      "<p>Seeds from {}; sides alternate (even game: A on the left). Statistics are from team A's view. "
      "Regenerate with <code>gliders report DIR</code>.</p>\n",
      html_escape(param(data, "seed")));
  h += summary_html(data, s);
  h += "<h2>Match figures</h2>\n" + figures_tables_html(data);
  if (gd.empty()) {
    h += "<p id=\"no-games\">No finished games yet.</p>\n";
  } else {
    h += "<h2>Goal differences</h2>\n" + histogram_svg(gd);
    h += "<h2>Running mean goal difference with its 95% confidence interval</h2>\n" + running_mean_svg(gd);
  }
  h += figures_plots_html(data);
  h += "<h2>Games</h2>\n" + games_table_html(data.games, dir);
  h += "</body>\n</html>\n";
  return h;
}

Result<ReportData> load_report_data(const fs::path& dir) {
  const fs::path db_path = dir / "results.sqlite";
  std::error_code ec;
  if (!fs::is_regular_file(db_path, ec)) return fail(db_path.string(), 0, "no tournament results here");
  ReportData d;
  // The identity first (read-only), so Store::open can check it against itself.
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    std::string m = db ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close(db);
    return fail(db_path.string(), 0, m);
  }
  sqlite3_busy_timeout(db, 5000);
  sqlite3_stmt* q = nullptr;
  if (sqlite3_prepare_v2(db, "SELECT key, value FROM params", -1, &q, nullptr) != SQLITE_OK) {
    std::string m = sqlite3_errmsg(db);
    sqlite3_close(db);
    return fail(db_path.string(), 0, "not a tournament store: " + m);
  }
  while (sqlite3_step(q) == SQLITE_ROW) {
    const auto* k = sqlite3_column_text(q, 0);
    const auto* v = sqlite3_column_text(q, 1);
    d.params[k ? reinterpret_cast<const char*>(k) : ""] = v ? reinterpret_cast<const char*>(v) : "";
  }
  sqlite3_finalize(q);
  sqlite3_close(db);
  auto store = Store::open(db_path.string(), d.params);
  if (!store) return tl::unexpected(store.error());
  auto games = (*store)->games();
  if (!games) return tl::unexpected(games.error());
  d.games = std::move(*games);
  return d;
}

Result<fs::path> write_report(const fs::path& dir) {
  auto data = load_report_data(dir);
  if (!data) return tl::unexpected(data.error());
  const fs::path out = dir / kReportFile;
  const fs::path tmp = dir / (std::string(kReportFile) + ".part");
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) return fail(tmp.string(), 0, "cannot write");
    f << render_report(*data, dir);
    if (!f.flush()) return fail(tmp.string(), 0, "write error");
  }
  std::error_code ec;
  fs::rename(tmp, out, ec);
  if (ec) return fail(out.string(), 0, "cannot write: " + ec.message());
  return out;
}

}  // namespace gliders::tournament
