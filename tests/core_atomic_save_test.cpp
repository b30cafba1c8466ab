// Crash-safe saving: a child process saving a large map over an existing one
// is killed with SIGKILL at random moments; the file at the path must then be
// the complete old map or the complete new one, never a torn mix. Leftovers
// of a killed save may stay next to it, but only under the temporary name
// ("<name>.tmp.<pid>.<n>"), which no map file dialog or loader mistakes for it.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "replan/generators.h"
#include "replan/map_io.h"
#include "test_scale.h"
#include "tiny_tmpfs.h"

using namespace replan;
namespace fs = std::filesystem;

namespace {

constexpr int kSide = 4096;
constexpr int kTrials = 24;

// Forks a child that saves `grid` to `path` and exits; returns its pid.
pid_t startSave(const std::string& path, const Grid& grid) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    int code = 0;
    try {
      saveMap(path, grid);
    } catch (...) {
      code = 3;
    }
    ::_exit(code);
  }
  return pid;
}

int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// True if `name` is a temporary file of a save to `target`: "<target>.tmp.<pid>.<n>".
bool isTempName(const std::string& name, const std::string& target) {
  const std::string prefix = target + ".tmp.";
  if (name.rfind(prefix, 0) != 0) return false;
  const std::string rest = name.substr(prefix.size());
  const size_t dot = rest.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == rest.size()) return false;
  return rest.find_first_not_of("0123456789.") == std::string::npos && rest.find('.', dot + 1) == std::string::npos;
}

bool tempFileExists(const fs::path& dir, const std::string& target) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (isTempName(entry.path().filename().string(), target)) return true;
  return false;
}

}  // namespace

TEST_CASE("temporary save names follow the pattern", "[atomic]") {
  CHECK(isTempName("w.map.tmp.123.0", "w.map"));
  CHECK_FALSE(isTempName("w.map", "w.map"));
  CHECK_FALSE(isTempName("w.map.tmp.123.0.map", "w.map"));
  CHECK_FALSE(isTempName("w.map.tmp.x.0", "w.map"));
}

TEST_CASE("a save killed at any moment leaves the old map or the new one, never a torn file", "[atomic]") {
  const fs::path dir = fs::current_path() / "core_atomic_save_test.dir";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string name = "world.map";
  const std::string path = (dir / name).string();

  const Grid a = randomGrid(kSide, kSide, 0.3, 1);
  const Grid b = randomGrid(kSide, kSide, 0.3, 2);
  REQUIRE_FALSE(a == b);
  saveMap(path, a);

  // How long one whole save takes here, so the kill moments spread over all of
  // it: building the text, writing, fsync, rename.
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE(WIFEXITED(waitFor(startSave(path, b))));
  const double fullSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  REQUIRE(loadMap(path) == b);
  const Grid* current = &b;

  Rng rng(99);
  int keptOld = 0, gotNew = 0, strays = 0;
  const int trials = test_scale::scaled(kTrials);
  for (int trial = 0; trial < trials; ++trial) {
    const Grid* next = current == &a ? &b : &a;
    const pid_t pid = startSave(path, *next);
    REQUIRE(pid > 0);
    if (trial % 3 == 0) {
      // Right after the temporary file appears, mid-write: wait for it, then a short random delay.
      int status = 0;
      while (!tempFileExists(dir, name) && ::waitpid(pid, &status, WNOHANG) == 0)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      std::this_thread::sleep_for(std::chrono::duration<double>(rng.uniform() * 0.2 * fullSeconds));
    } else {
      // Anywhere in the save, or in its second half (write, fsync, rename).
      const double at = trial % 3 == 1 ? rng.uniform() * 1.1 : 0.5 + 0.55 * rng.uniform();
      std::this_thread::sleep_for(std::chrono::duration<double>(at * fullSeconds));
    }
    ::kill(pid, SIGKILL);
    waitFor(pid);

    INFO("trial " << trial);
    Grid loaded;
    REQUIRE_NOTHROW(loaded = loadMap(path));
    REQUIRE((loaded == a || loaded == b));
    if (loaded == *current) {
      ++keptOld;
    } else {
      ++gotNew;
      current = next;
    }
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string file = entry.path().filename().string();
      if (file == name) continue;
      CHECK(isTempName(file, name));
      ++strays;
      fs::remove(entry.path());
    }
  }
  WARN("killed saves: " << keptOld << " kept the old map, " << gotNew << " completed, " << strays
                        << " temporary files left behind; one save takes " << fullSeconds << " s");
  fs::remove_all(dir);
}

