// session::RunSpec: its text form reads back as the same spec (random specs:
// maps with terrain, panes with every planner's parameters, changes,
// captions, pauses) and writes again to the same text; every shipped lesson
// survives the trip and plays the same; a map too large is refused.
#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

#include "replan/generators.h"
#include "replan/session/playback.h"
#include "replan/session/run_spec.h"
#include "test_scale.h"

using namespace replan;
using session::PaneSpec;
using session::RunSpec;

namespace {

Point freeCell(const Grid& g, Rng& rng) {
  for (;;) {
    const Point p{rng.below(g.width()), rng.below(g.height())};
    if (!g.blocked(p)) return p;
  }
}

RunSpec randomSpec(Rng& rng) {
  RunSpec s;
  const Connectivity conn = rng.below(2) ? Connectivity::Eight : Connectivity::Four;
  Grid g(2 + rng.below(30), 1 + rng.below(20), conn);
  const bool terrain = rng.below(2) == 0;
  for (Cell c = 0; c < g.cellCount(); ++c) {
    const int r = rng.below(10);
    if (r < 2) g.setCost(c, 0);
    else if (terrain && r < 5) g.setCost(c, static_cast<uint8_t>(1 + rng.below(rng.below(2) ? 255 : 4)));
  }
  s.start = {0, 0};
  s.goal = {g.width() - 1, g.height() - 1};
  g.setCost(g.index(s.start), 1);
  g.setCost(g.index(s.goal), 1);
  s.world = g;
  if (terrain) s.letters = lettersForGrid(g);
  if (rng.below(2)) s.title = "Run \"" + std::to_string(rng.next() % 1000) + "\" \\ title";
  s.navigation.knownWorld = rng.below(2);
  s.navigation.sensorRadius = 1 + rng.below(5);
  s.navigation.replan = rng.below(2) ? NavigatorOptions::Replan::EveryChange : NavigatorOptions::Replan::WhenInvalidated;
  s.navigation.maxMoves = rng.below(2) ? 0 : 1 + rng.next() % 100000;
  s.speed = rng.below(2) ? 1.0 + rng.uniform() * 500 : static_cast<double>(1 + rng.below(60));
  s.playBy = rng.below(2) ? LessonMoment::Move : LessonMoment::Step;
  const int panes = 1 + rng.below(4);
  std::vector<const PlannerInfo*> usable;
  for (const PlannerInfo& p : plannerRegistry())
    if (p.supports(conn)) usable.push_back(&p);
  for (int i = 0; i < panes; ++i) {
    PaneSpec p{usable[static_cast<size_t>(rng.below(static_cast<int>(usable.size())))]->id, {}};
    for (const ParamSpec& spec : p.info()->params) {
      double v = spec.min + rng.uniform() * (std::min(spec.max, spec.min + 1000.0) - spec.min);
      if (spec.integer) v = std::floor(v);
      spec.set(p.search, v);
    }
    p.search.tieBreak = rng.below(2) ? TieBreak::LargerG : TieBreak::SmallerG;
    if (rng.below(2)) p.search.heuristic = static_cast<Heuristic>(rng.below(5));
    if (rng.below(2)) p.search.order = NeighborOrder::parse("DRUL");
    s.panes.push_back(p);
  }
  const int events = rng.below(12);
  for (int k = 0; k < events; ++k) {
    LessonEvent e;
    e.kind = static_cast<LessonEvent::Kind>(rng.below(3));
    e.moment = rng.below(2) ? LessonMoment::Move : LessonMoment::Step;
    e.at = static_cast<uint64_t>(rng.below(50));
    e.line = 0;
    if (e.kind == LessonEvent::Kind::Change) {
      const int n = 1 + rng.below(4);
      for (int c = 0; c < n; ++c) {
        WorldChange w;
        w.atMove = e.moment == LessonMoment::Move ? e.at : 0;
        w.cell = freeCell(g, rng);
        if (w.cell == s.goal || w.cell == s.start) w.cell = {g.width() / 2, 0};
        const int kind = rng.below(3);
        if (kind == 2) w.cost = static_cast<uint8_t>(rng.below(256));
        w.blocked = kind == 0 || (w.cost && *w.cost == 0);
        if (w.blocked && (w.cell == s.goal || w.cell == s.start)) w.blocked = false, w.cost.reset();
        e.changes.push_back(w);
      }
    } else if (e.kind == LessonEvent::Kind::Caption || rng.below(2)) {
      e.text = rng.below(2) ? "{pane1.expanded} \"quoted\" {{braces}}" : "text " + std::to_string(k);
    }
    s.timeline.push_back(e);
  }
  // The timeline's order: by moment, then at; events made in code keep theirs.
  std::stable_sort(s.timeline.begin(), s.timeline.end(), [](const LessonEvent& a, const LessonEvent& b) {
    return a.moment != b.moment ? a.moment < b.moment : a.at < b.at;
  });
  return s;
}

RunSpec readBack(const std::string& text) {
  std::istringstream in(text);
  return session::readRunSpec(in, "spec.run");
}

}  // namespace

