// The --changes script reader ("at STEP block|free X,Y", "at STEP cost X,Y C") and its appliers.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "replan/map_io.h"
#include "replan/navigator.h"
#include "replan/registry.h"
#include "replan/world_changes.h"

using namespace replan;

namespace {

std::vector<WorldChange> parse(const std::string& text, const Grid* grid = nullptr) {
  std::istringstream in(text);
  return readWorldChanges(in, "test.changes", grid);
}

// The MapError message for `text`, or "" if it parses.
std::string errorOf(const std::string& text, const Grid* grid = nullptr) {
  try {
    parse(text, grid);
  } catch (const MapError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("world changes: a good file with comments, blank lines, CRLF and spacing") {
  const std::string text =
      "# a wall appears\r\n"
      "at 3 block 4,5\r\n"
      "\r\n"
      "   \t\n"
      "at 10 free 4,5   # and goes again\n"
      "\tat  0   block  19 , 9\t\n"
      "at 18446744073709551615 free 0,0";  // no final newline, largest step
  const Grid grid(20, 10);
  const auto changes = parse(text, &grid);
  REQUIRE(changes.size() == 4);
  CHECK(changes[0] == WorldChange{3, {4, 5}, true, 2, {}});
  CHECK(changes[1] == WorldChange{10, {4, 5}, false, 5, {}});
  CHECK(changes[2] == WorldChange{0, {19, 9}, true, 6, {}});
  CHECK(changes[3] == WorldChange{18446744073709551615ull, {0, 0}, false, 7, {}});
}

TEST_CASE("world changes: cost lines carry the exact cost, 0 is blocked") {
  const Grid grid(20, 10);
  const auto changes = parse("at 2 cost 4,5 7\nat 3 cost 4 , 5 0 # wall\r\nat 4 cost 19,9 255\nat 5 cost 0,0 1\n", &grid);
  REQUIRE(changes.size() == 4);
  CHECK(changes[0] == WorldChange{2, {4, 5}, false, 1, uint8_t{7}});
  CHECK(changes[1] == WorldChange{3, {4, 5}, true, 2, uint8_t{0}});
  CHECK(changes[2] == WorldChange{4, {19, 9}, false, 3, uint8_t{255}});
  CHECK(changes[3] == WorldChange{5, {0, 0}, false, 4, uint8_t{1}});
  // block/free lines carry no cost
  CHECK_FALSE(parse("at 1 block 1,1\nat 2 free 1,1\n").at(1).cost.has_value());
}

TEST_CASE("world changes: empty and comment-only files hold no changes") {
  CHECK(parse("").empty());
  CHECK(parse("# nothing\n\n  # still nothing\r\n").empty());
}

TEST_CASE("world changes: write then read gives the same changes") {
  const std::vector<WorldChange> changes = {{0, {1, 2}, true, 1, {}}, {7, {3, 0}, false, 2, {}}, {7, {3, 1}, true, 3, {}}};
  std::ostringstream out;
  writeWorldChanges(out, changes);
  CHECK(out.str() == "at 0 block 1,2\nat 7 free 3,0\nat 7 block 3,1\n");
  CHECK(parse(out.str()) == changes);
}

TEST_CASE("world changes: cost lines round-trip through write and read") {
  const std::vector<WorldChange> changes = {{0, {1, 2}, false, 1, uint8_t{3}},
                                            {7, {3, 0}, true, 2, uint8_t{0}},
                                            {7, {3, 0}, false, 3, {}},
                                            {9, {5, 6}, false, 4, uint8_t{255}}};
  std::ostringstream out;
  writeWorldChanges(out, changes);
  CHECK(out.str() == "at 0 cost 1,2 3\nat 7 cost 3,0 0\nat 7 free 3,0\nat 9 cost 5,6 255\n");
  CHECK(parse(out.str()) == changes);
}

TEST_CASE("world changes: every malformed line is rejected with file:line and a reason") {
  const Grid grid(20, 10);
  struct Case {
    std::string text;
    std::string message;
  };
  const std::vector<Case> cases = {
      // bad or missing verbs
      {"at 3 toggle 4,5", "test.changes:1: unknown change 'toggle' (expected 'block', 'free' or 'cost')"},
      {"at 3 BLOCK 4,5", "test.changes:1: unknown change 'BLOCK'"},
      {"# ok\nblock 4,5", "test.changes:2: expected 'at STEP block X,Y', 'at STEP free X,Y' or 'at STEP cost X,Y C', got 'block'"},
      {"on 3 block 4,5", "test.changes:1: expected 'at STEP block X,Y'"},
      // missing fields
      {"at", "test.changes:1: missing STEP after 'at'"},
      {"at 3", "test.changes:1: missing 'block', 'free' or 'cost' after the step"},
      {"at 3 block", "test.changes:1: missing coordinates X,Y after 'block'"},
      {"at 3 free   # comment", "test.changes:1: missing coordinates X,Y after 'free'"},
      {"at 3 block 4", "test.changes:1: coordinates '4' are not X,Y (two integers)"},
      {"at 3 block 4,", "test.changes:1: coordinates '4,' are not X,Y"},
      {"at 3 block ,5", "test.changes:1: coordinates ',5' are not X,Y"},
      // non-numbers
      {"at three block 4,5", "test.changes:1: step 'three' is not a non-negative integer"},
      {"at 3x block 4,5", "test.changes:1: step '3x' is not a non-negative integer"},
      {"at -1 block 4,5", "test.changes:1: step '-1' is not a non-negative integer"},
      {"at +1 block 4,5", "test.changes:1: step '+1' is not a non-negative integer"},
      {"at 1.5 block 4,5", "test.changes:1: step '1.5' is not a non-negative integer"},
      {"at 18446744073709551616 block 4,5", "test.changes:1: step '18446744073709551616' is not"},
      {"at 3 block a,5", "test.changes:1: coordinates 'a,5' are not X,Y"},
      {"at 3 block 4,b", "test.changes:1: coordinates '4,b' are not X,Y"},
      {"at 3 block 4.0,5", "test.changes:1: coordinates '4.0,5' are not X,Y"},
      {"at 3 block 4;5", "test.changes:1: coordinates '4;5' are not X,Y"},
      {"at 3 block 99999999999,5", "test.changes:1: coordinates '99999999999,5' are not X,Y"},
      // trailing junk
      {"at 3 block 4,5 6", "test.changes:1: unexpected '6' after the coordinates"},
      {"at 3 block 4,5,6", "test.changes:1: unexpected ',6' after the coordinates"},
      // outside the grid
      {"at 3 block 20,5", "test.changes:1: cell (20,5) is outside the 20x10 grid"},
      {"at 3 block 4,10", "test.changes:1: cell (4,10) is outside the 20x10 grid"},
      {"at 3 free -1,0", "test.changes:1: cell (-1,0) is outside the 20x10 grid"},
      // cost lines
      {"at 3 COST 4,5 2", "test.changes:1: unknown change 'COST'"},
      {"at 3 cost", "test.changes:1: missing coordinates X,Y after 'cost'"},
      {"at 3 cost 4,5", "test.changes:1: missing cost C after the coordinates (expected 'at STEP cost X,Y C', C in 0..255)"},
      {"at 3 cost 4,5   # no cost", "test.changes:1: missing cost C after the coordinates"},
      {"at 3 cost 4, 5", "test.changes:1: missing cost C after the coordinates"},
      {"at 3 cost 4 ,5", "test.changes:1: missing cost C after the coordinates"},
      {"at 3 cost 4,5 256", "test.changes:1: cost '256' is not an integer in 0..255 (0 = blocked)"},
      {"at 3 cost 4,5 -1", "test.changes:1: cost '-1' is not an integer in 0..255"},
      {"at 3 cost 4,5 +2", "test.changes:1: cost '+2' is not an integer in 0..255"},
      {"at 3 cost 4,5 2.5", "test.changes:1: cost '2.5' is not an integer in 0..255"},
      {"at 3 cost 4,5 x", "test.changes:1: cost 'x' is not an integer in 0..255"},
      {"at 3 cost 4,5 99999999999999999999", "test.changes:1: cost '99999999999999999999' is not an integer"},
      {"at 3 cost 4 2", "test.changes:1: coordinates '4' are not X,Y"},
      {"at 3 cost a,5 2", "test.changes:1: coordinates 'a,5' are not X,Y"},
      {"at 3 cost 4,5 6 7", "test.changes:1: unexpected '6' after the coordinates"},
      {"at 3 cost 20,5 2", "test.changes:1: cell (20,5) is outside the 20x10 grid"},
      {"at x cost 4,5 2", "test.changes:1: step 'x' is not a non-negative integer"},
      // the line number counts blank, comment and CRLF lines
      {"at 1 block 1,1\r\n\r\n# c\r\nat 2 blok 1,1\r\n", "test.changes:4: unknown change 'blok'"},
  };
  for (const Case& c : cases) {
    INFO("input: " << c.text);
    const std::string error = errorOf(c.text, &grid);
    CHECK_THAT(error, Catch::StartsWith(c.message));
  }
}

TEST_CASE("world changes: without a grid only negative coordinates are refused") {
  CHECK(parse("at 0 block 5000,7000").at(0).cell == Point{5000, 7000});
  CHECK_THAT(errorOf("at 0 block 3,-2"), Catch::StartsWith("test.changes:1: cell (3,-2) has a negative coordinate"));
}

TEST_CASE("world changes: MapError carries file, line and reason separately") {
  std::istringstream in("at 1 block 1,1\nat x block 1,1\n");
  try {
    readWorldChanges(in, "walls.changes");
    FAIL("no error");
  } catch (const MapError& e) {
    CHECK(e.file() == "walls.changes");
    CHECK(e.line() == 2);
    CHECK(e.reason() == "step 'x' is not a non-negative integer");
  }
}

TEST_CASE("world changes: long junk is quoted shortened in messages") {
  const std::string junk(500, 'z');
  const std::string error = errorOf("at 1 " + junk + " 1,1");
  CHECK_THAT(error, Catch::StartsWith("test.changes:1: unknown change 'zzzz"));
  CHECK(error.size() < 150);
}

TEST_CASE("world changes: a UTF-8 byte order mark is skipped, a UTF-16 one is named") {
  const std::vector<WorldChange> plain = parse("at 1 block 2,3\n");
  CHECK(parse("\xEF\xBB\xBF" "at 1 block 2,3\n") == plain);
  CHECK(parse("\xEF\xBB\xBF# comment\nat 1 block 2,3\n").size() == 1);
  CHECK(parse("\xEF\xBB\xBF").empty());
  CHECK(errorOf("\xFF\xFE" "a\0t\0") == "test.changes:1: UTF-16 text (byte order mark at the start); save the file as UTF-8 or ASCII");
  CHECK(errorOf("\xFE\xFF\0a") == "test.changes:1: UTF-16 text (byte order mark at the start); save the file as UTF-8 or ASCII");
  // Only at the start, and only the whole mark: anything else is quoted as found.
  CHECK_THAT(errorOf("\xEF\xBB" "at 1 block 2,3\n"), Catch::StartsWith("test.changes:1: expected 'at STEP"));
  CHECK_THAT(errorOf("at 1 block 2,3\n\xEF\xBB\xBF" "at 2 free 2,3\n"), Catch::StartsWith("test.changes:2: expected 'at STEP"));
}

TEST_CASE("world changes: loading a missing file names the file") {
  const std::string path = "/nonexistent-dir/none.changes";
  CHECK_THROWS_WITH(loadWorldChanges(path), path + ": No such file or directory");
}

TEST_CASE("world changes: loading a file from disk") {
  const std::string path = "core_world_changes_test.tmp.changes";
  {
    std::ofstream out(path, std::ios::binary);
    out << "at 2 block 1,0\r\nat 4 free 1,0\r\n";
  }
  const auto changes = loadWorldChanges(path);
  std::remove(path.c_str());
  REQUIRE(changes.size() == 2);
  CHECK(changes[1] == WorldChange{4, {1, 0}, false, 2, {}});
}

// --- applying changes to a Navigator ------------------------------------------

TEST_CASE("world changes: applyWorldChanges applies the changes of one move count, refusing the agent and the goal") {
  const Grid world(8, 3, Connectivity::Four);
  auto planner = makePlanner("astar");
  REQUIRE(planner);
  Navigator nav(world, {0, 1}, {7, 1}, *planner);
  std::istringstream in(
      "at 0 block 0,1\n"   // the agent's cell: refused
      "at 0 block 7,1\n"   // the goal: refused
      "at 0 block 3,0\n"
      "at 2 block 4,2\n");
  const auto changes = readWorldChanges(in, "t.changes", &world);
  const AppliedChanges first = applyWorldChanges(nav, changes, 0);
  CHECK(first.applied == 1);
  REQUIRE(first.refused.size() == 2);
  CHECK(first.refused[0].line == 1);
  CHECK(first.refused[1].line == 2);
  CHECK(nav.trueWorld().blocked(3, 0));
  CHECK_FALSE(nav.trueWorld().blocked(4, 2));
  CHECK(applyWorldChanges(nav, changes, 1).applied == 0);
  CHECK(applyWorldChanges(nav, changes, 2).applied == 1);
  CHECK(nav.trueWorld().blocked(4, 2));
}

TEST_CASE("world changes: a script applies each change once, when the move count reaches its step") {
  const Grid world(10, 3, Connectivity::Four);
  auto planner = makePlanner("astar");
  REQUIRE(planner);
  Navigator nav(world, {0, 1}, {9, 1}, *planner);
  std::istringstream in(
      "at 4 free 6,1\n"
      "at 1 block 6,1\n"   // earlier step listed later: sorted by step, file order kept within a step
      "at 1 block 6,0\n"
      "at 1 free 6,0\n"
      "at 3 block 9,1\n");  // the goal: refused
  WorldChangeScript script(readWorldChanges(in, "t.changes", &world));
  REQUIRE(script.changes().front().line == 2);
  CHECK(script.applyDue(nav).applied == 0);  // nothing at step 0
  std::vector<uint64_t> appliedAt;
  size_t refused = 0;
  while (!nav.done()) {
    nav.step();  // the script is polled after every step, many per move
    const AppliedChanges a = script.applyDue(nav);
    for (size_t i = 0; i < a.applied; ++i) appliedAt.push_back(nav.moves());
    refused += a.refused.size();
    if (nav.moves() == 1) CHECK(nav.trueWorld().blocked(6, 1));
    if (nav.moves() == 1) CHECK_FALSE(nav.trueWorld().blocked(6, 0));  // blocked, then freed again
  }
  CHECK(script.finished());
  CHECK(appliedAt == std::vector<uint64_t>{1, 1, 1, 4});
  CHECK(refused == 1);
  CHECK(nav.result().reached);
  CHECK_FALSE(nav.trueWorld().blocked(6, 1));
  script.rewind();
  CHECK_FALSE(script.finished());
}

TEST_CASE("world changes: cost lines set the true cost, free keeps a passable cell's cost") {
  Grid world(10, 3, Connectivity::Four);
  world.setCost(Point{5, 0}, 4);
  auto planner = makePlanner("astar");
  REQUIRE(planner);
  Navigator nav(world, {0, 1}, {9, 1}, *planner, {}, NavigatorOptions{.knownWorld = true});
  std::istringstream in(
      "at 0 cost 3,1 9\n"
      "at 0 free 5,0\n"     // passable already: keeps cost 4
      "at 0 cost 6,2 0\n"   // blocked
      "at 0 cost 9,1 0\n"   // blocking the goal: refused
      "at 0 cost 9,1 5\n"   // a cost on the goal is fine
      "at 1 free 6,2\n"     // blocked -> passable at cost 1
      "at 1 cost 3,1 1\n");
  const auto changes = readWorldChanges(in, "t.changes", &world);
  const AppliedChanges first = applyWorldChanges(nav, changes, 0);
  CHECK(first.applied == 4);
  REQUIRE(first.refused.size() == 1);
  CHECK(first.refused[0].line == 4);
  CHECK(nav.trueWorld().cost(Point{3, 1}) == 9);
  CHECK(nav.trueWorld().cost(Point{5, 0}) == 4);
  CHECK(nav.trueWorld().blocked(6, 2));
  CHECK(nav.trueWorld().cost(Point{9, 1}) == 5);
  CHECK(nav.belief().cost(Point{3, 1}) == 9);  // a known world tells the planner at once
  CHECK(applyWorldChanges(nav, changes, 1).applied == 2);
  CHECK(nav.trueWorld().cost(Point{6, 2}) == 1);
  CHECK(nav.trueWorld().cost(Point{3, 1}) == 1);

  // The script applies the same lines the same way.
  auto planner2 = makePlanner("astar");
  REQUIRE(planner2);
  Navigator nav2(world, {0, 1}, {9, 1}, *planner2);
  WorldChangeScript script(changes);
  CHECK(script.applyDue(nav2).applied == 4);
  CHECK(nav2.trueWorld().cost(Point{3, 1}) == 9);
  CHECK(nav2.trueWorld().blocked(6, 2));
}