TEST_CASE("a save that cannot write leaves the old file and says why", "[atomic]") {
  const fs::path dir = fs::current_path() / "core_atomic_save_test.ro";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "w.map").string();
  const Grid a = randomGrid(20, 10, 0.3, 5), b = randomGrid(20, 10, 0.3, 6);
  saveMap(path, a);
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  bool refused = false;
  try {
    saveMap(path, b);
  } catch (const std::runtime_error& e) {
    refused = true;
    CHECK_THAT(e.what(), Catch::StartsWith(path + ": "));
  }
  fs::permissions(dir, fs::perms::owner_all);
  if (::geteuid() != 0) CHECK(refused);  // root may write anyway; then the save simply succeeds
  CHECK(loadMap(path) == (refused ? a : b));
  for (const auto& entry : fs::directory_iterator(dir)) CHECK(entry.path().filename() == "w.map");
  CHECK_THROWS_WITH(saveMap((dir / "missing" / "w.map").string(), a), Catch::Contains("No such file or directory"));
  fs::remove_all(dir);
}

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// A fresh empty folder for one test case.
fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::current_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("a map and its sidecar are written together", "[atomic][pair]") {
  const fs::path dir = freshDir("core_atomic_save_test.pair");
  const std::string map = (dir / "w.map").string(), side = (dir / "w.map.start.scen").string();
  writeFilesTogether({{map, "old map\n"}, {side, "old side\n"}});
  CHECK(slurp(map) == "old map\n");
  CHECK(slurp(side) == "old side\n");
  writeFilesTogether({{map, "new map\n"}, {side, "new side\n"}});
  CHECK(slurp(map) == "new map\n");
  CHECK(slurp(side) == "new side\n");
  CHECK(namesIn(dir) == std::vector<std::string>{"w.map", "w.map.start.scen"});  // no backups or temporaries left
  fs::remove_all(dir);
}

TEST_CASE("when the second file cannot be put in place, the first is put back", "[atomic][pair]") {
  const fs::path dir = freshDir("core_atomic_save_test.pair-fail");
  const std::string map = (dir / "w.map").string(), side = (dir / "w.map.start.scen").string();
  writeFileAtomically(map, "old map\n");
  fs::create_directories(fs::path(side) / "inside");  // the sidecar's rename fails: a directory is there

  CHECK_THROWS_WITH(writeFilesTogether({{map, "new map\n"}, {side, "new side\n"}}), Catch::StartsWith(side + ": "));
  CHECK(slurp(map) == "old map\n");  // renamed over, then put back
  CHECK(fs::is_directory(fs::path(side) / "inside"));
  CHECK(namesIn(dir) == std::vector<std::string>{"w.map", "w.map.start.scen"});

  // A first file that did not exist before does not stay either.
  const std::string fresh = (dir / "fresh.map").string();
  CHECK_THROWS(writeFilesTogether({{fresh, "new map\n"}, {side, "new side\n"}}));
  CHECK(!fs::exists(fresh));
  CHECK(namesIn(dir) == std::vector<std::string>{"w.map", "w.map.start.scen"});

  // The first file a symlink: the link itself comes back.
  const std::string link = (dir / "link.map").string();
  fs::create_symlink("w.map", link);
  CHECK_THROWS(writeFilesTogether({{link, "new map\n"}, {side, "new side\n"}}));
  CHECK(fs::is_symlink(link));
  CHECK(slurp(link) == "old map\n");
  fs::remove_all(dir);
}

