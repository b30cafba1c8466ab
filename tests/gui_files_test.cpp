// The GUI never loses the user's files or edits: new grids are untitled,
// saving over another file asks, quitting with unsaved changes asks, failed
// autosaves / settings writes / restores are shown and keep what they could
// not write, the map and its sidecar are saved as a pair, screenshots report
// real failures, special files are refused before they can block. Driven
// frame by frame like gui_ui_test.
#include <catch2/catch.hpp>
#include <imgui_internal.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "gui_harness.h"
#include "scratch_files.h"
#include "replan/map_io.h"
#include "tiny_tmpfs.h"

using namespace replan;
using gui_test::Harness;
using scratch_files::slurp;
using scratch_files::writeText;
namespace key = replan::ui::key;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return scratch_files::freshFolder("files", name); }

bool popupActive(const char* name) {
  ImGuiWindow* w = ImGui::FindWindowByName(name);
  return w && w->Active;
}

// A saved map (with its sidecar) that tests must not destroy.
void writeMapFile(const fs::path& path, uint64_t seed) {
  ui::Document d;
  d.grid = randomGrid(16, 10, 0.2, seed);
  d.start = {0, 0};
  d.goal = {15, 9};
  d.grid.setBlocked(d.start, false);
  d.grid.setBlocked(d.goal, false);
  ui::saveDocument(d, path.string());
}

// An empty grid with some walls painted: a document with unsaved changes.
void paintSomething(Harness& h) {
  GeneratorParams p;
  p.kind = GeneratorKind::Empty;
  p.width = 20;
  p.height = 12;
  h.app().newGrid(p);
  h.frames(2);
  h.drag({5, 3}, {5, 8});
  REQUIRE(h.app().document().dirty);
}

bool anyMessage(const ui::App& app, const std::string& part, bool error) {
  return std::any_of(app.messages().begin(), app.messages().end(), [&](const ui::AppMessage& m) {
    return m.error == error && m.text.find(part) != std::string::npos;
  });
}

// Fills the file system of `file` to its last block with `file`.
void fillDisk(const fs::path& file) {
  struct statvfs vfs {};
  REQUIRE(::statvfs(file.parent_path().c_str(), &vfs) == 0);
  std::ofstream(file, std::ios::binary) << std::string(static_cast<size_t>(vfs.f_bavail) * vfs.f_frsize, 'x');
  REQUIRE(::statvfs(file.parent_path().c_str(), &vfs) == 0);
  REQUIRE(vfs.f_bavail == 0);
}

// A config folder no one can write, root included: its parent is a regular file.
fs::path unwritableConfig(const fs::path& dir) {
  writeText(dir / "not-a-folder", "x");
  return dir / "not-a-folder" / "config";
}

}  // namespace

TEST_CASE("a new grid is untitled: Ctrl+S asks for a name and never writes over the map opened before") {
  const fs::path dir = scratch("new-untitled");
  const fs::path opened = dir / "lesson.map";
  writeMapFile(opened, 1);
  const std::string mapBytes = slurp(opened), sideBytes = slurp(ui::sidecarPath(opened.string()));

  Harness h;
  REQUIRE(h.app().openFile(opened.string()));
  h.moveTo(ImVec2(600, 400));
  h.key('N', true);  // Ctrl+N: the New grid dialog, Enter creates
  REQUIRE(popupActive("New grid"));
  h.key(key::Enter);
  h.frame();
  REQUIRE(h.app().document().path.empty());
  REQUIRE(h.app().document().displayName() == "untitled");
  REQUIRE(h.app().windowTitle().find("lesson") == std::string::npos);

  h.key('S', true);  // Ctrl+S on an untitled map: Save As
  REQUIRE(h.app().fileDialogOpen());
  REQUIRE(popupActive("Save map as"));
  REQUIRE(slurp(opened) == mapBytes);

  // Typing the opened map's name: it is another file now, so the app asks.
  h.type(opened.string());
  h.key(key::Enter);
  h.frame();
  REQUIRE(h.app().overwritePromptOpen());
  REQUIRE(h.app().overwriteTarget() == opened.string());
  REQUIRE(popupActive("Overwrite?"));
  h.key(key::Escape);
  h.frame();
  REQUIRE(!h.app().overwritePromptOpen());
  REQUIRE(!popupActive("Overwrite?"));
  REQUIRE(slurp(opened) == mapBytes);
  REQUIRE(slurp(ui::sidecarPath(opened.string())) == sideBytes);
  REQUIRE(h.app().document().dirty);
  REQUIRE(h.app().document().path.empty());
}

