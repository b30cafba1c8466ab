// Live values in captions (replan/caption_fields.h): which placeholders a
// lesson may use, the reader's (and `lesson --check`'s) file:line for the
// others, filling them; and costs_ascii, the costs file's lines inline.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "replan/caption_fields.h"
#include "replan/lesson.h"
#include "run_cli.h"

namespace fs = std::filesystem;

using namespace replan;

namespace {

std::string lessonWith(const std::string& captionText, int panes = 2) {
  std::string s = "map_ascii = '''\n.....\n'''\nstart = [0, 0]\ngoal = [4, 0]\n";  // lines 1-5
  for (int i = 0; i < panes; ++i) s += "[[pane]]\nplanner = \"astar\"\n";
  return s + "[[caption]]\nat_step = 0\ntext = \"" + captionText + "\"\n";
}

Lesson read(const std::string& text) {
  std::istringstream in(text);
  return readLesson(in, "c.lesson", "");
}

}  // namespace

TEST_CASE("caption placeholders: the known fields of existing panes pass, the rest is named") {
  for (const CaptionField& f : kCaptionFields)
    CHECK(captionPlaceholderError(std::string("x {pane2.") + f.name + "} y", 2).empty());
  CHECK(captionPlaceholderError("no placeholders at all", 1).empty());
  CHECK(captionPlaceholderError("{{literal}} braces", 1).empty());
  CHECK(captionPlaceholderError("{pane1.cells}", 1).find("unknown placeholder {pane1.cells}") == 0);
  CHECK(captionPlaceholderError("{pane3.cost}", 2).find("names pane 3, but the lesson has 2 panes") != std::string::npos);
  CHECK(captionPlaceholderError("{pane0.cost}", 2).find("unknown placeholder {pane0.cost}") == 0);
  CHECK(captionPlaceholderError("{cost}", 2).find("{paneN.FIELD}") != std::string::npos);
  CHECK(captionPlaceholderError("a { b", 2).find("unmatched brace") == 0);
  CHECK(captionPlaceholderError("a } b", 2).find("unmatched brace") == 0);
}

TEST_CASE("caption placeholders are filled, literal braces kept single") {
  const auto value = [](size_t pane, std::string_view field) { return std::to_string(pane) + ":" + std::string(field); };
  CHECK(fillCaptionFields("{pane1.expanded} and {pane2.name}", value) == "0:expanded and 1:name");
  CHECK(fillCaptionFields("{{pane1.cost}} {pane4.cost}.", value) == "{pane1.cost} 3:cost.");
  CHECK(fillCaptionFields("plain", value) == "plain");
}

TEST_CASE("a lesson with an unknown placeholder is refused at the text's line") {
  CHECK_NOTHROW(read(lessonWith("{pane1.name} {pane2.expanded} {pane2.cost} {pane1.searches}")));
  for (const std::string& bad : {std::string("{pane1.cells}"), std::string("{pane3.cost}"), std::string("x {y")}) {
    INFO(bad);
    try {
      read(lessonWith(bad));
      FAIL("accepted");
    } catch (const MapError& e) {
      CHECK(e.line() == 12);
      CHECK(std::string(e.what()).rfind("c.lesson:12: 'text': ", 0) == 0);
    }
  }
  // A pause's text too.
  try {
    read(lessonWith("ok", 1) + "[[pause]]\nat_move = 1\ntext = \"{pane2.moves}\"\n");
    FAIL("accepted");
  } catch (const MapError& e) {
    CHECK(e.line() == 13);
    CHECK(std::string(e.what()).find("names pane 2, but the lesson has 1 pane") != std::string::npos);
  }
}

TEST_CASE("costs_ascii gives the inline map's letters their costs, its errors have the lesson's line") {
  const std::string head = "costs_ascii = '''\n. 1\nS 4\n@ 0\n'''\nmap_ascii = '''\n.S@\n'''\n";  // lines 1-8
  const std::string rest = "start = [0, 0]\ngoal = [1, 0]\n[[pane]]\nplanner = \"astar\"\n";
  const Lesson l = read(head + rest);
  CHECK(l.world.cost(l.world.index(1, 0)) == 4);
  CHECK(l.world.blocked(2, 0));
  CHECK(l.costs.costOf('S') == 4);
  CHECK(l.costsPath.empty());
  try {
    read("costs_ascii = '''\n. 1\nS 999\n'''\nmap_ascii = '''\n.S\n'''\n" + rest);
    FAIL("accepted");
  } catch (const MapError& e) {
    CHECK(e.line() == 3);
    CHECK(std::string(e.what()).find("costs_ascii: ") != std::string::npos);
  }
  try {
    read("costs_ascii = '''\n. 1\n'''\nmap = \"x.map\"\n" + rest);
    FAIL("accepted");
  } catch (const MapError& e) {
    CHECK(std::string(e.what()).find("'costs_ascii' goes with 'map_ascii'") != std::string::npos);
  }
}

TEST_CASE("cli: lesson --check rejects an unknown placeholder with file:line, exit 2") {
  const fs::path file = cli_test::scratch() / "placeholder.lesson";
  std::ofstream(file) << lessonWith("{pane1.expanded} and {pane2.cells}");
  const cli_test::Run r = cli_test::cli({"lesson", "--check", file.string()});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Contains(file.string() + ":12: 'text': unknown placeholder {pane2.cells}"));
  std::ofstream(file) << lessonWith("{pane1.expanded} and {pane2.cost}");
  CHECK(cli_test::cli({"lesson", "--check", file.string()}).code == 0);
}
