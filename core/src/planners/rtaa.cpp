// RTAA* (Koenig & Likhachev, "Real-Time Adaptive A*", AAMAS 2006): after each
// lookahead search every expanded cell s learns h(s) = f(best) - g(s), where
// best is the goal or the frontier cell the path leads to. With a consistent
// heuristic this never lowers h and keeps it consistent. On weighted terrain
// the engine's weighted loop gives g and f the terrain's costs (h scaled by the
// smallest cost), so the learned values stay admissible while costs only rise.
#include "engine/best_first_search.h"
#include "replan/registry.h"
#include "engine/learning_policy.h"

namespace replan {

namespace {

class RtaaPlanner final : public search::BestFirstPlanner<search::LearningPolicy> {
 public:
  RtaaPlanner() : BestFirstPlanner("rtaa") {}

 protected:
  void onSearchFinished(int32_t best) override {
    const search::FixedCost fBest = node(best).g + runtimeH(best);
    for (int32_t s : closedList())
      if (node(s).meta & kClosed) raiseH(s, fBest - node(s).g);
  }
};

}  // namespace

PlannerInfo describeRtaa() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "rtaa";
  info.name = "RTAA*";
  info.kind = PlannerKind::Dynamic;
  info.optimality = Optimality::None;
  info.capabilities = kCapLearnsH | kCapTerrain;
  info.summary = "lookahead A*, then every expanded cell learns h = f(best) - g";
  info.params = {lookaheadParam()};
  PseudoCodeBuilder b("RTAA*");
  b.line("procedure RTAA*(s_agent, goal, lookahead)")
      .line("  A* from s_agent: OPEN <- {s_agent}", {K::SearchStarted})
      .line("  repeat until goal is popped or lookahead cells expanded")
      .line("    s <- OPEN.pop()   // smallest f = g + h")
      .line("    CLOSED <- CLOSED + {s}", {K::Expanded})
      .line("    for each neighbour s': if g(s) + c(s,s') < g(s'): update, OPEN.insert(s')", {K::Generated})
      .line("  if OPEN is empty: return no path", {K::NoPath})
      .line("  s_best <- OPEN.top()")
      .line("  for each s in CLOSED: h(s) <- g(s_best) + h(s_best) - g(s)", {K::HeuristicUpdated})
      .line("  return path s_agent .. s_best", {K::PathFound})
      .agentLoop("path <- RTAA*(agent, goal, lookahead)");
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<RtaaPlanner>(); };
  return info;
}

}  // namespace replan
