// ARA*: every episode's solution costs at most its epsilon x the shortest and
// is a valid path; epsilons fall to 1, where the cost is optimal; costs never
// rise; later episodes reuse the earlier ones' g values (fewer expansions
// than fresh weighted A* searches at the same epsilons); `solve` improves to
// optimal unless --first.
#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "oracle.h"
#include "random_worlds.h"
#include "replan/map_io.h"
#include "replan/navigator.h"
#include "replan/registry.h"
#include "run_cli.h"
#include "test_scale.h"

using namespace replan;

namespace {

std::unique_ptr<Planner> make(const std::string& id) {
  std::unique_ptr<Planner> p = makePlanner(id);
  REQUIRE(p != nullptr);
  p->setRecordEvents(true);
  return p;
}

SearchOptions schedule(double epsilon, double step) {
  SearchOptions o;
  REQUIRE(setParam(o, "epsilon", epsilon));
  REQUIRE(setParam(o, "epsilon-step", step));
  return o;
}

std::string describe(const test_worlds::World& w) {
  return std::to_string(w.grid.width()) + "x" + std::to_string(w.grid.height()) + " " +
         std::to_string(int(w.grid.connectivity())) + "-connected, start (" + std::to_string(w.start.x) + "," +
         std::to_string(w.start.y) + ") goal (" + std::to_string(w.goal.x) + "," + std::to_string(w.goal.y) + ")";
}

size_t countOf(const std::vector<Event>& events, EventType t) {
  size_t n = 0;
  for (const Event& e : events) n += e.type == t;
  return n;
}

std::vector<Cell> expandedCells(const std::vector<Event>& events) {
  std::vector<Cell> out;
  for (const Event& e : events)
    if (e.type == EventType::Expanded) out.push_back(e.cell);
  return out;
}

// The epsilons the schedule visits: e, e - step, ..., 1.
std::vector<double> epsilons(double e, double step) {
  std::vector<double> out{e};
  while (out.back() > 1.0) {
    const double next = out.back() - step;
    out.push_back(next < 1.0 + 1e-9 ? 1.0 : next);
  }
  return out;
}

const std::vector<std::pair<double, double>> kSchedules = {{2.5, 0.5}, {3.0, 1.0}, {1.7, 0.35}, {5.0, 2.0}, {1.0, 0.5}};

// One episode's outcome.
struct Episode {
  double epsilon;   // of its SolutionImproved event
  double cost;      // pathCost() after it
  uint64_t expanded;
};

// Runs every episode until improvable() is false, checking each one.
std::vector<Episode> solveAll(Planner& p, const test_worlds::World& w, double optimal) {
  std::vector<Episode> out;
  double lastEpsilon = kInf, lastCost = kInf;
  uint64_t expandedBefore = 0;
  for (int episode = 0;; ++episode) {
    INFO("episode " << episode);
    REQUIRE(episode < 100);
    REQUIRE(p.run() == Status::Found);
    const std::vector<Event> events = p.takeEvents();
    REQUIRE(countOf(events, EventType::SearchStarted) == 1);
    REQUIRE(countOf(events, EventType::PathFound) == 1);
    REQUIRE(countOf(events, EventType::NoPath) == 0);
    double cost = 0;
    REQUIRE(oracle::validPath(w.grid, p.path(), w.start, w.goal, &cost));
    REQUIRE(p.pathCost() == Approx(cost).margin(1e-9));
    REQUIRE(cost >= optimal - 1e-9);
    REQUIRE(cost <= lastCost + 1e-9);  // never worse than the episode before
    double epsilon = lastEpsilon;
    for (const Event& e : events)
      if (e.type == EventType::SolutionImproved) {
        REQUIRE(e.h < lastEpsilon);  // a lower bound (every episode lowers epsilon)
        REQUIRE(e.h >= 1.0);
        REQUIRE(e.g == Approx(cost).margin(1e-9));
        REQUIRE(e.g <= e.h * optimal + 1e-9);
        epsilon = e.h;
      }
    REQUIRE(epsilon < lastEpsilon);  // every episode published at a lower epsilon
    REQUIRE(cost <= epsilon * optimal + 1e-9);
    out.push_back({epsilon, cost, p.stats().expanded - expandedBefore});
    expandedBefore = p.stats().expanded;
    lastEpsilon = epsilon;
    lastCost = cost;
    if (!p.improvable()) break;
    p.replan();
  }
  REQUIRE(out.back().epsilon == 1.0);
  REQUIRE(out.back().cost == Approx(optimal).margin(1e-9));
  REQUIRE(p.stats().searches == out.size());
  return out;
}

}  // namespace

