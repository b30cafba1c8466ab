// MovingAI .map / .scen reading and writing, and the atomic file save they use.
#include "replan/map_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>

#include "input_file.h"

namespace replan {

namespace {

// Longest line accepted: a map row of kMaxSide cells plus room for trailing
// blanks. Anything longer is rejected before it is buffered.
constexpr size_t kMaxLineLength = static_cast<size_t>(Grid::kMaxSide) + 256;

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// Shows a character in a message: 'x' when printable, else its byte value.
std::string describeChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  if (u >= 0x21 && u < 0x7f) return std::string("'") + c + "'";
  if (c == ' ') return "' ' (space)";
  if (c == '\t') return "tab";
  char buf[16];
  std::snprintf(buf, sizeof buf, "byte 0x%02X", u);
  return buf;
}

// Shortens user text quoted in a message.
std::string quote(std::string_view s) {
  constexpr size_t kMax = 40;
  if (s.size() > kMax) return "'" + std::string(s.substr(0, kMax)) + "...'";
  return "'" + std::string(s) + "'";
}

// Reads '\n'-terminated lines with bounded length, strips trailing blanks
// (spaces, tabs, '\r' of CRLF), and rejects bytes that cannot occur in a text
// file of this format (control characters other than tab/CR, and non-ASCII).
// A UTF-8 byte order mark at the start (editors on Windows write one) is
// skipped; a UTF-16 one is named as such.
class LineReader {
 public:
  LineReader(std::istream& in, const std::string& name) : sb_(in.rdbuf()), name_(name) { line_.reserve(256); }

  // Next line into `line_`; false at the end of the input.
  bool next() {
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
      if ((u < 0x20 && c != '\t' && c != '\r') || u >= 0x7f)
        throw MapError(name_, lineNo_,
                       "binary data (" + describeChar(c) + " at column " + std::to_string(line_.size() + 1) +
                           "); not a text file");
      if (line_.size() >= kMaxLineLength)
        throw MapError(name_, lineNo_, "line longer than " + std::to_string(kMaxLineLength) + " characters");
      line_.push_back(c);
    }
    while (!line_.empty() && isBlank(line_.back())) {
      if (line_.back() != '\r') ++trailing_;
      line_.pop_back();
    }
    return true;
  }

  const std::string& line() const { return line_; }
  // Spaces and tabs stripped from the end of the line last returned.
  int trailingBlanks() const { return trailing_; }
  int lineNo() const { return lineNo_; }  // of the line last returned
  [[noreturn]] void fail(const std::string& reason) const { throw MapError(name_, lineNo_, reason); }
  [[noreturn]] void failAt(int line, const std::string& reason) const { throw MapError(name_, line, reason); }

 private:
  void skipByteOrderMark() {
    const int first = sb_->sgetc();
    if (first == 0xEF) {
      sb_->sbumpc();
      if (sb_->sbumpc() != 0xBB || sb_->sbumpc() != 0xBF)
        throw MapError(name_, 1, "binary data (byte 0xEF at column 1); not a text file");
    } else if (first == 0xFF || first == 0xFE) {
      sb_->sbumpc();
      const int second = sb_->sgetc();
      if ((first == 0xFF && second == 0xFE) || (first == 0xFE && second == 0xFF))
        throw MapError(name_, 1, "UTF-16 text (byte order mark at the start); save the file as UTF-8 or ASCII");
      throw MapError(name_, 1, std::string("binary data (byte 0x") + (first == 0xFF ? "FF" : "FE") +
                                   " at column 1); not a text file");
    }
  }

  std::streambuf* sb_;
  const std::string& name_;
  std::string line_;
  int lineNo_ = 0;
  int trailing_ = 0;
  bool atEnd_ = false;
};

