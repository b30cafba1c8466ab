// replan-cli bench: the paper's study (time, expansions, trajectory cost per
// planner and grid size) on seeded random worlds.
#include <iostream>
#include <sstream>

#include "args.h"
#include "bench_plot.h"
#include "bench_report.h"
#include "commands.h"
#include "handover.h"
#include "load.h"
#include "output.h"
#include "progress.h"
#include "replan/registry.h"
#include "replan/study.h"
#include "replan/terrain_costs.h"

namespace replan::cli {

int cmdBench(int argc, char** argv, PlotWriter drawPlot) {
  Args args("bench",
            "Reproduces the evaluation of \"Dynamic Path Planning\": every planner navigates the same seeded\n"
            "random worlds (start and goal in opposite corners, regenerated until solvable) and the tables give\n"
            "planning time, expanded nodes and trajectory cost per grid size as mean ± 95% confidence interval.");
  args.optional("sizes", "N,N,...", "grid sides (N x N)", "10,20,50,100")
      .optional("density", "D", "probability that a cell is blocked", "0.25")
      .optional("seeds", "N", "worlds per size", "20")
      .optional("base-seed", "N", "first seed; the same seeds give the same worlds everywhere", "1")
      .optional("connectivity", "4|8", "neighbours per cell (the paper: 4)", "4")
      .optional("sensor", "R", "sensor radius (1 = the four neighbours when 4-connected)", "1")
      .optional("replan", "invalidated|every-change",
                "when the non-incremental planners search again after a sensed change", "invalidated")
      .flag("known", "the agent knows the world from the start (default: unknown, free-space assumption)")
      .optional("planners", "ID,ID,...", "planners to compare (default: every dynamic planner)", joinIds(dynamicPlannerIds()))
      .flag("terrain", "weighted terrain: blobs of costs 2..7 over about 35% of the free cells of every world (only "
                       "planners that run on terrain by default)")
      .optional("cost-changes", "N", "with --terrain: N cost changes of the true world per run (seeded, the same for "
                                     "every planner), each a few cells ahead on the shortest path", "0")
      .optional("format", "md|tsv", "md: the paper's three tables; tsv: planner size metric mean ci95 n", "md")
      .optional("plot", "FILE.png", "also draw the three metrics against grid size into a PNG")
      .optional("plot-size", "WxH", "size of the plot image", "1200x900");
  // Smaller-g ties by default: with them Forward A* expands as many cells as
  // the paper reports (larger-g ties make it ~30x cheaper on these worlds).
  addSearchOptions(args, "smaller-g");
  addCostsOption(args);
  args      .note("Progress goes to stderr, tables to stdout. Planning time is wall time inside the planner, one run at a\n"
            "time (no parallel runs, so times are not disturbed by each other).\n"
            "With --terrain every world is also painted with blobs of costly cells (the trajectory cost is then the sum\n"
            "of the entered cells' costs times the move lengths); --costs FILE paints with that file's costs above 1\n"
            "instead (and implies --terrain). A planner that does not run on terrain is refused (exit 2).\n"
            "Example: replan-cli bench --sizes 128,256,512,1024 --seeds 5 --plot big.png\n"
            "Example: replan-cli bench --terrain --cost-changes 20 --sizes 50,100,200");
  return runCommand(args, argc, argv, [&] {
    if (args.has("plot") && !drawPlot) return handOverToRenderer(argc, argv);  // returns only if that failed
    StudyConfig config;
    config.sizes.clear();
    for (long long side : args.integerList("sizes", 2, Grid::kMaxSide)) config.sizes.push_back(static_cast<int>(side));
    config.density = args.number("density", 0.0, 0.9);
    config.seeds = static_cast<int>(args.integer("seeds", 1, 100000));
    config.baseSeed = static_cast<uint64_t>(args.integer("base-seed", 0, 1LL << 62));
    config.connectivity = connectivityOf(args);
    config.sensorRadius = static_cast<int>(args.integer("sensor", 1, 64));
    config.knownWorld = args.isSet("known");
    config.replan = args.choice("replan", {"invalidated", "every-change"}) == "invalidated"
                        ? NavigatorOptions::Replan::WhenInvalidated
                        : NavigatorOptions::Replan::EveryChange;
    config.search = studySearchOptionsOf(args);
    // --costs: the blobs take the file's costs above 1 instead of 2..7.
    config.terrain = args.isSet("terrain") || args.given("costs");
    config.costChanges = static_cast<int>(args.integer("cost-changes", 0, 1'000'000));
    if (config.costChanges > 0 && !config.terrain) throw ArgError("--cost-changes: needs --terrain (or --costs)");
    config.planners = args.list("planners");
    for (const std::string& id : config.planners)  // ArgError listing valid ids, or for the wrong connectivity
      requireConnectivity(plannerById(id), config.connectivity);
    if (args.given("costs")) {
      const TerrainCosts costs = loadTerrainCosts(args.str("costs"));
      config.terrainBlobs.costs.clear();
      for (char letter : costs.letters())
        if (costs.costOf(letter) > 1) config.terrainBlobs.costs.push_back(static_cast<uint8_t>(costs.costOf(letter)));
      if (config.terrainBlobs.costs.empty())
        throw ArgError("--costs: " + args.str("costs") + " gives no cost above 1 to paint terrain with");
    }
    const std::string format = args.choice("format", {"md", "tsv"});
    PlotSize plotSize{};
    if (args.has("plot")) {
      plotSize = parsePlotSize(args);
      checkPlotPath(args.str("plot"));  // before the study, which can take hours
    }

    // The first world of every size before any run: a density no world of a
    // size satisfies is refused now (exit 2), not after the smaller sizes ran.
    for (int size : config.sizes)
      makeStudyWorld(config, size, 0, [&](uint64_t failed) {
        if (failed % 2000 == 0 && failed < kMaxWorldAttempts)
          std::cerr << "bench: " << size << "x" << size << ": " << failed << " of " << kMaxWorldAttempts
                    << " random worlds unsolvable so far at density " << config.density << "\n";
      });

    Progress progress("bench");
    const size_t totalRuns = config.sizes.size() * static_cast<size_t>(config.seeds) * config.planners.size();
    size_t doneRuns = 0;
    const std::vector<StudyRun> runs = runStudy(config, [&](uint64_t done, uint64_t total, const StudyRun& last) {
      ++doneRuns;
      progress.update(done, total,
                      std::to_string(doneRuns) + "/" + std::to_string(totalRuns) + " runs, last: " + last.planner +
                          " " + std::to_string(last.size) + "x" + std::to_string(last.size));
    });
    progress.finish();

    std::ostringstream tables;
    if (format == "md")
      writeMarkdown(tables, config, runs);
    else
      writeTsv(tables, config, runs);
    printText(tables.str());
    flushOutput();  // the tables are out before the plot is drawn
    if (args.has("plot")) {
      drawPlot(args.str("plot"), plotSize, config, runs);
      std::cerr << "bench: plot written to " << args.str("plot") << "\n";
    }
    return 0;
  });
}

}  // namespace replan::cli