TEST_CASE("saving over another existing file asks: Cancel keeps it byte for byte, Overwrite replaces it") {
  const fs::path dir = scratch("overwrite");
  const fs::path mine = dir / "mine.map", other = dir / "other.map";
  writeMapFile(other, 2);
  const std::string otherBytes = slurp(other);

  Harness h;
  paintSomething(h);
  REQUIRE(h.app().saveFile(mine.string()));  // a new file: no question
  h.drag({8, 2}, {8, 9});
  h.key('S', true);  // its own file: saved without a question
  REQUIRE(!h.app().overwritePromptOpen());
  REQUIRE(!h.app().document().dirty);
  REQUIRE(loadMap(mine.string()) == h.app().document().grid);

  h.drag({10, 2}, {10, 9});
  h.app().requestSave(other.string());  // what the Save As dialog does with the chosen name
  h.frame();
  REQUIRE(popupActive("Overwrite?"));
  h.key(key::Escape);
  h.frame();
  REQUIRE(slurp(other) == otherBytes);
  REQUIRE(h.app().document().path == mine.string());
  REQUIRE(h.app().document().dirty);

  // Only the sidecar exists: asked as well.
  const fs::path third = dir / "third.map";
  writeText(ui::sidecarPath(third.string()), "version 1\n");
  h.app().requestSave(third.string());
  h.frame();
  REQUIRE(h.app().overwritePromptOpen());
  h.app().answerOverwrite(false);
  REQUIRE(!fs::exists(third));

  h.app().requestSave(other.string());
  h.frame();
  REQUIRE(h.app().overwritePromptOpen());
  h.app().answerOverwrite(true);
  h.frame();
  REQUIRE(!h.app().overwritePromptOpen());
  REQUIRE(loadMap(other.string()) == h.app().document().grid);
  REQUIRE(h.app().document().path == other.string());
  REQUIRE(!h.app().document().dirty);
}

TEST_CASE("quitting with unsaved changes asks: Cancel keeps running with the edits, Discard quits") {
  const fs::path config = scratch("quit-config");
  Harness h(1280, 800, config.string());
  paintSomething(h);
  const Grid painted = h.app().document().grid;

  h.key('Q', true);
  REQUIRE(h.app().unsavedPromptOpen());
  REQUIRE(popupActive("Unsaved changes"));
  REQUIRE(!h.app().wantsQuit());
  h.key(key::Escape);  // Cancel
  h.frame();
  REQUIRE(!h.app().unsavedPromptOpen());
  REQUIRE(!popupActive("Unsaved changes"));
  REQUIRE(!h.app().wantsQuit());
  REQUIRE(h.app().document().dirty);
  REQUIRE(h.app().document().grid == painted);

  // The host's window close goes the same way.
  h.app().requestQuit();
  h.frame();
  REQUIRE(popupActive("Unsaved changes"));
  h.app().answerUnsaved(ui::UnsavedAnswer::Discard);
  h.frame();
  REQUIRE(h.app().wantsQuit());
  REQUIRE(fs::exists(config / "settings.ini"));
  REQUIRE(!fs::exists(config / "autosave.map"));  // discarded means discarded
}

TEST_CASE("Save in the quit prompt saves and then quits, untitled maps ask for a name first") {
  const fs::path dir = scratch("quit-save");
  SECTION("a map with a file") {
    Harness h;
    paintSomething(h);
    REQUIRE(h.app().saveFile((dir / "a.map").string()));
    h.drag({9, 2}, {9, 9});
    h.key('Q', true);
    REQUIRE(h.app().unsavedPromptOpen());
    h.key(key::Enter);  // Save
    h.frame();
    REQUIRE(h.app().wantsQuit());
    REQUIRE(loadMap((dir / "a.map").string()) == h.app().document().grid);
  }
  SECTION("an untitled map") {
    Harness h;
    paintSomething(h);
    h.key('Q', true);
    h.key(key::Enter);
    h.frame();
    REQUIRE(!h.app().wantsQuit());
    REQUIRE(popupActive("Save map as"));
    h.type((dir / "named.map").string());
    h.key(key::Enter);
    h.frame();
    REQUIRE(h.app().wantsQuit());
    REQUIRE(loadMap((dir / "named.map").string()) == h.app().document().grid);
  }
  SECTION("an untitled map whose Save As is cancelled: no quit") {
    Harness h;
    paintSomething(h);
    h.key('Q', true);
    h.key(key::Enter);
    h.frame();
    h.key(key::Escape);
    h.frame();
    REQUIRE(!h.app().fileDialogOpen());
    REQUIRE(!h.app().wantsQuit());
    REQUIRE(h.app().document().dirty);
    REQUIRE(h.app().message().find("quit cancelled") != std::string::npos);
  }
}

