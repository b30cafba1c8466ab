// MovingAI .map / .scen reading and writing, and the atomic save.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "oracle.h"
#include "replan/map_io.h"

using namespace replan;
namespace fs = std::filesystem;

namespace {

// The MapError readMap throws for `text` (named "t.map"); fails the test if it does not throw.
MapError mapError(const std::string& text) {
  std::istringstream in(text);
  try {
    readMap(in, "t.map");
  } catch (const MapError& e) {
    return e;
  }
  FAIL("no MapError for:\n" << text);
  throw;  // unreachable
}

MapError scenError(const std::string& text, const Grid* grid = nullptr) {
  std::istringstream in(text);
  try {
    readScenario(in, "t.scen", grid);
  } catch (const MapError& e) {
    return e;
  }
  FAIL("no MapError for:\n" << text);
  throw;
}

Grid readMapText(const std::string& text) {
  std::istringstream in(text);
  return readMap(in, "t.map");
}

std::vector<ScenarioEntry> readScenText(const std::string& text, const Grid* grid = nullptr) {
  std::istringstream in(text);
  return readScenario(in, "t.scen", grid);
}

const std::string kHeader = "type octile\nheight 2\nwidth 3\nmap\n";
const std::string kSmall = kHeader + ".@.\nGTW\n";

// Fresh empty directory under the system temp dir, removed at scope exit.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("replan_map_io_" + std::to_string(::getpid()) + "_" + std::to_string(next()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  static int next() {
    static int n = 0;
    return n++;
  }
  std::vector<std::string> files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("a small map reads with the MovingAI cell meanings") {
  const Grid g = readMapText(kSmall);
  REQUIRE(g.width() == 3);
  REQUIRE(g.height() == 2);
  CHECK_FALSE(g.blocked(0, 0));
  CHECK(g.blocked(1, 0));
  CHECK_FALSE(g.blocked(2, 0));
  CHECK_FALSE(g.blocked(0, 1));  // G
  CHECK(g.blocked(1, 1));        // T
  CHECK(g.blocked(2, 1));        // W
  CHECK(readMapText(kHeader + "OS.\n...\n").blocked(1, 0));
  CHECK(g.connectivity() == Connectivity::Eight);
  std::istringstream in(kSmall);
  CHECK(readMap(in, "x", Connectivity::Four).connectivity() == Connectivity::Four);
}

TEST_CASE("map: CRLF, trailing blanks and blank lines at the end are accepted") {
  const Grid expected = readMapText(kSmall);
  CHECK(readMapText("type octile\r\nheight 2\r\nwidth 3\r\nmap\r\n.@.\r\nGTW\r\n") == expected);
  CHECK(readMapText("type octile  \nheight 2\t\nwidth 3 \r\nmap \t\r\n.@.   \nGTW\t\r\n\n \n\r\n\t\n") == expected);
  CHECK(readMapText(kHeader + ".@.\nGTW") == expected);  // no final newline
  CHECK(readMapText("type anything\nheight 2\nwidth 3\nmap\n.@.\nGTW\n") == expected);
}

TEST_CASE("map: empty file") {
  for (const std::string text : {"", "\n\n"}) {
    const MapError e = mapError(text);
    CHECK(e.line() == 1);
    CHECK_THAT(e.what(), Catch::StartsWith("t.map:1: ") && Catch::Contains("empty"));
  }
  CHECK(mapError("").what() == std::string("t.map:1: ") + mapError("").reason());
}

TEST_CASE("map: binary data") {
  const MapError nul = mapError(std::string("type octile\nheight 2\nwid\0th 3\n", 29));
  CHECK(nul.line() == 3);
  CHECK_THAT(nul.what(), Catch::StartsWith("t.map:3: binary data") && Catch::Contains("0x00"));
  const MapError ctl = mapError(kHeader + ".@.\nG\x01W\n");
  CHECK(ctl.line() == 6);
  CHECK_THAT(ctl.reason(), Catch::Contains("binary data") && Catch::Contains("column 2"));
  CHECK_THAT(mapError("\x89PNG\r\n\x1a\n").what(), Catch::StartsWith("t.map:1: binary data"));
  CHECK_THAT(mapError(kHeader + ".\xc3\xa9.\nGTW\n").what(), Catch::StartsWith("t.map:5: binary data"));
}

