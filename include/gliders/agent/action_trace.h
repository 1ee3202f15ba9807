#pragma once
// Traces of the decisions that are neither the ball holder's search nor the desirable-state
// positioning (the debug stream, docs/debug-format.md): the formation's single home candidate,
// the holder's fallback when the search found nothing, and the acts of set plays, kick-off,
// penalties, the goalie and the chase for the ball. They carry no rated candidates: the kind is
// the act's label and the target where the act leads (a position or the ball).
#include <string_view>

#include "gliders/agent/decision_trace.h"
#include "gliders/agent/formation.h"
#include "gliders/agent/skills.h"

namespace gliders::agent {

/// Role "position" with one candidate, kind "home" at `home` (tactic home, rating 0): what the
/// formation positioning (agent2d) considers.
DecisionTrace formation_trace(const Scene& s, Vec2 home);

/// The holder's fallback act (the search found no safe chain): kind = the act's label, target =
/// the ball, depth 0 (not from the search).
TraceCandidate fallback_candidate(const Scene& s, const Act& a);

/// A trace of `a` in `role` ("kickoff", "penalty", "goalie", "setplay", "chase"): one chosen
/// candidate, no top list. Target and state: a move's point, the set-play or goalie position
/// the act walks to (tactic home), otherwise the ball (tactic "ball").
DecisionTrace action_trace(const Scene& s, const Act& a, std::string_view role, const FormationSet& formations);

}  // namespace gliders::agent
