#include "replan/line_reader.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace replan {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

const char* kindOf(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

}  // namespace

std::vector<std::string_view> splitFields(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    const size_t b = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

std::string quoteForMessage(std::string_view s) {
  constexpr size_t kMax = 40;
  return "'" + std::string(s.substr(0, kMax)) + (s.size() > kMax ? "...'" : "'");
}

std::string describeChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return std::string("'") + c + "'";
  if (c == ' ') return "' ' (space)";
  if (c == '\t') return "tab";
  char buf[16];
  std::snprintf(buf, sizeof buf, "byte 0x%02X", u);
  return buf;
}

LineReader::LineReader(std::istream& in, const std::string& name, Options options)
    : sb_(in.rdbuf()), name_(name), options_(options) {
  line_.reserve(256);
}

bool LineReader::next() {
  line_.clear();
  trailing_ = 0;
  if (!sb_ || atEnd_) return false;
  ++lineNo_;
  if (lineNo_ == 1) skipByteOrderMark();
  bool any = false;
  for (;;) {
    const int ch = sb_->sbumpc();
    if (ch == std::char_traits<char>::eof()) {
      atEnd_ = true;
      if (!any) {
        --lineNo_;
        return false;
      }
      break;
    }
    any = true;
    const char c = static_cast<char>(ch);
    if (c == '\n') break;
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t' && c != '\r') || u == 0x7f || (u > 0x7f && options_.asciiOnly))
      fail("binary data (" + describeChar(c) + " at column " + std::to_string(line_.size() + 1) +
           "); not a text file");
    if (line_.size() >= options_.maxLineLength)
      fail("line longer than " + std::to_string(options_.maxLineLength) + " characters");
    line_.push_back(c);
  }
  if (lineNo_ > options_.maxLines)
    fail("more than " + std::to_string(options_.maxLines) + " " + options_.what);
  while (!line_.empty() && isBlank(line_.back())) {
    if (line_.back() != '\r') ++trailing_;
    line_.pop_back();
  }
  return true;
}

void LineReader::skipByteOrderMark() {
  const int first = sb_->sgetc();
  if (first == 0xEF) {
    sb_->sbumpc();
    if (sb_->sbumpc() != 0xBB || sb_->sbumpc() != 0xBF) fail("binary data (byte 0xEF at column 1); not a text file");
  } else if (first == 0xFF || first == 0xFE) {
    sb_->sbumpc();
    const int second = sb_->sgetc();
    if ((first == 0xFF && second == 0xFE) || (first == 0xFE && second == 0xFF))
      fail("UTF-16 text (byte order mark at the start); save the file as UTF-8 or ASCII");
    fail(std::string("binary data (byte 0x") + (first == 0xFF ? "FF" : "FE") + " at column 1); not a text file");
  }
}

std::ifstream openTextFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw MapError(path, 0, std::strerror(errno));  // like cat: "FILE: No such file or directory"
  if (S_ISDIR(st.st_mode)) throw MapError(path, 0, "is a directory");
  if (!S_ISREG(st.st_mode))
    throw MapError(path, 0, std::string("is not a regular file (") + kindOf(st.st_mode) + ")");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MapError(path, 0, errno ? std::strerror(errno) : "cannot open");
  return in;
}

MapError readError(const std::string& path, const std::ios_base::failure& e) {
  const std::error_code& code = e.code();
  const bool fromErrno = code.value() != 0 &&
                         (code.category() == std::generic_category() || code.category() == std::system_category());
  return MapError(path, 0, "cannot read: " + (fromErrno ? code.message() : std::string("read error")));
}

}  // namespace replan
