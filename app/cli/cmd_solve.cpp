// replan-cli solve: every query of a MovingAI .scen file with one planner.
#include <time.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "args.h"
#include "commands.h"
#include "load.h"
#include "output.h"
#include "replan/heuristic.h"
#include "replan/map_io.h"
#include "replan/registry.h"

namespace replan::cli {

namespace {

// CPU time of this thread: on a shared machine wall time mostly measures the others.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

}  // namespace

int cmdSolve(int argc, char** argv) {
  Args args("solve", "Solves every query of a MovingAI .scen file with one planner on the fully known map.");
  args.required("map", "FILE", "MovingAI .map file")
      .required("scen", "FILE", "MovingAI .scen file for that map (its width/height must match)")
      .required("planner", "ID", "planner id (replan-cli planners lists them)");
  args.flag("first", "anytime planners: report the first solution instead of the last (improved until optimal)");
  addConnectivityOption(args);
  addCostsOption(args);
  addSearchOptions(args);
  args.note(
      "Output: TSV on stdout with the header\n"
      "  id  planner  expanded  generated  cost  micros\n"
      "and one row per query in file order: id counts from 0, cost is the found path's length (%.6f) or 'inf'\n"
      "when the planner found none (no path, a lookahead-limited search that stopped early, or a search that\n"
      "spent its work bound --max-expansions and gave up), micros is the wall time of that one search\n"
      "(reset + run; anytime planners also every improving search, unless --first). Dynamic planners do one\n"
      "static search each. With --costs the map's letters take the file's costs (a letter it does not give is an\n"
      "error) and cost is the weighted length (cost-blind planners such as bfs choose as if every move cost 1).\n"
      "Last, on stderr: the number of queries, the expansions of all of them and the rate, expansions per\n"
      "second of the searches' CPU time (reset + run, as micros; on a shared machine wall time mostly measures\n"
      "the other processes), and the same on wall time (the sum of the micros column).");
  return runCommand(args, argc, argv, [&] {
    const PlannerInfo& info = plannerById(args.str("planner"));
    const Connectivity connectivity = connectivityOf(args);
    requireConnectivity(info, connectivity);
    const SearchOptions options = searchOptionsOf(args, info);
    const Grid grid = loadMapOf(args, connectivity);
    const std::vector<ScenarioEntry> entries = loadScenario(args.str("scen"), &grid);
    if (!isAdmissible(options.heuristicFor(grid), connectivity))
      std::cerr << "replan-cli solve: warning: heuristic " << heuristicName(options.heuristicFor(grid))
                << " overestimates on this grid; costs may be longer than optimal\n";

    std::unique_ptr<Planner> planner = info.make();
    print("id\tplanner\texpanded\tgenerated\tcost\tmicros\n");
    uint64_t totalExpanded = 0;
    std::chrono::steady_clock::duration searching{};
    double cpuSeconds = 0;
    for (size_t i = 0; i < entries.size(); ++i) {
      const Problem problem{&grid, entries[i].start, entries[i].goal, options};
      const double cpu0 = threadCpuSeconds();
      const auto t0 = std::chrono::steady_clock::now();
      planner->reset(problem);
      Status status = planner->run();
      while (!args.isSet("first") && status == Status::Found && planner->improvable()) {
        planner->replan();
        status = planner->run();
      }
      const auto t1 = std::chrono::steady_clock::now();
      const long long micros = std::chrono::duration_cast<std::chrono::microseconds>(t1 - t0).count();
      searching += t1 - t0;
      cpuSeconds += threadCpuSeconds() - cpu0;
      totalExpanded += planner->stats().expanded;
      char cost[64] = "inf";  // also for Status::WorkBound
      if (status == Status::Found) std::snprintf(cost, sizeof cost, "%.6f", planner->pathCost());
      print("%zu\t%s\t%llu\t%llu\t%s\t%lld\n", i, info.id.c_str(),
                  static_cast<unsigned long long>(planner->stats().expanded),
                  static_cast<unsigned long long>(planner->stats().generated), cost, micros);
    }
    const double seconds = std::chrono::duration<double>(searching).count();
    auto rate = [&](double s) { return s > 0 ? static_cast<double>(totalExpanded) / s * 1e-6 : 0.0; };
    std::fprintf(stderr,
                 "replan-cli solve: %zu queries, %llu expansions in %.3f s CPU of search = %.2f M expansions/s "
                 "(wall %.3f s = %.2f M/s)\n",
                 entries.size(), static_cast<unsigned long long>(totalExpanded), cpuSeconds, rate(cpuSeconds), seconds,
                 rate(seconds));
    return 0;
  });
}

}  // namespace replan::cli
