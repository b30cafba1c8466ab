// The ordering of RTAA* and LRTA*: A* on a learned heuristic with an
// expansion budget (SearchOptions::lookahead). With a fresh learned table the
// first search expands exactly what A* expands.
#pragma once

namespace replan::search {

struct LearningPolicy {
  static constexpr bool kFifo = false, kUseG = true, kUseH = true, kReopen = true, kLearned = true,
                        kBudget = true;
};

}  // namespace replan::search
