#pragma once
// Test helper: replays one recorded player's transcript into a WorldModel, calling `on_think`
// after every (think) with the model as the recorded player had it at decision time.
#include <functional>
#include <string>

#include "gliders/agent/brain.h"
#include "gliders/agent/percept.h"
#include "gliders/agent/world_model.h"
#include "gliders/core/sexp.h"
#include "transcript.h"

namespace gliders::agent::fixtures {

/// The recorded player's own commands of one datagram, as a CommandSet.
inline CommandSet commands_from_text(std::string_view text) {
  CommandSet c;
  auto doc = sexp::parse(text);
  if (!doc) return c;
  for (auto v : doc->top()) {
    sexp::View cmd(&*doc, v);
    const auto h = cmd.head();
    auto a = [&](std::size_t i) { return cmd[i].as_double().value_or(0.0); };
    if (h == "turn") c.turn(a(1));
    else if (h == "dash") c.dash(a(1), cmd.size() > 2 ? a(2) : 0.0);
    else if (h == "kick") c.kick(a(1), a(2));
    else if (h == "move") c.move({a(1), a(2)});
    else if (h == "catch") c.catch_ball(a(1));
    else if (h == "tackle") c.tackle(a(1));
    else if (h == "turn_neck") c.turn_neck(a(1));
  }
  return c;
}

inline void replay_player(const std::string& file, WorldModel& wm,
                          const std::function<void(const WorldModel&)>& on_think) {
  auto lines = read_transcript(fixture("transcripts/" + file));
  std::string team;
  bool goalie = false;
  for (const auto& d : lines) {
    if (!d.s2c) {
      if (d.text.starts_with("(init ")) {
        const auto sp = d.text.find(' ', 6);
        team = d.text.substr(6, sp - 6);
        goalie = d.text.find("(goalie)") != std::string::npos;
        continue;
      }
      wm.update_after_commands(commands_from_text(d.text));
      continue;
    }
    auto p = parse_percept(d.text, wm.sp());
    if (!p) continue;
    if (p->kind == PerceptKind::Init) {
      wm.update(*p, d.text);
      wm.set_identity(p->init.side, p->init.unum, goalie, team);
      continue;
    }
    if (p->kind == PerceptKind::Think) {
      on_think(wm);
      continue;
    }
    wm.update(*p, d.text);
  }
}

}  // namespace gliders::agent::fixtures
