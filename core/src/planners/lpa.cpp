// LPA* (Koenig, Likhachev & Furcy 2004, "Lifelong Planning A*").
//
// Design decision: our LPA* searches from the goal towards the agent, like
// D* Lite, so its g-values (distances to the goal) stay valid when the agent
// moves and a repair after a move reuses the previous search. It does NOT
// use D* Lite's k_m: when the start has moved, the next repair first
// recomputes the key of every vertex in the open list from the new start and
// rebuilds the heap (each changed key counts as a generation). That is the
// textbook cost D* Lite's k_m removes. On one search it expands exactly what D* Lite expands; the engine
// is shared (incremental_search.h).
#include "replan/registry.h"
#include "engine/incremental_search.h"

namespace replan {
PlannerInfo describeLpa() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "lpa";
  info.name = "LPA*";
  info.kind = PlannerKind::Dynamic;
  info.optimality = Optimality::Optimal;
  info.capabilities = kCapIncremental | kCapHasRhs;
  info.summary = "incremental A*: repairs g and rhs after changes; re-keys its queue when the agent moves";
  PseudoCodeBuilder b("LPA*");
  b.line("procedure CalculateKey(s)")
      .line("  return [min(g(s), rhs(s)) + h(s); min(g(s), rhs(s))]")
      .line("procedure Initialize()")
      .line("  U <- {}; g(s) = rhs(s) <- inf for all s")
      .line("  rhs(start) <- 0; U.insert(start, CalculateKey(start))", {K::SearchStarted})
      .line("procedure UpdateVertex(u)")
      .line("  if u != start: rhs(u) <- min over s' in pred(u) of g(s') + c(s',u)")
      .line("  if u in U: U.remove(u)")
      .line("  if g(u) != rhs(u): U.insert(u, CalculateKey(u))", {K::Generated})
      .line("procedure ComputeShortestPath()")
      .line("  while U.TopKey() < CalculateKey(goal) or rhs(goal) != g(goal)")
      .line("    u <- U.Pop()", {K::Expanded})
      .line("    if g(u) > rhs(u): g(u) <- rhs(u); UpdateVertex(s) for s in succ(u)")
      .line("    else: g(u) <- inf; UpdateVertex(s) for s in succ(u) + {u}")
      .line("  if g(goal) = inf: no path", {K::NoPath})
      .line("  else: path from start to goal along g", {K::PathFound})
      .line("procedure Main()")
      .line("  Initialize(); loop: ComputeShortestPath()")
      .line("    wait for changed edge costs; for each changed edge (u,v): UpdateVertex(v)", {K::WorldChanged})
      .line("    the agent moves: LPA* searches again from its new cell", {K::Moved});
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<incremental::IncrementalPlanner<incremental::LpaPolicy>>(); };
  return info;
}
}  // namespace replan
