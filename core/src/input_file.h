// Opening the files the readers take (.map, .scen, change scripts), with
// every failure a MapError naming the file (line 0: "FILE: reason"), which
// the CLI reports as bad input (exit 2).
//
// Only regular files are opened. A directory, FIFO, device or socket is
// refused from stat() alone, before any open(): a FIFO without a writer would
// block the open, a terminal or /dev/zero would be read forever. A read that
// fails later (/proc/self/mem: EIO) is "cannot read: <strerror>" instead of
// libstdc++'s "basic_filebuf::underflow ..." escaping as an internal error.
#pragma once

#include <fstream>
#include <ios>
#include <string>
#include <utility>

#include "replan/map_io.h"

namespace replan::detail {

// MapError unless `path` names a regular file that opens for reading:
// "FILE: No such file or directory", "FILE: is a directory",
// "FILE: is not a regular file (a FIFO)", "FILE: Permission denied".
std::ifstream openInputFile(const std::string& path);

// The MapError for a read error thrown by the stream of `path`.
MapError readError(const std::string& path, const std::ios_base::failure& e);

// Opens `path` and returns read(stream), with read errors turned into MapErrors.
template <class Read>
auto readInputFile(const std::string& path, Read&& read) {
  std::ifstream in = openInputFile(path);
  try {
    return std::forward<Read>(read)(static_cast<std::istream&>(in));
  } catch (const std::ios_base::failure& e) {
    throw readError(path, e);
  }
}

}  // namespace replan::detail
