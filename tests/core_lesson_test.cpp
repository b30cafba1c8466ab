// Lesson files (replan/lesson.h): good lessons, every kind of bad input with
// its file:line message, relative paths, the cursor, and every shipped lesson.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "replan/lesson.h"
#include "replan/map_io.h"
#include "replan/navigator.h"
#include "replan/registry.h"
#include "run_cli.h"

using namespace replan;
namespace fs = std::filesystem;

namespace {

Lesson parse(const std::string& text, const std::string& baseDir = "", bool allowFiles = true) {
  std::istringstream in(text);
  return readLesson(in, "t.lesson", baseDir, allowFiles);
}

// The MapError message for `text`, or "" if it parses.
std::string errorOf(const std::string& text, const std::string& baseDir = "") {
  try {
    parse(text, baseDir);
  } catch (const MapError& e) {
    return e.what();
  }
  return "";
}

// A valid lesson: a 6x3 inline map (lines 2-5), one pane (line 8).
const std::string kHead =
    "title = \"t\"\n"              // 1
    "map_ascii = '''\n"            // 2
    "......\n"                     // 3
    "..@...\n"                     // 4
    "......\n"                     // 5
    "'''\n"                        // 6
    "start = [0, 1]\ngoal = [5, 1]\n";  // 7, 8
const std::string kPane = "[[pane]]\nplanner = \"dstar-lite\"\n";

struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("replan-lesson-test-" + std::to_string(::getpid()));
    fs::create_directories(path / "maps");
  }
  ~TempDir() { fs::remove_all(path); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path / name) << text; }
};

}  // namespace

TEST_CASE("lesson: a complete inline lesson parses into map, panes, options and a sorted timeline") {
  const Lesson l = parse(kHead +
                         "world = \"known\"\nsensor = 2\nconnectivity = 4\ntie_break = \"smaller-g\"\n"
                         "speed = 7.5\nreplan = \"every-change\"\nmax_moves = 90\nplay_by = \"move\"\n"
                         "[[pane]]\nplanner = \"rtaa\"\nlookahead = 3\n"
                         "[[pane]]\nplanner = \"astar\"\ntie_break = \"larger-g\"\nheuristic = \"zero\"\n"
                         "[[pause]]\nat_move = 2\ntext = \"look\"\n"
                         "[[change]]\nat_move = 2\ndo = [\"block 3,1\", \"free 2,1\"]\n"
                         "[[caption]]\nat_step = 0\ntext = \"hello\"\n"
                         "[[change]]\nat_move = 1\ndo = \"block 4,0\"\n");
  CHECK(l.title == "t");
  REQUIRE(l.world.width() == 6);
  REQUIRE(l.world.height() == 3);
  CHECK(l.world.blocked(2, 1));
  CHECK(l.world.blockedCount() == 1);
  CHECK(l.world.connectivity() == Connectivity::Four);
  CHECK(l.mapPath.empty());
  CHECK(l.start == Point{0, 1});
  CHECK(l.goal == Point{5, 1});
  CHECK(l.navigation.knownWorld);
  CHECK(l.navigation.sensorRadius == 2);
  CHECK(l.navigation.replan == NavigatorOptions::Replan::EveryChange);
  CHECK(l.navigation.maxMoves == 90);
  CHECK(l.speed == 7.5);
  CHECK(l.playBy == LessonMoment::Move);
  CHECK(lessonSummary(l).find("played by move, speed 7.5 moves/s") != std::string::npos);
  REQUIRE(l.panes.size() == 2);
  CHECK(l.panes[0].planner == "rtaa");
  CHECK(l.panes[0].search.lookahead == 3);
  CHECK(l.panes[0].search.tieBreak == TieBreak::SmallerG);  // from the top level
  CHECK(l.panes[1].search.tieBreak == TieBreak::LargerG);   // the pane's own
  CHECK(l.panes[1].search.heuristic == Heuristic::Zero);
  REQUIRE(l.timeline.size() == 4);
  // Moves first (1, then 2 in file order: the pause before the change), then steps.
  CHECK(l.timeline[0].kind == LessonEvent::Kind::Change);
  CHECK(l.timeline[0].at == 1);
  CHECK(l.timeline[1].kind == LessonEvent::Kind::Pause);
  CHECK(l.timeline[1].text == "look");
  CHECK(l.timeline[2].kind == LessonEvent::Kind::Change);
  REQUIRE(l.timeline[2].changes.size() == 2);
  CHECK(l.timeline[2].changes[0] == WorldChange{2, {3, 1}, true, l.timeline[2].changes[0].line, {}});
  CHECK(l.timeline[2].changes[1].blocked == false);
  CHECK(l.timeline[3].kind == LessonEvent::Kind::Caption);
  CHECK(l.timeline[3].moment == LessonMoment::Step);
  const auto byMove = l.changesByMove();
  REQUIRE(byMove.size() == 3);
  CHECK(byMove[0].atMove == 1);
  CHECK(byMove[2].atMove == 2);
  CHECK(lessonSummary(l).find("move 2: change block 3,1; free 2,1") != std::string::npos);
}

