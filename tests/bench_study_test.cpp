// The study behind `replan-cli bench`: per-seed guarantees on the core API,
// and the command's tables and plot on the real binary.
#include <catch2/catch.hpp>

#include <sys/mount.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <map>
#include <sstream>
#include <string>

#include "oracle.h"
#include "terrain_oracle.h"
#include "png.h"
#include "replan/registry.h"
#include "replan/study.h"
#include "run_cli.h"

using namespace replan;

namespace {

StudyConfig tinyConfig() {
  StudyConfig c;
  c.sizes = {10, 20};
  c.seeds = 3;
  return c;
}

// A* on the agent's knowledge right after its first sensing.
double aStarOnInitialKnowledge(const StudyWorld& w, const StudyConfig& c) {
  std::unique_ptr<Planner> probe = makePlanner("astar");
  NavigatorOptions nav;
  nav.sensorRadius = c.sensorRadius;
  Navigator n(w.grid, w.start, w.goal, *probe, {}, nav);
  std::unique_ptr<Planner> astar = makePlanner("astar");
  astar->reset({&n.belief(), w.start, w.goal, {}});
  astar->run();
  return astar->pathCost();
}

// Runs replan-cli with a space-separated argument string.
cli_test::Run runCli(const std::string& args) {
  std::vector<std::string> argv;
  std::istringstream in(args);
  for (std::string a; in >> a;) argv.push_back(a);
  return cli_test::cli(argv);
}

}  // namespace

TEST_CASE("study worlds are solvable, deterministic and have free corners") {
  const StudyConfig c = tinyConfig();
  for (int size : c.sizes)
    for (int s = 0; s < c.seeds; ++s) {
      const StudyWorld a = makeStudyWorld(c, size, s), b = makeStudyWorld(c, size, s);
      REQUIRE(a.grid == b.grid);
      REQUIRE(a.grid.width() == size);
      REQUIRE(a.start == Point{0, 0});
      REQUIRE(a.goal == Point{size - 1, size - 1});
      REQUIRE(a.optimalCost == Approx(oracle::shortestCost(a.grid, a.start, a.goal)));
      REQUIRE(a.optimalCost < kInf);
    }
  REQUIRE_FALSE(makeStudyWorld(c, 20, 0).grid == makeStudyWorld(c, 20, 1).grid);
}

TEST_CASE("every run obeys what is guaranteed") {
  const StudyConfig c = tinyConfig();
  const std::vector<StudyRun> runs = runStudy(c);
  REQUIRE(runs.size() == c.sizes.size() * c.seeds * c.planners.size());
  for (const StudyRun& r : runs) {
    INFO(r.planner << " size " << r.size << " seed " << r.seedIndex);
    const StudyWorld w = makeStudyWorld(c, r.size, r.seedIndex);
    REQUIRE(r.result.reached);
    REQUIRE(r.result.expanded > 0);
    REQUIRE(r.result.searches >= 1);
    REQUIRE(r.optimalCost == Approx(w.optimalCost));
    REQUIRE(r.result.cost >= w.optimalCost - 1e-9);
    if (r.planner == "forward-astar" || r.planner == "lpa" || r.planner == "dstar-lite")
      REQUIRE(r.firstPlanCost == Approx(aStarOnInitialKnowledge(w, c)));
  }
}

TEST_CASE("summaries give the mean and a Student-t 95% interval") {
  const Summary s = summarize({1, 2, 3, 4});
  REQUIRE(s.n == 4);
  REQUIRE(s.mean == Approx(2.5));
  // sd = 1.2910, t(3) = 3.182 -> 3.182 * 1.2910 / 2
  REQUIRE(s.ci95 == Approx(3.182 * 1.2909944 / 2).epsilon(1e-4));
  REQUIRE(summarize({7}).ci95 == 0);
}

