// `gliders params [server|player] [server::NAME=VALUE ...]`: the rcssserver 19.0.0 parameter
// tables (name, type, default, protocol version, meaning), the exact parameter messages the
// server sends (`--message 18|19|log`), the conf-file text (`--conf-out`) and the heterogeneous
// player types of a seed (`--types`). Overrides use the server's command-line syntax; conf
// files given with `--conf` are read first.
#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "gliders/core/params.h"
#include "gliders/core/player_type.h"

namespace gliders::app {

namespace {

struct ParamsArgs {
  std::vector<std::string> words;  // optional module name, then overrides
  std::string message;             // "", "18", "19", "log", or another protocol number
  std::vector<std::string> conf_files;
  bool conf_out = false;
  bool types = false;
  long long seed = -1;
};

template <class P>
void print_table(const P& current, bool show_current) {
  const auto table = P::table();
  std::size_t w_name = 4, w_def = 7;
  for (const auto& i : table) {
    w_name = std::max(w_name, i.name.size());
    w_def = std::max(w_def, i.default_text.size());
  }
  if (show_current) {
    fmt::print("{:<{}}  {:<6}  {:<{}}  {:<{}}  {:>3}  {}\n", "name", w_name, "type", "default", w_def,
               "value", w_def, "ver", "meaning");
  } else {
    fmt::print("{:<{}}  {:<6}  {:<{}}  {:>3}  {}\n", "name", w_name, "type", "default", w_def, "ver",
               "meaning");
  }
  for (const auto& i : table) {
    const std::string ver = i.version == kLogParamVersion ? "log" : std::to_string(i.version);
    if (show_current) {
      const std::string value = current.get_text(i.name).value_or("?");
      fmt::print("{:<{}}  {:<6}  {:<{}}  {:<{}}  {:>3}  {}{}\n", i.name, w_name, param_type_name(i.type),
                 i.default_text, w_def, value, w_def, ver, i.meaning, value == i.default_text ? "" : "  *");
    } else {
      fmt::print("{:<{}}  {:<6}  {:<{}}  {:>3}  {}\n", i.name, w_name, param_type_name(i.type),
                 i.default_text, w_def, ver, i.meaning);
    }
  }
}

int run_params(const ParamsArgs& a) {
  std::string module = "server";
  std::vector<std::string> overrides;
  for (std::size_t k = 0; k < a.words.size(); ++k) {
    const std::string& w = a.words[k];
    if (k == 0 && (w == "server" || w == "player")) {
      module = w;
    } else if (w.find("::") != std::string::npos) {
      overrides.push_back(w);
    } else {
      fmt::print(stderr, "gliders params: '{}' is neither server, player nor NAMESPACE::NAME=VALUE\n", w);
      return 2;
    }
  }

  ServerParams sp = ServerParams::defaults();
  PlayerParams pp = PlayerParams::defaults();
  for (const auto& path : a.conf_files) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      fmt::print(stderr, "gliders params: cannot read {}\n", path);
      return 2;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    auto w = apply_conf(ss.str(), path, sp, pp);
    if (!w) {
      fmt::print(stderr, "gliders params: {}\n", w.error().to_string());
      return 2;
    }
    for (const auto& msg : *w) fmt::print(stderr, "warning: {}\n", msg);
  }
  auto w = apply_options(overrides, sp, pp);
  if (!w) {
    fmt::print(stderr, "gliders params: {}\n", w.error().to_string());
    return 2;
  }
  for (const auto& msg : *w) fmt::print(stderr, "warning: {}\n", msg);

  if (!a.message.empty()) {
    int protocol = kLogParamVersion;
    if (a.message != "log") {
      try {
        protocol = std::stoi(a.message);
      } catch (const std::exception&) {
        fmt::print(stderr, "gliders params: --message takes 18, 19, log or a protocol number\n");
        return 2;
      }
    }
    fmt::print("{}\n", module == "player" ? player_param_message(pp, protocol) : server_param_message(sp, protocol));
    return 0;
  }
  if (a.conf_out) {
    fmt::print("{}", module == "player" ? player_conf_text(pp) : server_conf_text(sp));
    return 0;
  }
  if (a.types) {
    const long long seed = a.seed >= 0 ? a.seed : pp.random_seed;
    if (seed < 0) {
      fmt::print(stderr, "gliders params: --types needs --seed N or player::random_seed=N\n");
      return 2;
    }
    pp.random_seed = static_cast<int>(seed);
    for (const PlayerType& t : generate_player_types(sp, pp, static_cast<std::uint32_t>(seed))) {
      fmt::print("{}\n", player_type_message(t));
      fmt::print("  ; real_speed_max {:.4f}  kickable_area {:.4f}  cycles_to_max_speed {}  "
                 "stamina_drain_at_max_speed {:.3f}  dist_10_dashes {:.3f}\n",
                 t.real_speed_max(sp), t.kickable_area(sp), t.cycles_to_reach_max_speed(sp),
                 t.stamina_drain_at_max_speed(sp), t.dash_distance_table(sp, 10).back());
    }
    return 0;
  }
  const bool show_current = !overrides.empty() || !a.conf_files.empty();
  if (module == "player") {
    print_table(pp, show_current);
  } else {
    print_table(sp, show_current);
  }
  return 0;
}

}  // namespace

Run add_params(CLI::App& app) {
  auto a = std::make_shared<ParamsArgs>();
  CLI::App* sub = app.add_subcommand(
      "params", "rcssserver 19.0.0 parameters: table, server_param/player_param messages, player types");
  sub->add_option("args", a->words,
                  "optional 'server' (default) or 'player', then overrides like server::half_time=30");
  sub->add_option("--message", a->message,
                  "print the (server_param ...) (or player_param) message for protocol 18, 19 or log");
  sub->add_option("--conf", a->conf_files, "read an rcssserver conf file first (repeatable)")
      ->allow_extra_args(false);
  sub->add_flag("--conf-out", a->conf_out, "print the parameters as an rcssserver conf file");
  sub->add_flag("--types", a->types, "print the heterogeneous player types (player_type messages)");
  sub->add_option("--seed", a->seed, "hetero seed for --types (default: player::random_seed)");
  return [a]() { return run_params(*a); };
}

}  // namespace gliders::app
