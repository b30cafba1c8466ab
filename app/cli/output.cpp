#include "output.h"

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace replan::cli {

void throwOutputError(const std::string& what, int err) {
  throw OutputError("writing " + what + ": " + (err ? std::strerror(err) : "write error"));
}

namespace {
// errno of the failed call: stdio sets it from the failing write(2).
[[noreturn]] void stdoutFailed() { throwOutputError("standard output", errno); }
}  // namespace

void print(const char* format, ...) {
  va_list args;
  va_start(args, format);
  errno = 0;
  const int n = std::vfprintf(stdout, format, args);
  va_end(args);
  if (n < 0 || std::ferror(stdout)) stdoutFailed();
}

void printText(std::string_view text) {
  errno = 0;
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::ferror(stdout)) stdoutFailed();
}

void flushOutput() {
  errno = 0;
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) stdoutFailed();
}

}  // namespace replan::cli
