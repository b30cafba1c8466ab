// The files the readers open (maps, scenarios, change scripts): anything but a
// regular file is refused before it is opened, and read errors are MapErrors
// naming the file, never a stream exception escaping.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <future>
#include <string>

#include "replan/map_io.h"
#include "replan/world_changes.h"

using namespace replan;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("replan_input_files_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

struct Loader {
  const char* name;
  std::function<void(const std::string&)> load;
};
const Loader kLoaders[] = {
    {"loadMap", [](const std::string& p) { loadMap(p); }},
    {"loadScenario", [](const std::string& p) { loadScenario(p); }},
    {"loadWorldChanges", [](const std::string& p) { loadWorldChanges(p); }},
};

// The message of the MapError `load(path)` throws, "" if it throws none.
// Runs on a thread so a reader that blocks (a FIFO opened without a writer)
// fails the test after 20 s instead of hanging it: the FIFO is then opened
// for writing and closed, which ends the blocked open and read with EOF.
std::string errorOf(const Loader& l, const std::string& path) {
  auto result = std::async(std::launch::async, [&]() -> std::string {
    try {
      l.load(path);
    } catch (const MapError& e) {
      return e.what();
    }
    return "";
  });
  if (result.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd >= 0) ::close(fd);
    FAIL(l.name << "(" << path << ") blocked for 20 s");
  }
  return result.get();
}

}  // namespace

TEST_CASE("loaders refuse a directory, a FIFO, devices and a socket by name, before opening them") {
  TempDir dir;
  const std::string fifo = (dir.path / "pipe").string();
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  const std::string sock = (dir.path / "sock").string();
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  REQUIRE(s >= 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  sock.copy(addr.sun_path, sizeof addr.sun_path - 1);
  REQUIRE(::bind(s, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0);
  for (const Loader& l : kLoaders) {
    INFO(l.name);
    CHECK(errorOf(l, dir.path.string()) == dir.path.string() + ": is a directory");
    CHECK(errorOf(l, fifo) == fifo + ": is not a regular file (a FIFO)");
    CHECK(errorOf(l, "/dev/null") == "/dev/null: is not a regular file (a character device)");
    CHECK(errorOf(l, "/dev/zero") == "/dev/zero: is not a regular file (a character device)");
    CHECK(errorOf(l, sock) == sock + ": is not a regular file (a socket)");
    CHECK(errorOf(l, (dir.path / "none").string()) == (dir.path / "none").string() + ": No such file or directory");
  }
  ::close(s);
}

TEST_CASE("a regular file whose reading fails (/proc/self/mem) is 'cannot read: <reason>'") {
  struct stat st {};
  REQUIRE(::stat("/proc/self/mem", &st) == 0);
  REQUIRE(S_ISREG(st.st_mode));  // passes the regular-file check; read(2) at offset 0 then fails with EIO
  for (const Loader& l : kLoaders) {
    INFO(l.name);
    CHECK(errorOf(l, "/proc/self/mem") == "/proc/self/mem: cannot read: Input/output error");
  }
}