TEST_CASE("a save whose sidecar cannot be written leaves the old map byte for byte, and quitting waits") {
  const fs::path dir = scratch("pair");
  const fs::path map = dir / "pair.map";
  Harness h;
  paintSomething(h);
  REQUIRE(h.app().saveFile(map.string()));
  const std::string before = slurp(map);
  // The sidecar's place is taken by a folder: the second write of the pair fails.
  fs::remove(ui::sidecarPath(map.string()));
  fs::create_directories(fs::path(ui::sidecarPath(map.string())) / "inside");
  h.drag({12, 2}, {12, 9});

  h.key('S', true);
  REQUIRE(slurp(map) == before);
  REQUIRE(h.app().document().dirty);
  REQUIRE(anyMessage(h.app(), "cannot save", true));
  for (const auto& e : fs::directory_iterator(dir)) REQUIRE(!isTempFileName(e.path().filename().string()));

  h.key('Q', true);
  h.key(key::Enter);  // Save: fails again, so no quit
  h.frame();
  REQUIRE(!h.app().wantsQuit());
  REQUIRE(h.app().document().dirty);
  REQUIRE(slurp(map) == before);
  REQUIRE(h.app().message().find("quit cancelled") != std::string::npos);
}

TEST_CASE("opening another map with unsaved changes asks first") {
  const fs::path dir = scratch("open-dirty");
  const fs::path other = dir / "other.map";
  writeMapFile(other, 3);
  Harness h;
  paintSomething(h);
  const Grid painted = h.app().document().grid;
  h.app().requestOpen(other.string());  // the Open dialog and File > Open recent
  h.frame();
  REQUIRE(popupActive("Unsaved changes"));
  h.key(key::Escape);
  h.frame();
  REQUIRE(h.app().document().grid == painted);
  REQUIRE(h.app().document().dirty);

  h.app().requestOpen(other.string());
  h.frame();
  h.app().answerUnsaved(ui::UnsavedAnswer::Discard);
  h.frame();
  REQUIRE(h.app().document().path == other.string());
  REQUIRE(!h.app().document().dirty);
}

TEST_CASE("a failed autosave is shown and keeps the edits, quitting then waits instead of losing them") {
  const fs::path config = unwritableConfig(scratch("autosave-fails"));
  Harness h(1280, 800, config.string(), [](ui::AppOptions& o) { o.autosaveSeconds = 0; });
  paintSomething(h);
  h.frame();  // the autosave timer is due at once; the write runs in the background
  h.app().settleAutosave();
  REQUIRE(anyMessage(h.app(), "autosave failed", true));
  const size_t shown = h.app().messages().size();
  h.frames(3);  // retried every frame here, reported once per cause
  REQUIRE(h.app().messages().size() == shown);
  REQUIRE(h.app().document().dirty);
  const Grid painted = h.app().document().grid;

  h.app().quitToAutosave();  // SIGTERM: the autosave would be the only copy, and it cannot be written
  h.frame();
  REQUIRE(!h.app().wantsQuit());
  REQUIRE(anyMessage(h.app(), "not quitting", true));
  REQUIRE(h.app().document().grid == painted);

  // Discard is the user's explicit choice; the settings cannot be written
  // either, which is shown once before a second quit goes ahead.
  h.app().requestQuit();
  h.frame();
  h.app().answerUnsaved(ui::UnsavedAnswer::Discard);
  REQUIRE(!h.app().wantsQuit());
  REQUIRE(anyMessage(h.app(), "cannot save the settings", true));
  h.app().requestQuit();
  h.frame();
  h.app().answerUnsaved(ui::UnsavedAnswer::Discard);
  REQUIRE(h.app().wantsQuit());
}