TEST_CASE("a disk with room for the map but not the sidecar keeps the old pair", "[atomic][pair]") {
  test_disk::TinyTmpfs disk(fs::current_path() / "core_atomic_save_test.tmpfs", 64);
  if (!disk.mounted) {
    WARN("skipped: " << disk.why);
    return;
  }
  const std::string map = (disk.dir / "w.map").string(), side = (disk.dir / "w.map.start.scen").string();
  writeFilesTogether({{map, "old map\n"}, {side, "old side\n"}});
  struct statvfs vfs {};
  REQUIRE(::statvfs(disk.dir.c_str(), &vfs) == 0);
  const size_t freeBytes = static_cast<size_t>(vfs.f_bavail) * vfs.f_frsize;
  REQUIRE(freeBytes > 0);
  // A new map that fills the disk to the last block: its temporary file fits, the sidecar's does not.
  const std::string bigMap(freeBytes, '.');
  bool refused = false;
  try {
    writeFilesTogether({{map, bigMap}, {side, "new side\n"}});
  } catch (const std::runtime_error& e) {
    refused = true;
    CHECK_THAT(e.what(), Catch::StartsWith(side + ": ") && Catch::Contains("No space left"));
  }
  REQUIRE(refused);
  CHECK(slurp(map) == "old map\n");
  CHECK(slurp(side) == "old side\n");
  CHECK(namesIn(disk.dir) == std::vector<std::string>{"w.map", "w.map.start.scen"});
  // Room again: the pair is written.
  writeFilesTogether({{map, "new map\n"}, {side, "new side\n"}});
  CHECK(slurp(side) == "new side\n");
}

TEST_CASE("the temporary name pattern is recognised the same way by the library", "[atomic][stale]") {
  long pid = 0;
  CHECK(isTempFileName("w.map.tmp.123.0", &pid));
  CHECK(pid == 123);
  CHECK(isTempFileName("settings.ini.tmp.77.12"));
  for (const char* name : {"w.map", "w.map.tmp.123.0.map", "w.map.tmp.x.0", "w.map.tmp.123.", "w.map.tmp..4", ".tmp.1.2",
                           "w.map.tmp.0.1"})
    CHECK_FALSE(isTempFileName(name));
  // The test's own reading of the pattern agrees on the names a save produces.
  CHECK(isTempName("w.map.tmp.123.0", "w.map") == isTempFileName("w.map.tmp.123.0"));
}

TEST_CASE("leftover temporary files of dead saves are removed, live and foreign files stay", "[atomic][stale]") {
  const fs::path dir = freshDir("core_atomic_save_test.stale");
  // A pid that surely is gone: a child that has exited and been reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  waitFor(child);
  const std::string me = std::to_string(::getpid()), dead = std::to_string(child);
  auto touch = [&](const std::string& name) { std::ofstream(dir / name) << "x"; };
  touch("autosave.map.tmp." + dead + ".3");             // a killed save: removed
  touch("settings.ini.tmp." + me + ".0");               // a save in progress (this process): stays
  touch("autosave.map.info.tmp." + me + ".1");          // same pid, but written two hours ago: removed
  fs::last_write_time(dir / ("autosave.map.info.tmp." + me + ".1"), fs::file_time_type::clock::now() - std::chrono::hours(2));
  touch("autosave.map");                                 // not a temporary name: stays
  touch("notes.tmp.12x.1");                              // not the pattern: stays
  fs::create_directories(dir / ("folder.tmp." + dead + ".1"));  // not a file: stays

  auto removed = removeStaleTempFiles(dir.string());
  std::sort(removed.begin(), removed.end());
  CHECK(removed == std::vector<std::string>{"autosave.map.info.tmp." + me + ".1", "autosave.map.tmp." + dead + ".3"});
  CHECK(namesIn(dir) == std::vector<std::string>{"autosave.map", "folder.tmp." + dead + ".1", "notes.tmp.12x.1",
                                                 "settings.ini.tmp." + me + ".0"});
  CHECK(removeStaleTempFiles((dir / "missing").string()).empty());
  fs::remove_all(dir);
}
