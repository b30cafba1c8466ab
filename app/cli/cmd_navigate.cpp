// replan-cli navigate: one dynamic run of replan::Navigator.
#include <cstdio>

#include "args.h"
#include "commands.h"
#include "load.h"
#include "output.h"
#include "replan/map_io.h"
#include "replan/navigator.h"

namespace replan::cli {

int cmdNavigate(int argc, char** argv) {
  Args args("navigate",
            "Walks an agent from start to goal on the map with one planner. The agent knows only what its sensor\n"
            "has seen and assumes unknown cells are free (unless --known), replanning as it discovers obstacles.");
  args.required("map", "FILE", "MovingAI .map file (the true world)")
      .required("start", "X,Y", "start cell, x = column, y = row, origin top-left")
      .required("goal", "X,Y", "goal cell")
      .required("planner", "ID", "planner id (replan-cli planners lists them)");
  addConnectivityOption(args);
  args.optional("sensor", "R", "sensor radius in cells: the (2R+1)^2 square around the agent "
                               "(R=1 when 4-connected: the four neighbours)", "1")
      .flag("known", "the agent knows the whole map from the start")
      .optional("max-moves", "N", "give up after N moves (default: 20 * cells + 1000)");
  addSearchOptions(args);
  args.note(
      "Output: TSV on stdout, a header and one row:\n"
      "  planner  reached  moves  cost  expanded  searches  millis\n"
      "reached: yes (the agent stands on the goal), unreachable (the planner proved the goal cannot be\n"
      "reached from where the agent is, given what it knows), no (stopped at the move bound), gave up (a\n"
      "search spent its work bound --max-expansions; also said on stderr).\n"
      "cost: trajectory length in the true world (%.6f); expanded: all expansions over all searches;\n"
      "searches: the first search plus every replan/repair; millis: wall time inside the planner.\n"
      "The exit code is 0 whenever the run finished, whatever reached says; a bad start or goal, or a planner\n"
      "that needs the other connectivity, is exit 2.");
  return runCommand(args, argc, argv, [&] {
    const PlannerInfo& info = plannerById(args.str("planner"));
    const Connectivity connectivity = connectivityOf(args);
    requireConnectivity(info, connectivity);
    const SearchOptions search = searchOptionsOf(args, info);
    NavigatorOptions options;
    options.sensorRadius = static_cast<int>(args.integer("sensor", 1, Grid::kMaxSide));
    options.knownWorld = args.isSet("known");
    if (args.has("max-moves")) options.maxMoves = static_cast<uint64_t>(args.integer("max-moves", 1, 1LL << 62));
    const Point start = args.point("start"), goal = args.point("goal");
    const Grid world = loadMap(args.str("map"), connectivity);

    std::unique_ptr<Planner> planner = info.make();
    Navigator navigator(world, start, goal, *planner, search, options);  // invalid_argument: exit 2
    const NavigationResult r = navigator.run();
    const bool workBound = navigator.phase() == NavPhase::GaveUp && planner->status() == Status::WorkBound;
    const char* reached = r.reached ? "yes" : r.unreachable ? "unreachable" : workBound ? "gave up" : "no";
    if (workBound)
      std::fprintf(stderr,
                   "replan-cli navigate: gave up: %s spent its work bound (--max-expansions %llu) after %llu moves\n",
                   info.id.c_str(), static_cast<unsigned long long>(search.maxExpansions),
                   static_cast<unsigned long long>(r.moves));
    print("planner\treached\tmoves\tcost\texpanded\tsearches\tmillis\n");
    print("%s\t%s\t%llu\t%.6f\t%llu\t%llu\t%.3f\n", info.id.c_str(), reached,
                static_cast<unsigned long long>(r.moves), r.cost, static_cast<unsigned long long>(r.expanded),
                static_cast<unsigned long long>(r.searches), r.planningMillis);
    return 0;
  });
}

}  // namespace replan::cli
