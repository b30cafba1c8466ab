// replan-cli as a user runs it: the real binary, stdout and stderr captured.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "replan/map_io.h"
#include "replan/registry.h"
#include "run_cli.h"

namespace fs = std::filesystem;

namespace {

const std::string kAssets = REPLAN_ASSETS_DIR;
const std::string kDenMap = kAssets + "/maps/den520d.map";
const std::string kDenScen = kAssets + "/maps/den520d.map.scen";

using namespace cli_test;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> split(const std::string& line, char sep = '\t') {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

fs::path writeScratch(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// Solves den520d's scenario and checks every row against the optimal column.
void checkSolveMatchesOptimal(const std::string& planner) {
  const Run r = cli({"solve", "--map", kDenMap, "--scen", kDenScen, "--planner", planner});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto scen = replan::loadScenario(kDenScen);
  const auto rows = lines(r.out);
  REQUIRE(rows.size() == scen.size() + 1);
  CHECK(rows[0] == "id\tplanner\texpanded\tgenerated\tcost\tmicros");
  for (size_t i = 0; i < scen.size(); ++i) {
    const auto f = split(rows[i + 1]);
    INFO("row " << i << ": " << rows[i + 1]);
    REQUIRE(f.size() == 6);
    CHECK(f[0] == std::to_string(i));
    CHECK(f[1] == planner);
    CHECK(std::stoull(f[2]) > 0);
    CHECK(std::abs(std::stod(f[4]) - scen[i].optimal) < 1e-4);
    CHECK(f[4].find('.') != std::string::npos);
    CHECK(f[4].size() - f[4].find('.') - 1 >= 4);  // at least 4 decimals
  }
}

}  // namespace

TEST_CASE("cli: planners lists every registry id, one per line") {
  const Run r = cli({"planners"});
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  std::vector<std::string> ids;
  for (const auto& p : replan::plannerRegistry()) ids.push_back(p.id);
  CHECK(ids.size() >= 9);
  CHECK(lines(r.out) == ids);
}

TEST_CASE("cli: planners --long adds name, kind and parameters") {
  const Run r = cli({"planners", "--long"});
  REQUIRE(r.code == 0);
  const auto rows = lines(r.out);
  REQUIRE(rows.size() == replan::plannerRegistry().size() + 1);
  CHECK(rows[0] == "id\tname\tkind\toptimal\tcapabilities\tparams\tsummary");
  // Rows follow the registry's order; looked up by id so a new planner does not shift them.
  auto row = [&](const std::string& id) {
    for (const std::string& line : rows)
      if (line.rfind(id + "\t", 0) == 0) return line;
    return std::string("no row for ") + id;
  };
  for (size_t i = 0; i < replan::plannerRegistry().size(); ++i)
    CHECK(rows[i + 1] == row(replan::plannerRegistry()[i].id));
  CHECK_THAT(row("astar"), Catch::StartsWith("astar\tA*\tstatic\tyes\t-\t-\t"));
  CHECK_THAT(row("rtaa"), Catch::StartsWith("rtaa\tRTAA*\tdynamic\tno\tlearns-h\tlookahead=0"));
  CHECK_THAT(row("dstar-lite"), Catch::StartsWith("dstar-lite\tD* Lite\tdynamic\tyes\tincremental,rhs\t-\t"));
}

TEST_CASE("cli: solve with astar gives the scenario's optimal costs") { checkSolveMatchesOptimal("astar"); }

TEST_CASE("cli: solve with dijkstra gives the scenario's optimal costs") { checkSolveMatchesOptimal("dijkstra"); }

TEST_CASE("cli: solve runs every planner id over the whole scenario") {
  const auto scen = replan::loadScenario(kAssets + "/maps/ost003d.map.scen");
  for (const auto& p : replan::plannerRegistry()) {
    std::vector<std::string> args = {"solve", "--map", kAssets + "/maps/ost003d.map", "--scen",
                                     kAssets + "/maps/ost003d.map.scen", "--planner", p.id};
    // Planners with a work bound (IDA*) get a small one: rows that hit it say inf.
    bool bounded = false;
    double factor = 1.0;
    for (const auto& spec : p.params) {
      if (spec.id == "max-expansions") {
        args.insert(args.end(), {"--max-expansions", "20000"});
        bounded = true;
      }
      if (spec.id == p.optimalityBound) factor = spec.defaultValue;
    }
    const Run r = cli(args);
    INFO(p.id << ": " << r.err);
    CHECK(r.code == 0);
    const auto rows = lines(r.out);
    CHECK(rows.size() == scen.size() + 1);
    for (size_t i = 1; i < rows.size(); ++i) {
      const auto f = split(rows[i]);
      REQUIRE(f.size() == 6);
      if (bounded && f[4] == "inf") continue;
      CHECK(f[4] != "inf");  // every query is solvable and the lookahead is unlimited by default
      const double cost = std::stod(f[4]), optimal = scen[i - 1].optimal;
      if (p.optimal()) CHECK(std::abs(cost - optimal) < 1e-4);
      else if (p.optimality == replan::Optimality::Bounded) CHECK(cost <= factor * optimal + 1e-4);
      // Any-angle paths may be shorter than the grid optimum, never shorter than the straight line.
      if (!p.optimal() && !p.has(replan::kCapAnyAngle)) CHECK(cost >= optimal - 1e-4);
    }
  }
}

TEST_CASE("cli: solve on a 4-connected grid and with a heuristic option") {
  const Run four = cli({"solve", "--map", kDenMap, "--scen", kDenScen, "--planner", "astar", "--connectivity=4"});
  REQUIRE(four.code == 0);
  const Run zero = cli({"solve", "--map", kDenMap, "--scen", kDenScen, "--planner", "astar", "--connectivity", "4",
                        "--heuristic", "zero"});
  REQUIRE(zero.code == 0);
  const auto a = lines(four.out), b = lines(zero.out);
  REQUIRE(a.size() == 201);
  REQUIRE(b.size() == 201);
  const auto scen = replan::loadScenario(kDenScen);
  size_t longer = 0, moreWork = 0;
  for (size_t i = 1; i < a.size(); ++i) {
    const auto fa = split(a[i]), fb = split(b[i]);
    CHECK(std::abs(std::stod(fa[4]) - std::stod(fb[4])) < 1e-9);   // both optimal
    CHECK(std::stod(fa[4]) >= scen[i - 1].optimal - 1e-9);          // no diagonals: never shorter
    CHECK(std::abs(std::round(std::stod(fa[4])) - std::stod(fa[4])) < 1e-9);  // unit moves only
    longer += std::stod(fa[4]) > scen[i - 1].optimal + 1e-6;
    moreWork += std::stoull(fb[2]) > std::stoull(fa[2]);
  }
  CHECK(longer > 100);
  CHECK(moreWork > 100);
}

TEST_CASE("cli: a bad map file is exit 2 with file:line on stderr") {
  const fs::path bad = writeScratch("bad.map", "type octile\nheight 2\nwidth x\nmap\n..\n..\n");
  const Run r = cli({"solve", "--map", bad.string(), "--scen", kDenScen, "--planner", "astar"});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::StartsWith(bad.string() + ":3: width must be"));

  const Run missing = cli({"solve", "--map", (scratch() / "none.map").string(), "--scen", kDenScen, "--planner", "astar"});
  CHECK(missing.code == 2);
  CHECK_THAT(missing.err, Catch::Contains("none.map: No such file or directory"));

  const Run nav = cli({"navigate", "--map", bad.string(), "--start", "0,0", "--goal", "1,1", "--planner", "astar"});
  CHECK(nav.code == 2);
  CHECK_THAT(nav.err, Catch::StartsWith(bad.string() + ":3: "));
}

TEST_CASE("cli: a blocked start in the scenario is exit 2 naming the scen line") {
  const fs::path map = writeScratch("small.map", "type octile\nheight 2\nwidth 3\nmap\n.@.\n...\n");
  const fs::path scen = writeScratch("small.scen", "version 1\n0\tsmall.map\t3\t2\t0\t0\t2\t0\t2.82842712\n"
                                                   "0\tsmall.map\t3\t2\t1\t0\t2\t0\t1\n");
  const Run r = cli({"solve", "--map", map.string(), "--scen", scen.string(), "--planner", "astar"});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err == scen.string() + ":3: start (1,0) is a blocked cell\n");

