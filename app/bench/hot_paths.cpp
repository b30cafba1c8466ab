// replan-bench: Google Benchmark over the hot paths, so regressions show up
// as numbers (never as failing tests). Run from the repository root:
//   build/app/bench/replan-bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <fstream>
#include <map>
#include <sstream>

#include "replan/generators.h"
#include "replan/map_io.h"
#include "replan/navigator.h"
#include "replan/registry.h"
#include "replan/study.h"

using namespace replan;

namespace {

const std::string kAssets = REPLAN_ASSETS_DIR;

struct MapWithQueries {
  Grid grid;
  std::vector<ScenarioEntry> queries;
};

const MapWithQueries& loaded(const std::string& name) {
  static std::map<std::string, MapWithQueries> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    // "NAME-terrain": the painted map with its costs file, NAME's queries.
    const std::string base = name.substr(0, name.find("-terrain"));
    Grid g = base == name ? loadMap(kAssets + "/maps/" + name + ".map")
                          : loadMap(kAssets + "/maps/" + name + ".map", kAssets + "/maps/" + name + ".costs");
    auto q = loadScenario(kAssets + "/maps/" + base + ".map.scen", &g);
    it = cache.emplace(name, MapWithQueries{std::move(g), std::move(q)}).first;
  }
  return it->second;
}

// One static search per iteration over the map's scenario queries, round robin.
void staticSearch(benchmark::State& state, const std::string& planner, const std::string& map) {
  const MapWithQueries& m = loaded(map);
  std::unique_ptr<Planner> p = makePlanner(planner);
  size_t i = 0;
  uint64_t expanded = 0;
  for (auto _ : state) {
    const ScenarioEntry& q = m.queries[i++ % m.queries.size()];
    p->reset({&m.grid, q.start, q.goal, {}});
    p->run();
    expanded += p->stats().expanded;
    benchmark::DoNotOptimize(p->status());
  }
  state.counters["expansions/s"] = benchmark::Counter(static_cast<double>(expanded), benchmark::Counter::kIsRate);
}

// A whole unknown-world navigation of the paper's protocol per iteration.
void navigation(benchmark::State& state, const std::string& planner, int size, Connectivity connectivity) {
  StudyConfig config;
  config.connectivity = connectivity;
  const StudyWorld world = makeStudyWorld(config, size, 0);
  uint64_t expanded = 0;
  for (auto _ : state) {
    std::unique_ptr<Planner> p = makePlanner(planner);
    Navigator nav(world.grid, world.start, world.goal, *p);
    const NavigationResult r = nav.run();
    expanded += r.expanded;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["expansions/s"] = benchmark::Counter(static_cast<double>(expanded), benchmark::Counter::kIsRate);
}

// The protocol of Likhachev and Koenig's reference C implementation of D*
// Lite ("D* Lite, final version", 4-connected): a seeded 25% random world,
// start and goal in opposite corners, sensor 1 (the four neighbours), ties to
// larger g, neighbours in the order right, down, left, up, a repair as soon as
// a sensed cell differs, and the agent steps to the neighbour with the least
// g + cost. Time per run includes building the planner and its first search,
// as the reference's own timer does. Reference times on this machine class
// (best of 3): ~0.7-1.1 ms at 100x100, 8 ms at 256, 39 ms at 512, 150 ms at 1024.
void referenceProtocol(benchmark::State& state, const std::string& planner, int size) {
  StudyConfig config;
  config.connectivity = Connectivity::Four;
  config.density = 0.25;
  const StudyWorld world = makeStudyWorld(config, size, 0);
  SearchOptions search;
  search.tieBreak = TieBreak::LargerG;
  search.order = NeighborOrder::parse("RDLU");
  NavigatorOptions nav;
  nav.sensorRadius = 1;
  nav.replan = NavigatorOptions::Replan::EveryChange;
  uint64_t expanded = 0, runs = 0;
  for (auto _ : state) {
    std::unique_ptr<Planner> p = makePlanner(planner);
    Navigator navigator(world.grid, world.start, world.goal, *p, search, nav);
    const NavigationResult r = navigator.run();
    expanded += r.expanded;
    ++runs;
    benchmark::DoNotOptimize(r.cost);
  }
  state.counters["expanded/run"] = static_cast<double>(expanded) / static_cast<double>(runs ? runs : 1);
  state.counters["expansions/s"] = benchmark::Counter(static_cast<double>(expanded), benchmark::Counter::kIsRate);
}

void parseMap(benchmark::State& state) {
  std::ifstream in(kAssets + "/maps/brc202d.map");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  for (auto _ : state) {
    std::istringstream stream(s);
    benchmark::DoNotOptimize(readMap(stream, "brc202d.map"));
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * s.size()));
}

}  // namespace

BENCHMARK_CAPTURE(staticSearch, astar_den520d, "astar", "den520d")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(staticSearch, astar_brc202d, "astar", "brc202d")->Unit(benchmark::kMicrosecond);
// Weighted A* on the painted maps (replan-cli paint-terrain --seed 1, assets/maps/*-terrain.*).
BENCHMARK_CAPTURE(staticSearch, astar_terrain_den520d, "astar", "den520d-terrain")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(staticSearch, astar_terrain_brc202d, "astar", "brc202d-terrain")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(staticSearch, astar_terrain_ost003d, "astar", "ost003d-terrain")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(staticSearch, dijkstra_den520d, "dijkstra", "den520d")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(staticSearch, dstar_lite_den520d, "dstar-lite", "den520d")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(navigation, forward_astar_100, "forward-astar", 100, Connectivity::Four)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(navigation, dstar_lite_100, "dstar-lite", 100, Connectivity::Four)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(navigation, lpa_100, "lpa", 100, Connectivity::Four)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(navigation, dstar_lite_1024, "dstar-lite", 1024, Connectivity::Four)->Unit(benchmark::kMillisecond);
BENCHMARK(parseMap)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(referenceProtocol, dstar_lite_100, "dstar-lite", 100)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(referenceProtocol, dstar_lite_256, "dstar-lite", 256)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(referenceProtocol, dstar_lite_512, "dstar-lite", 512)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(referenceProtocol, dstar_lite_1024, "dstar-lite", 1024)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