TEST_CASE("ara-star: the descriptor is a static anytime planner bounded by epsilon") {
  const PlannerInfo* info = findPlanner("ara-star");
  REQUIRE(info != nullptr);
  CHECK(info->kind == PlannerKind::Static);
  CHECK(info->optimality == Optimality::Bounded);
  CHECK(info->optimalityBound == "epsilon");
  CHECK(info->capabilities == (kCapAnytime | kCapTerrain));
  REQUIRE(info->params.size() == 2);
  CHECK(info->params[0].id == "epsilon");
  CHECK(info->params[0].defaultValue == 2.5);
  CHECK(info->params[1].id == "epsilon-step");
  CHECK(info->params[1].defaultValue == 0.5);
  for (StepKind k : {StepKind::SolutionImproved, StepKind::Generated, StepKind::PathFound, StepKind::NoPath})
    CHECK(info->pseudo.line(k) >= 0);
}

TEST_CASE("ara-star: every solution is valid and within its epsilon, epsilons fall to 1, which is optimal") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(300), 7301, {1, 40, 0.0, 0.4});
  auto p = make("ara-star");
  for (auto [epsilon, step] : kSchedules) {
    INFO("epsilon " << epsilon << " step " << step);
    const std::vector<double> expected = epsilons(epsilon, step);
    int solved = 0, improvedCost = 0, eight = 0;
    for (const auto& w : worlds) {
      const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
      if (std::isinf(optimal)) continue;
      INFO(describe(w));
      p->reset({&w.grid, w.start, w.goal, schedule(epsilon, step)});
      const std::vector<Episode> episodes = solveAll(*p, w, optimal);
      REQUIRE(episodes.size() == expected.size());
      for (size_t k = 0; k < episodes.size(); ++k) REQUIRE(episodes[k].epsilon == Approx(expected[k]).margin(1e-9));
      ++solved;
      improvedCost += episodes.back().cost < episodes.front().cost - 1e-9;
      eight += w.grid.connectivity() == Connectivity::Eight;
    }
    REQUIRE(solved > static_cast<int>(worlds.size()) / 2);
    REQUIRE(eight > solved / 4);
    if (epsilon > 1.0) REQUIRE(improvedCost > 0);  // the later episodes really improve something
  }
}

TEST_CASE("ara-star: later episodes reuse work: fewer expansions than fresh weighted A* at the same epsilons") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(200), 7302, {20, 60, 0.0, 0.35});
  auto ara = make("ara-star");
  auto wastar = make("wastar");
  for (auto [epsilon, step] : kSchedules) {
    if (epsilon == 1.0) continue;
    INFO("epsilon " << epsilon << " step " << step);
    uint64_t araTotal = 0, freshTotal = 0;
    for (const auto& w : worlds) {
      const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
      if (std::isinf(optimal)) continue;
      INFO(describe(w));
      ara->reset({&w.grid, w.start, w.goal, schedule(epsilon, step)});
      for (const Episode& e : solveAll(*ara, w, optimal)) {
        araTotal += e.expanded;
        SearchOptions o;
        REQUIRE(setParam(o, "weight", e.epsilon));
        wastar->reset({&w.grid, w.start, w.goal, o});
        REQUIRE(wastar->run() == Status::Found);
        freshTotal += wastar->stats().expanded;
      }
    }
    INFO("ARA* " << araTotal << " expansions, fresh searches " << freshTotal);
    REQUIRE(freshTotal > 0);
    REQUIRE(araTotal * 5 < freshTotal * 4);  // measured: about 0.45-0.6
  }
}