std::string count(size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Splits on runs of spaces and tabs.
std::vector<std::string_view> fields(std::string_view s) {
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

// A non-negative decimal integer (digits only); a reason on failure.
bool parseCount(std::string_view token, const std::string& what, long long limit, int& out, std::string& reason) {
  const bool digits = !token.empty() && token.find_first_not_of("0123456789") == std::string_view::npos;
  if (!digits) {
    const bool negative = token.size() > 1 && token[0] == '-' &&
                          token.find_first_not_of("0123456789", 1) == std::string_view::npos;
    reason = what + (negative ? " must not be negative, got " : " must be a non-negative integer, got ") + quote(token);
    return false;
  }
  long long v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec == std::errc::result_out_of_range || v > limit) {
    reason = what + " " + quote(token) + " exceeds the limit of " + std::to_string(limit);
    return false;
  }
  out = static_cast<int>(v);
  return true;
}

bool cellBlocked(char c, bool& blocked) {
  switch (c) {
    case '.': case 'G': blocked = false; return true;
    case '@': case 'O': case 'T': case 'S': case 'W': blocked = true; return true;
    default: return false;
  }
}

// One "key value" header line of a .map file.
int readSizeHeader(LineReader& r, const char* key) {
  const auto f = fields(r.line());
  if (f.size() != 2) r.fail(std::string("expected '") + key + " N', got " + quote(r.line()));
  int v = 0;
  std::string reason;
  if (!parseCount(f[1], key, Grid::kMaxSide, v, reason)) r.fail(reason);
  if (v < 1) r.fail(std::string(key) + " must be at least 1, got " + quote(f[1]));
  return v;
}

// Checks that line r holds header `keys[i]`, with a message naming what went wrong.
void expectHeaderKey(LineReader& r, const std::vector<std::string_view>& keys, size_t i, const char* form) {
  const auto f = fields(r.line());
  if (f.empty()) r.fail(std::string("expected header line '") + form + "', got an empty line");
  if (f[0] == keys[i]) return;
  for (size_t k = 0; k < i; ++k)
    if (f[0] == keys[k]) r.fail("duplicated header line '" + std::string(keys[k]) + "' (expected '" + form + "')");
  for (size_t k = i + 1; k < keys.size(); ++k)
    if (f[0] == keys[k])
      r.fail("missing header line '" + std::string(form) + "' before '" + std::string(keys[k]) + "'");
  r.fail(std::string("bad header line: expected '") + form + "', got " + quote(r.line()));
}

std::string errnoText(const std::string& path, int err) { return path + ": " + std::strerror(err); }

// Shortest text that reads back as exactly `v`; %.8f (the MovingAI style) when that is exact.
std::string formatOptimal(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.8f", v);
  if (std::strtod(buf, nullptr) == v) return buf;
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, end);
}

}  // namespace

MapError::MapError(const std::string& file, int line, const std::string& reason)
    // Line 0 means the file as a whole (e.g. it cannot be opened): "file: reason".
    : std::runtime_error(line > 0 ? file + ":" + std::to_string(line) + ": " + reason : file + ": " + reason),
      file_(file), line_(line), reason_(reason) {}

// --- .map ------------------------------------------------------------------