TEST_CASE("map: missing header lines") {
  const MapError noType = mapError("height 2\nwidth 3\nmap\n.@.\nGTW\n");
  CHECK_THAT(noType.what(), Catch::StartsWith("t.map:1: missing header line 'type octile'"));
  const MapError noHeight = mapError("type octile\nwidth 3\nmap\n.@.\nGTW\n");
  CHECK_THAT(noHeight.what(), Catch::StartsWith("t.map:2: missing header line 'height H' before 'width'"));
  const MapError noMap = mapError("type octile\nheight 2\nwidth 3\n.@.\nGTW\n");
  CHECK_THAT(noMap.what(), Catch::StartsWith("t.map:4: bad header line: expected 'map'") && Catch::Contains(".@."));
  const MapError truncated = mapError("type octile\nheight 2\n");
  CHECK_THAT(truncated.what(), Catch::StartsWith("t.map:3: unexpected end of file") && Catch::Contains("width W"));
  const MapError blank = mapError("type octile\n\nheight 2\nwidth 3\nmap\n");
  CHECK_THAT(blank.what(), Catch::StartsWith("t.map:2: ") && Catch::Contains("empty line"));
}

TEST_CASE("map: bad header lines") {
  CHECK_THAT(mapError("type\nheight 2\nwidth 3\nmap\n").what(), Catch::StartsWith("t.map:1: expected 'type <name>'"));
  CHECK_THAT(mapError("type octile extra\nheight 2\n").what(), Catch::StartsWith("t.map:1: expected 'type <name>'"));
  CHECK_THAT(mapError("kind octile\nheight 2\n").what(),
             Catch::StartsWith("t.map:1: bad header line: expected 'type octile', got 'kind octile'"));
  CHECK_THAT(mapError("type octile\nheight\nwidth 3\n").what(), Catch::StartsWith("t.map:2: expected 'height N'"));
  CHECK_THAT(mapError("type octile\nheight 2 3\nwidth 3\n").what(), Catch::StartsWith("t.map:2: expected 'height N'"));
  CHECK_THAT(mapError(kHeader.substr(0, kHeader.size() - 4) + "map x\n.@.\nGTW\n").what(),
             Catch::StartsWith("t.map:4: expected 'map'"));
}

TEST_CASE("map: duplicated header lines") {
  const MapError type = mapError("type octile\ntype octile\nheight 2\n");
  CHECK_THAT(type.what(), Catch::StartsWith("t.map:2: duplicated header line 'type'"));
  const MapError height = mapError("type octile\nheight 2\nheight 2\nwidth 3\n");
  CHECK_THAT(height.what(), Catch::StartsWith("t.map:3: duplicated header line 'height'"));
  const MapError width = mapError("type octile\nheight 2\nwidth 3\nwidth 3\nmap\n");
  CHECK_THAT(width.what(), Catch::StartsWith("t.map:4: duplicated header line 'width'"));
}

TEST_CASE("map: sizes that are not positive numbers") {
  CHECK(mapError("type octile\nheight abc\nwidth 3\nmap\n").what() ==
        std::string("t.map:2: height must be a non-negative integer, got 'abc'"));
  CHECK(mapError("type octile\nheight 2\nwidth 3x\nmap\n").what() ==
        std::string("t.map:3: width must be a non-negative integer, got '3x'"));
  CHECK(mapError("type octile\nheight -2\nwidth 3\nmap\n").what() ==
        std::string("t.map:2: height must not be negative, got '-2'"));
  CHECK(mapError("type octile\nheight 2\nwidth 0\nmap\n").what() ==
        std::string("t.map:3: width must be at least 1, got '0'"));
  CHECK_THAT(mapError("type octile\nheight +2\nwidth 3\nmap\n").what(), Catch::StartsWith("t.map:2: height must be"));
  CHECK_THAT(mapError("type octile\nheight 2.5\nwidth 3\nmap\n").what(), Catch::StartsWith("t.map:2: height must be"));
}

