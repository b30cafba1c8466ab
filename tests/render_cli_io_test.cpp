// `replan-cli render` exports never half-happen: every option is checked
// before anything is written, frames go to a staging folder that replaces
// --out only when complete, and a full disk stops the export with exit 1
// leaving the previous export byte for byte as it was.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <cerrno>
#include <cstring>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "png.h"
#include "run_cli.h"

namespace fs = std::filesystem;
namespace headless = replan::headless;

namespace {

using namespace cli_test;

const std::string kAssets = REPLAN_ASSETS_DIR;

// Every entry under `dir` (recursively): relative path -> content ("<dir>" for folders).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out[fs::relative(e.path(), dir).string()] = e.is_directory() ? "<dir>" : slurp(e.path());
  return out;
}

size_t zeroByteFiles(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file() && e.file_size() == 0) ++n;
  return n;
}

// An export of 3 small frames into `dir`.
void smallExport(const fs::path& dir) {
  const Run r = cli({"render", "--size", "64x64", "--max-frames", "3", "--out", dir.string()});
  INFO(r.err);
  REQUIRE(r.code == 0);
}

// A tmpfs of `kib` KiB mounted on a fresh folder, unmounted at scope exit.
// mounted() is false (with the reason) where mounting is not allowed.
struct TinyDisk {
  fs::path path;
  std::string failure;
  explicit TinyDisk(int kib) : path(scratch() / ("tmpfs_" + std::to_string(kib))) {
    fs::create_directories(path);
    const std::string options = "size=" + std::to_string(kib) + "k";
    if (::mount("tmpfs", path.c_str(), "tmpfs", 0, options.c_str()) != 0)
      failure = std::string("mount -t tmpfs failed: ") + std::strerror(errno);
  }
  bool mounted() const { return failure.empty(); }
  ~TinyDisk() {
    if (mounted()) ::umount(path.c_str());
  }
};

}  // namespace

TEST_CASE("render replaces an earlier export as a whole and leaves no staging folders", "[render][cli][io]") {
  const fs::path parent = scratch() / "replace", dir = parent / "frames";
  const Run big = cli({"render", "--size", "64x64", "--max-frames", "5", "--out", dir.string()});
  REQUIRE(big.code == 0);
  REQUIRE(snapshot(dir).size() == 5);
  fs::permissions(dir, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec);
  smallExport(dir);
  const auto after = snapshot(dir);
  CHECK(after.size() == 3);  // none of the 5 earlier frames is left over
  for (const char* name : {"frame_00000.png", "frame_00001.png", "frame_00002.png"}) CHECK(after.count(name) == 1);
  CHECK(snapshot(parent).size() == 1 + 3);  // the folder and its frames, no .frames.partial-* / .frames.old-*
  CHECK(fs::status(dir).permissions() == (fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec));
}

