// MovingAI .map / .scen reading and writing, and the atomic file save they use.
#include "replan/map_io.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>

#include "replan/line_reader.h"

namespace replan {

namespace {

// Longest line accepted: a map row of kMaxSide cells plus room for trailing
// blanks. Anything longer is rejected before it is buffered.
constexpr size_t kMaxLineLength = static_cast<size_t>(Grid::kMaxSide) + 256;

// Shortens user text quoted in a message.
LineReader::Options mapLines() {
  LineReader::Options o;
  o.maxLineLength = kMaxLineLength;
  return o;
}

std::string count(size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// A non-negative decimal integer (digits only); a reason on failure.
bool parseCount(std::string_view token, const std::string& what, long long limit, int& out, std::string& reason) {
  const bool digits = !token.empty() && token.find_first_not_of("0123456789") == std::string_view::npos;
  if (!digits) {
    const bool negative = token.size() > 1 && token[0] == '-' &&
                          token.find_first_not_of("0123456789", 1) == std::string_view::npos;
    reason = what + (negative ? " must not be negative, got " : " must be a non-negative integer, got ") + quoteForMessage(token);
    return false;
  }
  long long v = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
  if (ec == std::errc::result_out_of_range || v > limit) {
    reason = what + " " + quoteForMessage(token) + " exceeds the limit of " + std::to_string(limit);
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
  const auto f = splitFields(r.line());
  if (f.size() != 2) r.fail(std::string("expected '") + key + " N', got " + quoteForMessage(r.line()));
  int v = 0;
  std::string reason;
  if (!parseCount(f[1], key, Grid::kMaxSide, v, reason)) r.fail(reason);
  if (v < 1) r.fail(std::string(key) + " must be at least 1, got " + quoteForMessage(f[1]));
  return v;
}

// Checks that line r holds header `keys[i]`, with a message naming what went wrong.
void expectHeaderKey(LineReader& r, const std::vector<std::string_view>& keys, size_t i, const char* form) {
  const auto f = splitFields(r.line());
  if (f.empty()) r.fail(std::string("expected header line '") + form + "', got an empty line");
  if (f[0] == keys[i]) return;
  for (size_t k = 0; k < i; ++k)
    if (f[0] == keys[k]) r.fail("duplicated header line '" + std::string(keys[k]) + "' (expected '" + form + "')");
  for (size_t k = i + 1; k < keys.size(); ++k)
    if (f[0] == keys[k])
      r.fail("missing header line '" + std::string(form) + "' before '" + std::string(keys[k]) + "'");
  r.fail(std::string("bad header line: expected '") + form + "', got " + quoteForMessage(r.line()));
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

namespace {

// Reads a .map; cellCost(row, x) gives the cost of the letter at column x
// (0 = blocked) or fails through the reader.
template <class CellCost>
Grid readMapWith(std::istream& in, const std::string& name, Connectivity connectivity, CellCost&& cellCost) {
  LineReader r(in, name, mapLines());
  const std::vector<std::string_view> keys = {"type", "height", "width", "map"};
  const char* forms[] = {"type octile", "height H", "width W", "map"};

  if (!r.next()) r.failAt(1, "empty file (expected a MovingAI map starting with 'type octile')");
  expectHeaderKey(r, keys, 0, forms[0]);
  if (splitFields(r.line()).size() != 2) r.fail("expected 'type <name>' (e.g. 'type octile'), got " + quoteForMessage(r.line()));

  int height = 0, width = 0;
  for (size_t i = 1; i < 4; ++i) {
    if (!r.next()) r.failAt(r.lineNo() + 1, std::string("unexpected end of file: missing header line '") + forms[i] + "'");
    expectHeaderKey(r, keys, i, forms[i]);
    if (i == 1) height = readSizeHeader(r, "height");
    if (i == 2) width = readSizeHeader(r, "width");
    if (i == 3 && splitFields(r.line()).size() != 1) r.fail("expected 'map', got " + quoteForMessage(r.line()));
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
      const uint8_t cost = cellCost(r, row[x], x);
      if (x < static_cast<size_t>(width)) bits.push_back(cost);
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
      r.fail("extra non-blank line after the " + std::to_string(height) + " map rows: " + quoteForMessage(r.line()));

  Grid grid(width, height, connectivity);
  for (size_t i = 0; i < bits.size(); ++i)
    if (bits[i] != 1) grid.setCost(static_cast<Cell>(i), bits[i]);
  return grid;
}

}  // namespace

Grid readMap(std::istream& in, const std::string& name, Connectivity connectivity) {
  return readMapWith(in, name, connectivity, [](const LineReader& r, char c, size_t x) -> uint8_t {
    bool blocked = false;
    if (!cellBlocked(c, blocked))
      r.fail("unknown cell character " + describeChar(c) + " at column " + std::to_string(x + 1) +
             " (passable: . G, blocked: @ O T S W)");
    return blocked ? 0 : 1;
  });
}

Grid readMap(std::istream& in, const std::string& name, const TerrainCosts& costs, const std::string& costsName,
             Connectivity connectivity) {
  return readMapWith(in, name, connectivity, [&](const LineReader& r, char c, size_t x) -> uint8_t {
    const int cost = costs.costOf(c);
    if (cost == TerrainCosts::kNone)
      r.fail("cell character " + describeChar(c) + " at column " + std::to_string(x + 1) + " has no cost in " +
             costsName);
    return static_cast<uint8_t>(cost);
  });
}

Grid loadMap(const std::string& path, Connectivity connectivity) {
  return readTextFile(path, [&](std::istream& in) { return readMap(in, path, connectivity); });
}

Grid loadMap(const std::string& path, const std::string& costsPath, Connectivity connectivity) {
  const TerrainCosts costs = loadTerrainCosts(costsPath);
  return readTextFile(path, [&](std::istream& in) { return readMap(in, path, costs, costsPath, connectivity); });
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

void writeMap(std::ostream& out, const Grid& grid, const TerrainCosts& letters) {
  std::array<char, 256> letterOf{};
  for (int k = 0; k < 256; ++k) letterOf[static_cast<size_t>(k)] = letters.letterFor(k);
  out << "type octile\nheight " << grid.height() << "\nwidth " << grid.width() << "\nmap\n";
  std::string row(static_cast<size_t>(grid.width()), '.');
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const char c = letterOf[grid.cost(grid.index(x, y))];
      if (c == '\0') throw GridError("no map letter for terrain cost " + std::to_string(grid.cost(grid.index(x, y))));
      row[static_cast<size_t>(x)] = c;
    }
    out << row << '\n';
  }
}

void saveMap(const std::string& path, const std::string& costsPath, const Grid& grid, const TerrainCosts& known) {
  const TerrainCosts letters = lettersForGrid(grid, known);
  std::ostringstream map;
  writeMap(map, grid, letters);
  writeFilesTogether({{path, map.str()}, {costsPath, terrainCostsText(letters)}});
}

// --- .scen -----------------------------------------------------------------

std::vector<ScenarioEntry> readScenario(std::istream& in, const std::string& name, const Grid* grid) {
  LineReader r(in, name, mapLines());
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
    const auto f = splitFields(line);

    if (r.lineNo() == 1 && f[0] == "version") {
      // A finite number: from_chars reads "nan" and "inf", and "1e999" only as out of range.
      double v = 0;
      bool ok = f.size() == 2;
      if (ok) {
        const auto [end, ec] = std::from_chars(f[1].data(), f[1].data() + f[1].size(), v);
        ok = ec == std::errc() && end == f[1].data() + f[1].size() && std::isfinite(v) && v >= 0;
      }
      if (!ok) r.fail("expected 'version N' with N a non-negative number (e.g. 'version 1'), got " + quoteForMessage(line));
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
      r.fail("optimal length must be a number, got " + quoteForMessage(opt));
    if (e.optimal < 0) r.fail("optimal length must not be negative, got " + quoteForMessage(opt));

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
  return readTextFile(path, [&](std::istream& in) { return readScenario(in, path, grid); });
}

void writeScenario(std::ostream& out, const std::vector<ScenarioEntry>& entries) {
  out << "version 1\n";
  for (const ScenarioEntry& e : entries) {
    if (e.map.empty() || e.map.find_first_of(" \t\r\n") != std::string::npos)
      throw std::invalid_argument("scenario map name " + quoteForMessage(e.map) + " must be non-empty and contain no blanks");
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

namespace {

std::atomic<unsigned> tempCounter{0};

// A fresh file beside `target` under the temporary name (see map_io.h), open
// for writing. O_EXCL guards against leftovers of another run; mode 0666 lets
// the umask decide the permissions, as for any new file.
int createTemp(const std::string& target, std::string& tmp) {
  for (int attempt = 0;; ++attempt) {
    tmp = target + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(tempCounter++);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return fd;
    if (errno != EEXIST || attempt > 100) throw std::runtime_error(errnoText(target, errno));
  }
}

// Writes `contents` to a new temporary file beside `target`, fsyncs and closes
// it, and returns its name. On failure the temporary file is removed and the
// error names `target`.
std::string writeTemp(const std::string& target, std::string_view contents) {
  std::string tmp;
  const int fd = createTemp(target, tmp);
  auto failWith = [&](int err) {
    ::unlink(tmp.c_str());
    throw std::runtime_error(errnoText(target, err));
  };
  const char* p = contents.data();
  size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      failWith(err);
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    failWith(err);
  }
  if (::close(fd) != 0) failWith(errno);
  return tmp;
}

// The whole file, or nullopt (errno set) if it cannot be read.
std::optional<std::string> readWhole(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return std::nullopt;
  std::string out;
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      errno = err;
      return std::nullopt;
    }
    out.append(buf, static_cast<size_t>(n));
  }
  ::close(fd);
  return out;
}

// A second name for the file now at `target` (a hard link, or a copy where the
// file system has none), so it can be put back; "" if there is no such file.
std::string backupOf(const std::string& target) {
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) {
    if (errno == ENOENT) return "";
    throw std::runtime_error(errnoText(target, errno));
  }
  if (S_ISDIR(st.st_mode)) return "";  // the rename over it fails anyway
  std::string backup;
  for (int attempt = 0; attempt <= 100; ++attempt) {
    backup = target + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(tempCounter++);
    if (::link(target.c_str(), backup.c_str()) == 0) return backup;  // a symlink is linked, not followed
    if (errno != EEXIST) break;
  }
  if (!S_ISREG(st.st_mode)) throw std::runtime_error(errnoText(target, errno));
  const auto old = readWhole(target);  // e.g. FAT: no hard links
  if (!old) throw std::runtime_error(errnoText(target, errno));
  return writeTemp(target, *old);
}

void syncDirectoryOf(const std::string& path) {
  // Makes the renames durable; failing here loses nothing, so it is not an error.
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace

bool isTempFileName(const std::string& name, long* pid) {
  // "<target>.tmp.<pid>.<n>": two runs of digits after the last ".tmp.".
  const size_t at = name.rfind(".tmp.");
  if (at == std::string::npos || at == 0) return false;
  const std::string_view rest = std::string_view(name).substr(at + 5);
  const size_t dot = rest.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == rest.size()) return false;
  const std::string_view p = rest.substr(0, dot), n = rest.substr(dot + 1);
  const auto digits = [](std::string_view t) { return t.find_first_not_of("0123456789") == std::string_view::npos; };
  if (!digits(p) || !digits(n) || p.size() > 10) return false;
  long v = 0;
  std::from_chars(p.data(), p.data() + p.size(), v);
  if (pid) *pid = v;
  return v > 0;
}

std::vector<std::string> removeStaleTempFiles(const std::string& dir) {
  std::vector<std::string> removed;
  std::error_code ec;
  const auto now = std::filesystem::file_time_type::clock::now();
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    long pid = 0;
    std::error_code entryEc;
    if (!isTempFileName(name, &pid) || !it->is_regular_file(entryEc)) continue;
    const bool gone = ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
    const auto written = it->last_write_time(entryEc);
    const bool old = !entryEc && now - written > std::chrono::hours(1);
    if ((gone || old) && ::unlink(it->path().c_str()) == 0) removed.push_back(name);
  }
  return removed;
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
  writeFilesTogether({{path, contents}});
}

void writeFilesTogether(const std::vector<FileWrite>& files) {
  const size_t n = files.size();
  std::vector<std::string> tmps, backups(n);
  size_t renamed = 0;
  auto removeLeftovers = [&] {
    for (size_t i = renamed; i < tmps.size(); ++i) ::unlink(tmps[i].c_str());
    for (const std::string& b : backups)
      if (!b.empty()) ::unlink(b.c_str());
  };
  try {
    for (const FileWrite& f : files) tmps.push_back(writeTemp(f.path, f.contents));
    // Every file but the last may have to be put back if a later rename fails.
    for (size_t i = 0; i + 1 < n; ++i) backups[i] = backupOf(files[i].path);
  } catch (...) {
    removeLeftovers();
    throw;
  }
  for (; renamed < n; ++renamed) {
    if (::rename(tmps[renamed].c_str(), files[renamed].path.c_str()) == 0) continue;
    const int err = errno;
    std::string message = errnoText(files[renamed].path, err);
    // Undo the renames done so far: old files come back, new ones go.
    for (size_t j = renamed; j-- > 0;) {
      const std::string& path = files[j].path;
      if (!backups[j].empty()) {
        if (::rename(backups[j].c_str(), path.c_str()) == 0) backups[j].clear();
        else {
          message += "; " + errnoText(path, errno) + " (the old file is kept as " + backups[j] + ")";
          backups[j].clear();  // the only copy left: never remove it
        }
      } else if (::unlink(path.c_str()) != 0) {
        message += "; " + errnoText(path, errno) + " (the new file could not be taken back)";
      }
    }
    removeLeftovers();
    throw std::runtime_error(message);
  }
  removeLeftovers();  // the backups
  for (const FileWrite& f : files) syncDirectoryOf(f.path);
}

}  // namespace replan