TEST_CASE("ara-star: the first episode expands what weighted A* expands, and A* at epsilon 1") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(200), 7303, {1, 40, 0.0, 0.4});
  auto ara = make("ara-star");
  auto wastar = make("wastar");
  for (double epsilon : {1.0, 1.5, 2.5, 4.0}) {
    for (const auto& w : worlds) {
      INFO("epsilon " << epsilon << " on " << describe(w));
      SearchOptions o = schedule(epsilon, 0.5);
      o.weight = epsilon;
      ara->reset({&w.grid, w.start, w.goal, o});
      wastar->reset({&w.grid, w.start, w.goal, o});
      REQUIRE(ara->run() == wastar->run());
      REQUIRE(expandedCells(ara->events()) == expandedCells(wastar->events()));
      // A closed cell reached more cheaply gives ARA* a parent weighted A* ignores.
      REQUIRE(ara->pathCost() <= wastar->pathCost() + 1e-9);
    }
  }
}

TEST_CASE("ara-star: cells closed this episode whose g falls wait in INCONS, then open the next episode") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(200), 7304, {20, 60, 0.1, 0.4});
  auto p = make("ara-star");
  size_t inconsistent = 0;
  for (const auto& w : worlds) {
    INFO(describe(w));
    p->reset({&w.grid, w.start, w.goal, schedule(2.0, 1.0)});
    if (p->run() != Status::Found || !p->improvable()) continue;
    std::vector<Cell> incons;
    for (Cell c = 0; c < w.grid.cellCount(); ++c) {
      const CellView v = p->cellView(c);
      if (!(v.flags & kInconsistent)) continue;
      REQUIRE(v.flags & kClosed);
      REQUIRE(!(v.flags & kOpen));
      REQUIRE(v.g < kInf);
      incons.push_back(c);
    }
    inconsistent += incons.size();
    p->replan();
    for (Cell c : incons) REQUIRE(p->cellFlags(c) & kOpen);  // OPEN u INCONS, before any expansion
    for (Cell c = 0; c < w.grid.cellCount(); ++c) REQUIRE(!(p->cellFlags(c) & kInconsistent));
  }
  REQUIRE(inconsistent > 0);
}

TEST_CASE("ara-star: an unreachable goal gives NoPath, and nothing to improve") {
  Grid g(9, 7, Connectivity::Eight);
  for (int y = 0; y < 7; ++y) g.setBlocked(Point{4, y}, true);
  auto p = make("ara-star");
  p->reset({&g, {0, 3}, {8, 3}, {}});
  REQUIRE(p->run() == Status::NoPath);
  REQUIRE(p->path().empty());
  REQUIRE(!p->improvable());
  REQUIRE(countOf(p->events(), EventType::NoPath) == 1);
  REQUIRE(countOf(p->events(), EventType::SolutionImproved) == 0);
  REQUIRE(p->stats().expanded > 0);
  p->replan();
  REQUIRE(p->run() == Status::NoPath);
  REQUIRE(p->stats().searches == 2);
  REQUIRE(p->liveText() == "epsilon 2.5");  // no solution: epsilon not lowered
}

TEST_CASE("ara-star: step() until done and run() give the same episodes, events and cells") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(150), 7305, {1, 30, 0.0, 0.35});
  auto stepped = make("ara-star"), ran = make("ara-star");
  for (size_t i = 0; i < worlds.size(); ++i) {
    const auto& w = worlds[i];
    INFO("world " << i << " " << describe(w));
    SearchOptions o = schedule(2.0 + 0.5 * static_cast<double>(i % 3), 0.25 + 0.25 * static_cast<double>(i % 2));
    if (i % 3 == 1) o.tieBreak = TieBreak::SmallerG;
    stepped->reset({&w.grid, w.start, w.goal, o});
    ran->reset({&w.grid, w.start, w.goal, o});
    for (int episode = 0; episode < 20; ++episode) {
      for (int guard = 0; !isDone(stepped->status()); ++guard) {
        REQUIRE(guard < 100000);
        const uint64_t before = stepped->stats().expanded;
        stepped->step();
        REQUIRE(stepped->stats().expanded == before + 1);
      }
      ran->run();
      REQUIRE(stepped->status() == ran->status());
      REQUIRE(stepped->path() == ran->path());
      REQUIRE(stepped->stats() == ran->stats());
      REQUIRE(stepped->liveText() == ran->liveText());
      REQUIRE(stepped->events().size() == ran->events().size());
      for (size_t k = 0; k < ran->events().size(); ++k) {
        const Event &a = stepped->events()[k], &b = ran->events()[k];
        REQUIRE((a.type == b.type && a.cell == b.cell && a.g == b.g && a.h == b.h));
      }
      for (Cell c = 0; c < w.grid.cellCount(); ++c) {
        const CellView a = stepped->cellView(c), b = ran->cellView(c);
        REQUIRE((a.g == b.g && a.h == b.h && a.flags == b.flags));
      }
      if (!ran->improvable()) break;
      stepped->replan();
      ran->replan();
    }
  }
}

