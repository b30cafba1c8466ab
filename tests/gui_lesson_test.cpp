// Lessons in the GUI: a shipped lesson opened from the command line plays to
// its first pause (caption over the panes, playback stopped, every pane at
// the pause's move), Space resumes; File > Open and recent files go through
// the same openFile; a bad lesson is a file:line message and the document
// (with unsaved edits: asked first) is kept.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "gui_harness.h"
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
    if (h.app().lessonPlayer() && h.app().lessonPlayer()->paused()) return true;
  }
  return false;
}

const replan::ui::AppMessage* lastError(const App& app) {
  for (auto it = app.messages().rbegin(); it != app.messages().rend(); ++it)
    if (it->error) return &*it;
  return nullptr;
}

}  // namespace

TEST_CASE("a lesson from the command line plays to its first pause, Space resumes", "[gui][lesson]") {
  Harness h(1280, 800, "", [](replan::ui::AppOptions& o) { o.files = {kLesson}; });
  App& app = h.app();
  REQUIRE(app.lesson() != nullptr);
  CHECK(app.paneCount() == 2);
  CHECK(app.pane(0).config().plannerId == "forward-astar");
  CHECK(app.pane(1).config().plannerId == "dstar-lite");
  CHECK(app.speed() == 6.0f);                   // the lesson's speed plays it
  CHECK(app.settings().speed != 6.0f);           // and the saved setting stays the user's
  const float savedSpeed = app.settings().speed;
  CHECK(app.playing());
  CHECK(app.captionDrawn() == "Both agents see an empty room: both plan the straight line to the goal.");
  CHECK(app.document().path.empty());  // Save never writes over the lesson

  app.setSpeed(600.0f);  // 10 steps a frame
  CHECK(app.speed() == 600.0f);
  CHECK(app.settings().speed == savedSpeed);
  REQUIRE(playUntilPaused(h, 600));
  h.frame();
  CHECK_FALSE(app.playing());
  CHECK(app.captionDrawn() == "A wall is about to rise across the room. Neither agent can see it yet.");
  CHECK(app.pane(0).result().moves == 2);
  CHECK(app.pane(1).result().moves == 2);
  CHECK(app.message().rfind("paused at 02-replan-vs-repair.lesson:", 0) == 0);
  CHECK(app.message().find("Space continues") != std::string::npos);
  if (const char* shot = std::getenv("REPLAN_LESSON_SHOT")) replan::headless::writePng(shot, h.pixels().data(), 1280, 800);
  const uint64_t steps = app.pane(0).stepsTaken();
  h.frames(5);  // paused: nothing moves
  CHECK(app.pane(0).stepsTaken() == steps);

  app.setSpeed(60.0f);  // a step a frame
  h.key(replan::ui::key::Space);
  CHECK(app.playing());
  CHECK_FALSE(app.lessonPlayer()->paused());
  CHECK(app.captionDrawn() == "The wall is there, but an agent only notices a cell when it stands next to it.");
  h.frame();
  CHECK(app.pane(0).stepsTaken() > steps);
  // The wall came at move 2, through the session: the true world has it.
  CHECK(app.pane(0).navigator()->trueWorld().blocked(replan::Point{8, 4}));

  // The next pause, then the end; a reset and Play replay the lesson.
  app.setSpeed(600.0f);
  REQUIRE(playUntilPaused(h, 600));
  CHECK(app.pane(0).result().moves == 6);
  CHECK(app.pane(1).result().moves == 6);
  h.key(replan::ui::key::Space);
  for (int i = 0; i < 600 && app.playing(); ++i) h.frame();
  CHECK(app.lessonPlayer()->finished());
  CHECK(app.pane(0).result().reached);
  app.resetRun();
  app.play();
  h.frame();
  REQUIRE(app.lessonPlayer() != nullptr);
  CHECK(app.pane(0).result().moves == 0);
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
  app.openFile(kLesson);  // two panes: the lesson starts playing, and the recording takes its first frame
  REQUIRE(app.lesson() != nullptr);
  REQUIRE(app.paneCount() == 2);
  app.setSpeed(600.0f);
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