TEST_CASE("render: a rejected option or input leaves the earlier export byte-identical", "[render][cli][io]") {
  const fs::path parent = scratch() / "rejected", dir = parent / "frames";
  smallExport(dir);
  const auto before = snapshot(parent);
  const fs::path fifo = scratch() / "rejected_fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const fs::path folder = scratch() / "a_folder";
  fs::create_directories(folder);
  struct Case {
    std::vector<std::string> args;
    std::string mentions;
  };
  const std::vector<Case> cases = {
      {{"--lookahead", "3"}, "--lookahead: planner dstar-lite has no such parameter"},
      {{"--planner", "rtaa", "--lookahead", "-1"}, "--lookahead: must be between"},
      {{"--planner", "astar,nope"}, "unknown planner 'nope'"},
      {{"--planner", "astar,"}, "--planner: item 2 of 'astar,' is empty"},
      {{"--size", "4294967360x800"}, "--size: width must be between 64 and 8192, got 4294967360"},
      {{"--size", "+800x800"}, "--size: expected WxH"},
      {{"--theme", "neon"}, "--theme"},
      {{"--every", "0"}, "--every"},
      {{"--sensor", "1e3"}, "--sensor: expected a whole number"},
      {{"--changes", folder.string()}, folder.string() + ": is a directory"},
      {{"--changes", fifo.string()}, fifo.string() + ": is not a regular file (a FIFO)"},
      {{"--map", folder.string(), "--start", "1,1", "--goal", "2,2"}, folder.string() + ": is a directory"},
      {{"--map", "/proc/self/mem", "--start", "1,1", "--goal", "2,2"}, "/proc/self/mem: cannot read: Input/output error"},
      {{"--start", "7,8"}, "blocked"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"30", REPLAN_CLI, "render", "--size", "64x64", "--out", dir.string()};
    // --size given twice would be its own error: drop the default one for the --size cases.
    if (c.args[0] == "--size") args.erase(args.begin() + 3, args.begin() + 5);
    args.insert(args.end(), c.args.begin(), c.args.end());
    std::string cmd = "timeout";  // a reader blocking on the FIFO fails the case (124) instead of hanging the test
    for (const std::string& a : args) cmd += " " + shellQuote(a);
    const fs::path err = scratch() / "stderr";
    cmd += " >/dev/null 2>" + shellQuote(err.string()) + " </dev/null";
    const int code = exitCodeOf(std::system(cmd.c_str()));
    INFO(c.args[0] << " " << c.args[1] << " -> " << slurp(err));
    CHECK(code == 2);
    CHECK_THAT(slurp(err), Catch::Contains(c.mentions));
    CHECK(snapshot(parent) == before);
  }
}

