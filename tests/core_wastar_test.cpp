// Weighted A*: paths cost at most weight x the shortest (closed cells are not
// reopened; the default heuristics are consistent), weight 1 is A* exactly
// (same path, same expansions), and a larger weight expands fewer cells on
// open grids, on average.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "oracle.h"
#include "random_worlds.h"
#include "replan/registry.h"
#include "test_scale.h"

using namespace replan;

namespace {

std::unique_ptr<Planner> make(const std::string& id) {
  std::unique_ptr<Planner> p = makePlanner(id);
  REQUIRE(p != nullptr);
  return p;
}

SearchOptions weighted(double w) {
  SearchOptions o;
  REQUIRE(setParam(o, "weight", w));
  return o;
}

std::string describe(const test_worlds::World& w) {
  return std::to_string(w.grid.width()) + "x" + std::to_string(w.grid.height()) + " " +
         std::to_string(int(w.grid.connectivity())) + "-connected, start (" + std::to_string(w.start.x) + "," +
         std::to_string(w.start.y) + ") goal (" + std::to_string(w.goal.x) + "," + std::to_string(w.goal.y) + ")";
}

}  // namespace

TEST_CASE("wastar: the descriptor names the weight as its bound") {
  const PlannerInfo* info = findPlanner("wastar");
  REQUIRE(info != nullptr);
  CHECK(info->optimality == Optimality::Bounded);
  CHECK(info->optimalityBound == "weight");
  REQUIRE(info->params.size() == 1);
  CHECK(info->params[0].id == "weight");
  CHECK(info->params[0].defaultValue == 1.5);
  CHECK(info->params[0].min == 1.0);
}

TEST_CASE("wastar: paths cost at most weight x the shortest, for weights 1, 1.5, 2 and 5") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(500), 5201, {1, 50, 0.0, 0.4});
  auto wastar = make("wastar");
  for (double weight : {1.0, 1.5, 2.0, 5.0}) {
    INFO("weight " << weight);
    int found = 0, longer = 0;
    for (const auto& w : worlds) {
      INFO(describe(w));
      const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
      wastar->reset({&w.grid, w.start, w.goal, weighted(weight)});
      const Status s = wastar->run();
      if (std::isinf(optimal)) {
        REQUIRE(s == Status::NoPath);
        continue;
      }
      REQUIRE(s == Status::Found);
      double cost = 0;
      REQUIRE(oracle::validPath(w.grid, wastar->path(), w.start, w.goal, &cost));
      REQUIRE(wastar->pathCost() == Approx(cost).margin(1e-9));
      REQUIRE(cost >= optimal - 1e-9);
      REQUIRE(cost <= weight * optimal + 1e-9);
      ++found;
      longer += cost > optimal + 1e-9;
    }
    REQUIRE(found > static_cast<int>(worlds.size()) / 2);
    // The weight really trades cost for speed (and weight 1 gives it nothing).
    if (weight == 1.0) REQUIRE(longer == 0);
    if (weight >= 2.0) REQUIRE(longer > 0);
  }
}

TEST_CASE("wastar with weight 1 is A*: the same path, expansions and generations") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(400), 5202, {1, 50, 0.0, 0.4});
  auto wastar = make("wastar");
  auto astar = make("astar");
  for (TieBreak tie : {TieBreak::LargerG, TieBreak::SmallerG})
    for (const auto& w : worlds) {
      INFO(describe(w) << (tie == TieBreak::LargerG ? " larger-g" : " smaller-g"));
      SearchOptions o = weighted(1.0);
      o.tieBreak = tie;
      astar->reset({&w.grid, w.start, w.goal, o});
      wastar->reset({&w.grid, w.start, w.goal, o});
      REQUIRE(wastar->run() == astar->run());
      REQUIRE(wastar->path() == astar->path());
      REQUIRE(wastar->pathCost() == astar->pathCost());
      REQUIRE(wastar->stats() == astar->stats());
    }
}

TEST_CASE("wastar: a larger weight expands fewer cells on open grids, on average") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(200), 5203, {30, 80, 0.1, 0.3});
  auto wastar = make("wastar");
  const double weights[] = {1.0, 1.5, 2.0, 5.0};
  double mean[4] = {};
  int solved = 0;
  for (const auto& w : worlds) {
    if (std::isinf(oracle::shortestCost(w.grid, w.start, w.goal))) continue;
    ++solved;
    for (int k = 0; k < 4; ++k) {
      wastar->reset({&w.grid, w.start, w.goal, weighted(weights[k])});
      REQUIRE(wastar->run() == Status::Found);
      mean[k] += static_cast<double>(wastar->stats().expanded);
    }
  }
  REQUIRE(solved > static_cast<int>(worlds.size()) / 2);
  for (double& m : mean) m /= solved;
  INFO("mean expansions for weights 1, 1.5, 2, 5: " << mean[0] << ", " << mean[1] << ", " << mean[2] << ", " << mean[3]);
  CHECK(mean[1] < mean[0]);
  CHECK(mean[2] < mean[1]);
  CHECK(mean[3] < mean[2]);
  CHECK(mean[3] < 0.5 * mean[0]);
}