TEST_CASE("ara-star: after the start moves, replan searches afresh from it at the next epsilon") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(150), 7306, {5, 40, 0.0, 0.3});
  auto p = make("ara-star"), fresh = make("ara-star");
  int moved = 0;
  for (const auto& w : worlds) {
    INFO(describe(w));
    p->reset({&w.grid, w.start, w.goal, schedule(3.0, 0.5)});
    if (p->run() != Status::Found || p->path().size() < 2) continue;
    const Point next = w.grid.point(p->path()[1]);
    p->takeEvents();
    p->moveStart(next);
    p->replan();
    REQUIRE(p->run() == Status::Found);
    REQUIRE(p->liveText().rfind("epsilon 2.5", 0) == 0);
    // The same as a first episode at 2.5 from there.
    fresh->reset({&w.grid, next, w.goal, schedule(2.5, 0.5)});
    fresh->run();
    REQUIRE(p->path() == fresh->path());
    const std::vector<Event> events = p->takeEvents();
    REQUIRE(expandedCells(events) == expandedCells(fresh->events()));
    REQUIRE(countOf(events, EventType::SolutionImproved) == 1);  // a first solution of the new problem
    const double optimal = oracle::shortestCost(w.grid, next, w.goal);
    REQUIRE(p->pathCost() <= 2.5 * optimal + 1e-9);
    ++moved;
  }
  REQUIRE(moved > static_cast<int>(worlds.size()) / 2);
}

TEST_CASE("ara-star: after a cell changes, replan searches afresh on the new grid, a no-op change reuses") {
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(150), 7308, {5, 40, 0.0, 0.3});
  auto p = make("ara-star"), fresh = make("ara-star");
  int changed = 0;
  for (auto w : worlds) {
    INFO(describe(w));
    p->reset({&w.grid, w.start, w.goal, schedule(3.0, 1.0)});
    if (p->run() != Status::Found || p->path().size() < 3) continue;
    // Telling it of a cell that did not change is no change: the next episode reuses.
    const Cell same = p->path()[1];
    p->cellsChanged(std::span<const Cell>(&same, 1));
    p->replan();
    p->run();
    REQUIRE(p->liveText().rfind("epsilon 2.0", 0) == 0);
    const uint64_t reused = p->stats().expanded;
    fresh->reset({&w.grid, w.start, w.goal, schedule(3.0, 1.0)});
    fresh->run();
    fresh->replan();  // told nothing
    fresh->run();
    REQUIRE(p->stats() == fresh->stats());
    REQUIRE(p->path() == fresh->path());
    // A wall on the path: afresh at the next epsilon, on the new grid.
    const Cell wall = p->path()[p->path().size() / 2];
    w.grid.setBlocked(wall, true);
    p->takeEvents();
    p->cellsChanged(std::span<const Cell>(&wall, 1));
    p->replan();
    const Status s = p->run();
    fresh->reset({&w.grid, w.start, w.goal, schedule(1.0, 1.0)});
    REQUIRE(s == fresh->run());
    REQUIRE(p->stats().expanded - reused == fresh->stats().expanded);
    REQUIRE(p->path() == fresh->path());
    if (s == Status::Found) {
      REQUIRE(oracle::validPath(w.grid, p->path(), w.start, w.goal));
      REQUIRE(p->pathCost() == Approx(oracle::shortestCost(w.grid, w.start, w.goal)).margin(1e-9));
    }
    ++changed;
  }
  REQUIRE(changed > static_cast<int>(worlds.size()) / 2);
}

