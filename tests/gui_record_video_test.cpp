// The GUI's Record into a video file (a typed .mp4/.webm/.gif name): one
// frame per step, written when the recording stops, decodable, and nothing
// left behind when it cannot be written.
#include <catch2/catch.hpp>

#include <sys/statvfs.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "gui_harness.h"
#include "tiny_tmpfs.h"
#include "video_probe.h"

using namespace replan;
using gui_test::Harness;
using gui_test::emptyGrid;
namespace fs = std::filesystem;

namespace {

fs::path outputDir() {
  const fs::path d = fs::path(REPLAN_TEST_OUTPUT_DIR) / "record_video";
  fs::create_directories(d);
  return d;
}

bool anyError(const ui::App& app, const std::string& part) {
  return std::any_of(app.messages().begin(), app.messages().end(),
                     [&](const ui::AppMessage& m) { return m.error && m.text.find(part) != std::string::npos; });
}

}  // namespace

TEST_CASE("recording into a .gif or .mp4 file writes one decodable video, one frame per step") {
  for (const std::string name : {"rec.gif", "rec.mp4"}) {
    INFO(name);
    Harness h;
    emptyGrid(h, 20, 12, {1, 5}, {18, 5});
    h.app().setSpeed(12);
    const fs::path file = outputDir() / name;
    fs::remove(file);
    h.app().startRecording(file.string());
    REQUIRE(h.app().recording());
    h.key('N');  // starts the run: one frame per step
    h.key('N');
    h.key('N');
    REQUIRE(!fs::exists(file));  // written when the recording stops
    h.app().stopRecording();
    REQUIRE(!h.app().recording());
    REQUIRE(fs::exists(file));
    const int recorded = h.app().framesRecorded();
    REQUIRE(recorded >= 3);
    const video_test::Probe p = video_test::probe(file.string());
    CHECK(p.frames == recorded);
    CHECK(p.width >= 64);
    CHECK(p.height >= 64);
    CHECK(static_cast<double>(p.rate.num) / p.rate.den == Approx(12).margin(0.5));
    for (const auto& e : fs::directory_iterator(outputDir()))
      CHECK(e.path().filename().string().find(".tmp.") == std::string::npos);
  }
}

TEST_CASE("a video recording that cannot be written stops with the reason and leaves no file") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  const fs::path dir = outputDir() / "blocked";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path inMissing = dir / "missing" / "rec.mp4";
  h.app().startRecording(inMissing.string());
  CHECK(!h.app().recording());
  CHECK(!fs::exists(inMissing));
  CHECK(fs::is_empty(dir));
}

TEST_CASE("a video recording on a full disk reports it when it stops and leaves no file, temporary or partial") {
  Harness h;
  emptyGrid(h, 20, 12, {1, 5}, {18, 5});
  test_disk::TinyTmpfs disk(outputDir() / "tiny", 64);
  if (!disk.mounted) {
    WARN("full-disk recording case skipped: " << disk.why);
    return;
  }
  {  // fill it to the last block
    struct statvfs vfs {};
    REQUIRE(::statvfs(disk.dir.c_str(), &vfs) == 0);
    std::ofstream(disk.dir / "fill", std::ios::binary) << std::string(static_cast<size_t>(vfs.f_bavail) * vfs.f_frsize, 'x');
  }
  const fs::path file = disk.dir / "rec.gif";
  h.app().startRecording(file.string());
  h.key('N');
  h.key('N');
  h.app().stopRecording();
  CHECK(!h.app().recording());
  CHECK(anyError(h.app(), "No space left on device"));
  for (const auto& e : fs::directory_iterator(disk.dir)) CHECK(e.path().filename() == "fill");
}
