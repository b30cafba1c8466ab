// Field-by-field comparison of two navigation results in Catch2 tests (each
// field its own REQUIRE, so a failure names the counter that differs), and
// what a trajectory's cost may be given the cells it walked.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "replan/grid.h"
#include "replan/navigator.h"
#include "replan/registry.h"

// Everything a run counts except its wall time.
inline void requireSameCounters(const replan::NavigationResult& a, const replan::NavigationResult& b) {
  REQUIRE(a.reached == b.reached);
  REQUIRE(a.unreachable == b.unreachable);
  REQUIRE(a.moves == b.moves);
  REQUIRE(a.cost == b.cost);
  REQUIRE(a.expanded == b.expanded);
  REQUIRE(a.generated == b.generated);
  REQUIRE(a.searches == b.searches);
}

// Any-angle planners plan straight segments; the Navigator walks them cell by
// cell and charges a segment its euclidean length (grid_geometry.h densePath),
// so a move costs more than 0 and at most its edge cost, and a trajectory at
// most the sum of its moves' edge costs and at least the straight line.
// Unregistered test planners count as grid planners.
inline bool segmentCosts(const replan::Planner& planner) {
  const replan::PlannerInfo* info = replan::describe(planner);
  return info != nullptr && info->has(replan::kCapAnyAngle);
}

// One move that cost `paid` in the result, `edge` its edge cost in the world.
inline void requireMoveCost(bool segments, double paid, double edge) {
  REQUIRE(edge > 0);  // never into a blocked cell, never across a blocked corner
  if (segments) {
    REQUIRE(paid > 0);
    REQUIRE(paid <= edge + 1e-9);
  } else {
    REQUIRE(paid == Approx(edge).margin(1e-9));
  }
}

// `cost` against the trail's moves, whose edge costs in `world` sum to `edgeSum`.
inline void requireTrailCost(bool segments, const replan::Grid& world, const std::vector<replan::Cell>& trail,
                             double cost, double edgeSum) {
  if (!segments) {
    REQUIRE(cost == Approx(edgeSum).epsilon(1e-12));
    return;
  }
  const replan::Point a = world.point(trail.front()), b = world.point(trail.back());
  REQUIRE(cost >= std::hypot(a.x - b.x, a.y - b.y) - 1e-9);
  REQUIRE(cost <= edgeSum + 1e-9);
}
