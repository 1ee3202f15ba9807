// ServerParams / PlayerParams: the table against rcssserver's own help dumps and conf files,
// message parsing and byte-exact writing against every recorded server_param/player_param,
// options, conf files, warnings and errors.
#include "gliders/core/params.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <regex>
#include <set>
#include <string>
#include <vector>

#include "param_fixtures.h"

namespace gliders {
namespace {

using testing::kFixtures;
using testing::read_gz;
using testing::recorded_games;

std::string read_text(const std::string& rel) { return read_gz(kFixtures / rel); }

// name -> (type word, current value) from an rcssserver "--module::help" dump.
std::map<std::string, std::pair<std::string, std::string>> help_entries(const std::string& text,
                                                                        const std::string& ns) {
  std::map<std::string, std::pair<std::string, std::string>> out;
  const std::regex opt("^\\t" + ns + "::(\\w+)=(\\S*)$");
  const std::regex cur("^\\t\\tcurrent value: (.*)$");
  std::string pending, pending_type;
  for (const auto& line : testing::split_lines(text, 100000)) {
    std::smatch m;
    if (std::regex_match(line, m, opt)) {
      pending = m[1];
      pending_type = m[2];
    } else if (!pending.empty() && std::regex_match(line, m, cur)) {
      out[pending] = {pending_type, m[1]};
      pending.clear();
    }
  }
  return out;
}

ParamType type_from_help(const std::string& t) {
  if (t == "<INTEGER>") return ParamType::Int;
  if (t == "<REAL>") return ParamType::Double;
  if (t.find("on|off") != std::string::npos) return ParamType::Bool;
  return ParamType::String;
}

TEST(Params, TableSizesOrderAndVersions) {
  const auto st = ServerParams::table();
  const auto pt = PlayerParams::table();
  EXPECT_EQ(st.size(), 202u);
  EXPECT_EQ(pt.size(), 29u);
  for (std::size_t i = 1; i < st.size(); ++i) EXPECT_LT(st[i - 1].name, st[i].name);
  for (std::size_t i = 1; i < pt.size(); ++i) EXPECT_LT(pt[i - 1].name, pt[i].name);
  auto count = [&](int v) {
    return std::count_if(st.begin(), st.end(), [&](const ParamInfo& i) { return i.version <= v; });
  };
  EXPECT_EQ(count(18), 196);
  EXPECT_EQ(count(19), 200);
  EXPECT_EQ(count(kLogParamVersion), 202);
  for (const auto& i : st) EXPECT_FALSE(i.meaning.empty()) << i.name;
  for (const auto& i : pt) EXPECT_FALSE(i.meaning.empty()) << i.name;
  ASSERT_NE(ServerParams::find("ball_decay"), nullptr);
  EXPECT_EQ(ServerParams::find("ball_decay")->default_text, "0.94");
  EXPECT_EQ(ServerParams::find("landmark_file")->default_text, "\"~/.rcssserver-landmark.xml\"");
  EXPECT_EQ(ServerParams::find("nonexistent"), nullptr);
  EXPECT_EQ(PlayerParams::find("random_seed")->default_text, "-1");
}

TEST(Params, TableMatchesServerHelpDump) {
  for (const auto& [ns, file] : {std::pair<std::string, std::string>{"server", "params/rcssserver_server_help.txt"},
                                 {"player", "params/rcssserver_player_help.txt"}}) {
    const auto entries = help_entries(read_text(file), ns);
    const bool server = ns == "server";
    const std::size_t n = server ? ServerParams::table().size() : PlayerParams::table().size();
    ASSERT_EQ(entries.size(), n) << file;
    ServerParams sp = ServerParams::defaults();
    PlayerParams pp = PlayerParams::defaults();
    for (const auto& [name, tv] : entries) {
      const ParamInfo* info = server ? ServerParams::find(name) : PlayerParams::find(name);
      ASSERT_NE(info, nullptr) << ns << "::" << name;
      EXPECT_EQ(info->type, type_from_help(tv.first)) << name;
      // Setting each parameter to the dump's "current value" must not change the defaults.
      auto r = server ? sp.set_text(name, tv.second) : pp.set_text(name, tv.second);
      EXPECT_TRUE(r) << name << ": " << (r ? "" : r.error().what);
    }
    EXPECT_TRUE(sp == ServerParams::defaults());
    EXPECT_TRUE(pp == PlayerParams::defaults());
  }
}

TEST(Params, DefaultConfFilesGiveTheDefaults) {
  // Start from values that differ everywhere, then read the server's own conf files.
  ServerParams sp;
  PlayerParams pp;
  for (const auto& i : ServerParams::table()) {
    if (i.type == ParamType::Int) {
      ASSERT_TRUE(sp.set(i.name, 12345));
    }
    if (i.type == ParamType::Double) {
      ASSERT_TRUE(sp.set(i.name, -7.25));
    }
    if (i.type == ParamType::Bool) {
      ASSERT_TRUE(sp.set(i.name, !std::get<bool>(*sp.get(i.name))));
    }
    if (i.type == ParamType::String) {
      ASSERT_TRUE(sp.set(i.name, std::string("x y")));
    }
  }
  for (const auto& i : PlayerParams::table()) {
    if (i.type == ParamType::Int) {
      ASSERT_TRUE(pp.set(i.name, 777));
    }
    if (i.type == ParamType::Double) {
      ASSERT_TRUE(pp.set(i.name, 3.5));
    }
    if (i.type == ParamType::Bool) {
      ASSERT_TRUE(pp.set(i.name, true));
    }
  }
  EXPECT_FALSE(sp == ServerParams::defaults());
  auto w1 = apply_conf(read_text("params/default_conf/server.conf"), "server.conf", sp, pp);
  ASSERT_TRUE(w1) << w1.error().to_string();
  EXPECT_TRUE(w1->empty()) << (*w1)[0];
  auto w2 = apply_conf(read_text("params/default_conf/player.conf"), "player.conf", sp, pp);
  ASSERT_TRUE(w2) << w2.error().to_string();
  EXPECT_TRUE(w2->empty());
  EXPECT_TRUE(sp == ServerParams::defaults());
  EXPECT_TRUE(pp == PlayerParams::defaults());
  // Another module's conf: every line is reported, nothing crashes.
  auto w3 = apply_conf(read_text("params/default_conf/CSVSaver.conf"), "CSVSaver.conf", sp, pp);
  ASSERT_TRUE(w3);
  EXPECT_EQ(w3->size(), 2u);  // save, filename (version is a file stamp)
}

// The server's conf file without its description comments (lines from "/*" to "*/" after the
// title line); everything else must be what we write, byte for byte.
std::string strip_descriptions(const std::string& conf) {
  std::string out;
  std::size_t pos = 0;
  bool first = true;
  bool in_comment = false;
  while (pos < conf.size()) {
    std::size_t end = conf.find('\n', pos);
    end = end == std::string::npos ? conf.size() : end + 1;
    const std::string line = conf.substr(pos, end - pos);
    pos = end;
    if (!first && !in_comment && line.rfind("/*", 0) == 0) in_comment = true;
    first = false;
    if (in_comment) {
      if (line.find("*/") != std::string::npos) in_comment = false;
      continue;
    }
    out += line;
  }
  return out;
}

TEST(Params, ConfWriterMatchesServerFormat) {
  const std::string server = read_text("params/default_conf/server.conf");
  const std::string player = read_text("params/default_conf/player.conf");
  ASSERT_FALSE(server.empty());
  EXPECT_EQ(server_conf_text(ServerParams::defaults()), strip_descriptions(server));
  EXPECT_EQ(player_conf_text(PlayerParams::defaults()), strip_descriptions(player));
}

TEST(Params, ConfRoundTrip) {
  ServerParams sp;
  PlayerParams pp;
  ASSERT_TRUE(sp.set("half_time", 25));
  ASSERT_TRUE(sp.set("ball_decay", 0.9312345678));
  ASSERT_TRUE(sp.set("synch_mode", true));
  ASSERT_TRUE(sp.set("game_log_dir", std::string("/tmp/some dir")));
  ASSERT_TRUE(sp.set("quantize_step", 1e-05));
  ASSERT_TRUE(pp.set("random_seed", 4242));
  ASSERT_TRUE(pp.set("kick_rand_delta_factor", 0.0));
  ServerParams sp2;
  PlayerParams pp2;
  auto w = apply_conf(server_conf_text(sp) + player_conf_text(pp), "roundtrip.conf", sp2, pp2);
  ASSERT_TRUE(w) << w.error().to_string();
  EXPECT_TRUE(w->empty());
  // Doubles are written with 6 significant digits, like every server output.
  EXPECT_DOUBLE_EQ(sp2.ball_decay, 0.931235);
  sp2.ball_decay = sp.ball_decay;
  EXPECT_TRUE(sp2 == sp);
  EXPECT_TRUE(pp2 == pp);
}

RC_GTEST_PROP(Params, ConfRoundTripRandomValues, (int i, int d_num, bool b)) {
  ServerParams sp;
  PlayerParams pp;
  // Values exactly representable in 6 digits survive a write/read cycle unchanged.
  const double d = static_cast<double>(d_num % 100000) / 64.0;
  for (const auto& info : ServerParams::table()) {
    if (info.type == ParamType::Int) {
      RC_ASSERT(bool(sp.set(info.name, i)));
    }
    if (info.type == ParamType::Bool) {
      RC_ASSERT(bool(sp.set(info.name, b)));
    }
    if (info.type == ParamType::Double) {
      RC_ASSERT(bool(sp.set(info.name, std::stod(testing::g6(d)))));
    }
  }
  ServerParams back;
  auto w = apply_conf(server_conf_text(sp), "prop.conf", back, pp);
  RC_ASSERT(bool(w));
  RC_ASSERT(back == sp);
}

RC_GTEST_PROP(Params, ArbitraryInputNeverCrashes, (const std::string& text)) {
  ServerParams sp;
  PlayerParams pp;
  (void)apply_server_param_message(text, sp);
  (void)apply_server_param_message("(server_param " + text + ")", sp);
  (void)apply_player_param_message("(player_param (pt_max " + text + "))", pp);
  (void)apply_conf(text, "fuzz.conf", sp, pp);
  (void)apply_conf("server::half_time = " + text + "\nplayer::pt_max=" + text, "fuzz.conf", sp, pp);
  (void)apply_option(text, sp, pp);
  (void)apply_option("server::ball_decay=" + text, sp, pp);
  (void)sp.set_text("landmark_file", text);
  RC_ASSERT(sp.landmark_file.size() <= text.size());
}

TEST(Params, MessagesOfTheDefaults) {
  const ServerParams sp = ServerParams::defaults();
  const std::string m18 = server_param_message(sp, 18);
  const std::string m19 = server_param_message(sp, 19);
  const std::string mlog = server_param_message(sp);
  auto items = [](const std::string& m) { return std::count(m.begin(), m.end(), '(') - 1; };
  EXPECT_EQ(items(m18), 196);
  EXPECT_EQ(items(m19), 200);
  EXPECT_EQ(items(mlog), 202);
  EXPECT_EQ(m18.rfind("(server_param (audio_cut_dist 50)(auto_mode 0)(back_dash_rate 0.7)", 0), 0u);
  EXPECT_NE(mlog.find("(coach_msg_file \"\")"), std::string::npos);
  EXPECT_EQ(m19.find("(coach_msg_file"), std::string::npos);
  EXPECT_NE(m19.find("(land_focus_dist_noise_rate 0.00125)"), std::string::npos);
  EXPECT_EQ(m18.find("(dist_noise_rate"), std::string::npos);
  EXPECT_EQ(m18.substr(m18.size() - 2), "))");
  EXPECT_EQ(player_param_message(PlayerParams::defaults()).substr(0, 42),
            "(player_param (allow_mult_default_type 0)(");
}

// The options each recorded game was started with (fixtures README).
std::vector<std::string> game_options(const std::string& source) {
  std::vector<std::string> o = {"server::synch_mode=true", "server::auto_mode=true",
                                "server::game_logging=true", "server::text_logging=true",
                                "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"};
  auto port = [&](int p) {
    o.push_back("server::port=" + std::to_string(p));
    o.push_back("server::coach_port=" + std::to_string(p + 1));
    o.push_back("server::olcoach_port=" + std::to_string(p + 2));
  };
  auto seed_from_readme = [&](const std::string& s) { o.push_back("player::random_seed=" + s); };
  if (source.find(".txt.gz") != std::string::npos || source.find("HELIOS_A") != std::string::npos) {
    port(6100);
    o.push_back("server::half_time=25");
    seed_from_readme("1003");
  } else if (source.find("HELIOS_L_0-vs-HELIOS_R_6") != std::string::npos) {
    port(6200);
    for (const char* n : {"server::player_rand=0", "server::ball_rand=0", "server::kick_rand=0",
                          "server::wind_none=true", "server::wind_rand=0", "server::wind_force=0",
                          "server::tackle_rand_factor=0", "server::kick_rand_factor_l=0",
                          "server::kick_rand_factor_r=0", "server::prand_factor_l=0",
                          "server::prand_factor_r=0", "player::kick_rand_delta_factor=0"})
      o.push_back(n);
    seed_from_readme("4242");
  } else {
    port(6000);
    const std::map<std::string, std::vector<std::string>> extra = {
        {"v4-text-short", {"server::half_time=20", "server::game_log_version=4", "player::random_seed=1797218577"}},
        {"v5-text-short", {"server::half_time=20", "server::game_log_version=5", "player::random_seed=1797218551"}},
        {"v6-text-short", {"server::half_time=10", "player::random_seed=1797218311"}},
        {"v6-servergzip-short",
         {"server::half_time=20", "server::game_log_version=6", "server::game_log_compression=1",
          "server::text_log_compression=1", "player::random_seed=1797218698"}},
        {"full-v6-match", {"player::random_seed=1797218343"}},
    };
    for (const auto& [k, v] : extra)
      if (source.rfind(k, 0) == 0) o.insert(o.end(), v.begin(), v.end());
  }
  return o;
}

TEST(Params, EveryRecordedParamMessageParsesAndIsRewrittenByteForByte) {
  const auto& games = recorded_games();
  // 5 text logs in rcg/, 1 in physics/, 1 in transcripts/, 12 client transcripts.
  ASSERT_EQ(games.size(), 19u);
  std::set<std::string> seen_server;
  for (const auto& g : games) {
    SCOPED_TRACE(g.source);
    ASSERT_FALSE(g.server_param.empty());
    ASSERT_FALSE(g.player_param.empty());
    Warnings w;
    auto sp = parse_server_param_message(g.server_param, &w);
    ASSERT_TRUE(sp) << sp.error().to_string();
    EXPECT_TRUE(w.empty());
    auto pp = parse_player_param_message(g.player_param, &w);
    ASSERT_TRUE(pp) << pp.error().to_string();
    EXPECT_TRUE(w.empty());
    EXPECT_EQ(server_param_message(*sp, g.protocol), g.server_param);
    EXPECT_EQ(player_param_message(*pp, g.protocol), g.player_param);
    // The values are the defaults plus the game's documented options.
    ServerParams expected_sp;
    PlayerParams expected_pp;
    auto ow = apply_options(game_options(g.source), expected_sp, expected_pp);
    ASSERT_TRUE(ow) << ow.error().to_string();
    EXPECT_TRUE(ow->empty());
    expected_sp.game_log_dir = sp->game_log_dir;  // recording directories are not documented
    expected_sp.text_log_dir = sp->text_log_dir;
    for (const auto& i : ServerParams::table())
      EXPECT_EQ(sp->get_text(i.name), expected_sp.get_text(i.name)) << i.name;
    for (const auto& i : PlayerParams::table())
      EXPECT_EQ(pp->get_text(i.name), expected_pp.get_text(i.name)) << i.name;
    seen_server.insert(g.server_param);
  }
  EXPECT_GE(seen_server.size(), 8u);
}

TEST(Params, JsonLogHeaderValues) {
  // The JSON log writes the same parameters as {"server_param":{...}} objects.
  const std::string text = read_gz(kFixtures / "rcg/json-short.rcg.gz", 1 << 16);
  ServerParams sp;
  PlayerParams pp;
  int n_server = 0, n_player = 0;
  for (const auto& line : testing::split_lines(text, 30)) {
    for (const auto& [k, v] : testing::json_members(line, "server_param")) {
      ASSERT_TRUE(sp.set_text(k, v)) << k << "=" << v;
      ++n_server;
    }
    for (const auto& [k, v] : testing::json_members(line, "player_param")) {
      ASSERT_TRUE(pp.set_text(k, v)) << k << "=" << v;
      ++n_player;
    }
  }
  EXPECT_EQ(n_server, 202);
  EXPECT_EQ(n_player, 29);
  EXPECT_EQ(sp.half_time, 20);
  EXPECT_EQ(sp.game_log_version, -1);
  EXPECT_EQ(pp.random_seed, 1797218675);
  EXPECT_DOUBLE_EQ(sp.ball_decay, 0.94);
}

TEST(Params, UnknownNamesWarnBadValuesFail) {
  ServerParams sp;
  auto w = apply_server_param_message("(server_param (ball_decay 0.9)(frobnicate 3)(half_time 20))", sp);
  ASSERT_TRUE(w);
  ASSERT_EQ(w->size(), 1u);
  EXPECT_NE((*w)[0].find("frobnicate"), std::string::npos);
  EXPECT_DOUBLE_EQ(sp.ball_decay, 0.9);
  EXPECT_EQ(sp.half_time, 20);

  auto bad = apply_server_param_message("(server_param (half_time abc))", sp);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().what.find("half_time"), std::string::npos);
  EXPECT_NE(bad.error().what.find("abc"), std::string::npos);
  EXPECT_GT(bad.error().offset, 0u);
  EXPECT_FALSE(apply_server_param_message("(server_param (half_time 2.5))", sp));
  EXPECT_FALSE(apply_server_param_message("(server_param (synch_mode 2))", sp));
  EXPECT_FALSE(apply_server_param_message("(server_param (ball_decay \"x\"))", sp));
  EXPECT_FALSE(apply_server_param_message("(server_param (ball_decay))", sp));
  EXPECT_FALSE(apply_server_param_message("(player_param (pt_max 1))", sp));
  EXPECT_FALSE(apply_server_param_message("(server_param (ball_decay 0.9)", sp));
  EXPECT_FALSE(apply_server_param_message("", sp));

