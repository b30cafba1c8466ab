// Inputs that broke (or could break) the readers: fuzzing finds and the input
// limits. Every reader must refuse oversized or endless input with a clear
// "file:line: reason" after reading a bounded amount, never buffer it whole.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "replan/map_io.h"
#include "replan/world_changes.h"

using namespace replan;

namespace {

// An input stream produced on the fly and never held in memory: `head`, then
// `body` repeated until `total` bytes have been produced (or forever if 0).
// consumed() tells how much a reader took.
class GeneratedInput : public std::streambuf {
 public:
  GeneratedInput(std::string head, std::string body, uint64_t total = 0)
      : head_(std::move(head)), body_(std::move(body)), total_(total) {}
  uint64_t consumed() const { return produced_ - static_cast<uint64_t>(egptr() - gptr()); }

 protected:
  int_type underflow() override {
    if (total_ && produced_ >= total_) return traits_type::eof();
    chunk_.clear();
    while (chunk_.size() < 1 << 16) {
      if (headPos_ < head_.size()) {
        chunk_.append(head_, headPos_);
        headPos_ = head_.size();
      } else {
        chunk_ += body_;
      }
    }
    if (total_ && produced_ + chunk_.size() > total_) chunk_.resize(static_cast<size_t>(total_ - produced_));
    produced_ += chunk_.size();
    setg(chunk_.data(), chunk_.data(), chunk_.data() + chunk_.size());
    return traits_type::to_int_type(chunk_[0]);
  }