TEST_CASE("lesson: defaults, CRLF line ends and a map without a leading newline") {
  const Lesson l = parse("map_ascii = '''...\r\n...'''\r\nstart = [0, 0]\r\ngoal = [2, 1]\r\n" + kPane);
  CHECK(l.world.width() == 3);
  CHECK(l.world.height() == 2);
  CHECK(l.world.connectivity() == Connectivity::Eight);
  CHECK_FALSE(l.navigation.knownWorld);
  CHECK(l.navigation.sensorRadius == 1);
  CHECK(l.panes[0].search.tieBreak == TieBreak::LargerG);
  CHECK(l.playBy == LessonMoment::Step);
  CHECK(lessonSummary(l).find("played by step, speed 20 steps/s") != std::string::npos);
  CHECK(l.timeline.empty());
}

TEST_CASE("lesson: map and costs paths resolve against the lesson's folder") {
  TempDir dir;
  dir.write("maps/room.map", "type octile\nheight 2\nwidth 3\nmap\n.S.\n...\n");
  dir.write("maps/room.costs", ". 1\nS 4\n");
  dir.write("a.lesson", "map = \"maps/room.map\"\ncosts = \"maps/room.costs\"\nstart = [0, 0]\ngoal = [2, 0]\n" + kPane);
  const Lesson l = loadLesson((dir.path / "a.lesson").string());
  CHECK(l.mapPath == (dir.path / "maps/room.map").lexically_normal().string());
  CHECK(l.costsPath == (dir.path / "maps/room.costs").lexically_normal().string());
  CHECK(l.world.cost(Point{1, 0}) == 4);

  // A missing map is an error at the map key, carrying the map's own message.
  dir.write("b.lesson", "map = \"maps/none.map\"\nstart = [0, 0]\ngoal = [2, 0]\n" + kPane);
  try {
    loadLesson((dir.path / "b.lesson").string());
    FAIL("no error");
  } catch (const MapError& e) {
    CHECK(e.line() == 1);
    CHECK(std::string(e.what()).find("none.map: No such file or directory") != std::string::npos);
  }
  // An inline map with a costs file.
  const std::string terrain = "costs = \"maps/room.costs\"\nmap_ascii = '''\n.S.\n'''\nstart = [0, 0]\ngoal = [2, 0]\n";
  CHECK(parse(terrain + kPane, dir.path.string()).world.cost(Point{1, 0}) == 4);
}

