// The ordering of A*, shared by A* and Forward A* (which must expand the same
// cells in the same order).
#pragma once

namespace replan::search {

// f = g + h; a closed cell reached more cheaply (only possible with an
// inconsistent heuristic) is reopened, so admissible heuristics give optimal paths.
struct AStarPolicy {
  static constexpr bool kFifo = false, kUseG = true, kUseH = true, kReopen = true, kLearned = false,
                        kBudget = false;
};

}  // namespace replan::search