TEST_CASE("a failed settings write is shown, the next quit goes ahead") {
  const fs::path config = unwritableConfig(scratch("settings-fail"));
  Harness h(1280, 800, config.string());
  h.app().requestQuit();  // nothing unsaved: straight to the settings
  REQUIRE(!h.app().wantsQuit());
  REQUIRE(anyMessage(h.app(), "cannot save the settings", true));
  REQUIRE(h.app().message().find("quit again") != std::string::npos);
  h.app().requestQuit();
  REQUIRE(h.app().wantsQuit());
}

TEST_CASE("a failed restore keeps the autosave files, and a later autosave sets them aside instead of over them") {
  const fs::path config = scratch("restore-fails");
  // A truncated autosave: the header promises more rows than there are.
  const std::string truncated = "type octile\nheight 10\nwidth 8\nmap\n........\n....";
  const std::string info = "path=/somewhere/lesson.map\nstart=0,0\ngoal=7,9\nconnectivity=8\n";
  writeText(config / "autosave.map", truncated);
  writeText(config / "autosave.map.info", info);
  {
    Harness h(1280, 800, config.string());
    REQUIRE(h.app().autosaveOffered());
    const Grid before = h.app().document().grid;
    h.app().answerAutosave(true);
    h.frame();
    REQUIRE(anyMessage(h.app(), "cannot restore the autosave", true));
    REQUIRE(h.app().document().grid == before);
    REQUIRE(slurp(config / "autosave.map") == truncated);
    REQUIRE(slurp(config / "autosave.map.info") == info);
  }  // quits with nothing unsaved: the files stay all the same
  REQUIRE(slurp(config / "autosave.map") == truncated);
  REQUIRE(slurp(config / "autosave.map.info") == info);
  {
    Harness h(1280, 800, config.string());
    REQUIRE(h.app().autosaveOffered());  // offered again
    h.app().answerAutosave(true);
    paintSomething(h);
    h.app().quitToAutosave();
    REQUIRE(h.app().wantsQuit());
    REQUIRE(slurp(config / "autosave-unreadable.map") == truncated);
    REQUIRE(slurp(config / "autosave-unreadable.map.info") == info);
    REQUIRE(loadMap((config / "autosave.map").string()) == h.app().document().grid);
  }
}

TEST_CASE("the periodic autosave of a 8192x8192 map writes in the background and keeps later edits unsaved") {
  const fs::path config = scratch("autosave-big");
  fs::remove_all(config);
  Harness h(1280, 800, config.string(), [](ui::AppOptions& o) { o.autosaveSeconds = 0; });
  GeneratorParams p;
  p.kind = GeneratorKind::Random;
  p.width = p.height = 8192;
  p.seed = 1;
  h.app().newGrid(p);
  const Grid first = h.app().document().grid;
  h.frame();  // the timer is due: the autosave of `first` starts
  p.seed = 2;
  h.app().newGrid(p);  // an edit while it writes
  h.app().settleAutosave();
  // The UI thread only copied the grid; the report goes to the issue note.
  std::printf("autosave of 8192x8192: %.1f ms on the UI thread\n", h.app().lastAutosaveUiMillis());
  CHECK(h.app().lastAutosaveUiMillis() > 0);
  CHECK(loadMap((config / "autosave.map").string()) == first);
  REQUIRE(h.app().document().dirty);
  REQUIRE(h.app().document().grid != first);
  // The later edit is not taken for autosaved: the next tick writes it.
  h.frame();
  h.app().settleAutosave();
  std::printf("autosave of 8192x8192, the next one: %.1f ms on the UI thread\n", h.app().lastAutosaveUiMillis());
  CHECK(loadMap((config / "autosave.map").string()) == h.app().document().grid);
}

