// Lessons in the GUI: a shipped lesson opened from the command line waits on
// its title card (title in the window's title and the caption strip, the
// card over the panes), Space starts it, it plays to its first pause
// (caption over the panes, playback stopped, every pane at the pause's move),
// Space resumes; at the end Space does nothing and R goes back to the title
// card; PageUp / PageDown jump between pauses; a pause and a change at one
// move show the world as the file orders them in every pane; captions fill
// their live values; File > Open and recent files go through the same
// openFile; a bad lesson is a file:line message and the document (with
// unsaved edits: asked first) is kept.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "gui_harness.h"
#include "lesson_texts.h"
#include "replan/session/scene.h"
#include "png.h"

namespace fs = std::filesystem;
using gui_test::Harness;
using replan::ui::App;

namespace {

const std::string kLesson = REPLAN_ASSETS_DIR "/lessons/02-replan-vs-repair.lesson";

fs::path scratchDir() {
  const fs::path d = fs::temp_directory_path() / ("replan-gui-lesson-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

bool playUntilPaused(Harness& h, int maxFrames) {
  for (int i = 0; i < maxFrames; ++i) {
    h.frame();
    if (h.app().lessonPlayback() && h.app().lessonPlayback()->paused()) return true;
  }
  return false;
}

const replan::ui::AppMessage* lastError(const App& app) {
  for (auto it = app.messages().rbegin(); it != app.messages().rend(); ++it)
    if (it->error) return &*it;
  return nullptr;
}

}  // namespace

TEST_CASE("a lesson from the command line waits on its title card, Space starts it and resumes it", "[gui][lesson]") {
  Harness h(1280, 800, "", [](replan::ui::AppOptions& o) { o.files = {kLesson}; });
  App& app = h.app();
  REQUIRE(app.lesson() != nullptr);
  CHECK(app.paneCount() == 2);
  CHECK(app.pane(0).config().plannerId == "forward-astar");
  CHECK(app.pane(1).config().plannerId == "dstar-lite");
  CHECK(app.speed() == 6.0f);                   // the lesson's speed plays it
  CHECK(app.settings().speed != 6.0f);           // and the saved setting stays the user's
  const float savedSpeed = app.settings().speed;
  CHECK(app.document().path.empty());  // Save never writes over the lesson
  // The title card: paused at the lesson's start, the title in the window's title and the strip.
  CHECK(app.atTitleCard());
  CHECK_FALSE(app.playing());
  CHECK(app.windowTitle() == "replan - Forward A* starts over, D* Lite repairs");
  CHECK(app.captionDrawn() == "Forward A* starts over, D* Lite repairs");
  h.frames(5);
  REQUIRE(app.lessonPlayback() != nullptr);
  CHECK(app.lessonPlayback()->step() == 0);  // nothing moves until Space
  CHECK(app.pane(0).active());

  app.setSpeed(600.0f);  // 10 steps a frame
  CHECK(app.speed() == 600.0f);
  CHECK(app.settings().speed == savedSpeed);
  app.togglePlay();  // Space
  CHECK_FALSE(app.atTitleCard());
  CHECK(app.playing());
  CHECK(app.lessonPlayback()->step() == 1);  // the first step at once
  CHECK(app.lessonPlayback()->caption() == "Both agents see an empty room: both plan the straight line to the goal.");
  REQUIRE(playUntilPaused(h, 600));
  h.frame();
  CHECK_FALSE(app.playing());
  CHECK(app.captionDrawn() == "A wall is about to rise across the room. Neither agent can see it yet.");
  CHECK(app.pane(0).result().moves == 2);
  CHECK(app.pane(1).result().moves == 2);
  // The pause comes before the change in the file: no pane has the wall yet.
  CHECK_FALSE(app.pane(0).navigator()->trueWorld().blocked(replan::Point{8, 4}));
  CHECK_FALSE(app.pane(1).navigator()->trueWorld().blocked(replan::Point{8, 4}));
  CHECK(app.message().rfind("paused at 02-replan-vs-repair.lesson:38:", 0) == 0);
  CHECK(app.message().find("Space continues") != std::string::npos);
  if (const char* shot = std::getenv("REPLAN_LESSON_SHOT")) replan::headless::writePng(shot, h.pixels().data(), 1280, 800);
  const uint64_t steps = app.pane(0).stepsTaken();
  h.frames(5);  // paused: nothing moves
  CHECK(app.pane(0).stepsTaken() == steps);

  app.setSpeed(1.0f);  // no step from the frames
  app.togglePlay();  // Space goes on at once: the change, the caption after it, a step
  CHECK(app.playing());
  CHECK_FALSE(app.lessonPlayback()->paused());
  CHECK(app.pane(0).stepsTaken() == steps + 1);
  h.frame();
  CHECK(app.captionDrawn() == "The wall is there, but an agent only notices a cell when it stands next to it.");
  // The wall came at move 2, in both panes.
  CHECK(app.pane(0).navigator()->trueWorld().blocked(replan::Point{8, 4}));
  CHECK(app.pane(1).navigator()->trueWorld().blocked(replan::Point{8, 4}));

  // The next pause, then the end.
  app.setSpeed(600.0f);
  REQUIRE(playUntilPaused(h, 600));
  CHECK(app.pane(0).result().moves == 6);
  CHECK(app.pane(1).result().moves == 6);
  h.key(replan::ui::key::Space);
  for (int i = 0; i < 600 && app.playing(); ++i) h.frame();
  REQUIRE(app.lessonPlayback()->finished());
  CHECK(app.pane(0).result().reached);
  // At the end Space does nothing: the comparison stays.
  const uint64_t moves = app.pane(0).result().moves;
  h.key(replan::ui::key::Space);
  h.frames(3);
  CHECK_FALSE(app.playing());
  CHECK(app.lessonPlayback()->finished());
  CHECK(app.pane(0).result().moves == moves);
  CHECK(app.message().find("R replays") != std::string::npos);
  // R: back to the title card, and Space plays it again.
  h.key('R');
  CHECK(app.atTitleCard());
  REQUIRE(app.lessonPlayback() != nullptr);
  CHECK(app.pane(0).result().moves == 0);
  CHECK(app.lessonPlayback()->step() == 0);
  app.togglePlay();  // Space
  CHECK(app.playing());
  CHECK(app.lessonPlayback()->step() == 1);
}

TEST_CASE("the title card is drawn over the panes, and goes with Space", "[gui][lesson]") {
  Harness h(1280, 720, "", [](replan::ui::AppOptions& o) { o.files = {kLesson}; });
  App& app = h.app();
  h.frames(2);
  REQUIRE(app.atTitleCard());
  // The card (the title bar's colour) covers the middle of the panes' area.
  const replan::render::Theme theme = replan::render::Theme::dark();
  auto colourAt = [&](ImVec2 p) {
    const size_t i = (static_cast<size_t>(p.y) * 1280 + static_cast<size_t>(p.x)) * 4;
    return IM_COL32(h.pixels()[i], h.pixels()[i + 1], h.pixels()[i + 2], 255);
  };
  const replan::render::Rect a = app.paneRect(0);
  const replan::render::Rect b = app.paneRect(1);
  const ImVec2 middle(std::floor((a.min.x + b.max.x) * 0.5f), std::floor((a.min.y + a.max.y) * 0.5f));
  REQUIRE(app.settings().theme == "dark");
  CHECK(colourAt(middle) == theme.paneTitleBg);
  h.key(replan::ui::key::Space);
  app.pause();
  h.frames(2);
  CHECK(colourAt(middle) != theme.paneTitleBg);
}

TEST_CASE("PageDown and PageUp jump to the lesson's next and previous pause", "[gui][lesson]") {
  Harness h(1280, 800, "", [](replan::ui::AppOptions& o) { o.files = {kLesson}; });
  App& app = h.app();
  REQUIRE(app.atTitleCard());
  h.key(replan::ui::key::PageDown);
  REQUIRE(app.lessonPlayback()->paused());
  CHECK(app.lessonPlayback()->pauseLine() == 38);
  CHECK(app.pane(0).result().moves == 2);
  h.key(replan::ui::key::PageDown);
  REQUIRE(app.lessonPlayback()->paused());
  CHECK(app.lessonPlayback()->pauseLine() == 50);
  const uint64_t second = app.lessonPlayback()->step();
  h.key(replan::ui::key::PageUp);  // back to the first pause: the world before the wall again
  REQUIRE(app.lessonPlayback()->paused());
  CHECK(app.lessonPlayback()->pauseLine() == 38);
  CHECK(app.pane(0).result().moves == 2);
  CHECK_FALSE(app.pane(0).navigator()->trueWorld().blocked(replan::Point{8, 4}));
  h.key(replan::ui::key::PageDown);
  CHECK(app.lessonPlayback()->step() == second);  // the same moment as the first time
  CHECK(app.pane(1).result().moves == 6);
  h.key(replan::ui::key::PageUp);
  h.key(replan::ui::key::PageUp);  // before the first pause: the title card
  CHECK(app.atTitleCard());
  CHECK(app.lesson() != nullptr);
  CHECK(app.pane(0).config().plannerId == "forward-astar");  // the planners stayed: the keys did not cycle them
  bool listed = false;
  for (const replan::ui::HelpRow& r : replan::ui::helpRows())
    listed = listed || (r.keys == "PageDown" && r.action.find("next pause") != std::string::npos);
  CHECK(listed);
}

namespace {

// The lesson_text lesson with a pause and a change at the same move, a
// known world: the wall shows as blocked cells at once.
fs::path pauseAndChangeLesson(bool pauseFirst) {
  const fs::path file = scratchDir() / (pauseFirst ? "pause-first.lesson" : "change-first.lesson");
  std::ofstream(file) << lesson_text::pauseAndChange(pauseFirst, lesson_text::kThreePanes, "known");
  return file;
}

}  // namespace

TEST_CASE("a pause and a change at one move: the frame at the pause shows the world as the file orders them, in every pane",
          "[gui][lesson]") {
  for (const bool pauseFirst : {true, false}) {
    INFO((pauseFirst ? "the pause, then the change" : "the change, then the pause"));
    Harness h(1280, 720);
    App& app = h.app();
    REQUIRE(app.openFile(pauseAndChangeLesson(pauseFirst).string()));
    app.setSpeed(600.0f);
    h.key(replan::ui::key::Space);
    REQUIRE(playUntilPaused(h, 600));
    h.frame();
    if (const char* dir = std::getenv("REPLAN_KEEP_FRAMES"))
      replan::headless::writePng(std::string(dir) + (pauseFirst ? "/pause-first.png" : "/change-first.png"),
                                 h.pixels().data(), 1280, 720);
    const replan::render::Theme theme = replan::render::Theme::dark();
    for (int i = 0; i < 3; ++i) {
      INFO("pane " << i + 1);
      CHECK(app.pane(i).result().moves == 2);
      for (const int y : {3, 5}) {
        const ImVec2 c = h.cellCenter({8, y}, i);
        const size_t at = (static_cast<size_t>(c.y) * 1280 + static_cast<size_t>(c.x)) * 4;
        const ImU32 colour = IM_COL32(h.pixels()[at], h.pixels()[at + 1], h.pixels()[at + 2], 255);
        INFO("cell (8," << y << ") at " << c.x << "," << c.y << ": colour " << std::hex << colour);
        CHECK((colour == theme.blockedCell) == !pauseFirst);
      }
    }
  }
}

TEST_CASE("a caption's live values are the counters the panes show at that moment", "[gui][lesson]") {
  const fs::path file = scratchDir() / "live.lesson";
  std::ofstream(file) << "map_ascii = '''\n..........\n....@.....\n..........\n'''\nstart = [0, 1]\ngoal = [9, 1]\n"
                         "world = \"unknown\"\n[[pane]]\nplanner = \"forward-astar\"\n[[pane]]\nplanner = \"dstar-lite\"\n"
                         "[[caption]]\nat_step = 0\n"
                         "text = \"{pane1.name}: {pane1.expanded} expanded, {pane2.name}: {pane2.searches} searches, "
                         "cost {pane2.cost}\"\n";
  Harness h(1280, 720);
  App& app = h.app();
  REQUIRE(app.openFile(file.string()));
  h.key(replan::ui::key::Space);
  app.pause();
  for (int k = 0; k < 25 && !app.lessonPlayback()->finished(); ++k) {
    h.frame();
    const replan::session::GridScene a = app.paneScene(0), b = app.paneScene(1);
    const std::string expected = "Forward A*: " + std::to_string(a.counters->expansions) + " expanded, D* Lite: " +
                                 std::to_string(b.counters->searches) + " searches, cost " +
                                 replan::session::formatValue(b.counters->cost);
    INFO("step " << k);
    CHECK(app.captionDrawn() == expected);
    app.stepOnce(replan::ui::Granularity::Expansion);
  }
}

TEST_CASE("File > Open and recent files open a lesson, another map closes it", "[gui][lesson]") {
  Harness h;
  App& app = h.app();
  app.requestOpen(kLesson);  // what the file dialog and Open recent call
  REQUIRE(app.lesson() != nullptr);
  REQUIRE_FALSE(app.settings().recentFiles.empty());
  CHECK(fs::path(app.settings().recentFiles.front()).filename() == "02-replan-vs-repair.lesson");
  h.frame();
  CHECK(app.speed() == 6.0f);
  app.openFile(REPLAN_ASSETS_DIR "/maps/demo.map");
  CHECK(app.lesson() == nullptr);
  CHECK(app.speed() == app.settings().speed);  // the lesson's speed went with it
  app.requestOpen(app.settings().recentFiles[1]);
  CHECK(app.lesson() != nullptr);
  // Screenshots (and recorded frames) of a lesson have its caption strip on
  // top, where the panes begin once the lesson is closed.
  h.frames(2);
  // The colour at the middle of the image's second row.
  auto topColour = [&](const std::string& name) {
    const fs::path shot = scratchDir() / name;
    REQUIRE(app.screenshot(shot.string()) == shot.string());
    int w = 0, hh = 0;
    const std::vector<uint8_t> px = replan::headless::readPng(shot.string(), w, hh);
    const size_t i = (static_cast<size_t>(w) + static_cast<size_t>(w / 2)) * 4;
    return IM_COL32(px[i], px[i + 1], px[i + 2], 255);
  };
  const replan::render::Theme theme = replan::render::Theme::dark();
  REQUIRE(app.settings().theme == "dark");
  CHECK(topColour("lesson.png") == theme.paneTitleBg);
  const bool known = app.pane(0).config().knownWorld;
  app.setKnownWorld(!known);  // other options close the lesson
  app.setKnownWorld(known);
  REQUIRE(app.lesson() == nullptr);
  h.frames(2);
  CHECK(topColour("no-lesson.png") == theme.background);
  app.requestOpen(app.settings().recentFiles[0]);
  REQUIRE(app.lesson() != nullptr);
  app.setPaneCount(1);
  CHECK(app.lesson() == nullptr);
}

TEST_CASE("a bad lesson shows file:line and keeps the document, unsaved edits are asked about first", "[gui][lesson]") {
  const fs::path bad = scratchDir() / "bad.lesson";
  std::ofstream(bad) << "map_ascii = '''\n...\n'''\nstart = [0, 0]\ngoal = [2, 0]\n[[pane]]\nplanner = \"no-such\"\n";
  Harness h;
  App& app = h.app();
  const replan::Grid before = app.document().grid;
  app.requestOpen(bad.string());
  h.frame();
  const replan::ui::AppMessage* e = lastError(app);
  REQUIRE(e != nullptr);
  CHECK(e->text.find(bad.string() + ":7:") != std::string::npos);
  CHECK(app.lesson() == nullptr);
  CHECK(app.document().grid == before);

  // An edit, then the bad lesson: asked first; Discard tries, fails, keeps the edit.
  h.drag({3, 3}, {6, 3});
  REQUIRE(app.document().dirty);
  const replan::Grid edited = app.document().grid;
  app.requestOpen(bad.string());
  REQUIRE(app.unsavedPromptOpen());
  app.answerUnsaved(replan::ui::UnsavedAnswer::Discard);
  h.frame();
  CHECK(app.document().dirty);
  CHECK(app.document().grid == edited);
  CHECK(lastError(app)->text.find(":7:") != std::string::npos);
  // A good lesson over the edit asks too.
  app.requestOpen(kLesson);
  CHECK(app.unsavedPromptOpen());
  CHECK(app.lesson() == nullptr);
  app.answerUnsaved(replan::ui::UnsavedAnswer::Cancel);
  CHECK(app.document().grid == edited);
}

TEST_CASE("a bad lesson on the command line: the message, the default map, no crash", "[gui][lesson]") {
  const fs::path bad = scratchDir() / "syntax.lesson";
  std::ofstream(bad) << "title = \"t\"\nspeed = = 3\n";
  Harness h(1280, 800, "", [&](replan::ui::AppOptions& o) { o.files = {bad.string()}; });
  App& app = h.app();
  const replan::ui::AppMessage* e = lastError(app);
  REQUIRE(e != nullptr);
  CHECK(e->text.find(bad.string() + ":2:") != std::string::npos);
  CHECK(app.message().find(":2:") != std::string::npos);
  CHECK(app.lesson() == nullptr);
  h.key(replan::ui::key::Space);  // plays the map it kept
  h.frames(3);
  CHECK(app.pane(0).active());
}

TEST_CASE("recording while a lesson with fewer panes opens keeps recording, every frame of the lesson's panes", "[gui][lesson]") {
  Harness h(1024, 640);
  App& app = h.app();
  app.setPaneCount(3);
  h.frames(2);
  const fs::path frames = scratchDir() / "record-over-lesson";
  fs::remove_all(frames);
  app.startRecording(frames.string());
  REQUIRE(app.recording());
  app.openFile(kLesson);  // two panes, on the title card: the recording takes its first frame
  REQUIRE(app.lesson() != nullptr);
  REQUIRE(app.paneCount() == 2);
  app.setSpeed(600.0f);
  app.play();
  REQUIRE(playUntilPaused(h, 600));
  app.stopRecording();
  CHECK_FALSE(app.recording());
  const int recorded = app.framesRecorded();
  CHECK(recorded > 2);
  // Every frame has the first one's size (a recording keeps it, whatever the
  // status line or a lesson's caption do to the window's layout).
  int w0 = 0, h0 = 0;
  replan::headless::readPng((frames / "frame_00000.png").string(), w0, h0);
  for (int k = 1; k < recorded; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    int w = 0, hh = 0;
    replan::headless::readPng((frames / name).string(), w, hh);
    INFO(name);
    CHECK(w == w0);
    CHECK(hh == h0);
  }
  if (!std::getenv("REPLAN_KEEP_FRAMES")) fs::remove_all(frames);
}