TEST_CASE("bench prints the paper's tables and a TSV of the right shape") {
  const cli_test::Run md = runCli("bench --sizes 10,20 --seeds 3");
  REQUIRE(md.code == 0);
  for (const char* heading : {"### Planning time (ms)", "### Expanded nodes", "### Trajectory cost"})
    REQUIRE(md.out.find(heading) != std::string::npos);
  REQUIRE(md.out.find("| planner | 10x10 | 20x20 |") != std::string::npos);
  REQUIRE(md.out.find("| D* Lite |") != std::string::npos);
  REQUIRE(md.out.find("Seeds: 3 per size") != std::string::npos);
  REQUIRE(md.err.find("100%") != std::string::npos);  // progress on stderr

  const cli_test::Run tsv = runCli("bench --sizes 10,20 --seeds 3 --format tsv");
  REQUIRE(tsv.code == 0);
  std::istringstream in(tsv.out);
  std::string line;
  std::getline(in, line);
  REQUIRE(line == "planner\tsize\tmetric\tmean\tci95\tn");
  std::map<std::string, int> rowsPerMetric;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string planner, size, metric;
    double mean, ci;
    int n;
    row >> planner >> size >> metric >> mean >> ci >> n;
    REQUIRE(n == 3);
    REQUIRE(ci >= 0);
    if (metric == "expanded" || metric == "cost" || metric == "searches") REQUIRE(mean > 0);
    ++rowsPerMetric[metric];
  }
  // One row per dynamic planner (bench's default set) and size.
  const int rows = static_cast<int>(dynamicPlannerIds().size()) * 2;
  for (const char* metric : {"millis", "expanded", "cost"}) REQUIRE(rowsPerMetric[metric] == rows);
}

TEST_CASE("bench --plot writes a non-blank PNG of the requested size") {
  const std::string plot = (cli_test::scratch() / "bench_plot.png").string();
  const cli_test::Run r = runCli("bench --sizes 10,20 --seeds 2 --plot " + plot + " --plot-size 640x480");
  REQUIRE(r.code == 0);
  int w = 0, h = 0;
  const std::vector<uint8_t> px = headless::readPng(plot, w, h);
  REQUIRE(w == 640);
  REQUIRE(h == 480);
  std::map<uint32_t, int> colors;
  for (size_t i = 0; i + 3 < px.size(); i += 4) ++colors[px[i] << 16 | px[i + 1] << 8 | px[i + 2]];
  REQUIRE(colors.size() > 20);              // lines, text, series colours
  REQUIRE(colors[0xFFFFFF] < w * h * 0.97);  // not just background
  REQUIRE(colors.count(0x0072B2) > 0);       // the first series' colour (Okabe-Ito blue)
}

TEST_CASE("bench rejects bad arguments with exit code 2") {
  REQUIRE(runCli("bench --sizes 10,x").code == 2);
  REQUIRE(runCli("bench --planners astar,nope").code == 2);
  REQUIRE(runCli("bench --format csv").code == 2);
  REQUIRE(runCli("bench --plot-size 10x10 --plot x.png").code == 2);
  REQUIRE(runCli("bench --help").code == 0);
}

TEST_CASE("bench --plot refuses a path it cannot write before the study runs (exit 2)") {
  const std::string missing = (cli_test::scratch() / "no_such_folder" / "p.png").string();
  struct Case {
    std::string plot;
    std::string mentions;
  };
  for (const Case& c : {Case{"/dev/full", "--plot /dev/full: exists and is not a regular file"},
                        Case{cli_test::scratch().string(), ": is a directory"},
                        Case{missing, "cannot create a file in"}}) {
    const cli_test::Run r = runCli("bench --sizes 10 --seeds 1 --plot " + c.plot);
    INFO(c.plot << ": " << r.err);
    CHECK(r.code == 2);
    CHECK_THAT(r.err, Catch::Contains(c.mentions));
    CHECK(r.err.find("bench ") == std::string::npos);  // no progress: the study did not start
    CHECK(r.out.empty());
  }
  struct stat st {};
  REQUIRE(::stat("/dev/full", &st) == 0);
  CHECK(S_ISCHR(st.st_mode));  // not replaced by a PNG
}