  const fs::path other = writeScratch("other.scen", "version 1\n0\tx.map\t4\t2\t0\t0\t2\t0\t2\n");
  const Run size = cli({"solve", "--map", map.string(), "--scen", other.string(), "--planner", "astar"});
  CHECK(size.code == 2);
  CHECK_THAT(size.err, Catch::StartsWith(other.string() + ":2: map size 4x2 differs"));
}

TEST_CASE("cli: unknown options, planners and bad values are exit 2 with a message") {
  struct Case {
    std::vector<std::string> args;
    const char* expect;
  };
  const std::vector<Case> cases = {
      {{"solve", "--map", kDenMap, "--scen", kDenScen, "--planner", "astar", "--bogus", "1"}, "unknown option --bogus"},
      {{"solve", "--map", kDenMap, "--scen", kDenScen, "--planner", "nope"}, "unknown planner 'nope'"},
      {{"solve", "--map", kDenMap, "--planner", "astar"}, "missing required option --scen"},
      {{"solve", "--map", kDenMap, "--scen", kDenScen, "--planner"}, "--planner: needs a value"},
      {{"solve", "--map", kDenMap, "--scen", kDenScen, "--planner", "astar", "--connectivity", "6"},
       "--connectivity: must be one of 4, 8, got '6'"},
      {{"solve", "--map", kDenMap, "--scen", kDenScen, "--planner", "astar", "--heuristic", "taxi"},
       "--heuristic: must be one of"},
      {{"solve", "--map", kDenMap, "--scen", kDenScen, "--planner", "astar", "--lookahead", "5"},
       "--lookahead: planner astar has no such parameter"},
      {{"solve", "--map", kDenMap, "--scen", kDenScen, "--planner", "rtaa", "--lookahead", "-1"},
       "--lookahead: must be between 0 and"},
      {{"solve", "--map", kDenMap, "--map", kDenMap, "--scen", kDenScen, "--planner", "astar"},
       "--map: given more than once"},
      {{"solve", kDenMap}, "unexpected argument"},
      {{"planners", "--long=yes"}, "--long: is a switch and takes no value"},
      {{"planners", "--verbose"}, "unknown option --verbose"},
      {{"navigate", "--map", kDenMap, "--start", "3", "--goal", "1,1", "--planner", "astar"}, "--start: expected X,Y"},
      {{"navigate", "--map", kDenMap, "--start", "0,0", "--goal", "1,1", "--planner", "astar", "--sensor", "0"},
       "--sensor: must be between 1 and"},
      {{"navigate", "--map", kDenMap, "--start", "0,0", "--goal", "100,100", "--planner", "astar"},
       "start (0,0) is blocked"},
      {{"navigate", "--map", kDenMap, "--start", "9999,0", "--goal", "100,100", "--planner", "astar"},
       "outside the grid"},
  };
  for (const Case& c : cases) {
    const Run r = cli(c.args);
    INFO(c.args.front() << " ... expecting: " << c.expect << "\nstderr: " << r.err);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Contains(c.expect));
  }
}

