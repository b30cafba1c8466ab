// Depth-First Search: the open list is a stack, so the cell generated last is
// expanded next and the search dives down one branch until it hits a dead
// end. A cell is generated once, by the first cell that reaches it, and keeps
// that parent: the path is the branch the dive happened to take, valid but
// often far longer than the shortest. g still shows the path cost (on
// weighted terrain the terrain's).
#include "engine/best_first_search.h"
#include "replan/registry.h"

namespace replan {

namespace {
struct DfsPolicy {
  // The stack path never reads kUseG or kReopen; spelled out like BFS's.
  [[maybe_unused]] static constexpr bool kFifo = false, kLifo = true, kUseG = false, kUseH = false,
                                         kReopen = false, kLearned = false, kBudget = false;
};
}  // namespace

PlannerInfo describeDfs() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "dfs";
  info.name = "Depth-First Search";
  info.optimality = Optimality::None;
  info.capabilities = kCapCostBlind;
  info.summary = "last in, first out; dives down one branch, paths valid but often far from shortest";
  PseudoCodeBuilder b("Depth-First Search");
  b.line("procedure DFS(start, goal)")
      .line("  g(start) <- 0; STACK <- [start]", {K::SearchStarted})
      .line("  while STACK is not empty")
      .line("    s <- STACK.pop()   // the cell pushed last: the deepest branch")
      .line("    if s = goal: return path via parents", {K::PathFound})
      .line("    mark s expanded", {K::Expanded})
      .line("    for each neighbour s' of s not seen yet (pushed in reverse order)")
      .line("      g(s') <- g(s) + c(s,s'); parent(s') <- s; STACK.push(s')", {K::Generated})
      .line("      // s' keeps this parent even if a shorter route reaches it later")
      .line("  return no path", {K::NoPath})
      .agentLoop("path <- DFS(agent, goal)");
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<search::BestFirstPlanner<DfsPolicy>>("dfs"); };
  return info;
}

}  // namespace replan
