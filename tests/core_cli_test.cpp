// replan-cli as a user runs it: the real binary, stdout and stderr captured.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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
  // Rows in registry order; a few checked in full, found by id so new planners may come anywhere.
  auto row = [&](const std::string& id) {
    for (size_t i = 0; i < replan::plannerRegistry().size(); ++i)
      if (replan::plannerRegistry()[i].id == id) return rows[i + 1];
    return std::string("no planner ") + id;
  };
  for (size_t i = 0; i < replan::plannerRegistry().size(); ++i)
    CHECK_THAT(rows[i + 1], Catch::StartsWith(replan::plannerRegistry()[i].id + "\t"));
  CHECK_THAT(row("astar"), Catch::StartsWith("astar\tA*\tstatic\tyes\tterrain\t-\t"));
  CHECK_THAT(row("rtaa"), Catch::StartsWith("rtaa\tRTAA*\tdynamic\tno\tlearns-h,terrain\tlookahead=0"));
  CHECK_THAT(row("dstar-lite"), Catch::StartsWith("dstar-lite\tD* Lite\tdynamic\tyes\tincremental,rhs,terrain\t-\t"));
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

TEST_CASE("cli: a planner runs on the connectivities its descriptor supports and is refused on the others") {
  // Once an 8-connected-only planner (kCapEightOnly) is registered this also
  // covers the refusal; until then every planner must be accepted on both.
  const fs::path map = writeScratch("conn.map", "type octile\nheight 5\nwidth 7\nmap\n.......\n..@@...\n.......\n"
                                                "...@...\n.......\n");
  const fs::path scen = writeScratch("conn.scen", "version 1\n0\tconn.map\t7\t5\t0\t0\t6\t4\t7.65685425\n"
                                                  "0\tconn.map\t7\t5\t6\t0\t0\t4\t7.65685425\n");
  const fs::path out = scratch() / "conn_frames";
  int accepted = 0, refused = 0;
  for (const auto& p : replan::plannerRegistry()) {
    for (const char* conn : {"4", "8"}) {
      const bool ok = p.supports(std::string(conn) == "4" ? replan::Connectivity::Four : replan::Connectivity::Eight);
      const std::vector<std::vector<std::string>> commands = {
          {"solve", "--map", map.string(), "--scen", scen.string(), "--planner", p.id, "--connectivity", conn},
          {"navigate", "--map", map.string(), "--start", "0,0", "--goal", "6,4", "--planner", p.id, "--connectivity",
           conn},
          {"render", "--map", map.string(), "--start", "0,0", "--goal", "6,4", "--planner", p.id, "--connectivity",
           conn, "--max-frames", "1", "--size", "96x96", "--out", out.string()},
          {"bench", "--planners", p.id, "--connectivity", conn, "--sizes", "5", "--seeds", "1", "--format", "tsv"},
      };
      // Accepted runs of render and bench are the render and bench tests' business.
      for (const auto& args : commands) {
        if (ok && (args.front() == "render" || args.front() == "bench")) continue;
        const Run r = cli(args);
        INFO(p.id << " " << args.front() << " --connectivity " << conn << ": " << r.err);
        if (ok) {
          CHECK(r.code == 0);
          CHECK_FALSE(r.out.empty());
          ++accepted;
        } else {
          CHECK(r.code == 2);
          CHECK(r.out.empty());
          CHECK_THAT(r.err, Catch::Contains(p.id + " needs 8-connected grids (--connectivity 8)"));
          ++refused;
        }
      }
      if (ok) {  // solve's rows: every query answered
        const Run r = cli(commands.front());
        const auto rows = lines(r.out);
        REQUIRE(rows.size() == 3);
        for (size_t i = 1; i < rows.size(); ++i) CHECK(split(rows[i]).at(1) == p.id);
      }
    }
  }
  int eightOnly = 0;
  for (const auto& p : replan::plannerRegistry()) eightOnly += !p.supports(replan::Connectivity::Four);
  CHECK(refused == eightOnly * 4);
  CHECK(accepted == (static_cast<int>(replan::plannerRegistry().size()) * 2 - eightOnly) * 2);
}

TEST_CASE("cli: a search that spends its work bound: solve says inf, navigate says gave up") {
  // The help says so for every planner; the runs apply to the planners with a
  // max-expansions parameter (IDA*), on a serpentine no single expansion solves.
  const Run solveHelp = cli({"solve", "--help"});
  CHECK_THAT(solveHelp.out, Catch::Contains("work bound --max-expansions"));
  CHECK_THAT(solveHelp.out, Catch::Contains("'inf'"));
  const Run navHelp = cli({"navigate", "--help"});
  CHECK_THAT(navHelp.out, Catch::Contains("gave up (a\nsearch spent its work bound --max-expansions"));
  const fs::path map = writeScratch("snake.map", "type octile\nheight 5\nwidth 7\nmap\n.......\n@@@@@@.\n"
                                                 ".......\n.@@@@@@\n.......\n");
  const fs::path scen = writeScratch("snake.scen", "version 1\n0\tsnake.map\t7\t5\t0\t0\t6\t4\t22\n");
  for (const auto& p : replan::plannerRegistry()) {
    const bool bounded = std::any_of(p.params.begin(), p.params.end(),
                                     [](const replan::ParamSpec& s) { return s.id == "max-expansions"; });
    if (!bounded) continue;
    const Run solve = cli({"solve", "--map", map.string(), "--scen", scen.string(), "--planner", p.id,
                           "--max-expansions", "1"});
    INFO(p.id << ": " << solve.err);
    REQUIRE(solve.code == 0);
    const auto rows = lines(solve.out);
    REQUIRE(rows.size() == 2);
    CHECK(split(rows[1]).at(4) == "inf");
    const Run nav = cli({"navigate", "--map", map.string(), "--start", "0,0", "--goal", "6,4", "--planner", p.id,
                         "--known", "--max-expansions", "1"});
    INFO(nav.err);
    REQUIRE(nav.code == 0);
    const auto navRows = lines(nav.out);
    REQUIRE(navRows.size() == 2);
    CHECK(split(navRows[1]).at(1) == "gave up");
    CHECK_THAT(nav.err, Catch::Contains("gave up: " + p.id + " spent its work bound (--max-expansions 1)"));
  }
}

TEST_CASE("cli: no command or an unknown one is exit 2") {
  CHECK(cli({}).code == 2);
  const Run r = cli({"frobnicate"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("unknown command"));
}
