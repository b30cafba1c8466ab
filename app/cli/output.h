// Standard output of replan-cli with every write checked. The tables of
// solve, navigate, bench and planners go through print()/printText(); the
// first failed write (full disk, closed pipe, ...) throws an OutputError,
// which runCommand turns into "replan-cli CMD: writing standard output:
// No space left on device" on stderr and exit code 1.
//
// main() ignores SIGPIPE, so a reader that goes away (`| head -1`) is an
// EPIPE write error like any other, not a silent death by signal.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace replan::cli {

// An output (stdout or a file) could not be written: exit code 1.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "writing WHAT: strerror(err)" as an OutputError.
[[noreturn]] void throwOutputError(const std::string& what, int err);

// printf to stdout; OutputError if the write fails.
void print(const char* format, ...) __attribute__((format(printf, 1, 2)));
void printText(std::string_view text);
// Flushes stdout; OutputError if anything written so far did not get out.
void flushOutput();

}  // namespace replan::cli
