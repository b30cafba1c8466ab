// The planner descriptors: every registered planner is fully described, and
// what it does matches what its descriptor says. Loops over the registry, so
// a new planner is checked without editing this file.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "random_worlds.h"
#include "replan/navigator.h"
#include "replan/registry.h"
#include "test_scale.h"

using namespace replan;

namespace {
// Every step kind a planner produced, searching alone and inside the Navigator.
std::set<StepKind> stepsSeen(const PlannerInfo& info) {
  std::set<StepKind> seen;
  const auto worlds = test_worlds::randomWorlds(test_scale::scaled(40), 91, {2, 16, 0.0, 0.4});
  for (const auto& w : worlds) {
    if (!info.supports(w.grid.connectivity())) continue;
    auto planner = info.make();
    planner->setRecordEvents(true);
    SearchOptions o;
    o.maxExpansions = 5000;
    planner->reset({&w.grid, w.start, w.goal, o});
    planner->run();
    for (const Event& e : planner->events()) seen.insert(stepKindOf(e.type));
    if (w.start == w.goal) continue;
    // Unknown world: the agent moves and senses differences.
    auto navPlanner = info.make();
    navPlanner->setRecordEvents(true);
    Navigator nav(w.grid, w.start, w.goal, *navPlanner, o);
    const uint64_t before = nav.moves();
    bool changed = false;
    while (!nav.done()) {
      const NavPhase phase = nav.step();
      for (const Event& e : navPlanner->takeEvents()) seen.insert(stepKindOf(e.type));
      if (phase == NavPhase::Planning && nav.moves() > 0) changed = true;
    }
    if (nav.moves() > before) seen.insert(StepKind::Moved);
    if (changed) seen.insert(StepKind::WorldChanged);
  }
  return seen;
}
}  // namespace

TEST_CASE("every planner has an id, a name, a summary and a factory that builds it") {
  std::set<std::string> ids;
  REQUIRE(plannerRegistry().size() >= 9);
  for (const PlannerInfo& info : plannerRegistry()) {
    INFO(info.id);
    REQUIRE(!info.id.empty());
    REQUIRE(ids.insert(info.id).second);
    REQUIRE(!info.name.empty());
    REQUIRE(!info.summary.empty());
    REQUIRE(findPlanner(info.id) == &info);
    auto p = info.make();
    REQUIRE(p != nullptr);
    REQUIRE(p->id() == info.id);
    REQUIRE(describe(*p) == &info);
    REQUIRE(p->incremental() == info.has(kCapIncremental));
    REQUIRE(p->hasRhs() == info.has(kCapHasRhs));
    if (info.optimality == Optimality::Bounded) {
      bool named = false;
      for (const ParamSpec& s : info.params) named = named || s.id == info.optimalityBound;
      REQUIRE(named);
    } else {
      REQUIRE(info.optimalityBound.empty());
    }
  }
}

TEST_CASE("every parameter's default is what SearchOptions holds, and set/get round-trip") {
  for (const PlannerInfo& info : plannerRegistry())
    for (const ParamSpec& spec : info.params) {
      INFO(info.id << " " << spec.id);
      REQUIRE(spec.set != nullptr);
      REQUIRE(spec.get != nullptr);
      REQUIRE(!spec.help.empty());
      REQUIRE(spec.min <= spec.defaultValue);
      REQUIRE(spec.defaultValue <= spec.max);
      // Clients that leave a parameter alone get the descriptor's default.
      REQUIRE(spec.get(SearchOptions{}) == spec.defaultValue);
      for (double v : {spec.min, spec.max, spec.integer ? std::floor((spec.min + spec.max) / 2) : (spec.min + spec.max) / 2}) {
        SearchOptions o;
        spec.set(o, v);
        REQUIRE(spec.get(o) == v);
        SearchOptions viaId;
        REQUIRE(setParam(viaId, spec.id, v));
        REQUIRE(spec.get(viaId) == v);
      }
    }
  SearchOptions o;
  REQUIRE_FALSE(setParam(o, "no-such-parameter", 1));
}

TEST_CASE("every planner has pseudo-code with a line for the start, expansions, the outcome and agent moves") {
  for (const PlannerInfo& info : plannerRegistry()) {
    INFO(info.id);
    const PseudoCode& code = info.pseudo;
    REQUIRE(!code.title.empty());
    REQUIRE(code.lines.size() > 5);
    for (StepKind k : {StepKind::SearchStarted, StepKind::Expanded, StepKind::PathFound, StepKind::NoPath,
                       StepKind::Moved, StepKind::WorldChanged}) {
      INFO("step kind " << static_cast<int>(k));
      REQUIRE(code.line(k) >= 0);
    }
    for (int line : code.lineFor) REQUIRE(line < static_cast<int>(code.lines.size()));
  }
}

TEST_CASE("every event a planner emits maps to a line of its pseudo-code") {
  for (const PlannerInfo& info : plannerRegistry()) {
    INFO(info.id);
    const std::set<StepKind> seen = stepsSeen(info);
    REQUIRE(seen.count(StepKind::Expanded) == 1);
    REQUIRE(seen.count(StepKind::Moved) == 1);
    for (StepKind k : seen) {
      INFO("step kind " << static_cast<int>(k) << " seen but mapped to no line");
      REQUIRE(info.pseudo.line(k) >= 0);
    }
  }
}

TEST_CASE("the listing defaults name registered planners") {
  REQUIRE(findPlanner(defaultPlanner().id) != nullptr);
  REQUIRE(findPlanner(studyBaseline().id) != nullptr);
  REQUIRE(findPlanner(demoPlanner().id) != nullptr);
  for (const std::string& id : defaultComparePlanners()) REQUIRE(findPlanner(id) != nullptr);
  for (const std::string& id : dynamicPlannerIds()) REQUIRE(findPlanner(id)->kind == PlannerKind::Dynamic);
}

// The clients read descriptors only: no source file of the GUI, the CLI or the
// renderer names a planner id (benchmarks in app/bench name what they measure).
TEST_CASE("no source in app/ or render/ names a planner id") {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(REPLAN_ASSETS_DIR).parent_path();
  size_t files = 0;
  for (const char* dir : {"app", "render"})
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      const fs::path& p = entry.path();
      if (!entry.is_regular_file() || (p.extension() != ".cpp" && p.extension() != ".h")) continue;
      if (p.string().find("/app/bench/") != std::string::npos) continue;
      std::ifstream in(p);
      std::stringstream text;
      text << in.rdbuf();
      ++files;
      for (const PlannerInfo& info : plannerRegistry()) {
        INFO(p.string() << " names \"" << info.id << "\"");
        REQUIRE(text.str().find("\"" + info.id + "\"") == std::string::npos);
      }
    }
  REQUIRE(files > 20);
}

// Issue 12: every planner plans on weighted terrain, keeping its promise
// (kCapTerrain) or choosing as if every move cost the same (kCapCostBlind), so
// the CLI, the GUI and lessons accept any planner with --costs. A planner
// that cannot do either needs a refusal in those clients first.
TEST_CASE("every planner runs on weighted terrain, with exactly one of the two terrain capabilities") {
  for (const PlannerInfo& info : plannerRegistry()) {
    INFO(info.id);
    CHECK(info.has(kCapTerrain) != info.has(kCapCostBlind));
  }
}
