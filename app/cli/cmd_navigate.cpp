// replan-cli navigate: dynamic runs of replan::Navigator, one query
// (--start/--goal) or every query of a MovingAI scenario (--scen).
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "args.h"
#include "commands.h"
#include "load.h"
#include "output.h"
#include "progress.h"
#include "replan/map_io.h"
#include "replan/navigator.h"

namespace replan::cli {

namespace {

struct Query {
  Point start, goal;
  int line = 0;  // in the scenario file; 0 for --start/--goal
};

// --scen, or both --start and --goal; ArgError otherwise (before any file is read).
void requireOneQuerySource(const Args& args) {
  const bool start = args.has("start"), goal = args.has("goal");
  if (args.has("scen")) {
    if (start || goal)
      throw ArgError(std::string("--scen and ") + (start ? "--start" : "--goal") +
                     " are mutually exclusive: give one query with --start and --goal, or every query of a "
                     "scenario with --scen");
    return;
  }
  if (!start || !goal)
    throw ArgError(std::string("missing ") + (start ? "--goal X,Y" : goal ? "--start X,Y" : "--start X,Y and --goal X,Y") +
                   " (or --scen FILE for every query of a scenario; see replan-cli navigate --help)");
}

}  // namespace

int cmdNavigate(int argc, char** argv) {
  Args args("navigate",
            "Walks an agent from start to goal on the map with one planner. The agent knows only what its sensor\n"
            "has seen and assumes unknown cells are free (unless --known), replanning as it discovers obstacles.\n"
            "One query (--start and --goal) or every query of a MovingAI scenario (--scen), each a fresh run.");
  args.required("map", "FILE", "MovingAI .map file (the true world)")
      .optional("start", "X,Y", "start cell, x = column, y = row, origin top-left (with --goal; not with --scen)")
      .optional("goal", "X,Y", "goal cell (with --start; not with --scen)")
      .optional("scen", "FILE", "MovingAI .scen file for that map: navigate every query instead of --start/--goal")
      .required("planner", "ID", "planner id (replan-cli planners lists them)");
  addConnectivityOption(args);
  addCostsOption(args);
  args.optional("sensor", "R", "sensor radius in cells: the (2R+1)^2 square around the agent "
                               "(R=1 when 4-connected: the four neighbours)", "1")
      .flag("known", "the agent knows the whole map from the start")
      .optional("max-moves", "N", "give up after N moves (default: 20 * cells + 1000)");
  addSearchOptions(args);
  args.note(
      "Output: TSV on stdout, a header and one row:\n"
      "  planner  reached  moves  cost  expanded  searches  millis\n"
      "With --scen, an id column first and one row per query in file order (id counts from 0, like solve),\n"
      "each row written as soon as its run ends; progress on stderr once a run of them takes over a second.\n"
      "reached: yes (the agent stands on the goal), unreachable (the planner proved the goal cannot be\n"
      "reached from where the agent is, given what it knows), no (stopped at the move bound), gave up (a\n"
      "search spent its work bound --max-expansions; also said on stderr).\n"
      "cost: trajectory length in the true world (%.6f); expanded: all expansions over all searches;\n"
      "searches: the first search plus every replan/repair; millis: wall time inside the planner.\n"
      "The exit code is 0 whenever the run finished, whatever reached says; a bad start or goal, or a planner\n"
      "that needs the other connectivity, is exit 2. With --costs the map's letters take the file's costs: the agent\n"
      "believes unknown cells cost the map's lowest cost and learns each cell's cost when it senses it; cost is\n"
      "then the weighted length.");
  return runCommand(args, argc, argv, [&] {
    requireOneQuerySource(args);
    const PlannerInfo& info = plannerById(args.str("planner"));
    const Connectivity connectivity = connectivityOf(args);
    requireConnectivity(info, connectivity);
    const SearchOptions search = searchOptionsOf(args, info);
    NavigatorOptions options;
    options.sensorRadius = static_cast<int>(args.integer("sensor", 1, Grid::kMaxSide));
    options.knownWorld = args.isSet("known");
    if (args.has("max-moves")) options.maxMoves = static_cast<uint64_t>(args.integer("max-moves", 1, 1LL << 62));
    const bool scenario = args.has("scen");
    std::vector<Query> queries;
    if (!scenario) queries.push_back({args.point("start"), args.point("goal")});
    const Grid world = loadMapOf(args, connectivity);
    if (scenario)  // checked against the map: its size, bounds and blocked cells are file:line errors
      for (const ScenarioEntry& e : loadScenario(args.str("scen"), &world)) queries.push_back({e.start, e.goal, e.line});

    // One planner for every query: each Navigator resets it, which forgets the previous run.
    std::unique_ptr<Planner> planner = info.make();
    Progress progress("navigate", std::chrono::seconds(1));
    const char* const header = "planner\treached\tmoves\tcost\texpanded\tsearches\tmillis\n";
    if (scenario) print("id\t%s", header);  // its cells are checked already
    for (size_t i = 0; i < queries.size(); ++i) {
      const Query& q = queries[i];
      Navigator navigator(world, q.start, q.goal, *planner, search, options);  // invalid_argument: exit 2
      if (!scenario) printText(header);  // only now: nothing on stdout for a bad --start or --goal
      const NavigationResult r = navigator.run();
      const bool workBound = navigator.phase() == NavPhase::GaveUp && planner->status() == Status::WorkBound;
      const char* reached = r.reached ? "yes" : r.unreachable ? "unreachable" : workBound ? "gave up" : "no";
      if (workBound) {
        progress.interrupt();
        const std::string which =
            scenario ? "query " + std::to_string(i) + " (" + args.str("scen") + ":" + std::to_string(q.line) + "): " : "";
        std::fprintf(stderr,
                     "replan-cli navigate: %sgave up: %s spent its work bound (--max-expansions %llu) after %llu moves\n",
                     which.c_str(), info.id.c_str(), static_cast<unsigned long long>(search.maxExpansions),
                     static_cast<unsigned long long>(r.moves));
      }
      if (scenario) print("%zu\t", i);
      print("%s\t%s\t%llu\t%.6f\t%llu\t%llu\t%.3f\n", info.id.c_str(), reached,
            static_cast<unsigned long long>(r.moves), r.cost, static_cast<unsigned long long>(r.expanded),
            static_cast<unsigned long long>(r.searches), r.planningMillis);
      if (scenario) {
        flushOutput();  // the row is out now: a long scenario streams
        progress.update(i + 1, queries.size(), std::to_string(i + 1) + "/" + std::to_string(queries.size()) + " queries");
      }
    }
    progress.finish();
    return 0;
  });
}

}  // namespace replan::cli