TEST_CASE("lesson: every bad input is a file:line message") {
  struct Case {
    std::string text, message;
  };
  const std::string p = kPane;
  const Case cases[] = {
      {"title = \n", "t.lesson:1: "},  // TOML syntax
      {kHead + p + "colour = 3\n", "t.lesson:11: unknown key 'colour' in [[pane]]"},
      {kHead + "colour = 3\n" + p, "t.lesson:9: unknown key 'colour' (known: "},
      {kHead + "sensor = \"big\"\n" + p, "t.lesson:9: 'sensor' must be a whole number, got a string"},
      {kHead + "sensor = 0\n" + p, "t.lesson:9: 'sensor' = 0 is outside 1..8192"},
      {kHead + "connectivity = 6\n" + p, "t.lesson:9: 'connectivity' must be 4 or 8"},
      {kHead + "world = \"half\"\n" + p, "t.lesson:9: 'world' = 'half' is not one of known, unknown"},
      {kHead + "speed = 0.5\n" + p, "t.lesson:9: 'speed' = 0.5 is outside 1..1e+06"},
      {kHead + "play_by = \"moves\"\n" + p, "t.lesson:9: 'play_by' = 'moves' is not one of step, move"},
      {kHead + "play_by = 1\n" + p, "t.lesson:9: 'play_by' must be a string, got an integer"},
      {kHead + p + "play_by = \"move\"\n", "t.lesson:11: unknown key 'play_by' in [[pane]]"},
      {kHead + "tie_break = \"random\"\n" + p, "t.lesson:9: 'tie_break' = 'random' is not one of larger-g, smaller-g"},
      {kHead + "order = \"UUDR\"\n" + p, "t.lesson:9: 'order': neighbour order must be a permutation"},
      {kHead + "title2 = \"a\nb\"\n" + p, "t.lesson:9: "},
      {"start = [0, 0]\ngoal = [1, 0]\n" + p, "t.lesson:1: missing the map"},
      {"map_ascii = '''\n...\n'''\nmap = \"x.map\"\nstart = [0, 0]\ngoal = [1, 0]\n" + p,
       "t.lesson:1: give either 'map'"},
      {"map_ascii = '''\n...\n..\n'''\nstart = [0, 0]\ngoal = [1, 0]\n" + p,
       "t.lesson:3: map_ascii: row y=1 has 2 cells, expected 3"},
      {"map_ascii = '''\n...\n.x.\n'''\nstart = [0, 0]\ngoal = [1, 0]\n" + p,
       "t.lesson:3: map_ascii: unknown cell character 'x' at column 2"},
      {"map_ascii = '''\n...\n\n...\n'''\nstart = [0, 0]\ngoal = [1, 0]\n" + p, "t.lesson:3: blank line inside map_ascii"},
      {"map_ascii = '''\n'''\nstart = [0, 0]\ngoal = [1, 0]\n" + p, "t.lesson:1: map_ascii has no rows"},
      {"map_ascii = '''\n...\n'''\ngoal = [1, 0]\n" + p, "t.lesson:1: missing 'start = [X, Y]'"},
      {"map_ascii = '''\n...\n'''\nstart = [0, 0]\ngoal = [3, 0]\n" + p, "t.lesson:5: goal (3,0) is outside the 3x1 map"},
      {"map_ascii = '''\n.@.\n'''\nstart = [1, 0]\ngoal = [2, 0]\n" + p, "t.lesson:4: start (1,0) is blocked in the map"},
      {"map_ascii = '''\n...\n'''\nstart = [0]\ngoal = [2, 0]\n" + p, "t.lesson:4: 'start' must be [X, Y]"},
      {"map_ascii = '''\n...\n'''\nstart = [-1, 0]\ngoal = [2, 0]\n" + p, "t.lesson:4: 'start x' = -1 is outside"},
      {kHead, "t.lesson:1: no [[pane]]"},
      {kHead + "pane = 3\n", "t.lesson:9: 'pane' must be [[pane]] tables, got an integer"},
      {kHead + "[[pane]]\n", "t.lesson:9: [[pane]] without 'planner = \"ID\"' (planners: "},
      {kHead + "[[pane]]\nplanner = \"a-star\"\n", "t.lesson:10: unknown planner 'a-star' (planners: "},
      {kHead + p + p + p + p + p, "t.lesson:9: 5 panes: a lesson has 1 to 4"},
      {kHead + "[[pane]]\nplanner = \"dstar-lite\"\nweight = 2\n",
       "t.lesson:11: planner dstar-lite has no parameter 'weight' (its parameters: none)"},
      {kHead + "[[pane]]\nplanner = \"rtaa\"\nlookahead = 1.5\n", "t.lesson:11: 'lookahead' must be a whole number"},
      {kHead + "[[pane]]\nplanner = \"rtaa\"\nlookahead = -1\n", "t.lesson:11: 'lookahead' = -1 is outside 0.."},
      {kHead + p + "[[change]]\ndo = \"block 3,0\"\n", "t.lesson:11: [[change]] needs 'at_move = N'"},
      {kHead + p + "[[change]]\nat_move = 1\nat_step = 2\ndo = \"block 3,0\"\n",
       "t.lesson:13: [[change]] has both 'at_move' and 'at_step'"},
      {kHead + p + "[[change]]\nat_move = -1\ndo = \"block 3,0\"\n", "t.lesson:12: 'at_move' = -1 is outside"},
      {kHead + p + "[[change]]\nat_move = 1\n", "t.lesson:11: [[change]] needs 'do = \"block X,Y\"'"},
      {kHead + p + "[[change]]\nat_move = 1\ndo = \"wall 3,0\"\n",
       "t.lesson:13: 'do' 'wall 3,0': unknown change 'wall' (expected 'block', 'free' or 'cost')"},
      {kHead + p + "[[change]]\nat_move = 1\ndo = [\"block 3,0\",\n \"block 9,0\"]\n",
       "t.lesson:14: 'do' 'block 9,0': cell (9,0) is outside the 6x3 grid"},
      {kHead + p + "[[change]]\nat_move = 1\ndo = []\n", "t.lesson:13: 'do' is empty"},
      {kHead + p + "[[change]]\nat_move = 1\ndo = \"\"\n", "t.lesson:13: empty change in 'do'"},
      {kHead + p + "[[change]]\nat_move = 1\ndo = 5\n", "t.lesson:13: 'do' must be a change like"},
      {kHead + p + "[[change]]\nat_move = 4\ndo = \"block 5,1\"\n", "t.lesson:13: 'do' blocks the goal (5,1)"},
      {kHead + p + "[[change]]\nat_step = 0\ndo = \"block 0,1\"\n", "t.lesson:13: 'do' blocks the start (0,1)"},
      {kHead + p + "[[change]]\nat_move = 1\ndo = \"block 1,1\"\ntext = \"x\"\n",
       "t.lesson:14: unknown key 'text' in [[change]]"},
      {kHead + p + "[[caption]]\nat_move = 1\n", "t.lesson:11: [[caption]] needs 'text = \"...\"'"},
      {kHead + p + "[[caption]]\nat_move = 1\ntext = \"a\\nb\"\n", "t.lesson:13: 'text' must be one line of text"},
      {kHead + p + "[[caption]]\nat_move = 1\ntext = \"" + std::string(201, 'x') + "\"\n",
       "t.lesson:13: 'text' is longer than 200 characters"},
      {kHead + p + "[[pause]]\nat_step = \"soon\"\n", "t.lesson:12: 'at_step' must be a whole number, got a string"},
      {kHead + "caption = \"x\"\n" + p, "t.lesson:9: 'caption' must be [[caption]] tables, got a string"},
      {kHead + "title = \"caf\xc3\xa9\"\n" + p, "t.lesson:9: binary data (byte 0xC3 at column 13)"},
      {kHead + "x = \"\x01\"\n", "t.lesson:9: binary data (byte 0x01 at column 6)"},
      {std::string(5000, '#'), "t.lesson:1: line longer than 4096 characters"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    INFO(errorOf(c.text));
    CHECK(errorOf(c.text).rfind(c.message, 0) == 0);
  }
}

TEST_CASE("lesson: connectivity is checked for every pane's planner") {
  bool checked = false;
  for (const PlannerInfo& p : plannerRegistry())
    if (!p.supports(Connectivity::Four)) {
      CHECK(errorOf(kHead + "connectivity = 4\n[[pane]]\nplanner = \"" + p.id + "\"\n") ==
            "t.lesson:11: " + p.id + " needs 8-connected grids (connectivity = 8)");
      checked = true;
    }
  CHECK(checked);
}

TEST_CASE("lesson: every parameter of every planner is accepted by its ParamSpec id and range") {
  for (const PlannerInfo& p : plannerRegistry()) {
    if (!p.supports(Connectivity::Eight)) continue;
    for (const ParamSpec& spec : p.params) {
      INFO(p.id << " " << spec.id);
      const std::string pane = "[[pane]]\nplanner = \"" + p.id + "\"\n" + spec.id + " = ";
      std::ostringstream maxText;
      maxText << (spec.integer ? std::to_string(static_cast<long long>(spec.max)) : std::to_string(spec.max));
      const Lesson l = parse(kHead + pane + maxText.str() + "\n");
      CHECK(spec.get(l.panes[0].search) == Approx(spec.max));
      CHECK(errorOf(kHead + pane + std::to_string(static_cast<long long>(spec.max) + 1) + "\n")
                .rfind("t.lesson:11: '" + spec.id + "' = ", 0) == 0);
    }
  }
}

TEST_CASE("lesson: files are refused where they are not allowed, and garbage never crashes") {
  std::istringstream in("map = \"/etc/hostname\"\n");
  CHECK_THROWS_AS(readLesson(in, "t.lesson", "", false), MapError);
  for (const std::string& junk : {std::string("\xff\xfe"), std::string("[[[[[["), std::string("a = [[[[[[[[[[[[]]]]"),
                                  std::string("x = 1979-05-27T07:32:00Z"), std::string(300, '['), std::string("=")}) {
    std::istringstream j(junk);
    CHECK_THROWS_AS(readLesson(j, "t.lesson", "", false), MapError);
  }
}

TEST_CASE("lesson cursor: each event once, as soon as its move or step is reached") {
  const Lesson l = parse(kHead + kPane +
                         "[[caption]]\nat_step = 3\ntext = \"s3\"\n"
                         "[[pause]]\nat_move = 1\n"
                         "[[caption]]\nat_move = 0\ntext = \"m0\"\n");
  LessonCursor cursor(l);
  auto due = cursor.due(0, 0);
  REQUIRE(due.size() == 1);
  CHECK(due[0]->text == "m0");
  CHECK(cursor.due(0, 2).empty());
  due = cursor.due(2, 5);  // past both
  REQUIRE(due.size() == 2);
  CHECK(due[0]->kind == LessonEvent::Kind::Pause);
  CHECK(due[1]->text == "s3");
  CHECK(cursor.due(9, 9).empty());
  cursor.rewind();
  CHECK(cursor.due(9, 9).size() == 3);
}

TEST_CASE("lesson: every shipped lesson parses, validates and runs to its goal") {
  const fs::path dir = fs::path(REPLAN_ASSETS_DIR) / "lessons";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".lesson") continue;
    ++count;
    INFO(entry.path().string());
    Lesson l;
    try {
      l = loadLesson(entry.path().string());
    } catch (const MapError& e) {
      FAIL(e.what());
    }
    CHECK(!l.title.empty());
    CHECK(!l.timeline.empty());
    bool hasCaption = false, hasPause = false;
    for (const LessonEvent& e : l.timeline) {
      hasCaption = hasCaption || e.kind == LessonEvent::Kind::Caption;
      hasPause = hasPause || e.kind == LessonEvent::Kind::Pause;
    }
    CHECK(hasCaption);
    CHECK(hasPause);
    // Each pane reaches the goal with the lesson's changes applied at their
    // moves and steps, and the navigator accepts every scripted change.
    for (const LessonPane& pane : l.panes) {
      INFO(pane.planner);
      auto planner = makePlanner(pane.planner);
      Navigator nav(l.world, l.start, l.goal, *planner, pane.search, l.navigation);
      LessonCursor cursor(l);
      for (uint64_t steps = 0;; ++steps) {
        for (const LessonEvent* e : cursor.due(nav.moves(), steps))
          if (e->kind == LessonEvent::Kind::Change) CHECK(applyLessonChanges(nav, *e).refused.empty());
        if (nav.done()) break;
        nav.stepExpansion();
      }
      CHECK(nav.result().reached);
    }
  }
  CHECK(count >= 6);
}

