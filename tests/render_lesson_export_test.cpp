// replan-cli render --lesson: the frames of a shipped lesson (its title card,
// then one per lesson step: an expansion step, or a move with play_by =
// "move"; the title card and pauses held for --pause-frames or
// --pause-seconds, the caption strip over the panes), and a bad lesson is
// exit 2 with FILE:LINE.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "lesson_texts.h"
#include "png.h"
#include "replan/lesson.h"
#include "replan/render/theme.h"
#include "replan/session/playback.h"
#include "run_cli.h"
#include "video_probe.h"

namespace fs = std::filesystem;
using namespace cli_test;

namespace {

size_t frameCount(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir))
    n += std::regex_match(e.path().filename().string(), std::regex(R"(frame_\d{5}\.png)"));
  return n;
}

// The frames the export's rule gives (the title card P frames, the initial
// state, a frame every lesson step, a pause P frames, the final state once
// more unless the last step drew it).
uint64_t expectedFrames(const replan::Lesson& lesson, uint64_t pauseFrames, int* pauses) {
  replan::session::Playback player(replan::session::RunSpec::fromLesson(lesson));
  uint64_t frames = pauseFrames + 1;
  bool lastDrawn = true;
  auto hold = [&] {
    if (!player.paused()) return;
    frames += pauseFrames - 1;
    ++*pauses;
  };
  hold();
  while (!player.finished()) {
    player.advance(player.lessonUnit());  // leaves a pause first
    lastDrawn = !player.finished();
    frames += lastDrawn;
    hold();
  }
  return frames + (lastDrawn ? 0 : 1);
}

const std::string kLessons = REPLAN_ASSETS_DIR "/lessons/";

}  // namespace