  PlayerParams pp;
  auto o = apply_option("server::nonsense=1", sp, pp);
  ASSERT_TRUE(o);
  ASSERT_EQ(o->size(), 1u);
  EXPECT_NE((*o)[0].find("server::nonsense"), std::string::npos);
  auto o2 = apply_option("CSVSaver::save=false", sp, pp);
  ASSERT_TRUE(o2);
  EXPECT_EQ(o2->size(), 1u);
  auto o3 = apply_option("server::half_time=abc", sp, pp);
  ASSERT_FALSE(o3);
  EXPECT_NE(o3.error().what.find("half_time"), std::string::npos);
  EXPECT_NE(o3.error().what.find("abc"), std::string::npos);
  EXPECT_FALSE(apply_option("server::half_time", sp, pp));

  auto c = apply_conf("server::ball_decay = 0.5\nserver::bogus = 1\nplayer::pt_max = x\n", "t.conf", sp, pp);
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().what.find("pt_max"), std::string::npos);
  EXPECT_NE(c.error().what.find("line 3"), std::string::npos);
  EXPECT_EQ(c.error().where, "t.conf");
}

TEST(Params, OptionsForms) {
  ServerParams sp;
  PlayerParams pp;
  const std::vector<std::string> opts = {"server::half_time=25", "--server::synch_mode=on",
                                         "-player::random_seed=1003", "server::game_log_dir='/a b'",
                                         "server::ball_decay 0.9", "server::coach=1",
                                         "server::kick_rand=+0.5", "server::stamina_max=8e3"};
  auto w = apply_options(opts, sp, pp);
  ASSERT_TRUE(w) << w.error().to_string();
  EXPECT_TRUE(w->empty());
  EXPECT_EQ(sp.half_time, 25);
  EXPECT_TRUE(sp.synch_mode);
  EXPECT_EQ(pp.random_seed, 1003);
  EXPECT_EQ(sp.game_log_dir, "/a b");
  EXPECT_DOUBLE_EQ(sp.ball_decay, 0.9);
  EXPECT_TRUE(sp.coach);
  EXPECT_DOUBLE_EQ(sp.kick_rand, 0.5);
  EXPECT_DOUBLE_EQ(sp.stamina_max, 8000.0);
  // Integers are accepted for doubles; typed set rejects the wrong type.
  EXPECT_TRUE(sp.set("ball_decay", 1));
  EXPECT_FALSE(sp.set("half_time", 2.5));
  EXPECT_FALSE(sp.set("game_log_dir", 3));
  EXPECT_FALSE(sp.set("nope", 3));
  EXPECT_FALSE(sp.get("nope"));
  EXPECT_EQ(*sp.get_text("game_log_dir"), "\"/a b\"");
}

TEST(Params, TimeConversionsAndHeteroSeed) {
  ServerParams sp;
  EXPECT_EQ(sp.half_time_cycles(), 3000);
  EXPECT_EQ(sp.extra_half_time_cycles(), 1000);
  sp.half_time = 25;
  EXPECT_EQ(sp.half_time_cycles(), 250);  // the transcript game: half time at cycle 250
  sp.simulator_step = 40;
  EXPECT_EQ(sp.half_time_cycles(), 625);
  PlayerParams pp;
  EXPECT_EQ(pp.hetero_seed(1797219519u), 1797219519u);
  pp.random_seed = 1003;
  EXPECT_EQ(pp.hetero_seed(1797219519u), 1003u);
}

TEST(Params, StringValuesWithEscapesInMessages) {
  ServerParams sp;
  auto w = apply_server_param_message(R"x((server_param (team_l_start "run \"x\" (now)")))x", sp);
  ASSERT_TRUE(w) << w.error().to_string();
  EXPECT_EQ(sp.team_l_start, "run \"x\" (now)");
}

}  // namespace
}  // namespace gliders