TEST_CASE("ara-star: an agent's plan improves after every move until epsilon is 1") {
  // Known world: nothing is sensed, so every search after the first is the
  // Navigator's anytime replan after a move (afresh, at the next epsilon).
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(100), 7307, {5, 40, 0.0, 0.3});
  int walked = 0;
  for (const auto& w : worlds) {
    const double optimal = oracle::shortestCost(w.grid, w.start, w.goal);
    if (std::isinf(optimal) || w.start == w.goal) continue;
    INFO(describe(w));
    auto p = make("ara-star");
    NavigatorOptions known;
    known.knownWorld = true;
    Navigator nav(w.grid, w.start, w.goal, *p, schedule(2.5, 0.5), known);
    const NavigationResult r = nav.run();
    REQUIRE(r.reached);
    REQUIRE(r.cost <= 2.5 * optimal + 1e-9);
    REQUIRE(r.searches == 1 + std::min<uint64_t>(r.moves - 1, 3));  // 2.5, 2.0, 1.5, 1.0
    if (r.moves > 3) {
      REQUIRE(p->liveText() == "epsilon 1.0, path optimal");
      ++walked;
    }
  }
  REQUIRE(walked > static_cast<int>(worlds.size()) / 5);
}

TEST_CASE("ara-star: live text names epsilon and the bound of the solution") {
  Grid g(30, 20, Connectivity::Eight);
  auto p = make("ara-star");
  REQUIRE(p->liveText().empty());
  p->reset({&g, {0, 0}, {29, 19}, schedule(2.0, 0.5)});
  REQUIRE(p->liveText() == "epsilon 2.0");
  p->run();
  REQUIRE(p->liveText() == "epsilon 2.0, path within 2.0 x optimal");
  p->replan();
  p->run();
  REQUIRE(p->liveText() == "epsilon 1.5, path within 1.5 x optimal");
  p->replan();
  p->run();
  REQUIRE(p->liveText() == "epsilon 1.0, path optimal");
  REQUIRE(!p->improvable());
  // Nothing left to improve: one more episode keeps the solution and publishes no improvement.
  p->takeEvents();
  const uint64_t expanded = p->stats().expanded;
  p->replan();
  REQUIRE(p->status() == Status::Found);
  REQUIRE(p->stats().expanded == expanded);  // g(goal) <= every f in OPEN already
  REQUIRE(countOf(p->events(), EventType::PathFound) == 1);
  REQUIRE(countOf(p->events(), EventType::SolutionImproved) == 0);
  REQUIRE(p->stats().searches == 4);
}

namespace {
std::vector<std::vector<std::string>> rowsOf(const std::string& out) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string s; std::getline(fields, s, '\t');) f.push_back(s);
    rows.push_back(f);
  }
  return rows;
}
}  // namespace

TEST_CASE("ara-star: cli solve improves to the optimal costs, --first reports the bounded first ones") {
  const std::string maps = std::string(REPLAN_ASSETS_DIR) + "/maps/";
  const auto scen = loadScenario(maps + "den520d.map.scen");
  const std::vector<std::string> args = {"solve", "--map", maps + "den520d.map", "--scen", maps + "den520d.map.scen",
                                         "--planner", "ara-star"};
  std::vector<std::string> firstArgs = args;
  firstArgs.push_back("--first");
  const cli_test::Run all = cli_test::cli(args), first = cli_test::cli(firstArgs);
  INFO(all.err << first.err);
  REQUIRE(all.code == 0);
  REQUIRE(first.code == 0);
  const auto a = rowsOf(all.out), f = rowsOf(first.out);
  REQUIRE(a.size() == scen.size() + 1);
  REQUIRE(f.size() == scen.size() + 1);
  int longer = 0;
  for (size_t i = 0; i < scen.size(); ++i) {
    INFO("row " << i);
    REQUIRE(a[i + 1].size() == 6);
    REQUIRE(f[i + 1].size() == 6);
    const double optimal = scen[i].optimal, costAll = std::stod(a[i + 1][4]), costFirst = std::stod(f[i + 1][4]);
    CHECK(std::abs(costAll - optimal) < 1e-4);
    CHECK(costFirst >= optimal - 1e-4);
    CHECK(costFirst <= 2.5 * optimal + 1e-4);
    CHECK(std::stoull(f[i + 1][2]) <= std::stoull(a[i + 1][2]));  // the first episode is part of the whole run
    longer += costFirst > optimal + 1e-4;
  }
  CHECK(longer > static_cast<int>(scen.size()) / 4);
}
