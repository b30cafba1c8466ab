// replan-cli paint-terrain: seeded blobs of terrain costs over a map's free
// cells, saved as .map + .costs; and the painted game maps in assets/maps/.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <vector>

#include "replan/generators.h"
#include "replan/map_io.h"
#include "replan/registry.h"
#include "run_cli.h"

using namespace cli_test;

namespace {

const std::string kAssets = REPLAN_ASSETS_DIR;

// Every cell of `painted` is blocked exactly where `walls` is, and costs 1..7.
void requireSameWallsAndCosts(const replan::Grid& walls, const replan::Grid& painted) {
  REQUIRE(painted.width() == walls.width());
  REQUIRE(painted.height() == walls.height());
  for (replan::Cell c = 0; c < walls.cellCount(); ++c) {
    REQUIRE(painted.blocked(c) == walls.blocked(c));
    REQUIRE(painted.cost(c) <= 7);
  }
}

}  // namespace

TEST_CASE("cli: paint-terrain writes a seeded .map and .costs that keep the walls and every scenario") {
  const std::string src = kAssets + "/maps/ost003d.map";
  const std::string a = (scratch() / "a.map").string(), b = (scratch() / "b.map").string(),
                    c = (scratch() / "c.map").string();
  const Run ra = cli({"paint-terrain", "--map", src, "--seed", "5", "--out", a});
  INFO(ra.err);
  REQUIRE(ra.code == 0);
  CHECK_THAT(ra.out, Catch::StartsWith("wrote " + a + " and " + (scratch() / "a.costs").string() + ": "));
  REQUIRE(cli({"paint-terrain", "--map", src, "--seed", "5", "--out", b}).code == 0);
  REQUIRE(cli({"paint-terrain", "--map", src, "--seed", "6", "--out", c}).code == 0);
  CHECK(slurp(a) == slurp(b));
  CHECK(slurp(a) != slurp(c));
  CHECK(slurp(scratch() / "a.costs") == replan::terrainCostsText(replan::defaultTerrainPalette()));

  const replan::Grid walls = replan::loadMap(src);
  const replan::Grid painted = replan::loadMap(a, (scratch() / "a.costs").string());
  requireSameWallsAndCosts(walls, painted);
  std::vector<int> count(8, 0);
  for (replan::Cell i = 0; i < painted.cellCount(); ++i)
    if (!painted.blocked(i)) ++count[painted.cost(i)];
  for (int cost = 2; cost <= 7; ++cost) CHECK(count[static_cast<size_t>(cost)] > 0);
  // The scenario still fits and its queries are still solvable with the costs.
  const auto entries = replan::loadScenario(kAssets + "/maps/ost003d.map.scen", &painted);
  REQUIRE_FALSE(entries.empty());
  std::string terrain;
  for (const replan::PlannerInfo& p : replan::plannerRegistry())
    if (p.has(replan::kCapTerrain) && terrain.empty()) terrain = p.id;
  REQUIRE_FALSE(terrain.empty());
  const Run solve = cli({"solve", "--map", a, "--costs", (scratch() / "a.costs").string(), "--scen",
                         kAssets + "/maps/ost003d.map.scen", "--planner", terrain});
  INFO(solve.err);
  REQUIRE(solve.code == 0);
  CHECK(solve.out.find("\tinf\t") == std::string::npos);

  // Bad input is exit 2 and writes nothing.
  const std::string bad = (scratch() / "bad.map").string();
  CHECK(cli({"paint-terrain", "--map", src, "--coverage", "1.5", "--out", bad}).code == 2);
  CHECK(cli({"paint-terrain", "--map", "/no/such.map", "--out", bad}).code == 2);
  CHECK(cli({"paint-terrain", "--map", src}).code == 2);
  CHECK_FALSE(fs::exists(bad));
}

TEST_CASE("assets: the painted game maps are paint-terrain --seed 1 of the originals and fit their scenarios") {
  for (const std::string name : {"den520d", "brc202d", "ost003d"}) {
    INFO(name);
    const std::string map = kAssets + "/maps/" + name + "-terrain.map";
    const std::string costs = kAssets + "/maps/" + name + "-terrain.costs";
    const replan::Grid painted = replan::loadMap(map, costs);
    requireSameWallsAndCosts(replan::loadMap(kAssets + "/maps/" + name + ".map"), painted);
    CHECK_FALSE(replan::loadScenario(kAssets + "/maps/" + name + ".map.scen", &painted).empty());
    const std::string again = (scratch() / (name + ".map")).string();
    REQUIRE(cli({"paint-terrain", "--map", kAssets + "/maps/" + name + ".map", "--seed", "1", "--out", again}).code == 0);
    CHECK(slurp(again) == slurp(map));
    CHECK(slurp(scratch() / (name + ".costs")) == slurp(costs));
  }
}