TEST_CASE("map: sizes over the grid limit are refused before anything is allocated") {
  CHECK(mapError("type octile\nheight 8193\nwidth 3\nmap\n").what() ==
        std::string("t.map:2: height '8193' exceeds the limit of 8192"));
  // Would need exabytes if allocated, and does not even fit an int.
  CHECK(mapError("type octile\nheight 2\nwidth 99999999999999999999999\nmap\n").what() ==
        std::string("t.map:3: width '99999999999999999999999' exceeds the limit of 8192"));
  // The largest legal header with a short body fails on the missing rows, quickly.
  CHECK_THAT(mapError("type octile\nheight 8192\nwidth 8192\nmap\n").what(),
             Catch::StartsWith("t.map:5: too few rows: expected 8192, got 0"));
}

TEST_CASE("map: row of the wrong length says what it found") {
  CHECK(mapError(kHeader + ".@.\nGT\n").what() == std::string("t.map:6: row y=1 has 2 cells, expected 3"));
  CHECK(mapError(kHeader + ".@..\nGTW\n").what() == std::string("t.map:5: row y=0 has 4 cells, expected 3"));
  CHECK(mapError(kHeader + ".@.\n\nGTW\n").what() == std::string("t.map:6: row y=1 is empty, expected 3 cells"));
  // Trailing blanks are allowed and ignored; the message says so instead of
  // miscounting what the user sees.
  CHECK(mapError(kHeader + ". \nGTW\n").what() ==
        std::string("t.map:5: row y=0 has 1 cell (and 1 trailing blank, ignored), expected 3"));
  CHECK(mapError(kHeader + ".@.\nG \t \r\n").what() ==
        std::string("t.map:6: row y=1 has 1 cell (and 3 trailing blanks, ignored), expected 3"));
  CHECK(mapError(kHeader + "   \nGTW\n").what() ==
        std::string("t.map:5: row y=0 is empty (and 3 trailing blanks, ignored), expected 3 cells"));
  // A blank inside a row is a wrong character, whatever the row's length.
  CHECK_THAT(mapError(kHeader + ". @.\nGTW\n").what(),
             Catch::StartsWith("t.map:5: unknown cell character ' ' (space) at column 2"));
}

TEST_CASE("map: a UTF-8 byte order mark is skipped, a UTF-16 one is named") {
  CHECK(readMapText("\xEF\xBB\xBF" + kSmall) == readMapText(kSmall));
  CHECK(mapError("\xFF\xFEt\0y\0").what() ==
        std::string("t.map:1: UTF-16 text (byte order mark at the start); save the file as UTF-8 or ASCII"));
  CHECK(mapError("\xFE\xFF\0t").what() ==
        std::string("t.map:1: UTF-16 text (byte order mark at the start); save the file as UTF-8 or ASCII"));
  // Only at the very start, and only the whole mark.
  CHECK_THAT(mapError("\xEF\xBBtype octile\n").what(), Catch::StartsWith("t.map:1: binary data (byte 0xEF at column 1)"));
  CHECK_THAT(mapError(kHeader + "\xEF\xBB\xBF.@.\nGTW\n").what(), Catch::StartsWith("t.map:5: binary data (byte 0xEF"));
  CHECK_THAT(mapError("\xEF\xBB\xBF\xEF\xBB\xBF" + kSmall).what(), Catch::StartsWith("t.map:1: binary data (byte 0xEF"));
}

TEST_CASE("map: unknown cell character names the character and the column") {
  CHECK(mapError(kHeader + ".@.\nGxW\n").what() ==
        std::string("t.map:6: unknown cell character 'x' at column 2 (passable: . G, blocked: @ O T S W)"));
  CHECK_THAT(mapError(kHeader + ". .\nGTW\n").what(), Catch::StartsWith("t.map:5: unknown cell character ' ' (space) at column 2"));
  CHECK_THAT(mapError(kHeader + ".\t.\nGTW\n").what(), Catch::StartsWith("t.map:5: unknown cell character tab at column 2"));
  CHECK_THAT(mapError(kHeader + "..g\nGTW\n").what(), Catch::StartsWith("t.map:5: unknown cell character 'g' at column 3"));
}

TEST_CASE("map: too few rows") {
  CHECK(mapError(kHeader + ".@.\n").what() == std::string("t.map:6: too few rows: expected 2, got 1 (end of file)"));
  CHECK(mapError(kHeader + ".@.").what() == std::string("t.map:6: too few rows: expected 2, got 1 (end of file)"));
  CHECK_THAT(mapError(kHeader).what(), Catch::StartsWith("t.map:5: too few rows: expected 2, got 0"));
}