TEST_CASE("cli: lesson --check prints the summary, --run plays the panes, a bad lesson is exit 2 with file:line") {
  const std::string lesson = std::string(REPLAN_ASSETS_DIR) + "/lessons/02-replan-vs-repair.lesson";
  cli_test::Run r = cli_test::cli({"lesson", "--check", lesson});
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("pane 2: dstar-lite"));
  CHECK_THAT(r.out, Catch::Contains("move 2: change block 8,1; block 8,2"));
  r = cli_test::cli({"lesson", "--check", lesson, "--run", "--trail"});
  CHECK(r.code == 0);
  CHECK_THAT(r.out, Catch::Contains("  reached: moves "));
  CHECK_THAT(r.out, Catch::Contains("+"));  // the scripted wall in the trail picture

  const fs::path bad = cli_test::scratch() / "bad.lesson";
  std::ofstream(bad) << kHead << "[[pane]]\nplanner = \"nope\"\n";
  r = cli_test::cli({"lesson", "--check", bad.string()});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Contains(bad.string() + ":10: unknown planner 'nope'"));
}

TEST_CASE("cli: lesson --run notes a refused at_step change as it does an at_move one") {
  // A one-row corridor: the agent stands on (0,0) until its first move and on (1,0) after it.
  const std::string head = "map_ascii = '''\n......\n'''\nstart = [0, 0]\ngoal = [5, 0]\n" + kPane + "[[change]]\n";
  std::vector<int> codes;
  for (const auto& [moment, cell, where] :
       {std::tuple<std::string, std::string, std::string>{"at_move = 1", "1,0", "at move 1, step "},
        std::tuple<std::string, std::string, std::string>{"at_step = 1", "0,0", "at move 0, step 1, "}}) {
    INFO(moment);
    const fs::path file = cli_test::scratch() / "refused.lesson";
    std::ofstream(file) << head << moment << "\ndo = [\"block " << cell << "\"]\n";  // [[change]] on line 8
    const cli_test::Run r = cli_test::cli({"lesson", "--check", file.string(), "--run"});
    INFO(r.out << r.err);
    codes.push_back(r.code);
    CHECK_THAT(r.out, Catch::Contains("  line 8: change " + where) && Catch::Contains("(1 refused by the navigator)"));
    CHECK_THAT(r.out, Catch::Contains("  reached: moves 5"));
  }
  CHECK(codes == std::vector<int>{0, 0});
}
