// LRTA* with a lookahead search (Koenig, "A comparison of fast search methods
// for real-time situated agents", AAMAS 2004): after each search the expanded
// cells get the values of a Dijkstra run backwards from the open list,
// h(s) = min over neighbours s' of c(s,s') + h(s'), the fixpoint the paper's
// pseudo-code reaches by repeated sweeps. The values never fall below the old
// ones when h is consistent; raiseH() keeps the maximum anyway. On weighted
// terrain c(s,s') is the terrain's edge cost (forEachMove) and h is scaled by
// the smallest cost, so the values stay admissible while costs only rise.
#include <algorithm>
#include <functional>
#include <utility>
#include <vector>

#include "engine/best_first_search.h"
#include "replan/registry.h"
#include "engine/learning_policy.h"

namespace replan {

namespace {

class LrtaPlanner final : public search::BestFirstPlanner<search::LearningPolicy> {
 public:
  LrtaPlanner() : BestFirstPlanner("lrta") {}

 protected:
  void onSearchFinished(int32_t) override {
    // value_[p]: the new h of closed cells, the (unchanged) learned h of open ones.
    if (value_.size() != nodeCount()) value_.assign(nodeCount(), search::kFixedInf);
    size_t remaining = 0;
    for (int32_t s : closedList()) {
      if (!(node(s).meta & kClosed)) continue;
      value_[static_cast<size_t>(s)] = search::kFixedInf;
      ++remaining;
    }
    queue_.clear();
    forEachOpen([&](int32_t p) {
      value_[static_cast<size_t>(p)] = runtimeH(p);
      push(value_[static_cast<size_t>(p)], p);
    });
    while (!queue_.empty() && remaining > 0) {
      std::pop_heap(queue_.begin(), queue_.end(), std::greater<>());
      // Plain variables: C++20 lambdas may not capture structured bindings (clang rejects it).
      const search::FixedCost value = queue_.back().first;
      const int32_t p = queue_.back().second;
      queue_.pop_back();
      search::Node& n = node(p);
      if ((n.meta & search::kMark) || value > value_[static_cast<size_t>(p)]) continue;  // done, or stale
      n.meta |= search::kMark;
      if (n.meta & kClosed) --remaining;
      forEachMove(p, [&](int32_t s, search::FixedCost cost) {
        if (!touched(s)) return;
        const search::Node& m = node(s);
        if (!(m.meta & kClosed) || (m.meta & search::kMark)) return;
        const search::FixedCost v = cost + value;
        if (v < value_[static_cast<size_t>(s)]) {
          value_[static_cast<size_t>(s)] = v;
          push(v, s);
        }
      });
    }
    for (int32_t s : closedList())
      if ((node(s).meta & kClosed) && value_[static_cast<size_t>(s)] < search::kFixedInf)
        raiseH(s, value_[static_cast<size_t>(s)]);
    // Clear the scratch marks so cellView and the next update see clean flags.
    for (int32_t s : closedList()) node(s).meta &= ~search::kMark;
    forEachOpen([&](int32_t p) { node(p).meta &= ~search::kMark; });
  }

 private:
  void push(search::FixedCost value, int32_t p) {
    queue_.emplace_back(value, p);
    std::push_heap(queue_.begin(), queue_.end(), std::greater<>());
  }

  std::vector<search::FixedCost> value_;
  std::vector<std::pair<search::FixedCost, int32_t>> queue_;  // min-heap on value
};

}  // namespace

PlannerInfo describeLrta() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "lrta";
  info.name = "LRTA*";
  info.kind = PlannerKind::Dynamic;
  info.optimality = Optimality::None;
  info.capabilities = kCapLearnsH | kCapTerrain;
  info.summary = "lookahead A*, then a Dijkstra backup of h over the expanded cells";
  info.params = {lookaheadParam()};
  PseudoCodeBuilder b("LRTA*");
  b.line("procedure LRTA*(s_agent, goal, lookahead)")
      .line("  A* from s_agent: OPEN <- {s_agent}", {K::SearchStarted})
      .line("  repeat until goal is popped or lookahead cells expanded")
      .line("    s <- OPEN.pop(); CLOSED <- CLOSED + {s}", {K::Expanded})
      .line("    for each neighbour s': update g(s'), OPEN.insert(s')", {K::Generated})
      .line("  if OPEN is empty: return no path", {K::NoPath})
      .line("  for s in CLOSED, smallest h first (Dijkstra backup):")
      .line("    h(s) <- min over s' of c(s,s') + h(s')", {K::HeuristicUpdated})
      .line("  return path from s_agent down h to the frontier", {K::PathFound})
      .agentLoop("path <- LRTA*(agent, goal, lookahead)");
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<LrtaPlanner>(); };
  return info;
}

}  // namespace replan