TEST_CASE("map: extra non-blank rows after the map") {
  CHECK(mapError(kSmall + "...\n").what() == std::string("t.map:7: extra non-blank line after the 2 map rows: '...'"));
  CHECK_THAT(mapError(kSmall + "\n\n  x\n").what(), Catch::StartsWith("t.map:9: extra non-blank line"));
}

TEST_CASE("map: over-long lines are refused without buffering them") {
  const std::string huge(Grid::kMaxSide + 1000, '.');
  CHECK_THAT(mapError("type octile\nheight 1\nwidth 8192\nmap\n" + huge + "\n").what(),
             Catch::StartsWith("t.map:5: line longer than"));
  CHECK_THAT(mapError(huge).what(), Catch::StartsWith("t.map:1: line longer than"));
  // A full-width row with trailing blanks is still fine.
  const Grid wide = readMapText("type octile\nheight 1\nwidth 8192\nmap\n" + std::string(8192, '.') + "   \r\n");
  CHECK(wide.width() == 8192);
}

TEST_CASE("writeMap output reads back identically") {
  Grid g(37, 11);
  for (int i = 0; i < g.cellCount(); ++i)
    if ((i * 7919) % 5 < 2) g.setBlocked(i, true);
  std::stringstream s;
  writeMap(s, g);
  const Grid back = readMap(s, "round-trip");
  CHECK(back == g);
  CHECK(back.blockedCount() > 0);
  // Blocked letters other than '@' come back as '@'.
  std::stringstream s2;
  writeMap(s2, readMapText(kSmall));
  CHECK(s2.str() == kHeader + ".@.\n.@@\n");
}

TEST_CASE("the real MovingAI maps in assets read with their sizes") {
  struct Want {
    const char* file;
    int width, height;
  };
  for (const Want w : {Want{"den520d.map", 256, 257}, Want{"brc202d.map", 530, 481}, Want{"ost003d.map", 194, 194}}) {
    const Grid g = loadMap(std::string(REPLAN_ASSETS_DIR) + "/maps/" + w.file);
    CHECK(g.width() == w.width);
    CHECK(g.height() == w.height);
    CHECK(g.blockedCount() > 0);
    CHECK(g.blockedCount() < g.cellCount());
  }
}

TEST_CASE("loadMap reports files that cannot be read") {
  const std::string missing = "/nonexistent-dir/none.map";
  try {
    loadMap(missing);
    FAIL("no error");
  } catch (const MapError& e) {
    CHECK(e.what() == missing + ": No such file or directory");
    CHECK(e.file() == missing);
  }
  CHECK_THROWS_WITH(loadMap(REPLAN_ASSETS_DIR), Catch::EndsWith(": is a directory"));
}

// --- .scen -------------------------------------------------------------------

const std::string kScenLine = "0\tt.map\t3\t2\t0\t0\t2\t0\t2.00000000\n";

TEST_CASE("scenario lines read with version header, tabs or spaces") {
  const auto e = readScenText("version 1\n" + kScenLine + "3 maps/t.map 3 2 2 0 0 1  1.41421356\r\n");
  REQUIRE(e.size() == 2);
  CHECK(e[0].bucket == 0);
  CHECK(e[0].map == "t.map");
  CHECK(e[0].mapWidth == 3);
  CHECK(e[0].mapHeight == 2);
  CHECK(e[0].start == Point{0, 0});
  CHECK(e[0].goal == Point{2, 0});
  CHECK(e[0].optimal == 2.0);
  CHECK(e[0].line == 2);
  CHECK(e[1].bucket == 3);
  CHECK(e[1].map == "maps/t.map");
  CHECK(e[1].goal == Point{0, 1});
  CHECK(e[1].optimal == Approx(1.41421356));
  CHECK(e[1].line == 3);
  // Without the version line, and with another version number.
  CHECK(readScenText(kScenLine).at(0).line == 1);
  CHECK(readScenText("version 1.0\n" + kScenLine + "\n\n").size() == 1);
}

TEST_CASE("scenario with only a version line has zero entries") {
  CHECK(readScenText("version 1\n").empty());
  CHECK(readScenText("version 1\r\n\r\n").empty());
  CHECK(scenError("").line() == 1);
  CHECK_THAT(scenError("").reason(), Catch::Contains("empty file"));
}