TEST_CASE("render --lesson exports one frame per lesson step and holds the pauses", "[render][lesson]") {
  const std::string file = kLessons + "01-astar-fgh.lesson";
  int pauses = 0;
  const uint64_t expected = expectedFrames(replan::loadLesson(file), 3, &pauses);
  REQUIRE(pauses == 2);
  const fs::path dir = scratch() / "lesson01";
  const Run r = cli({"render", "--lesson", file, "--out", dir.string(), "--size", "320x240", "--pause-frames", "3"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(frameCount(dir) == expected);
  CHECK(r.out.find("wrote " + std::to_string(expected) + " frames") != std::string::npos);

  // The first frame's caption strip holds text: more than its background colour.
  int w = 0, h = 0;
  const std::vector<uint8_t> px = replan::headless::readPng((dir / "frame_00000.png").string(), w, h);
  std::set<uint32_t> colours;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 4;
      colours.insert(static_cast<uint32_t>(px[i]) << 16 | static_cast<uint32_t>(px[i + 1]) << 8 | px[i + 2]);
    }
  CHECK(colours.size() > 2);
}

TEST_CASE("render --lesson of a lesson played by move exports one frame per move", "[render][lesson]") {
  // The wall lesson (two panes) played by move: play_by on line 1.
  std::ifstream in(kLessons + "02-replan-vs-repair.lesson");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path file = scratch() / "by-move.lesson";
  std::ofstream(file) << "play_by = \"move\"\n" << text;
  const replan::Lesson lesson = replan::loadLesson(file.string());
  REQUIRE(lesson.playBy == replan::LessonMoment::Move);
  int pauses = 0;
  const uint64_t expected = expectedFrames(lesson, 2, &pauses);
  REQUIRE(pauses == 2);
  // By the player: the title card twice, one frame first, one per lesson
  // step (each a move, a pause or the end), and a pause's frame held once
  // more (--pause-frames 2).
  replan::session::Playback player(replan::session::RunSpec::fromLesson(lesson));
  uint64_t advances = 0;
  while (!player.finished()) {
    const uint64_t before = player.totalMoves();
    player.advance(player.lessonUnit());
    ++advances;
    REQUIRE((player.totalMoves() > before || player.paused() || player.finished()));
  }
  CHECK(expected == 2 + 1 + advances + static_cast<uint64_t>(pauses));
  replan::Lesson bySteps = lesson;
  bySteps.playBy = replan::LessonMoment::Step;
  int stepPauses = 0;
  CHECK(expected < expectedFrames(bySteps, 2, &stepPauses));  // fewer frames than one per expansion step

  const fs::path dir = scratch() / "by-move";
  const Run r = cli({"render", "--lesson", file.string(), "--out", dir.string(), "--size", "160x120", "--pause-frames", "2"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(frameCount(dir) == expected);
  CHECK(r.out.find("wrote " + std::to_string(expected) + " frames") != std::string::npos);
}

TEST_CASE("render --lesson to a video plays at the lesson's speed, the title card and pauses held 3 s", "[render][lesson]") {
  const std::string file = kLessons + "01-astar-fgh.lesson";
  const replan::Lesson lesson = replan::loadLesson(file);
  REQUIRE(lesson.speed == 2.0);
  int pauses = 0;
  const uint64_t expected = expectedFrames(lesson, 6, &pauses);  // --pause-seconds 3 at 2 frames/s
  const fs::path video = scratch() / "lesson01.mp4";
  const Run r = cli({"render", "--lesson", file, "--out", video.string(), "--size", "160x120"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  const video_test::Probe p = video_test::probe(video.string());
  CHECK(p.frames == static_cast<int>(expected));
  CHECK(p.rate.num == 2 * p.rate.den);
}

TEST_CASE("render --lesson: the default folder is NAME-frames, the run options are the lesson's", "[render][lesson]") {
  const fs::path work = scratch() / "default-out";
  fs::create_directories(work);
  const Run r = cli({"render", "--lesson", kLessons + "01-astar-fgh.lesson", "--size", "200x150", "--every", "50",
                     "--pause-frames", "1"},
                    work);
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(frameCount(work / "01-astar-fgh-frames") > 2);

  const Run clash = cli({"render", "--lesson", kLessons + "01-astar-fgh.lesson", "--planner", "astar"}, work);
  CHECK(clash.code == 2);
  CHECK(clash.err.find("--planner: the lesson sets it") != std::string::npos);
  const Run noOut = cli({"render"}, work);
  CHECK(noOut.code == 2);
  CHECK(noOut.err.find("--out is required") != std::string::npos);
}

TEST_CASE("render --lesson with a bad lesson is exit 2 with FILE:LINE and writes nothing", "[render][lesson]") {
  const fs::path bad = scratch() / "bad.lesson";
  std::ofstream(bad) << "map_ascii = '''\n...\n'''\nstart = [0, 0]\ngoal = [2, 0]\n[[pane]]\nplanner = \"no-such\"\n";
  const fs::path dir = scratch() / "bad-frames";
  const Run r = cli({"render", "--lesson", bad.string(), "--out", dir.string()});
  CHECK(r.code == 2);
  CHECK(r.err.rfind(bad.string() + ":7:", 0) == 0);
  CHECK_FALSE(fs::exists(dir));
}

// A one-row corridor: the agent stands on (0,0) until its first move and on
// (1,0) after it, so a change blocking that cell is refused by the navigator.
std::string refusedLesson(const std::string& moment, const std::string& cell) {
  return "map_ascii = '''\n......\n'''\n"      // 1-3
         "start = [0, 0]\ngoal = [5, 0]\n"     // 4-5
         "[[pane]]\nplanner = \"dstar-lite\"\n"  // 6-7
         "[[change]]\n" +                      // 8
         moment + "\n"                         // 9
         "do = [\"block " + cell + "\"]\n";    // 10
}

TEST_CASE("render --lesson reports refused at_step changes as it does at_move ones, with FILE:LINE",
          "[render][lesson]") {
  std::vector<int> codes;
  for (const auto& [moment, cell] : {std::pair<std::string, std::string>{"at_move = 1", "1,0"},
                                     std::pair<std::string, std::string>{"at_step = 1", "0,0"}}) {
    INFO(moment);
    const fs::path file = scratch() / "refused.lesson";
    std::ofstream(file) << refusedLesson(moment, cell);
    const Run r = cli({"render", "--lesson", file.string(), "--size", "96x64", "--out", (scratch() / "refused").string()});
    INFO(r.err);
    codes.push_back(r.code);
    CHECK_THAT(r.err, Catch::Contains("replan-cli render: dstar-lite: change at " + file.string() + ":10 refused (" +
                                      cell + ": the agent's cell or the goal)"));
    CHECK_THAT(r.err, Catch::Contains("dstar-lite: reached"));
  }
  CHECK(codes == std::vector<int>{0, 0});  // a refusal is a note, the export still succeeds
}

namespace {

// The lesson_text lesson with a pause and a change at the same move, three
// panes side by side, a known world: the wall shows as blocked cells.
fs::path pauseAndChangeLesson(bool pauseFirst) {
  const fs::path file = scratch() / (pauseFirst ? "pause-first.lesson" : "change-first.lesson");
  std::ofstream(file) << lesson_text::pauseAndChange(pauseFirst, lesson_text::kThreePanes, "known");
  return file;
}

// Pixels of colour `c` in each third of the image (a pane each).
std::vector<size_t> countPerThird(const std::vector<uint8_t>& px, int w, int h, ImU32 c) {
  std::vector<size_t> n(3, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 4;
      if (IM_COL32(px[i], px[i + 1], px[i + 2], 255) == c) ++n[static_cast<size_t>(x * 3 / w)];
    }
  return n;
}

}  // namespace

TEST_CASE("render --lesson: the frame at a pause shows the world as the file orders the pause and the change, in every pane",
          "[render][lesson]") {
  std::vector<std::vector<size_t>> walls;
  for (const bool pauseFirst : {true, false}) {
    INFO((pauseFirst ? "the pause, then the change" : "the change, then the pause"));
    const fs::path dir = scratch() / (pauseFirst ? "pause-first-frames" : "change-first-frames");
    const Run r = cli({"render", "--lesson", pauseAndChangeLesson(pauseFirst).string(), "--out", dir.string(), "--size",
                       "1280x720", "--every", "100000", "--pause-frames", "1"});
    INFO(r.err);
    REQUIRE(r.code == 0);
    REQUIRE(frameCount(dir) == 4);  // the title card, the start, the pause, the end
    int w = 0, h = 0;
    const std::vector<uint8_t> px = replan::headless::readPng((dir / "frame_00002.png").string(), w, h);
    walls.push_back(countPerThird(px, w, h, replan::render::Theme::dark().blockedCell));
  }
  for (size_t pane = 0; pane < 3; ++pane) {
    INFO("pane " << pane + 1 << ": " << walls[0][pane] << " wall pixels with the pause first, " << walls[1][pane]
                 << " with the change first");
    // Four wall cells more (cells are about 27 px) with the change written first.
    CHECK(walls[1][pane] >= walls[0][pane] + 4 * 20 * 20 / 2);
  }
}

TEST_CASE("render --lesson: the title card first, held as long as a pause, --pause-seconds at the frame rate",
          "[render][lesson]") {
  const std::string file = kLessons + "05-tie-breaking.lesson";
  const replan::Lesson lesson = replan::loadLesson(file);
  REQUIRE(lesson.speed == 10.0);
  int pauses = 0;
  const uint64_t expected = expectedFrames(lesson, 5, &pauses);  // 0.5 s at the lesson's 10 frames/s
  REQUIRE(pauses == 2);
  const fs::path dir = scratch() / "title-card";
  const Run r = cli({"render", "--lesson", file, "--out", dir.string(), "--size", "320x180", "--pause-seconds", "0.5"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(frameCount(dir) == expected);
  // The title card's frames are the same picture, and the next frame differs.
  auto pixels = [&](int k) {
    int w = 0, h = 0;
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    return replan::headless::readPng((dir / name).string(), w, h);
  };
  for (int k = 1; k < 5; ++k) CHECK(pixels(k) == pixels(0));
  CHECK(pixels(5) != pixels(0));

  const Run both = cli({"render", "--lesson", file, "--out", dir.string(), "--pause-seconds", "1", "--pause-frames", "2"});
  CHECK(both.code == 2);
  CHECK(both.err.find("--pause-seconds: give --pause-frames or --pause-seconds, not both") != std::string::npos);
  const Run plain = cli({"render", "--out", dir.string(), "--pause-seconds", "1"});
  CHECK(plain.code == 2);
  CHECK(plain.err.find("--pause-seconds: only with --lesson") != std::string::npos);
}

TEST_CASE("render --spec exports a saved run: a plain one without title card, a lesson with it", "[render][lesson]") {
  using replan::session::RunSpec;
  RunSpec plain = RunSpec::plain(replan::Grid(12, 6, replan::Connectivity::Four), {0, 2}, {11, 2},
                                 {{"astar", {}}, {"dstar-lite", {}}});
  plain.addChanges({{2, {5, 2}, true, 1, {}}});
  const fs::path file = scratch() / "plain.run";
  replan::session::saveRunSpec(file.string(), plain);
  // The frames by the export's rule: the start, every step, the end.
  replan::session::Playback counted(plain);
  const uint64_t expected = counted.play({}, [](const replan::session::Playback::Frame&) {});
  uint64_t steps = 0;
  replan::session::Playback stepped(plain);
  while (stepped.stepOnce()) ++steps;
  CHECK(expected == steps + 1);  // the start, then one per step, the last one the final state
  const fs::path dir = scratch() / "plain-run";
  const Run r = cli({"render", "--spec", file.string(), "--out", dir.string(), "--size", "160x90"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(frameCount(dir) == expected);
  CHECK_THAT(r.err, Catch::Contains("dstar-lite: reached"));

  const fs::path lessonRun = scratch() / "lesson.run";
  replan::session::saveRunSpec(lessonRun.string(), replan::session::loadRunSpec(kLessons + "01-astar-fgh.lesson"));
  int pauses = 0;
  const uint64_t withCard = expectedFrames(replan::loadLesson(lessonRun.string()), 2, &pauses);
  const fs::path ldir = scratch() / "lesson-run";
  const Run l = cli({"render", "--spec", lessonRun.string(), "--out", ldir.string(), "--size", "160x90", "--pause-frames", "2"});
  INFO(l.err);
  REQUIRE(l.code == 0);
  CHECK(frameCount(ldir) == withCard);
  const Run clash = cli({"render", "--spec", file.string(), "--lesson", lessonRun.string(), "--out", ldir.string()});
  CHECK(clash.code == 2);
}
