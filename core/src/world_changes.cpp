#include "replan/world_changes.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <ostream>
#include <string_view>
#include <utility>

#include "replan/line_reader.h"
#include "replan/navigator.h"

namespace replan {

namespace {

constexpr std::string_view kSpaces = " \t\r\v\f";
constexpr std::string_view kExpected = "expected 'at STEP block X,Y', 'at STEP free X,Y' or 'at STEP cost X,Y C'";

std::string_view trim(std::string_view s) {
  const size_t b = s.find_first_not_of(kSpaces);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(kSpaces) - b + 1);
}

// Splits off the next whitespace-separated word of s.
std::string_view nextWord(std::string_view& s) {
  s = trim(s);
  const size_t end = std::min(s.find_first_of(kSpaces), s.size());
  const std::string_view word = s.substr(0, end);
  s.remove_prefix(end);
  return word;
}

// Shortens user text quoted in a message.
// Parses an optionally signed decimal integer at the front of s (no leading
// '+', no spaces), removing it. Returns false if there is none or it overflows.
template <class Int>
bool takeInteger(std::string_view& s, Int& value) {
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first == last || (*first != '-' && (*first < '0' || *first > '9'))) return false;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc()) return false;
  s.remove_prefix(static_cast<size_t>(ptr - first));
  return true;
}

WorldChange parseLine(std::string_view text, const std::string& name, int line, const Grid* grid) {
  auto fail = [&](const std::string& reason) { return MapError(name, line, reason); };
  std::string_view rest = text;
  const std::string_view at = nextWord(rest);
  if (at != "at") throw fail(std::string(kExpected) + ", got " + quoteForMessage(at));

  const std::string_view stepText = nextWord(rest);
  if (stepText.empty()) throw fail("missing STEP after 'at' (" + std::string(kExpected) + ")");
  WorldChange change;
  change.line = line;
  std::string_view stepRest = stepText;
  if (stepText.front() == '-' || !takeInteger(stepRest, change.atMove) || !stepRest.empty())
    throw fail("step " + quoteForMessage(stepText) + " is not a non-negative integer");

  const std::string_view verb = nextWord(rest);
  if (verb.empty()) throw fail("missing 'block', 'free' or 'cost' after the step");
  const bool isCost = verb == "cost";
  if (verb == "block") change.blocked = true;
  else if (verb == "free") change.blocked = false;
  else if (!isCost) throw fail("unknown change " + quoteForMessage(verb) + " (expected 'block', 'free' or 'cost')");

  std::string_view coords = trim(rest);
  if (coords.empty()) throw fail("missing coordinates X,Y after '" + std::string(verb) + "'");
  if (isCost) {
    // The cost is the last word; the coordinates (which may hold spaces) are before it.
    const size_t split = coords.find_last_of(kSpaces);
    const std::string_view costText = split == std::string_view::npos ? std::string_view{} : coords.substr(split + 1);
    if (split == std::string_view::npos || costText.find(',') != std::string_view::npos ||
        trim(coords.substr(0, split)).back() == ',')
      throw fail("missing cost C after the coordinates (expected 'at STEP cost X,Y C', C in 0..255)");
    coords = trim(coords.substr(0, split));
    std::string_view costRest = costText;
    unsigned value = 0;
    if (costText.front() == '-' || !takeInteger(costRest, value) || !costRest.empty() || value > 255)
      throw fail("cost " + quoteForMessage(costText) + " is not an integer in 0..255 (0 = blocked)");
    change.cost = static_cast<uint8_t>(value);
    change.blocked = value == 0;
  }
  const std::string_view coordsText = coords;
  const std::string badCoords = "coordinates " + quoteForMessage(coordsText) + " are not X,Y (two integers)";
  if (!takeInteger(coords, change.cell.x)) throw fail(badCoords);
  coords = trim(coords);
  if (coords.empty() || coords.front() != ',') throw fail(badCoords);
  coords = trim(coords.substr(1));
  if (!takeInteger(coords, change.cell.y)) throw fail(badCoords);
  coords = trim(coords);
  if (!coords.empty()) throw fail("unexpected " + quoteForMessage(coords) + " after the coordinates");

  if (grid && !grid->inBounds(change.cell))
    throw fail("cell (" + std::to_string(change.cell.x) + "," + std::to_string(change.cell.y) + ") is outside the " +
               std::to_string(grid->width()) + "x" + std::to_string(grid->height()) + " grid");
  if (!grid && (change.cell.x < 0 || change.cell.y < 0))
    throw fail("cell (" + std::to_string(change.cell.x) + "," + std::to_string(change.cell.y) +
               ") has a negative coordinate");
  return change;
}

// Longest line accepted. Reading stops there, so a file without line breaks
// (or /dev/zero) is refused instead of being buffered whole.
constexpr size_t kMaxLineLength = 4096;