TEST_CASE("scenario: wrong field count") {
  CHECK(scenError("version 1\n0 t.map 3 2 0 0 2 0\n").what() ==
        std::string("t.scen:2: expected 9 fields 'bucket map width height start-x start-y goal-x goal-y optimal', got 8"));
  // A map name with a space splits into an extra field.
  CHECK_THAT(scenError("version 1\n" + kScenLine + "0 my map 3 2 0 0 2 0 2\n").what(),
             Catch::StartsWith("t.scen:3: expected 9 fields") && Catch::EndsWith("got 10"));
  CHECK_THAT(scenError("version\n").what(), Catch::StartsWith("t.scen:1: expected 'version N'"));
  CHECK_THAT(scenError("version one\n").what(), Catch::StartsWith("t.scen:1: expected 'version N'"));
  CHECK_THAT(scenError(kScenLine + "version 1\n").what(), Catch::StartsWith("t.scen:2: 'version' is only allowed"));
  CHECK_THAT(scenError("version 1\n\n" + kScenLine).what(), Catch::StartsWith("t.scen:2: empty line inside"));
}

TEST_CASE("scenario: fields that are not numbers") {
  CHECK(scenError("version 1\n0 t.map 3 2 0 zero 2 0 2\n").what() ==
        std::string("t.scen:2: start y must be a non-negative integer, got 'zero'"));
  CHECK(scenError("version 1\nb t.map 3 2 0 0 2 0 2\n").what() ==
        std::string("t.scen:2: bucket must be a non-negative integer, got 'b'"));
  CHECK(scenError("version 1\n0 t.map 3 2 0 0 2 0 two\n").what() ==
        std::string("t.scen:2: optimal length must be a number, got 'two'"));
  CHECK_THAT(scenError("0 t.map 3 2 0 0 2 0 2.0x\n").what(), Catch::StartsWith("t.scen:1: optimal length must be"));
  CHECK_THAT(scenError("0 t.map 3 2 0 0 2 0 inf\n").what(), Catch::StartsWith("t.scen:1: optimal length must be"));
  CHECK_THAT(scenError("0 t.map 3 2 0 0 2.5 0 2\n").what(), Catch::StartsWith("t.scen:1: goal x must be"));
}

TEST_CASE("scenario: numbers are strict (no '+', no overflow, no nan or inf)") {
  for (const char* version : {"nan", "inf", "-inf", "1e999", "-1", "+1", "0x1", "1,0"}) {
    INFO(version);
    CHECK(scenError(std::string("version ") + version + "\n" + kScenLine).what() ==
          "t.scen:1: expected 'version N' with N a non-negative number (e.g. 'version 1'), got 'version " +
              std::string(version) + "'");
  }
  for (const char* optimal : {"nan", "1e999", "+2", "0x2", "2,0"}) {
    INFO(optimal);
    CHECK_THAT(scenError(std::string("0 t.map 3 2 0 0 2 0 ") + optimal + "\n").what(),
               Catch::StartsWith("t.scen:1: optimal length must be a number"));
  }
  CHECK(scenError("0 t.map 3 2 0 0 +2 0 2\n").what() ==
        std::string("t.scen:1: goal x must be a non-negative integer, got '+2'"));
  CHECK(scenError("0 t.map 3 99999999999999999999 0 0 2 0 2\n").what() ==
        std::string("t.scen:1: map height '99999999999999999999' exceeds the limit of 8192"));
  CHECK(scenError("0 t.map 4294967299 2 0 0 2 0 2\n").what() ==
        std::string("t.scen:1: map width '4294967299' exceeds the limit of 8192"));
  CHECK(readScenText("version 1e0\n" + kScenLine).size() == 1);
}

TEST_CASE("scenario: a UTF-8 byte order mark is skipped") {
  const auto plain = readScenText("version 1\n" + kScenLine);
  const auto marked = readScenText("\xEF\xBB\xBFversion 1\n" + kScenLine);
  REQUIRE(marked.size() == 1);
  CHECK(marked[0].goal == plain[0].goal);
  CHECK(readScenText("\xEF\xBB\xBF" + kScenLine).size() == 1);
}