TEST_CASE("cli: --help on every subcommand is exit 0 with usage on stdout") {
  for (const char* cmd : {"planners", "solve", "navigate"}) {
    const Run r = cli({cmd, "--help"});
    INFO(cmd);
    CHECK(r.code == 0);
    CHECK(r.err.empty());
    CHECK_THAT(r.out, Catch::StartsWith(std::string("usage: replan-cli ") + cmd));
  }
  const Run solve = cli({"solve", "--planner", "x", "-h"});  // help wins over the missing options
  CHECK(solve.code == 0);
  for (const char* option : {"--map FILE", "--scen FILE", "--planner ID", "--connectivity 4|8", "--heuristic NAME",
                             "--lookahead N", "micros"})
    CHECK_THAT(solve.out, Catch::Contains(option));
  const Run nav = cli({"navigate", "--help"});
  for (const char* option : {"--start X,Y", "--goal X,Y", "--sensor R", "--known", "reached", "unreachable"})
    CHECK_THAT(nav.out, Catch::Contains(option));
}

TEST_CASE("cli: navigate reaches the goal of a solvable query") {
  const auto scen = replan::loadScenario(kDenScen);
  const auto& q = scen.back();  // the longest query
  const std::string start = std::to_string(q.start.x) + "," + std::to_string(q.start.y);
  const std::string goal = std::to_string(q.goal.x) + "," + std::to_string(q.goal.y);
  for (const char* planner : {"astar", "forward-astar", "dstar-lite"}) {
    for (const bool known : {false, true}) {
      std::vector<std::string> args = {"navigate", "--map", kDenMap, "--start", start, "--goal", goal, "--planner",
                                       planner};
      if (known) args.push_back("--known");
      const Run r = cli(args);
      INFO(planner << (known ? " known" : " unknown") << ": " << r.err);
      REQUIRE(r.code == 0);
      const auto rows = lines(r.out);
      REQUIRE(rows.size() == 2);
      CHECK(rows[0] == "planner\treached\tmoves\tcost\texpanded\tsearches\tmillis");
      const auto f = split(rows[1]);
      REQUIRE(f.size() == 7);
      CHECK(f[0] == planner);
      CHECK(f[1] == "yes");
      CHECK(std::stoull(f[2]) > 0);
      // The walk can never beat the optimal path; with full knowledge an optimal planner walks exactly it.
      CHECK(std::stod(f[3]) >= q.optimal - 1e-4);
      if (known) CHECK(std::abs(std::stod(f[3]) - q.optimal) < 1e-4);
      CHECK(std::stoull(f[5]) >= 1);
    }
  }
}

TEST_CASE("cli: navigate says unreachable when the goal is walled off") {
  const fs::path map = writeScratch("walled.map", "type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n");
  const Run r = cli({"navigate", "--map", map.string(), "--start", "0,1", "--goal", "4,1", "--planner", "astar"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto rows = lines(r.out);
  REQUIRE(rows.size() == 2);
  CHECK(split(rows[1]).at(1) == "unreachable");
}

TEST_CASE("cli: no command or an unknown one is exit 2") {
  CHECK(cli({}).code == 2);
  const Run r = cli({"frobnicate"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown command"));
}