TEST_CASE("bench --plot on a full disk is exit 1 and keeps the earlier plot") {
  const std::filesystem::path dir = cli_test::scratch() / "plot_tmpfs";
  std::filesystem::create_directories(dir);
  if (::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") != 0) {
    WARN("skipped: mount -t tmpfs failed: " << std::strerror(errno));
    return;
  }
  struct Unmount {
    const std::filesystem::path& dir;
    ~Unmount() { ::umount(dir.c_str()); }
  } unmount{dir};
  const std::string plot = (dir / "study.png").string();
  const cli_test::Run small = runCli("bench --sizes 10 --seeds 1 --plot " + plot + " --plot-size 300x200");
  REQUIRE(small.code == 0);
  const std::string before = cli_test::slurp(plot);
  REQUIRE(before.size() > 1000);
  // A big plot of noise-free lines still needs more than the ~60 KiB left for its temporary file.
  const cli_test::Run big = runCli("bench --sizes 10,20 --seeds 1 --plot " + plot + " --plot-size 3000x3000");
  INFO(big.err);
  CHECK(big.code == 1);
  CHECK_THAT(big.err, Catch::Contains("replan-cli bench: writing " + plot + ": No space left on device"));
  CHECK_THAT(big.out, Catch::Contains("### Expanded nodes"));  // the tables were printed before the plot
  CHECK(cli_test::slurp(plot) == before);
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  CHECK(files == 1);  // no temporary file left
}

TEST_CASE("an unsatisfiable density is an UnsolvableStudyError after kMaxWorldAttempts grids") {
  StudyConfig c;
  c.density = 0.9;
  uint64_t calls = 0, last = 0;
  try {
    makeStudyWorld(c, 30, 0, [&](uint64_t failed) {
      ++calls;
      last = failed;
    });
    FAIL("a 30x30 world at density 0.9 was solvable");
  } catch (const UnsolvableStudyError& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("no solvable 30x30 world at density 0.9 in 10000 random grids"));
  }
  CHECK(calls == kMaxWorldAttempts);
  CHECK(last == kMaxWorldAttempts);
  // At the paper's density a world comes within a few attempts, each reported.
  c.density = 0.25;
  uint64_t failed = 0;
  const StudyWorld w = makeStudyWorld(c, 30, 0, [&](uint64_t n) { failed = n; });
  CHECK(w.optimalCost < kInf);
  CHECK(failed < 100);
}

TEST_CASE("bench refuses an unsatisfiable density with exit 2 before any run") {
  // Density 0.5: 10x10 worlds exist (a few percent of the grids), 60x60 ones practically not.
  StudyConfig c;
  c.density = 0.5;
  REQUIRE_NOTHROW(makeStudyWorld(c, 10, 0));
  const cli_test::Run r = runCli("bench --sizes 10,60 --seeds 2 --density 0.5");
  INFO(r.err);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("replan-cli bench: no solvable 60x60 world at density 0.5 in 10000 random grids") &&
                        Catch::Contains("use a lower --density"));
  CHECK_THAT(r.err, Catch::Contains("bench: 60x60: 2000 of 10000 random worlds unsolvable so far"));
  CHECK_THAT(r.err, !Catch::Contains("internal error"));
  CHECK_THAT(r.err, !Catch::Contains("runs, last:"));  // no navigation ran, not even for 10x10
  CHECK(r.out.empty());
}

// --- weighted terrain (bench --terrain, --cost-changes) ---------------------------

namespace {

StudyConfig terrainConfig() {
  StudyConfig c = tinyConfig();
  c.terrain = true;
  c.costChanges = 6;
  c.planners.clear();
  for (const std::string& id : dynamicPlannerIds())
    if (findPlanner(id)->runsOnTerrain()) c.planners.push_back(id);
  return c;
}

}  // namespace