TEST_CASE("map: header numbers are strict") {
  for (const char* h : {"+2", " 2x", "2.0", "0x2", "-2", "4294967298", "99999999999999999999"}) {
    INFO(h);
    const MapError e = mapError(std::string("type octile\nheight ") + h + "\nwidth 3\nmap\n.@.\nGTW\n");
    CHECK(e.line() == 2);
    CHECK_THAT(e.reason(), Catch::StartsWith("height") || Catch::StartsWith("expected 'height N'"));
  }
}

TEST_CASE("scenario: negative values") {
  CHECK(scenError("version 1\n0 t.map 3 2 -1 0 2 0 2\n").what() ==
        std::string("t.scen:2: start x must not be negative, got '-1'"));
  CHECK(scenError("version 1\n0 t.map 3 2 0 0 2 0 -2\n").what() ==
        std::string("t.scen:2: optimal length must not be negative, got '-2'"));
  CHECK_THAT(scenError("-1 t.map 3 2 0 0 2 0 2\n").what(), Catch::StartsWith("t.scen:1: bucket must not be negative"));
  CHECK_THAT(scenError("0 t.map 0 2 0 0 0 0 2\n").what(), Catch::StartsWith("t.scen:1: map size 0x2 must be at least"));
}

TEST_CASE("scenario: coordinates outside the scenario's own map size") {
  CHECK(scenError("version 1\n0 t.map 3 2 3 0 2 0 2\n").what() ==
        std::string("t.scen:2: start (3,0) is outside the 3x2 map"));
  CHECK(scenError("version 1\n" + kScenLine + "0 t.map 3 2 0 0 1 2 2\n").what() ==
        std::string("t.scen:3: goal (1,2) is outside the 3x2 map"));
}

TEST_CASE("scenario checked against a grid: size, blocked start or goal") {
  const Grid g = readMapText(kSmall);  // .@. / GTW
  CHECK(readScenText("version 1\n" + kScenLine, &g).size() == 1);
  CHECK(scenError("version 1\n0 t.map 4 2 0 0 2 0 2\n", &g).what() ==
        std::string("t.scen:2: map size 4x2 differs from the map's 3x2"));
  CHECK(scenError("version 1\n" + kScenLine + "0 t.map 3 2 1 0 2 0 2\n", &g).what() ==
        std::string("t.scen:3: start (1,0) is a blocked cell"));
  CHECK(scenError("version 1\n0 t.map 3 2 0 0 2 1 2\n", &g).what() ==
        std::string("t.scen:2: goal (2,1) is a blocked cell"));
  CHECK(scenError("version 1\n0 t.map 3 2 0 0 0 2 2\n", &g).what() ==
        std::string("t.scen:2: goal (0,2) is outside the 3x2 map"));
}

TEST_CASE("scenario: more than kMaxScenarioEntries lines is an error") {
  std::string text = "version 1\n";
  text.reserve(kScenLine.size() * (kMaxScenarioEntries + 2));
  for (size_t i = 0; i < kMaxScenarioEntries; ++i) text += kScenLine;
  CHECK(readScenText(text).size() == kMaxScenarioEntries);
  text += kScenLine;
  const MapError e = scenError(text);
  CHECK(e.line() == static_cast<int>(kMaxScenarioEntries) + 2);
  CHECK_THAT(e.reason(), Catch::Contains("more than 1000000 scenario entries"));
}

TEST_CASE("writeScenario output reads back identically") {
  std::vector<ScenarioEntry> in = {
      {0, "maps/dao/den520d.map", 256, 257, {1, 2}, {3, 4}, 2.82842712, 0},
      {12, "x.map", 8, 9, {7, 8}, {0, 0}, 48.5, 0},
      {1, "x.map", 8, 9, {0, 0}, {0, 1}, 1.0 / 3.0, 0},  // needs more than 8 decimals
  };
  std::stringstream s;
  writeScenario(s, in);
  CHECK_THAT(s.str(), Catch::StartsWith("version 1\n0\tmaps/dao/den520d.map\t256\t257\t1\t2\t3\t4\t2.82842712\n"));
  const auto back = readScenario(s, "round-trip");
  REQUIRE(back.size() == in.size());
  for (size_t i = 0; i < in.size(); ++i) {
    CHECK(back[i].bucket == in[i].bucket);
    CHECK(back[i].map == in[i].map);
    CHECK(back[i].mapWidth == in[i].mapWidth);
    CHECK(back[i].mapHeight == in[i].mapHeight);
    CHECK(back[i].start == in[i].start);
    CHECK(back[i].goal == in[i].goal);
    CHECK(back[i].optimal == in[i].optimal);  // exact
    CHECK(back[i].line == static_cast<int>(i) + 2);
  }
  std::stringstream bad;
  CHECK_THROWS_AS(writeScenario(bad, {{0, "my map", 3, 2, {0, 0}, {1, 0}, 1.0, 0}}), std::invalid_argument);
}

