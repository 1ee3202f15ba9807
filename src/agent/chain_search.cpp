// Best-first action chain search (see chain_search.h).
#include "gliders/agent/chain_search.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <queue>

namespace gliders::agent {

namespace {

struct Node {
  ChainStep step;
  int parent = -1;  ///< index of the previous action's node, -1 for a first action
  int depth = 1;
  int first = 0;    ///< index of the chain's first action node
};

std::vector<ChainStep> chain_of(const std::vector<Node>& nodes, int i) {
  std::vector<ChainStep> c;
  for (; i >= 0; i = nodes[static_cast<std::size_t>(i)].parent) c.push_back(nodes[static_cast<std::size_t>(i)].step);
  std::reverse(c.begin(), c.end());
  return c;
}

bool is_terminal(const ActionCandidate& a) { return a.kind == ActionKind::Shoot || a.kind == ActionKind::Hold; }

}  // namespace

ChainResult search_chain(const Scene& s, Evaluator& eval, const ChainSearchConfig& cfg) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const auto over_time = [&] {
    if (cfg.time_budget_ms <= 0.0) return false;
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count() > cfg.time_budget_ms;
  };

  ChainResult res;
  eval.prepare(s);
  ActionContext ctx(s, cfg.gen);
  std::vector<Node> nodes;
  nodes.reserve(static_cast<std::size_t>(std::max(cfg.max_nodes, 1)));
  // queue of expandable nodes, best rating first; ties by index so the order is deterministic
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;

  const auto add_children = [&](const ChainState& from, int parent) {
    const int depth = parent < 0 ? 1 : nodes[static_cast<std::size_t>(parent)].depth + 1;
    for (auto& a : ctx.generate(from)) {
      if (res.nodes >= cfg.max_nodes) return;
      Node n;
      n.step.state = eval.state_for(a);
      if (!eval.accepts(a, n.step.state)) continue;  // too risky for what it aims at
      n.step.rating = eval.rate(a, n.step.state, depth);
      n.step.action = std::move(a);
      n.parent = parent;
      n.depth = depth;
      const int idx = static_cast<int>(nodes.size());
      n.first = parent < 0 ? idx : nodes[static_cast<std::size_t>(parent)].first;
      ++res.nodes;
      const bool expandable = depth < cfg.max_depth && !is_terminal(n.step.action);
      const double rating = n.step.rating;
      nodes.push_back(std::move(n));
      if (expandable) open.emplace(rating, idx);
    }
  };

  add_children(ctx.root_state(), -1);
  ++res.expansions;
  while (!open.empty() && res.nodes < cfg.max_nodes) {
    if (over_time()) {
      res.time_capped = true;
      break;
    }
    const int i = open.top().second;
    open.pop();
    const ChainState from = nodes[static_cast<std::size_t>(i)].step.action.result;
    add_children(from, i);
    ++res.expansions;
  }
  if (nodes.empty()) return res;

  // best chain overall, and the best chain of every first action
  std::vector<int> best_of_first(nodes.size(), -1);
  int best = 0;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    const auto& n = nodes[static_cast<std::size_t>(i)];
    if (n.step.rating < nodes[static_cast<std::size_t>(best)].step.rating) best = i;
    int& b = best_of_first[static_cast<std::size_t>(n.first)];
    if (b < 0 || n.step.rating < nodes[static_cast<std::size_t>(b)].step.rating) b = i;
  }
  res.chain = chain_of(nodes, best);
  res.rating = nodes[static_cast<std::size_t>(best)].step.rating;
  std::vector<int> firsts;
  for (int b : best_of_first)
    if (b >= 0) firsts.push_back(b);
  std::stable_sort(firsts.begin(), firsts.end(), [&](int a, int b) {
    return nodes[static_cast<std::size_t>(a)].step.rating < nodes[static_cast<std::size_t>(b)].step.rating;
  });
  constexpr std::size_t kAlternatives = 8;
  for (std::size_t k = 0; k < firsts.size() && k < kAlternatives; ++k) res.alternatives.push_back(chain_of(nodes, firsts[k]));
  return res;
}

}  // namespace gliders::agent
