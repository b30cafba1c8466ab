// The legal moves out of a cell given which of its 8 neighbours are free:
// shared by the best-first and the incremental engines' neighbour loops.
#pragma once

#include <array>
#include <cstdint>

namespace replan {

// Legal moves for an 8-bit mask of free neighbours (bit d = Dir d): a
// diagonal needs its target and both orthogonal cells it passes free.
constexpr std::array<uint8_t, 256> makeLegalMoves8() {
  std::array<uint8_t, 256> t{};
  constexpr unsigned U = 1, L = 2, D = 4, R = 8;
  for (unsigned m = 0; m < 256; ++m) {
    unsigned legal = m & 0xFu;
    if ((m & 16u) && (m & U) && (m & L)) legal |= 16u;    // up-left
    if ((m & 32u) && (m & D) && (m & L)) legal |= 32u;    // down-left
    if ((m & 64u) && (m & D) && (m & R)) legal |= 64u;    // down-right
    if ((m & 128u) && (m & U) && (m & R)) legal |= 128u;  // up-right
    t[m] = static_cast<uint8_t>(legal);
  }
  return t;
}
inline constexpr std::array<uint8_t, 256> kLegalMoves8 = makeLegalMoves8();

}  // namespace replan
