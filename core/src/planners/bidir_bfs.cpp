// Bidirectional BFS: a FIFO frontier from the start and one from the goal,
// the smaller one expanded first, until no path with fewer moves than the
// best meeting cell's can remain (bidirectional.h has the rule and its proof).
// Fewest moves, so shortest only on 4-connected unit grids, like BFS; on
// weighted terrain still the fewest moves, g and the path priced by the terrain.
#include "bidirectional.h"
#include "replan/registry.h"

namespace replan {

PlannerInfo describeBidirBfs() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "bidir-bfs";
  info.name = "Bidirectional BFS";
  info.optimality = Optimality::None;  // fewest moves: shortest only on 4-connected grids
  info.capabilities = kCapBidirectional | kCapCostBlind;  // fewest moves on terrain too
  info.summary = "BFS from both ends, smaller frontier first, until the frontiers meet; fewest moves";
  PseudoCodeBuilder b("Bidirectional BFS");
  b.line("procedure BidirectionalBFS(start, goal)")
      .line("  dF(start) <- 0; FIFO_F <- [start]; dB(goal) <- 0; FIFO_B <- [goal]; mu <- inf", {K::SearchStarted})
      .line("  while FIFO_F, FIFO_B not empty and mu > dF(FIFO_F.front) + dB(FIFO_B.front) + 1")
      .line("    D <- the direction with the smaller open list (forward on a tie); s <- FIFO_D.popFront()")
      .line("    mark s expanded by D", {K::Expanded})
      .line("    for each neighbour s' of s not seen by D yet")
      .line("      dD(s') <- dD(s) + 1; parentD(s') <- s; FIFO_D.pushBack(s')", {K::Generated})
      .line("      if the other direction saw s' and dF(s') + dB(s') < mu:")
      .line("        mu <- dF(s') + dB(s'); meet <- s'", {K::FrontiersMet})
      .line("  if mu = inf: return no path", {K::NoPath})
      .line("  return start ..parentF.. meet ..parentB.. goal", {K::PathFound})
      .agentLoop("path <- BidirectionalBFS(agent, goal)");
  info.pseudo = std::move(b).build();
  info.make = [] {
    return std::make_unique<search::BidirectionalPlanner<search::BidirKind::Bfs>>("bidir-bfs");
  };
  return info;
}

}  // namespace replan
