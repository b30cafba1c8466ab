// Breadth-First Search: cells leave the open list in the order they were
// first generated; costs are ignored, so paths are shortest only in moves
// (optimal on 4-connected unit-cost grids). g still shows the path cost, on
// weighted terrain the terrain's.
#include "engine/best_first_search.h"
#include "replan/registry.h"

namespace replan {

namespace {
struct BfsPolicy {
  // Every trait is spelled out; the FIFO path never reads kUseG or kReopen.
  [[maybe_unused]] static constexpr bool kFifo = true, kUseG = false, kUseH = false, kReopen = false,
                                         kLearned = false, kBudget = false;
};
}  // namespace

PlannerInfo describeBfs() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "bfs";
  info.name = "Breadth-First Search";
  // Fewest moves: shortest only on 4-connected unit grids, so not "optimal".
  info.optimality = Optimality::None;
  info.capabilities = kCapCostBlind;  // on terrain still the fewest moves, priced by the terrain
  info.summary = "first in, first out; fewest moves, shortest only on 4-connected grids";
  PseudoCodeBuilder b("Breadth-First Search");
  b.line("procedure BFS(start, goal)")
      .line("  d(start) <- 0; FIFO <- [start]", {K::SearchStarted})
      .line("  while FIFO is not empty")
      .line("    s <- FIFO.popFront()")
      .line("    if s = goal: return path via parents", {K::PathFound})
      .line("    mark s expanded", {K::Expanded})
      .line("    for each neighbour s' of s not seen yet")
      .line("      d(s') <- d(s) + 1; parent(s') <- s; FIFO.pushBack(s')", {K::Generated})
      .line("  return no path", {K::NoPath})
      .agentLoop("path <- BFS(agent, goal)");
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<search::BestFirstPlanner<BfsPolicy>>("bfs"); };
  return info;
}

}  // namespace replan
