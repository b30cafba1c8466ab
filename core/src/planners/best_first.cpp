// Greedy Best-First: the open list ordered by h alone (ties by g, then FIFO).
// An open cell reached more cheaply takes the cheaper parent; closed cells
// are never reopened, so the path is valid but not necessarily shortest.
#include "engine/best_first_search.h"
#include "best_first_pseudo.h"
#include "replan/registry.h"

namespace replan {

namespace {
struct GreedyPolicy {
  static constexpr bool kFifo = false, kUseG = false, kUseH = true, kReopen = false, kLearned = false,
                        kBudget = false;
};
}  // namespace

PlannerInfo describeBestFirst() {
  PlannerInfo info;
  info.id = "best-first";
  info.name = "Greedy Best-First";
  info.optimality = Optimality::None;
  // On terrain the order is still by h alone (scaled by the smallest cost: the same order).
  info.capabilities = kCapCostBlind;
  info.summary = "smallest h first; fast, paths not shortest";
  info.pseudo = bestFirstPseudo("GreedyBestFirst", "h", "if s' not seen yet: g(s') <- g(s) + c(s,s')");
  info.make = [] { return std::make_unique<search::BestFirstPlanner<GreedyPolicy>>("best-first"); };
  return info;
}

}  // namespace replan