TEST_CASE("the shipped .scen files are genuine MovingAI scenarios for their maps") {
  for (const std::string name : {"den520d.map", "ost003d.map", "brc202d.map"}) {
    INFO(name);
    const std::string dir = std::string(REPLAN_ASSETS_DIR) + "/maps/";
    const Grid g = loadMap(dir + name);
    const auto entries = loadScenario(dir + name + ".scen", &g);  // sizes match, starts and goals free
    REQUIRE(entries.size() == 200);
    CHECK_THAT(slurp(dir + name + ".scen"), Catch::StartsWith("version 1\n"));
    for (size_t i = 0; i < entries.size(); ++i) {
      const ScenarioEntry& e = entries[i];
      CHECK(e.map == name);
      CHECK(e.bucket == static_cast<int>(e.optimal / 4));
      if (i > 0) CHECK(entries[i - 1].bucket <= e.bucket);
      if (i % 10 == 0) CHECK(std::abs(oracle::shortestCost(g, e.start, e.goal) - e.optimal) < 1e-8);
    }
  }
}

// --- atomic save -----------------------------------------------------------

TEST_CASE("saveMap replaces the content atomically and leaves no temp files") {
  TempDir dir;
  const std::string path = (dir.path / "m.map").string();
  Grid a(5, 4);
  a.setBlocked(Point{1, 1}, true);
  saveMap(path, a);
  CHECK(dir.files() == std::vector<std::string>{"m.map"});
  CHECK(loadMap(path) == a);

  Grid b(7, 3);
  b.setBlocked(Point{6, 2}, true);
  saveMap(path, b);
  CHECK(dir.files() == std::vector<std::string>{"m.map"});
  CHECK(loadMap(path) == b);
  std::ostringstream expected;
  writeMap(expected, b);
  CHECK(slurp(path) == expected.str());
}

TEST_CASE("saveScenario writes a file loadScenario reads back") {
  TempDir dir;
  const std::string path = (dir.path / "s.scen").string();
  saveScenario(path, {{2, "m.map", 5, 4, {0, 0}, {4, 3}, 8.5, 0}});
  const auto back = loadScenario(path);
  REQUIRE(back.size() == 1);
  CHECK(back[0].goal == Point{4, 3});
  CHECK(back[0].optimal == 8.5);
  CHECK(dir.files() == std::vector<std::string>{"s.scen"});
}

TEST_CASE("saving into a missing directory throws and loses nothing") {
  TempDir dir;
  const std::string missing = (dir.path / "no-such-dir" / "m.map").string();
  CHECK_THROWS_WITH(saveMap(missing, Grid(2, 2)), missing + ": No such file or directory");
  CHECK(dir.files().empty());
  CHECK_THROWS_WITH(writeFileAtomically(missing, "x"), missing + ": No such file or directory");
}

TEST_CASE("a failed save keeps the old file and removes its temp file") {
  TempDir dir;
  // The target is a non-empty directory: the rename fails after the temp file was written.
  const fs::path target = dir.path / "taken";
  fs::create_directories(target / "inside");
  CHECK_THROWS_WITH(writeFileAtomically(target.string(), "new"), Catch::StartsWith(target.string() + ": "));
  CHECK(dir.files() == std::vector<std::string>{"taken"});
  CHECK(fs::is_directory(target / "inside"));

  // An existing file survives a failed save of something else next to it.
  const std::string path = (dir.path / "keep.map").string();
  saveMap(path, Grid(3, 3));
  const std::string before = slurp(path);
  CHECK_THROWS(writeFileAtomically((dir.path / "taken").string(), "other"));
  CHECK(slurp(path) == before);
  CHECK(dir.files() == std::vector<std::string>{"keep.map", "taken"});
}
