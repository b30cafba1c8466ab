// Field-by-field comparison of two navigation results in Catch2 tests (each
// field its own REQUIRE, so a failure names the counter that differs).
#pragma once

#include <catch2/catch.hpp>

#include "replan/navigator.h"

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
