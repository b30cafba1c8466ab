// Seeded random problems for the planner tests: a grid of random size,
// density and connectivity (alternating 4 / 8 by index) with a free start and
// goal. The same (count, seed, shape) gives the same worlds everywhere.
#pragma once

#include <cstdint>
#include <vector>

#include "replan/generators.h"
#include "replan/grid.h"

namespace test_worlds {

struct World {
  replan::Grid grid;
  replan::Point start, goal;
};

struct Shape {
  int minSide = 1, maxSide = 30;               // width and height, each in [minSide, maxSide]
  double minDensity = 0.0, maxDensity = 0.35;  // obstacle density, uniform in the range
};

inline std::vector<World> randomWorlds(int count, uint64_t seed, Shape shape = {}) {
  std::vector<World> out;
  replan::Rng rng(seed);
  const int span = shape.maxSide - shape.minSide + 1;
  for (int i = 0; i < count; ++i) {
    const int w = shape.minSide + rng.below(span), h = shape.minSide + rng.below(span);
    const double density = shape.minDensity + (shape.maxDensity - shape.minDensity) * rng.uniform();
    World wd{replan::randomGrid(w, h, density, seed + static_cast<uint64_t>(i),
                                i % 2 ? replan::Connectivity::Eight : replan::Connectivity::Four),
             {rng.below(w), rng.below(h)},
             {rng.below(w), rng.below(h)}};
    wd.grid.setBlocked(wd.start, false);
    wd.grid.setBlocked(wd.goal, false);
    out.push_back(std::move(wd));
  }
  return out;
}

}  // namespace test_worlds
