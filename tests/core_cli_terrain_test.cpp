// replan-cli solve / navigate --costs: weighted costs for the terrain planners,
// exit 2 with a clear message for the others and for bad costs files.
#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <vector>

#include "replan/registry.h"
#include "run_cli.h"

using namespace cli_test;

namespace {

// A corridor of 'S' cells between two walls: blocked without a costs file.
const std::string kMap = "type octile\nheight 3\nwidth 5\nmap\n@@@@@\n.SSS.\n@@@@@\n";
const std::string kScen = "version 1\n0\tc.map\t5\t3\t0\t1\t4\t1\t4\n";

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p) << text;
  return p.string();
}

std::vector<std::string> idsWith(bool terrain) {
  std::vector<std::string> ids;
  for (const replan::PlannerInfo& p : replan::plannerRegistry())
    if (p.runsOnTerrain() == terrain && p.supports(replan::Connectivity::Eight)) ids.push_back(p.id);
  return ids;
}

// The cost column (5th of solve, 4th of navigate) of the only data row.
std::string column(const std::string& out, size_t index) {
  const std::string row = out.substr(out.find('\n') + 1);
  size_t at = 0;
  for (size_t i = 0; i < index; ++i) at = row.find('\t', at) + 1;
  return row.substr(at, row.find_first_of("\t\n", at) - at);
}

}  // namespace

TEST_CASE("cli: solve and navigate --costs give the weighted cost with every terrain planner") {
  const std::string map = write("c.map", kMap), scen = write("c.scen", kScen);
  const std::string costs = write("c.costs", ". 1\nS 3\n@ 0\n");
  REQUIRE(!idsWith(true).empty());
  for (const std::string& id : idsWith(true)) {
    INFO(id);
    const Run solve = cli({"solve", "--map", map, "--scen", scen, "--planner", id, "--costs", costs});
    REQUIRE(solve.code == 0);
    CHECK(column(solve.out, 4) == "10.000000");  // 2 + 3 + 3 + 2
    const Run nav = cli({"navigate", "--map", map, "--start", "0,1", "--goal", "4,1", "--planner", id, "--costs", costs});
    REQUIRE(nav.code == 0);
    CHECK(column(nav.out, 1) == "yes");
    CHECK(column(nav.out, 3) == "10.000000");
    // Without the costs file the S cells are walls, as in MovingAI maps.
    const Run plain = cli({"solve", "--map", map, "--scen", scen, "--planner", id});
    REQUIRE(plain.code == 0);
    CHECK(column(plain.out, 4) == "inf");
  }
}

TEST_CASE("cli: a bad costs file or a letter without a cost is exit 2 with file:line") {
  const std::string map = write("c.map", kMap), scen = write("c.scen", kScen);
  const std::string id = idsWith(true).front();
  const std::string bad = write("bad.costs", ". 1\nS three\n");
  const Run r = cli({"solve", "--map", map, "--scen", scen, "--planner", id, "--costs", bad});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains(bad + ":2: cost of 'S' must be an integer 0..255"));
  const std::string partial = write("partial.costs", ". 1\nS 3\n");
  const Run m = cli({"solve", "--map", map, "--scen", scen, "--planner", id, "--costs", partial});
  CHECK(m.code == 2);
  CHECK_THAT(m.err, Catch::Contains(map + ":5: cell character '@' at column 1 has no cost in " + partial));
}