TEST_CASE("opening a FIFO, a device or a folder is refused at once, without blocking") {
  const fs::path dir = scratch("special");
  const fs::path fifo = dir / "pipe.map";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  Harness h;
  const Grid before = h.app().document().grid;

  // If the open blocked, this writer would unblock it after a while and the test fail instead of hanging.
  std::atomic<bool> done{false}, rescued{false};
  std::thread watchdog([&] {
    for (int i = 0; i < 100 && !done; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (done) return;
    rescued = true;
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    if (fd >= 0) ::close(fd);
  });
  const bool opened = h.app().openFile(fifo.string());
  done = true;
  watchdog.join();
  REQUIRE(!rescued);
  REQUIRE(!opened);
  REQUIRE(h.app().message().find("named pipe") != std::string::npos);
  REQUIRE(anyMessage(h.app(), fifo.string() + ": is a named pipe (FIFO)", true));  // in full in the Messages
  REQUIRE(h.app().document().grid == before);

  REQUIRE(!h.app().openFile("/dev/null"));
  REQUIRE(h.app().message().find("is a device") != std::string::npos);
  REQUIRE(!h.app().openFile(dir.string()));
  REQUIRE(h.app().message().find("is a folder") != std::string::npos);
  REQUIRE(!h.app().openFile((dir / "pipe.scen").string()));  // missing

  // A FIFO in the sidecar's place does not stop (or block) opening the map.
  const fs::path map = dir / "m.map";
  writeMapFile(map, 4);
  fs::remove(ui::sidecarPath(map.string()));
  REQUIRE(::mkfifo(ui::sidecarPath(map.string()).c_str(), 0600) == 0);
  REQUIRE(h.app().openFile(map.string()));
}

TEST_CASE("screenshots and recordings report write failures and leave no torn PNG") {
  const fs::path dir = scratch("png-fails");
  writeText(dir / "file", "x");
  Harness h;
  REQUIRE(h.app().screenshot((dir / "file" / "shot.png").string()).empty());
  REQUIRE(anyMessage(h.app(), "screenshot failed", true));
  h.app().startRecording((dir / "file" / "frames").string());
  REQUIRE(!h.app().recording());
  REQUIRE(anyMessage(h.app(), "cannot record into", true));

  test_disk::TinyTmpfs disk(dir / "tiny", 2048);
  if (!disk.mounted) {
    WARN("full-disk screenshot case skipped: " << disk.why);
    return;
  }
  fs::create_directories(disk.dir / "frames");
  fillDisk(disk.dir / "fill");
  REQUIRE(h.app().screenshot((disk.dir / "shot.png").string()).empty());
  REQUIRE(h.app().message().find("No space left") != std::string::npos);
  for (const auto& e : fs::directory_iterator(disk.dir)) REQUIRE(e.path().filename() != "shot.png");
  for (const auto& e : fs::directory_iterator(disk.dir)) REQUIRE(!isTempFileName(e.path().filename().string()));

  h.app().startRecording((disk.dir / "frames").string());
  REQUIRE(!h.app().recording());
  REQUIRE(anyMessage(h.app(), "recording stopped after 0 frames", true));
  REQUIRE(fs::is_empty(disk.dir / "frames"));

  fs::remove(disk.dir / "fill");  // room again: both work
  const std::string shot = h.app().screenshot((disk.dir / "shot.png").string());
  REQUIRE(shot == (disk.dir / "shot.png").string());
  REQUIRE(fs::file_size(shot) > 100);
}

TEST_CASE("recording into a folder that holds frames asks first") {
  const fs::path dir = scratch("record-over");
  writeText(dir / "frame_00000.png", "an earlier recording");
  Harness h;
  h.app().requestRecording(dir.string());
  h.frame();
  REQUIRE(popupActive("Overwrite?"));
  REQUIRE(!h.app().recording());
  h.key(key::Escape);
  h.frame();
  REQUIRE(!h.app().recording());
  REQUIRE(slurp(dir / "frame_00000.png") == "an earlier recording");
  h.app().requestRecording(dir.string());
  h.frame();
  h.app().answerOverwrite(true);
  REQUIRE(h.app().recording());
  h.app().stopRecording();
}

TEST_CASE("leftover temporary files of killed saves are removed from the config folder at start") {
  const fs::path config = scratch("stale-config");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  const std::string stale = "autosave.map.tmp." + std::to_string(child) + ".0";
  writeText(config / stale, "half a map");
  writeText(config / "keep.txt", "mine");
  Harness h(1280, 800, config.string());
  REQUIRE(!fs::exists(config / stale));
  REQUIRE(fs::exists(config / "keep.txt"));
  REQUIRE(anyMessage(h.app(), "leftover temporary file", false));
}
