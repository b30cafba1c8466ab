// Bit-packed lines of the padded grid for block-based Jump Point Search
// (Harabor & Grastien, "Improving Jump Point Search", ICAPS 2014): one bit per
// cell, 1 = free, 64 cells per word. JPS keeps two of these, the rows (for
// horizontal scans) and the columns (the transposed grid, for vertical ones),
// so a straight jump tests 63 cells per step with a few word operations.
#pragma once

#include "engine/prefault_allocator.h"

#include <bit>
#include <climits>
#include <cstdint>
#include <cstring>
#include <vector>

namespace replan::search {

// A scan's end: the first cell that stops it, and whether that is a jump
// point (free: the goal or a cell with a forced neighbour) or a blocked cell.
struct ScanStop {
  int pos;
  bool found;
};

// Where no goal lies on a scanned line: far from every position, so that
// goal - c never falls inside a 63-cell window.
inline constexpr int kNoGoal = INT_MIN / 2;

class BitLines {
 public:
  // count lines of length cells each, all blocked.
  void reset(int count, int length) {
    // A leading pad word (positions -64..-1) and two trailing ones, so every
    // window a scan reads stays inside its own line.
    words_ = (length + 63) / 64 + 3;
    bits_.assign(static_cast<size_t>(count) * static_cast<size_t>(words_), 0);
  }
  void set(int line, int pos, bool free) {
    const unsigned b = static_cast<unsigned>(pos + 64);
    uint64_t& w = bits_[static_cast<size_t>(line) * static_cast<size_t>(words_) + (b >> 6)];
    const uint64_t m = uint64_t{1} << (b & 63);
    w = free ? (w | m) : (w & ~m);
  }
  // Builders on freshly reset lines, from bytes 1 = free / 0 = blocked:
  // all of one line, 8 cells per multiply ...
  void fillLine(int line, const uint8_t* free, int length) {
    uint64_t* w = bits_.data() + static_cast<size_t>(line) * static_cast<size_t>(words_) + 1;  // position 0
    int x = 0;
    for (; x + 8 <= length; x += 8) {
      uint64_t bytes;
      std::memcpy(&bytes, free + x, 8);
      // Byte i (0 or 1) lands on bit i of the top byte.
      w[x >> 6] |= ((bytes * 0x0102040810204080u) >> 56) << (x & 63);
    }
    for (; x < length; ++x) w[x >> 6] |= uint64_t{free[x]} << (x & 63);
  }
  // ... and position pos of lines 0 .. count - 1 (a row of the transposed grid).
  void fillAcross(int pos, const uint8_t* free, int count) {
    const unsigned b = static_cast<unsigned>(pos + 64);
    uint64_t* w = bits_.data() + (b >> 6);
    for (int line = 0; line < count; ++line)
      w[static_cast<size_t>(line) * static_cast<size_t>(words_)] |= uint64_t{free[line]} << (b & 63);
  }
  // Scans line from `from` (exclusive) towards larger positions while the
  // lines beside it (line - 1, line + 1) are compared one step back: a cell
  // has a forced neighbour where a side cell is free and the side cell
  // before it is blocked. goal: its position if it lies on this line, else
  // kNoGoal. kStops: the same line of `stops` marks more free cells where
  // the scan ends with a jump point (JPS on weighted terrain).
  template <bool kStops = false>
  ScanStop forward(int line, int from, int goal, const BitLines* stops = nullptr) const {
    const uint64_t* mid = lineBits(line);
    const uint64_t* lo = mid - words_;
    const uint64_t* hi = mid + words_;
    for (int c = from + 1;; c += 63) {
      const uint64_t f = window(mid, c);
      const uint64_t a = window(lo, c - 1), b = window(hi, c - 1);  // bit i: side cell c - 1 + i
      uint64_t stop = (~f | ((a >> 1) & ~a) | ((b >> 1) & ~b)) & kLow63;
      if constexpr (kStops) stop |= window(stops->lineBits(line), c) & kLow63;
      const unsigned g = static_cast<unsigned>(goal - c);
      if (g < 63) stop |= uint64_t{1} << g;
      if (stop) {
        const int i = std::countr_zero(stop);
        return {c + i, ((f >> i) & 1u) != 0};
      }
    }
  }

  // The same towards smaller positions.
  template <bool kStops = false>
  ScanStop backward(int line, int from, int goal, const BitLines* stops = nullptr) const {
    const uint64_t* mid = lineBits(line);
    const uint64_t* lo = mid - words_;
    const uint64_t* hi = mid + words_;
    for (int c = from - 1;; c -= 63) {
      const int s = c - 62;  // bit j: cell s + j; bit 62 is c, bit 63 the cell behind it
      const uint64_t f = window(mid, s);
      const uint64_t a = window(lo, s), b = window(hi, s);
      uint64_t stop = (~f | (a & ~(a >> 1)) | (b & ~(b >> 1))) & kLow63;
      if constexpr (kStops) stop |= window(stops->lineBits(line), s) & kLow63;
      const unsigned g = static_cast<unsigned>(goal - s);
      if (g < 63) stop |= uint64_t{1} << g;
      if (stop) {
        const int j = 63 - std::countl_zero(stop);
        return {s + j, ((f >> j) & 1u) != 0};
      }
    }
  }

 private:
  static constexpr uint64_t kLow63 = ~uint64_t{0} >> 1;

  const uint64_t* lineBits(int line) const {
    return bits_.data() + static_cast<size_t>(line) * static_cast<size_t>(words_);
  }
  // 64 bits of a line from position pos on (bit i = cell pos + i); pos >= -64.
  static uint64_t window(const uint64_t* line, int pos) {
    const unsigned b = static_cast<unsigned>(pos + 64);
    const uint64_t* w = line + (b >> 6);
    const unsigned sh = b & 63;
    return (w[0] >> sh) | ((w[1] << 1) << (63 - sh));
  }

  int words_ = 0;
  search::GridVector<uint64_t> bits_;
};

}  // namespace replan::search
