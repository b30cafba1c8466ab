// The listing shared by the best-first family (Dijkstra, Greedy, A*, Forward
// A*, weighted A*): one loop, the priority and the relaxation differ.
#pragma once

#include <string>

#include "replan/pseudo_code.h"

namespace replan {

inline PseudoCode bestFirstPseudo(const std::string& title, const std::string& priority, const std::string& relax) {
  using K = StepKind;
  PseudoCodeBuilder b(title);
  b.line("procedure " + title + "(start, goal)")
      .line("  g(start) <- 0; OPEN <- {start}", {K::SearchStarted})
      .line("  while OPEN is not empty")
      .line("    s <- OPEN.pop()   // smallest " + priority)
      .line("    if s = goal: return path via parents", {K::PathFound})
      .line("    CLOSED <- CLOSED + {s}", {K::Expanded})
      .line("    for each neighbour s' of s")
      .line("      " + relax)
      .line("        parent(s') <- s; OPEN.insert(s')", {K::Generated})
      .line("  return no path", {K::NoPath})
      .agentLoop("path <- " + title + "(agent, goal)");
  return std::move(b).build();
}

inline const char* kRelaxG = "if g(s) + c(s,s') < g(s'): g(s') <- g(s) + c(s,s')";

}  // namespace replan