Grid readMap(std::istream& in, const std::string& name, Connectivity connectivity) {
  LineReader r(in, name);
  const std::vector<std::string_view> keys = {"type", "height", "width", "map"};
  const char* forms[] = {"type octile", "height H", "width W", "map"};

  if (!r.next()) r.failAt(1, "empty file (expected a MovingAI map starting with 'type octile')");
  expectHeaderKey(r, keys, 0, forms[0]);
  if (fields(r.line()).size() != 2) r.fail("expected 'type <name>' (e.g. 'type octile'), got " + quote(r.line()));

  int height = 0, width = 0;
  for (size_t i = 1; i < 4; ++i) {
    if (!r.next()) r.failAt(r.lineNo() + 1, std::string("unexpected end of file: missing header line '") + forms[i] + "'");
    expectHeaderKey(r, keys, i, forms[i]);
    if (i == 1) height = readSizeHeader(r, "height");
    if (i == 2) width = readSizeHeader(r, "width");
    if (i == 3 && fields(r.line()).size() != 1) r.fail("expected 'map', got " + quote(r.line()));
  }

  // Grows with the input, so a header promising a huge map costs nothing until rows arrive.
  std::vector<uint8_t> bits;
  for (int y = 0; y < height; ++y) {
    if (!r.next())
      r.failAt(r.lineNo() + 1, "too few rows: expected " + std::to_string(height) + ", got " + std::to_string(y) +
                                   " (end of file)");
    const std::string& row = r.line();
    // Characters first: in ". @" the blank is what is wrong, not the count.
    for (size_t x = 0; x < row.size(); ++x) {
      bool blocked = false;
      if (!cellBlocked(row[x], blocked))
        r.fail("unknown cell character " + describeChar(row[x]) + " at column " + std::to_string(x + 1) +
               " (passable: . G, blocked: @ O T S W)");
      if (x < static_cast<size_t>(width)) bits.push_back(blocked ? 1 : 0);
    }
    if (row.size() != static_cast<size_t>(width)) {
      const std::string ignored =
          r.trailingBlanks() ? " (and " + count(static_cast<size_t>(r.trailingBlanks()), "trailing blank", "trailing blanks") +
                                   ", ignored)"
                             : "";
      r.fail(row.empty() ? "row y=" + std::to_string(y) + " is empty" + ignored + ", expected " +
                               count(static_cast<size_t>(width), "cell", "cells")
                         : "row y=" + std::to_string(y) + " has " + count(row.size(), "cell", "cells") + ignored +
                               ", expected " + std::to_string(width));
    }
  }
  while (r.next())
    if (!r.line().empty())
      r.fail("extra non-blank line after the " + std::to_string(height) + " map rows: " + quote(r.line()));

  Grid grid(width, height, connectivity);
  for (size_t i = 0; i < bits.size(); ++i)
    if (bits[i]) grid.setBlocked(static_cast<Cell>(i), true);
  return grid;
}

Grid loadMap(const std::string& path, Connectivity connectivity) {
  return detail::readInputFile(path, [&](std::istream& in) { return readMap(in, path, connectivity); });
}

void writeMap(std::ostream& out, const Grid& grid) {
  out << "type octile\nheight " << grid.height() << "\nwidth " << grid.width() << "\nmap\n";
  std::string row(static_cast<size_t>(grid.width()), '.');
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) row[static_cast<size_t>(x)] = grid.blocked(x, y) ? '@' : '.';
    out << row << '\n';
  }
}

void saveMap(const std::string& path, const Grid& grid) {
  std::ostringstream out;
  writeMap(out, grid);
  writeFileAtomically(path, out.str());
}

// --- .scen -----------------------------------------------------------------