 private:
  std::string head_, body_, chunk_;
  size_t headPos_ = 0;
  uint64_t total_, produced_ = 0;
};

template <class Read>
std::string errorOf(Read&& read) {
  try {
    read();
  } catch (const MapError& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHugeHeader = "type octile\nheight 8192\nwidth 8192\nmap\n";

}  // namespace

// --- input limits ---------------------------------------------------------------

TEST_CASE("maps over the size limit are refused from the header", "[limits]") {
  for (const char* header : {"type octile\nheight 8193\nwidth 4\nmap\n", "type octile\nheight 4\nwidth 8193\nmap\n",
                             "type octile\nheight 99999999999999999999\nwidth 4\nmap\n"}) {
    GeneratedInput gen(header, "....\n");  // endless rows: only the header may be read
    std::istream in(&gen);
    const std::string error = errorOf([&] { readMap(in, "big.map"); });
    CHECK_THAT(error, Catch::Contains("exceeds the limit of 8192"));
    CHECK(gen.consumed() < 100);
  }
}

TEST_CASE("a map at the size limit is read, one beyond it in rows is refused", "[limits]") {
  std::string row(8192, '.');
  row += '\n';
  {
    GeneratedInput gen(kHugeHeader, row, kHugeHeader.size() + 8192ull * row.size());
    std::istream in(&gen);
    const Grid g = readMap(in, "limit.map");
    CHECK(g.width() == 8192);
    CHECK(g.height() == 8192);
    CHECK(g.blockedCount() == 0);
  }
  GeneratedInput gen(kHugeHeader, row, kHugeHeader.size() + 8193ull * row.size());
  std::istream in(&gen);
  CHECK(errorOf([&] { readMap(in, "limit.map"); }) ==
        "limit.map:8197: extra non-blank line after the 8192 map rows: '" + std::string(40, '.') + "...'");
}

TEST_CASE("map, scenario and change readers refuse an endless line after a bounded read", "[limits]") {
  SECTION("map row") {
    GeneratedInput gen(kHugeHeader, "@");
    std::istream in(&gen);
    CHECK_THAT(errorOf([&] { readMap(in, "endless.map"); }), Catch::StartsWith("endless.map:5: line longer than"));
    CHECK(gen.consumed() < 10'000);
  }
  SECTION("scenario line") {
    GeneratedInput gen("version 1\n", "x");
    std::istream in(&gen);
    CHECK_THAT(errorOf([&] { readScenario(in, "endless.scen"); }), Catch::StartsWith("endless.scen:2: line longer than"));
    CHECK(gen.consumed() < 10'000);
  }
  SECTION("change line") {
    // Regression: the reader used std::getline, which buffers a line of any length.
    GeneratedInput gen("at 1 block 2,2\n# ", "comment ", 1ull << 28);
    std::istream in(&gen);
    CHECK(errorOf([&] { readWorldChanges(in, "endless.changes"); }) ==
          "endless.changes:2: line longer than 4096 characters");
    CHECK(gen.consumed() < 10'000);
  }
}

TEST_CASE("readers refuse binary input at its first byte", "[limits]") {
  const std::string zeros(1 << 20, '\0');
  {
    std::istringstream in("at 1 block 2,2\nat 2 fr\x01" "ee 2,2\n");
    CHECK(errorOf([&] { readWorldChanges(in, "ctl.changes"); }) ==
          "ctl.changes:2: binary data (byte 0x01 at column 8); not a text file");
  }
  // Regression: /dev/zero as --changes made std::getline read until memory ran out.
  // Devices are now refused before they are opened; a file of zeros stops at byte 1.
  CHECK(errorOf([] { loadWorldChanges("/dev/zero"); }) == "/dev/zero: is not a regular file (a character device)");
  CHECK(errorOf([] { loadMap("/dev/zero"); }) == "/dev/zero: is not a regular file (a character device)");
  CHECK(errorOf([] { loadScenario("/dev/zero"); }) == "/dev/zero: is not a regular file (a character device)");
  const std::string zeroFile = "core_regressions_test.zeros.tmp";
  std::ofstream(zeroFile, std::ios::binary) << zeros;
  CHECK(errorOf([&] { loadWorldChanges(zeroFile); }) ==
        zeroFile + ":1: binary data (byte 0x00 at column 1); not a text file");
  CHECK_THAT(errorOf([&] { loadMap(zeroFile); }), Catch::StartsWith(zeroFile + ":1: binary data (byte 0x00"));
  CHECK_THAT(errorOf([&] { loadScenario(zeroFile); }), Catch::StartsWith(zeroFile + ":1: binary data (byte 0x00"));
  std::remove(zeroFile.c_str());
  // Bytes >= 0x80 are text (UTF-8) in a comment of a change script.
  std::istringstream utf8("# \xC3\x84nderung\nat 0 free 1,1\n");
  CHECK(readWorldChanges(utf8, "utf8.changes").size() == 1);
}

TEST_CASE("scenario files over kMaxScenarioEntries are refused at the first extra line", "[limits]") {
  const std::string line = "0\tm.map\t64\t64\t1\t2\t3\t4\t2.82842712\n";
  GeneratedInput gen("version 1\n", line, 10 + (kMaxScenarioEntries + 1000) * line.size());
  std::istream in(&gen);
  CHECK(errorOf([&] { readScenario(in, "many.scen"); }) ==
        "many.scen:" + std::to_string(kMaxScenarioEntries + 2) + ": more than " +
            std::to_string(kMaxScenarioEntries) + " scenario entries");
  CHECK(gen.consumed() <= 10 + (kMaxScenarioEntries + 1) * line.size());
}

TEST_CASE("change scripts over kMaxWorldChanges are refused at the first extra change", "[limits]") {
  const std::string line = "at 7 block 3,4\n";
  GeneratedInput gen("# many\n", line, 7 + (kMaxWorldChanges + 1000) * line.size());
  std::istream in(&gen);
  CHECK(errorOf([&] { readWorldChanges(in, "many.changes"); }) ==
        "many.changes:" + std::to_string(kMaxWorldChanges + 2) + ": more than " +
            std::to_string(kMaxWorldChanges) + " changes");
}

#ifdef REPLAN_CLI
TEST_CASE("replan-cli refuses endless or binary files with exit code 2", "[limits][cli]") {
  // /dev/zero never ends: a reader that slurped whole files would hang here
  // (ctest's timeout) or run out of memory, instead of failing at byte 1.
  const std::string cmd = std::string(REPLAN_CLI) + " solve --map /dev/zero --scen /dev/zero --planner astar 2>&1";
  FILE* p = ::popen(cmd.c_str(), "r");
  REQUIRE(p);
  std::string out;
  char buf[512];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = ::pclose(p);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  CHECK_THAT(out, Catch::Contains("/dev/zero: is not a regular file (a character device)"));
}
#endif

// --- fuzzing finds ------------------------------------------------------------------
// (none so far: see the report of issue 6 for the exec counts of the 10-minute runs)
