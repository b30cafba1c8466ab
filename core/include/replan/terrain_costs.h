// Terrain costs files (warthog's format): one line per map letter,
// "LETTER COST" with spaces or tabs between, COST 0..255 where 0 = blocked,
// e.g. ". 1", "S 3", "W 7", "@ 0". Blank lines are allowed; every other
// problem (a missing or extra field, a letter of more than one character or
// a blank one, a cost out of range, a letter given twice, no letters at all)
// is a MapError "file:line: reason".
//
// With a costs file a .map row's letters are looked up in it (a letter it
// does not give is an error at the row's line); without one, the .map reads
// exactly as before (`.` `G` free, `@ O T S W` blocked).
#pragma once

#include <array>
#include <cstdint>
#include <istream>
#include <string>

#include "replan/grid.h"

namespace replan {

class TerrainCosts {
 public:
  static constexpr int kNone = -1;

  // The cost of letter c, or kNone.
  int costOf(char c) const { return byLetter_[static_cast<unsigned char>(c)]; }
  // Sets (or replaces) a letter's cost; letters keep the order they were first given in.
  void set(char letter, uint8_t cost);
  // The letters given, in file order.
  const std::string& letters() const { return letters_; }
  // The first letter (in file order) whose cost is `cost`, or '\0'.
  char letterFor(int cost) const;

  friend bool operator==(const TerrainCosts&, const TerrainCosts&) = default;

 private:
  std::array<int16_t, 256> byLetter_ = filled();
  std::string letters_;
  static std::array<int16_t, 256> filled() {
    std::array<int16_t, 256> a{};
    a.fill(kNone);
    return a;
  }
};

inline constexpr int kMaxCostsFileLines = 1024;

// `name` is used in messages.
TerrainCosts readTerrainCosts(std::istream& in, const std::string& name);
TerrainCosts loadTerrainCosts(const std::string& path);  // MapError on failure
// One "LETTER COST" line per letter, in order.
std::string terrainCostsText(const TerrainCosts& costs);

// The letters to save `grid` with: `known` plus, for every cost on the grid
// that no letter of `known` has, a new letter ('.' for 1 and '@' for 0 when
// free, else the first unused of A-Z a-z 0-9 and other printable characters).
// GridError if the grid holds more distinct costs than there are letters.
TerrainCosts lettersForGrid(const Grid& grid, const TerrainCosts& known = {});

}  // namespace replan