std::vector<ScenarioEntry> readScenario(std::istream& in, const std::string& name, const Grid* grid) {
  LineReader r(in, name);
  std::vector<ScenarioEntry> entries;
  int firstBlank = 0;  // blank lines are allowed only at the end of the file
  bool sawVersion = false;

  while (r.next()) {
    const std::string& line = r.line();
    if (line.empty()) {
      if (!firstBlank) firstBlank = r.lineNo();
      continue;
    }
    if (firstBlank) r.failAt(firstBlank, "empty line inside the scenario (only allowed at the end of the file)");
    const auto f = fields(line);

    if (r.lineNo() == 1 && f[0] == "version") {
      // A finite number: from_chars reads "nan" and "inf", and "1e999" only as out of range.
      double v = 0;
      bool ok = f.size() == 2;
      if (ok) {
        const auto [end, ec] = std::from_chars(f[1].data(), f[1].data() + f[1].size(), v);
        ok = ec == std::errc() && end == f[1].data() + f[1].size() && std::isfinite(v) && v >= 0;
      }
      if (!ok) r.fail("expected 'version N' with N a non-negative number (e.g. 'version 1'), got " + quote(line));
      sawVersion = true;
      continue;
    }
    if (f[0] == "version") r.fail("'version' is only allowed on the first line");

    if (f.size() != 9)
      r.fail("expected 9 fields 'bucket map width height start-x start-y goal-x goal-y optimal', got " +
             std::to_string(f.size()));
    if (entries.size() >= kMaxScenarioEntries)
      r.fail("more than " + std::to_string(kMaxScenarioEntries) + " scenario entries");

    ScenarioEntry e;
    e.line = r.lineNo();
    e.map = std::string(f[1]);
    std::string reason;
    const struct {
      size_t field;
      const char* what;
      long long limit;
      int* out;
    } ints[] = {
        {0, "bucket", 1'000'000'000, &e.bucket},   {2, "map width", Grid::kMaxSide, &e.mapWidth},
        {3, "map height", Grid::kMaxSide, &e.mapHeight}, {4, "start x", Grid::kMaxSide, &e.start.x},
        {5, "start y", Grid::kMaxSide, &e.start.y},  {6, "goal x", Grid::kMaxSide, &e.goal.x},
        {7, "goal y", Grid::kMaxSide, &e.goal.y},
    };
    for (const auto& spec : ints)
      if (!parseCount(f[spec.field], spec.what, spec.limit, *spec.out, reason)) r.fail(reason);
    if (e.mapWidth < 1 || e.mapHeight < 1)
      r.fail("map size " + std::to_string(e.mapWidth) + "x" + std::to_string(e.mapHeight) + " must be at least 1x1");

    const std::string_view opt = f[8];
    const auto [end, ec] = std::from_chars(opt.data(), opt.data() + opt.size(), e.optimal);
    if (ec != std::errc() || end != opt.data() + opt.size() || !std::isfinite(e.optimal))
      r.fail("optimal length must be a number, got " + quote(opt));
    if (e.optimal < 0) r.fail("optimal length must not be negative, got " + quote(opt));

    const std::string size = std::to_string(e.mapWidth) + "x" + std::to_string(e.mapHeight);
    for (const auto& [p, what] : {std::pair{e.start, "start"}, std::pair{e.goal, "goal"}})
      if (p.x >= e.mapWidth || p.y >= e.mapHeight)
        r.fail(std::string(what) + " (" + std::to_string(p.x) + "," + std::to_string(p.y) + ") is outside the " +
               size + " map");
    if (grid) {
      if (e.mapWidth != grid->width() || e.mapHeight != grid->height())
        r.fail("map size " + size + " differs from the map's " + std::to_string(grid->width()) + "x" +
               std::to_string(grid->height()));
      for (const auto& [p, what] : {std::pair{e.start, "start"}, std::pair{e.goal, "goal"}})
        if (grid->blocked(p))
          r.fail(std::string(what) + " (" + std::to_string(p.x) + "," + std::to_string(p.y) + ") is a blocked cell");
    }
    entries.push_back(std::move(e));
  }
  if (!sawVersion && entries.empty())
    r.failAt(1, "empty file (expected 'version 1' and scenario lines)");
  return entries;
}

std::vector<ScenarioEntry> loadScenario(const std::string& path, const Grid* grid) {
  return detail::readInputFile(path, [&](std::istream& in) { return readScenario(in, path, grid); });
}

void writeScenario(std::ostream& out, const std::vector<ScenarioEntry>& entries) {
  out << "version 1\n";
  for (const ScenarioEntry& e : entries) {
    if (e.map.empty() || e.map.find_first_of(" \t\r\n") != std::string::npos)
      throw std::invalid_argument("scenario map name " + quote(e.map) + " must be non-empty and contain no blanks");
    out << e.bucket << '\t' << e.map << '\t' << e.mapWidth << '\t' << e.mapHeight << '\t' << e.start.x << '\t'
        << e.start.y << '\t' << e.goal.x << '\t' << e.goal.y << '\t' << formatOptimal(e.optimal) << '\n';
  }
}

void saveScenario(const std::string& path, const std::vector<ScenarioEntry>& entries) {
  std::ostringstream out;
  writeScenario(out, entries);
  writeFileAtomically(path, out.str());
}

// --- atomic save -------------------------------------------------------------

void writeFileAtomically(const std::string& path, const std::string& contents) {
  static std::atomic<unsigned> counter{0};
  // Unique per process and call; O_EXCL guards against leftovers of another run.
  // Opening with mode 0666 lets the umask decide the permissions, as for any new file.
  std::string tmp;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    tmp = path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && (errno != EEXIST || attempt > 100)) throw std::runtime_error(errnoText(path, errno));
  }
  auto failWith = [&](int err) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw std::runtime_error(errnoText(path, err));
  };
  const char* p = contents.data();
  size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      failWith(errno);
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) failWith(errno);
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error(errnoText(path, err));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw std::runtime_error(errnoText(path, err));
  }
  // Make the rename itself durable; failing here loses nothing, so it is not an error.
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace replan
