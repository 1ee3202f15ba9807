// Traces of the decisions outside the holder search and the desirable-state positioning.
#include "gliders/agent/action_trace.h"

#include "gliders/agent/goalie.h"
#include "gliders/agent/setplay.h"

namespace gliders::agent {
namespace {

TraceCandidate home_candidate(Vec2 home, std::string kind) {
  TraceCandidate c;
  c.kind = std::move(kind);
  c.target = home;
  c.state = {Tactic::Home, home, 0.0};
  c.depth = 0;
  return c;
}

TraceCandidate ball_candidate(const Scene& s, std::string kind) {
  TraceCandidate c;
  c.kind = std::move(kind);
  c.target = s.ball.pos;
  c.state.point = s.ball.pos;
  c.tactic = "ball";
  c.depth = 0;
  return c;
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

}  // namespace

DecisionTrace formation_trace(const Scene& s, Vec2 home) {
  DecisionTrace t;
  t.cycle = s.cycle;
  t.unum = s.self.unum;
  t.role = "position";
  t.chosen = home_candidate(home, std::string(tactic_name(Tactic::Home)));
  t.chosen.depth = 1;  // a real (single) candidate, like the desirable-state positioning's
  t.top.push_back(t.chosen);
  t.states.push_back(t.chosen.state);
  return t;
}

TraceCandidate fallback_candidate(const Scene& s, const Act& a) { return ball_candidate(s, a.label); }

DecisionTrace action_trace(const Scene& s, const Act& a, std::string_view role, const FormationSet& formations) {
  DecisionTrace t;
  t.cycle = s.cycle;
  t.unum = s.self.unum;
  t.role = std::string(role);
  // The labels name the walk to a position (BaseBrain's set plays, goalie_position); the point
  // is recomputed here from the same scene (pure functions) rather than carried by the Act.
  if (a.body == BodyCommand::Move)
    t.chosen = home_candidate({a.a1, a.a2}, a.label);
  else if (starts_with(a.label, "setplay_position") || starts_with(a.label, "setplay_defend"))
    t.chosen = home_candidate(set_play_position(s, formations, s.self.unum), a.label);
  else if (role == "goalie" && starts_with(a.label, "goalie_position"))  // not the rotated penalty goalie
    t.chosen = home_candidate(goalie_position(s), a.label);
  else
    t.chosen = ball_candidate(s, a.label);
  return t;
}

}  // namespace gliders::agent
