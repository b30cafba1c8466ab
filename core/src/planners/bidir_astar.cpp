// Bidirectional A*: A* from the start towards the goal and from the goal
// towards the start, expanding the side with the smaller open list. mu is the
// best gF + gB over the cells both searches reached; the search stops when
// either open list's smallest f reaches mu (Pohl 1971; the rule and its proof
// are in bidirectional.h). Optimal with admissible heuristics, on weighted
// terrain too (edge costs from the cells, h scaled by the smallest cost).
#include "bidirectional.h"
#include "replan/registry.h"

namespace replan {

PlannerInfo describeBidirAStar() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "bidir-astar";
  info.name = "Bidirectional A*";
  info.optimality = Optimality::Optimal;
  info.capabilities = kCapBidirectional | kCapTerrain;
  info.summary = "A* from both ends, smaller open list first, until a side's smallest f reaches the best meeting cost";
  PseudoCodeBuilder b("Bidirectional A*");
  b.line("procedure BidirectionalAStar(start, goal)")
      .line("  gF(start) <- 0; OPEN_F <- {start}; gB(goal) <- 0; OPEN_B <- {goal}; mu <- inf", {K::SearchStarted})
      .line("  while OPEN_F, OPEN_B not empty and min fF < mu and min fB < mu   // Pohl 1971")
      .line("    D <- the direction with the smaller open list (forward on a tie)")
      .line("    s <- OPEN_D.pop()   // smallest fD = gD + hD; hF to the goal, hB to the start")
      .line("    CLOSED_D <- CLOSED_D + {s}", {K::Expanded})
      .line("    for each neighbour s' of s")
      .line("      if gD(s) + c(s,s') < gD(s'): gD(s') <- gD(s) + c(s,s')")
      .line("        parentD(s') <- s; OPEN_D.insert(s')", {K::Generated})
      .line("        if gF(s') + gB(s') < mu: mu <- gF(s') + gB(s'); meet <- s'", {K::FrontiersMet})
      .line("  if mu = inf: return no path", {K::NoPath})
      .line("  return start ..parentF.. meet ..parentB.. goal   // costs mu", {K::PathFound})
      .agentLoop("path <- BidirectionalAStar(agent, goal)");
  info.pseudo = std::move(b).build();
  info.make = [] {
    return std::make_unique<search::BidirectionalPlanner<search::BidirKind::AStar>>("bidir-astar");
  };
  return info;
}

}  // namespace replan
