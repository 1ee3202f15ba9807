#pragma once
// Best-first search over the ball holder's action chains (as agent2d's ActionChainGraph).
//
// The root's candidate actions (actions.h) are rated by an Evaluator (evaluate.h) and queued;
// the best queued chain is expanded from its result state (the receiver holds the ball at the
// receive point, later; the opponents have closed in) until the chain length reaches
// max_depth or the node budget is spent. A chain is rated by its last action's result; the
// decision is the first action of the best chain.
//
// Limits: max_nodes (rated candidates) is the primary limit, so in fast mode the decision
// never depends on wall time. time_budget_ms is only a safety cap so a player never misses a
// cycle on an overloaded machine; the default is far above the measured cost (docs/
// benchmarks.md) and is normally never hit -- ChainResult::time_capped says when it was.
#include <vector>

#include "gliders/agent/actions.h"
#include "gliders/agent/evaluate.h"

namespace gliders::agent {

struct ChainSearchConfig {
  int max_depth = 2;             ///< actions per chain (1 = rate single actions only)
  int max_nodes = 500;           ///< rated candidates per decision (agent2d: 500)
  double time_budget_ms = 30.0;  ///< safety cap; 0 = none
  ActionGenConfig gen;
  EvalConfig eval;
};

struct ChainStep {
  ActionCandidate action;
  DesirableState state;  ///< tactics(action) when this step ends the chain
  double rating = 0.0;   ///< the rating of the chain that ends with this step
};

struct ChainResult {
  std::vector<ChainStep> chain;  ///< best chain, first action first; empty = no safe action
  double rating = 0.0;
  int nodes = 0;                 ///< rated candidates
  int expansions = 0;            ///< states expanded (the root included)
  bool time_capped = false;      ///< the time budget stopped the search
  /// Best chain per distinct first action, best first (for the debug trace).
  std::vector<std::vector<ChainStep>> alternatives;
};

/// Searches the chains of the ball holder of `s` (self must be the holder).
ChainResult search_chain(const Scene& s, Evaluator& eval, const ChainSearchConfig& cfg = {});

}  // namespace gliders::agent
