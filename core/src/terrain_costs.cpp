// Reading and writing terrain costs files (see terrain_costs.h).
#include "replan/terrain_costs.h"

#include <charconv>
#include <sstream>
#include <string_view>
#include <vector>

#include "replan/line_reader.h"

namespace replan {

namespace {

bool printable(char c) { return c > ' ' && c < 127; }

}  // namespace

void TerrainCosts::set(char letter, uint8_t cost) {
  int16_t& slot = byLetter_[static_cast<unsigned char>(letter)];
  if (slot == kNone) letters_ += letter;
  slot = cost;
}

char TerrainCosts::letterFor(int cost) const {
  for (char c : letters_)
    if (costOf(c) == cost) return c;
  return '\0';
}

TerrainCosts readTerrainCosts(std::istream& in, const std::string& name) {
  LineReader::Options o;
  o.maxLineLength = 256;
  o.maxLines = kMaxCostsFileLines;
  o.what = "lines of terrain costs";
  LineReader r(in, name, o);
  TerrainCosts costs;
  std::array<int, 256> givenAt{};
  while (r.next()) {
    const auto f = splitFields(r.line());
    if (f.empty()) continue;
    if (f.size() != 2) r.fail("expected 'LETTER COST' (e.g. 'S 3'), got " + quoteForMessage(r.line()));
    if (f[0].size() != 1) r.fail("a terrain letter is one character, got " + quoteForMessage(f[0]));
    const char letter = f[0][0];
    if (!printable(letter)) r.fail("terrain letter " + describeChar(letter) + " is not a printable character");
    int cost = 0;
    const auto [end, ec] = std::from_chars(f[1].data(), f[1].data() + f[1].size(), cost);
    const bool digits = f[1].find_first_not_of("0123456789") == std::string_view::npos;
    if (!digits || ec != std::errc{} || end != f[1].data() + f[1].size() || cost > 255)
      r.fail("cost of '" + std::string(1, letter) + "' must be an integer 0..255 (0 = blocked), got " + quoteForMessage(f[1]));
    int& first = givenAt[static_cast<unsigned char>(letter)];
    if (first) r.fail("letter '" + std::string(1, letter) + "' given twice (first at line " + std::to_string(first) + ")");
    first = r.lineNo();
    costs.set(letter, static_cast<uint8_t>(cost));
  }
  if (costs.letters().empty()) r.failAt(1, "no terrain letters (expected lines 'LETTER COST', e.g. '. 1')");
  return costs;
}

TerrainCosts loadTerrainCosts(const std::string& path) {
  return readTextFile(path, [&](std::istream& in) { return readTerrainCosts(in, path); });
}

std::string terrainCostsText(const TerrainCosts& costs) {
  std::string out;
  for (char c : costs.letters()) out += std::string(1, c) + ' ' + std::to_string(costs.costOf(c)) + '\n';
  return out;
}

TerrainCosts lettersForGrid(const Grid& grid, const TerrainCosts& known) {
  std::array<bool, 256> present{};
  for (uint8_t k : grid.costs()) present[k] = true;
  TerrainCosts out = known;
  std::string pool = ".@ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  for (char c = '!'; c < 127; ++c)
    if (pool.find(c) == std::string::npos) pool += c;
  size_t next = 2;  // '.' and '@' are kept for costs 1 and 0
  auto unused = [&](char c) { return out.costOf(c) == TerrainCosts::kNone; };
  for (int k = 0; k < 256; ++k) {
    if (!present[static_cast<size_t>(k)] || out.letterFor(k) != '\0') continue;
    char letter = '\0';
    if (k == 1 && unused('.')) letter = '.';
    else if (k == 0 && unused('@')) letter = '@';
    while (letter == '\0' && next < pool.size())
      if (unused(pool[next])) letter = pool[next];
      else ++next;
    if (letter == '\0') throw GridError("the grid has more distinct terrain costs than there are map letters");
    out.set(letter, static_cast<uint8_t>(k));
  }
  return out;
}

}  // namespace replan
