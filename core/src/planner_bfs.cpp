// Breadth-First Search: cells leave the open list in the order they were
// first generated; costs are ignored, so paths are shortest only in moves
// (optimal on 4-connected unit-cost grids). g still shows the path cost.
#include "best_first_search.h"
#include "factories.h"

namespace replan {

namespace {
struct BfsPolicy {
  // Every trait is spelled out; the FIFO path never reads kUseG or kReopen.
  [[maybe_unused]] static constexpr bool kFifo = true, kUseG = false, kUseH = false, kReopen = false,
                                         kLearned = false, kBudget = false;
};
}  // namespace

std::unique_ptr<Planner> makeBfs() { return std::make_unique<search::BestFirstPlanner<BfsPolicy>>("bfs"); }

}  // namespace replan
