// Reading the text files replan takes (maps, scenarios, settings, and the
// formats to come) with bounded work: lines of bounded length, read one byte
// at a time from the stream so nothing larger is ever buffered, a bound on
// the number of lines where a format has one, and every problem a MapError
// "file:line: reason". Binary data (NUL and other control bytes; non-ASCII
// where the format is ASCII) is named as such at its line and column, a
// UTF-8 byte order mark is skipped and a UTF-16 one named.
//
// openTextFile opens only regular files: a directory, FIFO, device or socket
// is refused from stat() alone, before any open() (a FIFO without a writer
// would block the open, /dev/zero would be read forever).
#pragma once

#include <cstddef>
#include <fstream>
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "replan/map_io.h"

namespace replan {

class LineReader {
 public:
  struct Options {
    size_t maxLineLength = 4096;
    bool asciiOnly = true;  // false: bytes >= 0x80 (UTF-8) are text
    // More lines than this: "more than N lines" at line N + 1.
    int maxLines = std::numeric_limits<int>::max();
    const char* what = "lines";  // the format's word in that message, e.g. "lines of settings"
  };

  LineReader(std::istream& in, const std::string& name, Options options);

  // Next line into line(), without its '\n' and trailing blanks (spaces,
  // tabs, the '\r' of CRLF); false at the end of the input.
  bool next();

  const std::string& line() const { return line_; }
  // Spaces and tabs stripped from the end of the line last returned.
  int trailingBlanks() const { return trailing_; }
  int lineNo() const { return lineNo_; }  // of the line last returned
  const std::string& name() const { return name_; }
  [[noreturn]] void fail(const std::string& reason) const { throw MapError(name_, lineNo_, reason); }
  [[noreturn]] void failAt(int line, const std::string& reason) const { throw MapError(name_, line, reason); }

 private:
  void skipByteOrderMark();

  std::streambuf* sb_;
  std::string name_;
  Options options_;
  std::string line_;
  int lineNo_ = 0;
  int trailing_ = 0;
  bool atEnd_ = false;
};

// Shows a character in a message: 'x' when printable, else its byte value.
std::string describeChar(char c);

// Shows text in a message: 'text', cut to 40 characters with "...".
std::string quoteForMessage(std::string_view s);

// The fields of a line split on runs of spaces and tabs (views into `s`).
std::vector<std::string_view> splitFields(std::string_view s);

// MapError unless `path` names a regular file that opens for reading:
// "FILE: No such file or directory", "FILE: is a directory",
// "FILE: is not a regular file (a FIFO)", "FILE: Permission denied".
std::ifstream openTextFile(const std::string& path);

// The MapError for a read error thrown by the stream of `path`
// ("FILE: cannot read: Input/output error").
MapError readError(const std::string& path, const std::ios_base::failure& e);

// Opens `path` (openTextFile) and returns read(stream), with read errors
// turned into MapErrors.
template <class Read>
auto readTextFile(const std::string& path, Read&& read) {
  std::ifstream in = openTextFile(path);
  try {
    return std::forward<Read>(read)(static_cast<std::istream&>(in));
  } catch (const std::ios_base::failure& e) {
    throw readError(path, e);
  }
}

}  // namespace replan