TEST_CASE("terrain study worlds: seeded, walls as without terrain, blobs of costs 2..7, cost changes ahead") {
  const StudyConfig t = terrainConfig();
  StudyConfig plain = t;
  plain.terrain = false;
  plain.costChanges = 0;
  REQUIRE_FALSE(t.planners.empty());
  for (int size : t.sizes)
    for (int s = 0; s < t.seeds; ++s) {
      const StudyWorld a = makeStudyWorld(t, size, s), b = makeStudyWorld(t, size, s);
      CHECK(a.grid == b.grid);
      CHECK(a.costChanges == b.costChanges);
      const StudyWorld walls = makeStudyWorld(plain, size, s);
      size_t costly = 0;
      for (Cell c = 0; c < a.grid.cellCount(); ++c) {
        if (a.grid.blocked(c)) continue;
        REQUIRE(a.grid.cost(c) >= 1);
        REQUIRE(a.grid.cost(c) <= 7);
        costly += a.grid.cost(c) > 1;
      }
      CHECK(costly > 0);
      if (a.seed == walls.seed)  // the same wall grid got through
        for (Cell c = 0; c < a.grid.cellCount(); ++c) REQUIRE(a.grid.blocked(c) == walls.grid.blocked(c));
      CHECK(a.optimalCost == Approx(terrain_oracle::shortestCost(a.grid, a.start, a.goal)));
      REQUIRE(a.costChanges.size() == 6);
      Grid now = a.grid;
      for (size_t i = 0; i < a.costChanges.size(); ++i) {
        const WorldChange& c = a.costChanges[i];
        if (i) CHECK(c.atMove >= a.costChanges[i - 1].atMove);
        REQUIRE(c.cost.has_value());
        CHECK(*c.cost >= 1);
        CHECK(*c.cost <= 7);
        CHECK_FALSE(now.blocked(c.cell));
        CHECK(*c.cost != now.cost(c.cell));  // every change changes something
        now.setCost(c.cell, *c.cost);
      }
    }
  StudyConfig other = t;
  other.baseSeed = 2;
  CHECK_FALSE(makeStudyWorld(other, 20, 0).grid == makeStudyWorld(t, 20, 0).grid);
}

TEST_CASE("terrain study: reproducible, the cost changes happen during the runs, every run reaches the goal") {
  const StudyConfig t = terrainConfig();
  const std::vector<StudyRun> a = runStudy(t), b = runStudy(t);
  REQUIRE(a.size() == t.sizes.size() * static_cast<size_t>(t.seeds) * t.planners.size());
  uint64_t applied = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    INFO(a[i].planner << " " << a[i].size << " seed " << a[i].seedIndex);
    CHECK(a[i].result.reached);
    CHECK(a[i].result.cost == b[i].result.cost);
    CHECK(a[i].result.expanded == b[i].result.expanded);
    CHECK(a[i].costChangesApplied == b[i].costChangesApplied);
    // Exactly the changes due by the run's last move were applied.
    const StudyWorld w = makeStudyWorld(t, a[i].size, a[i].seedIndex);
    uint64_t due = 0;
    for (const WorldChange& c : w.costChanges) due += c.atMove <= a[i].result.moves;
    CHECK(a[i].costChangesApplied == due);
    applied += a[i].costChangesApplied;
  }
  // The changes are timed within the cheapest path's moves, which the runs rarely beat.
  CHECK(applied * 10 >= 9 * 6 * a.size());
}

TEST_CASE("bench --terrain --cost-changes prints the three tables for the default planners, bad options are exit 2") {
  const cli_test::Run md = runCli("bench --terrain --cost-changes 4 --sizes 10,20 --seeds 2");
  REQUIRE(md.code == 0);
  for (const char* title : {"### Planning time (ms)", "### Expanded nodes", "### Trajectory cost"})
    CHECK(md.out.find(title) != std::string::npos);
  CHECK(md.out.find("terrain blobs of costs 2,3,4,5,6,7") != std::string::npos);
  CHECK(md.out.find("4 cost changes per world during each run") != std::string::npos);
  const std::vector<std::string> defaults = dynamicPlannerIds();
  for (const PlannerInfo& p : plannerRegistry()) {
    const bool listed = md.out.find("| " + p.name + " |") != std::string::npos;
    const bool isDefault = std::find(defaults.begin(), defaults.end(), p.id) != defaults.end();
    INFO(p.id);
    CHECK(listed == isDefault);
  }
  CHECK(runCli("bench --cost-changes 3 --sizes 10 --seeds 1").code == 2);  // needs --terrain
  CHECK(runCli("bench --terrain --cost-changes -1 --sizes 10 --seeds 1").code == 2);
}