// At the start of the file: drops a UTF-8 byte order mark, refuses a UTF-16
// one. Other bytes it had to read to tell are left in `raw` (text >= 0x80 is
// allowed in comments).
void skipByteOrderMark(std::streambuf& sb, std::string& raw, const std::string& name) {
  auto take = [&](int expected) {
    if (sb.sgetc() != expected) return false;
    raw.push_back(static_cast<char>(sb.sbumpc()));
    return true;
  };
  if (take(0xEF)) {
    if (take(0xBB) && take(0xBF)) raw.clear();
  } else if ((take(0xFF) && sb.sgetc() == 0xFE) || (take(0xFE) && sb.sgetc() == 0xFF)) {
    throw MapError(name, 1, "UTF-16 text (byte order mark at the start); save the file as UTF-8 or ASCII");
  }
}

// The next '\n'-terminated line into `raw`; false at the end of the input.
// Refuses NUL and other control bytes (tab, CR, VT, FF are blanks) and lines
// longer than kMaxLineLength. A UTF-8 byte order mark starting line 1 is
// dropped; a UTF-16 one is named as such.
bool readBoundedLine(std::istream& in, std::string& raw, const std::string& name, int line) {
  raw.clear();
  std::streambuf* sb = in.rdbuf();
  if (!sb) return false;
  if (line == 1) skipByteOrderMark(*sb, raw, name);
  for (bool any = !raw.empty();; any = true) {
    const int ch = sb->sbumpc();
    if (ch == std::char_traits<char>::eof()) return any;
    if (ch == '\n') return true;
    if (ch < 0x20 && kSpaces.find(static_cast<char>(ch)) == std::string_view::npos) {
      char byte[16];  // room for any unsigned, so the compiler sees no truncation
      std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned>(ch));
      throw MapError(name, line, std::string("binary data (byte ") + byte + " at column " +
                                     std::to_string(raw.size() + 1) + "); not a text file");
    }
    if (raw.size() >= kMaxLineLength)
      throw MapError(name, line, "line longer than " + std::to_string(kMaxLineLength) + " characters");
    raw.push_back(static_cast<char>(ch));
  }
}

}  // namespace

std::vector<WorldChange> readWorldChanges(std::istream& in, const std::string& name, const Grid* grid) {
  std::vector<WorldChange> changes;
  std::string raw;
  int line = 0;
  while (readBoundedLine(in, raw, name, line + 1)) {
    ++line;
    std::string_view text = raw;
    text = text.substr(0, std::min(text.find('#'), text.size()));
    text = trim(text);
    if (text.empty()) continue;
    if (changes.size() >= kMaxWorldChanges)
      throw MapError(name, line, "more than " + std::to_string(kMaxWorldChanges) + " changes");
    changes.push_back(parseLine(text, name, line, grid));
  }
  if (in.bad()) throw MapError(name, line, "read error");
  return changes;
}

std::vector<WorldChange> loadWorldChanges(const std::string& path, const Grid* grid) {
  return readTextFile(path, [&](std::istream& in) { return readWorldChanges(in, path, grid); });
}

void writeWorldChanges(std::ostream& out, const std::vector<WorldChange>& changes) {
  for (const WorldChange& c : changes) {
    if (c.cost) {
      out << "at " << c.atMove << " cost " << c.cell.x << ',' << c.cell.y << ' ' << static_cast<unsigned>(*c.cost) << '\n';
      continue;
    }
    out << "at " << c.atMove << (c.blocked ? " block " : " free ") << c.cell.x << ',' << c.cell.y << '\n';
  }
}

namespace {

bool applyOne(Navigator& navigator, const WorldChange& c) {
  return c.cost ? navigator.setTrueCost(c.cell, *c.cost) : navigator.setTrueCell(c.cell, c.blocked);
}

}  // namespace

AppliedChanges applyWorldChanges(Navigator& navigator, const std::vector<WorldChange>& changes, uint64_t moveCount) {
  AppliedChanges out;
  for (const WorldChange& c : changes) {
    if (c.atMove != moveCount) continue;
    if (applyOne(navigator, c)) ++out.applied;
    else out.refused.push_back(c);
  }
  return out;
}

WorldChangeScript::WorldChangeScript(std::vector<WorldChange> changes) : changes_(std::move(changes)) {
  std::stable_sort(changes_.begin(), changes_.end(),
                   [](const WorldChange& a, const WorldChange& b) { return a.atMove < b.atMove; });
}

AppliedChanges WorldChangeScript::applyDue(Navigator& navigator) {
  AppliedChanges out;
  for (; next_ < changes_.size() && changes_[next_].atMove <= navigator.moves(); ++next_) {
    const WorldChange& c = changes_[next_];
    if (applyOne(navigator, c)) ++out.applied;
    else out.refused.push_back(c);
  }
  return out;
}

}  // namespace replan