TEST_CASE("a RunSpec's text reads back as the same spec and writes again to the same text", "[session]") {
  Rng rng(0x5eed1234abcdULL);
  const int n = test_scale::scaled(300);
  for (int i = 0; i < n; ++i) {
    const RunSpec spec = randomSpec(rng);
    const std::string text = session::runSpecText(spec);
    INFO("case " << i << "\n" << text);
    RunSpec back;
    REQUIRE_NOTHROW(back = readBack(text));
    CHECK(session::sameSpec(spec, back));
    CHECK(session::runSpecText(back) == text);
  }
}

TEST_CASE("sameSpec sees a changed field", "[session]") {
  Rng rng(99);
  const RunSpec spec = randomSpec(rng);
  const std::vector<std::function<void(RunSpec&)>> edits = {
      [](RunSpec& s) { s.world.setCost(s.world.index(s.goal), 0); },
      [](RunSpec& s) { s.navigation.sensorRadius += 1; },
      [](RunSpec& s) { s.panes[0].search.tieBreak = s.panes[0].search.tieBreak == TieBreak::LargerG ? TieBreak::SmallerG : TieBreak::LargerG; },
      [](RunSpec& s) { s.speed += 1; },
      [](RunSpec& s) { s.title += "!"; },
      [](RunSpec& s) { s.timeline.push_back(LessonEvent{}); },
  };
  for (size_t k = 0; k < edits.size(); ++k) {
    RunSpec other = spec;
    edits[k](other);
    INFO("edit " << k);
    CHECK_FALSE(session::sameSpec(spec, other));
  }
  RunSpec lines = spec;
  for (LessonEvent& e : lines.timeline) e.line += 7;  // source lines are not compared
  CHECK(session::sameSpec(spec, lines));
}

TEST_CASE("every shipped lesson survives the text form and plays the same", "[session][lesson]") {
  for (const auto& entry : std::filesystem::directory_iterator(REPLAN_ASSETS_DIR "/lessons")) {
    if (entry.path().extension() != ".lesson") continue;
    INFO(entry.path().filename().string());
    const RunSpec spec = session::loadRunSpec(entry.path().string());
    const RunSpec back = readBack(session::runSpecText(spec));
    REQUIRE(session::sameSpec(spec, back));
    session::Playback a(spec), b(back);
    while (a.stepOnce()) {
      REQUIRE(b.stepOnce());
      REQUIRE(a.caption() == b.caption());
      REQUIRE(a.paused() == b.paused());
      for (size_t i = 0; i < a.paneCount(); ++i)
        REQUIRE(a.session(i)->counters().expansions == b.session(i)->counters().expansions);
    }
    CHECK(b.finished());
  }
}

TEST_CASE("a map too large for a run file is refused with the reason", "[session]") {
  const RunSpec spec = RunSpec::plain(Grid(4100, 2), {0, 0}, {1, 0}, {{"astar", {}}});
  try {
    session::runSpecText(spec);
    FAIL("written");
  } catch (const GridError& e) {
    CHECK(std::string(e.what()).find("too large for a run file") != std::string::npos);
  }
}