TEST_CASE("render refuses an --out that holds other files, a file, or a mount point, and changes nothing",
          "[render][cli][io]") {
  const fs::path mixed = scratch() / "mixed";
  smallExport(mixed);
  std::ofstream(mixed / "notes.txt") << "mine";
  const auto before = snapshot(mixed);
  Run r = cli({"render", "--size", "64x64", "--out", mixed.string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("holds 'notes.txt', which is not part of an earlier export"));
  CHECK(snapshot(mixed) == before);

  r = cli({"render", "--size", "64x64", "--out", (mixed / "notes.txt").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("notes.txt: exists and is not a folder"));
  CHECK(snapshot(mixed) == before);

  r = cli({"render", "--size", "64x64", "--out", "."}, mixed);
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("--out .: is the current folder"));

  TinyDisk disk(256);
  if (!disk.mounted()) {
    WARN("skipped the mount-point case: " << disk.failure);
    return;
  }
  r = cli({"render", "--size", "64x64", "--out", disk.path.string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Catch::Contains("is a mount point"));
  CHECK(snapshot(disk.path).empty());
}

TEST_CASE("render on a full disk stops at the first failed frame, exit 1, the earlier export intact",
          "[render][cli][io]") {
  TinyDisk disk(256);
  if (!disk.mounted()) {
    WARN("skipped the full-disk case: " << disk.failure);
    return;
  }
  const fs::path dir = disk.path / "frames";
  smallExport(dir);
  const auto before = snapshot(disk.path);
  // 800x800 frames of the demo run: a few fit in 256 KiB, the whole run (~270 frames) does not.
  const Run r = cli({"render", "--out", dir.string()});
  INFO(r.err);
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Matches(".*replan-cli render: writing frame_\\d{5}\\.png: No space left on device "
                                   "\\(export stopped; .*frames is unchanged\\)\\n.*",
                                   Catch::CaseSensitive::Yes));
  CHECK_THAT(r.err, !Catch::Contains("internal error"));
  CHECK(r.out.empty());
  CHECK(snapshot(disk.path) == before);  // same frames, same bytes, no staging folder left
  CHECK(zeroByteFiles(disk.path) == 0);

  // A fresh export onto the full disk: nothing is created at all.
  const Run fresh = cli({"render", "--out", (disk.path / "new").string()});
  CHECK(fresh.code == 1);
  CHECK_THAT(fresh.err, Catch::Contains("No space left on device (export stopped;") &&
                            Catch::Contains("new was not created)"));
  CHECK(snapshot(disk.path) == before);
}

TEST_CASE("render killed mid-export leaves the earlier export intact, the next export removes the stale staging",
          "[render][cli][io]") {
  const fs::path parent = scratch() / "killed", dir = parent / "frames";
  smallExport(dir);
  const auto before = snapshot(dir);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::dup2(devnull, 2);
    ::execl(REPLAN_CLI, REPLAN_CLI, "render", "--size", "400x400", "--out", dir.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Wait until the staging folder holds a few frames, then SIGKILL: no
  // cleanup code runs.
  fs::path staging;
  for (int i = 0; i < 3000 && staging.empty(); ++i) {
    for (const auto& e : fs::directory_iterator(parent))
      if (e.path().filename().string().rfind(".frames.partial-", 0) == 0) {
        std::error_code ec;
        size_t n = 0;
        for ([[maybe_unused]] const auto& f : fs::directory_iterator(e.path(), ec)) ++n;
        if (n >= 3) staging = e.path();
      }
    if (staging.empty()) ::usleep(10'000);
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE_FALSE(staging.empty());
  CHECK(WIFSIGNALED(status));
  CHECK(snapshot(dir) == before);
  CHECK(fs::exists(staging));  // what a kill leaves behind ...
  smallExport(dir);
  CHECK_FALSE(fs::exists(staging));  // ... the next export removes
  CHECK(snapshot(parent).size() == 1 + 3);
}

TEST_CASE("render with stdout on a full disk (/dev/full) is exit 1 after a complete export", "[render][cli][io]") {
  const fs::path dir = scratch() / "stdout_full";
  const Run r = cliStdoutTo({"render", "--size", "64x64", "--max-frames", "3", "--out", dir.string()}, ">/dev/full");
  CHECK(r.code == 1);
  CHECK_THAT(r.err, Catch::Contains("replan-cli render: writing standard output: No space left on device"));
  CHECK(snapshot(dir).size() == 3);
}

TEST_CASE("PngWriter stops at the first failed frame and drops the frames queued after it", "[render][png][io]") {
  const fs::path dir = scratch() / "pngwriter";
  fs::create_directories(dir);
  std::vector<uint8_t> px(64 * 64 * 4, 100);
  headless::PngWriter writer(1, 1, 64);  // one worker, room for 64 queued frames
  writer.write((dir / "missing" / "bad.png").string(), px, 64, 64);
  // The failure is seen by the next write() at the latest once the worker got to it.
  bool threw = false;
  for (int i = 0; i < 1000 && !threw; ++i) {
    try {
      writer.write((dir / ("after" + std::to_string(i) + ".png")).string(), px, 64, 64);
    } catch (const headless::PngFileError& e) {
      threw = true;
      CHECK(e.path() == (dir / "missing" / "bad.png").string());
      CHECK(e.reason() == "No such file or directory");
    }
    if (!threw) ::usleep(1000);
  }
  REQUIRE(threw);
  CHECK_THROWS_AS(writer.write((dir / "later.png").string(), px, 64, 64), headless::PngFileError);
  CHECK_THROWS_AS(writer.finish(), headless::PngFileError);
  // One worker takes frames in order: the failed one came first, so every
  // frame queued behind it was dropped, none written.
  CHECK(writer.written() == 0);
  CHECK(fs::is_empty(dir));
}

TEST_CASE("writePng on a full disk removes what it wrote", "[render][png][io]") {
  TinyDisk disk(64);
  if (!disk.mounted()) {
    WARN("skipped the full-disk case: " << disk.failure);
    return;
  }
  // Noise does not compress: 256x256 RGB is ~196 kB, more than the 64 KiB disk.
  std::vector<uint8_t> px(256 * 256 * 4);
  uint32_t x = 12345;
  for (auto& b : px) b = static_cast<uint8_t>((x = x * 1103515245 + 12345) >> 16);
  for (size_t i = 3; i < px.size(); i += 4) px[i] = 255;
  const std::string path = (disk.path / "noise.png").string();
  try {
    headless::writePng(path, px.data(), 256, 256);
    FAIL("no error on a full disk");
  } catch (const headless::PngFileError& e) {
    CHECK(e.reason() == "No space left on device");
  }
  CHECK_FALSE(fs::exists(path));
}
