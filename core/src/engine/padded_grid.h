// The copy of the grid every engine searches on: one byte per cell (1 = free)
// with a blocked border, so a neighbour test needs no bounds check and every
// direction is a constant index offset. Shared by the best-first and the
// incremental engines, the bidirectional search and IDA*.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

#include "engine/fixed_cost.h"
#include "engine/prefault_allocator.h"
#include "replan/grid.h"
#include "replan/heuristic.h"

namespace replan::search {

// What a search needs besides the padded cells: neighbour offsets by Dir,
// how many directions the connectivity allows, and p / stride without a
// division.
struct PaddedGrid {
  int width = 0, height = 0;
  int32_t stride = 0;  // width + 2
  bool eight = true;
  unsigned dirCount = 8;
  std::array<int32_t, 8> offset{};  // by Dir
  GridVector<uint8_t> free;
  // Weighted terrain only (Grid::unitCosts() false): the cells' costs, 0 on the border.
  bool weighted = false;
  GridVector<uint8_t> weight;
  int minCost = 1;

  // Exact cost of the legal move p -> p + offset[d] on a weighted grid (fixed_cost.h).
  FixedCost terrainMoveCost(int32_t p, unsigned d) const {
    const uint8_t* w = weight.data();
    const int32_t q = p + offset[d];
    if (d < 4) return FixedCost{w[p] + w[q]} * kTerrainHalf;
    const int sum = w[p] + w[q] + w[p + kDirDx[d]] + w[p + kDirDy[d] * stride];
    return FixedCost{sum} * kTerrainDiagonalQuarter;
  }

  // Copies g (sizes, connectivity, free cells). Returns true if the size changed.
  bool build(const Grid& g) {
    const bool resized = g.width() != width || g.height() != height;
    width = g.width();
    height = g.height();
    stride = width + 2;
    eight = g.connectivity() == Connectivity::Eight;
    dirCount = eight ? 8 : 4;
    for (size_t d = 0; d < 8; ++d) offset[d] = kDirDy[d] * stride + kDirDx[d];
    // Division by an invariant: with l = ceil(log2 d) and m = ceil(2^(27+l) / d),
    // (n * m) >> (27 + l) == n / d for every n < 2^27 (Granlund & Montgomery);
    // padded indices stay below (8192 + 2)^2 < 2^27.
    unsigned l = 0;
    while ((1u << l) < static_cast<unsigned>(stride)) ++l;
    rowShift_ = 27 + l;
    rowMagic_ = ((uint64_t{1} << rowShift_) + static_cast<uint64_t>(stride) - 1) / static_cast<uint64_t>(stride);
    // Every byte is written once (border zeros, then the rows), without a
    // clearing pass first: a search resets on every query, and this copy was
    // a tenth of A*'s time on a 530x481 map.
    const uint8_t* blockedBits = g.blockedBits().data();
    weighted = !g.unitCosts();
    minCost = g.minCost();
    const uint8_t* costs = g.costs().data();
    resizeWithBorder(free);
    if (weighted) resizeWithBorder(weight);
    else weight.clear();
    for (int y = 0; y < height; ++y) {
      const size_t row = static_cast<size_t>(y) * static_cast<size_t>(width);
      uint8_t* dst = free.data() + padded(0, y);
      if (weighted) {
        const uint8_t* src = costs + row;
        std::copy(src, src + width, weight.data() + padded(0, y));
        freeRow(src, dst, width, 0);
      } else {
        freeRow(blockedBits + row, dst, width, 1);
      }
    }
    return resized;
  }

  // Copies the terrain costs of g (or drops them when g has unit costs).
  void buildWeights(const Grid& g) {
    weighted = !g.unitCosts();
    minCost = g.minCost();
    if (!weighted) {
      weight.clear();
      return;
    }
    resizeWithBorder(weight);
    const uint8_t* src = g.costs().data();
    for (int y = 0; y < height; ++y)
      std::copy(src + static_cast<size_t>(y) * static_cast<size_t>(width),
                src + static_cast<size_t>(y + 1) * static_cast<size_t>(width), weight.data() + padded(0, y));
  }

  bool sameShape(const Grid& g) const {
    return g.width() == width && g.height() == height && (g.connectivity() == Connectivity::Eight) == eight;
  }
  // Takes over cell c of g (after an edit).
  // (The caller checks that g's unitCosts() still matches `weighted`.)
  void update(const Grid& g, Cell c) {
    free[static_cast<size_t>(toPadded(c))] = g.blocked(c) ? 0 : 1;
    if (weighted) weight[static_cast<size_t>(toPadded(c))] = g.cost(c);
  }

  size_t cells() const { return static_cast<size_t>(stride) * static_cast<size_t>(height + 2); }
  int32_t padded(int x, int y) const { return (y + 1) * stride + (x + 1); }
  int32_t toPadded(Cell c) const { return padded(c % width, c / width); }
  Cell toUser(int32_t p) const { return (rowOf(p) - 1) * width + (p - rowOf(p) * stride - 1); }
  bool inside(Cell c) const { return c >= 0 && c < width * height; }
  // p / stride by multiply and shift (exact for p < 2^27).
  int rowOf(int32_t p) const { return static_cast<int>((static_cast<uint64_t>(p) * rowMagic_) >> rowShift_); }
  int columnOf(int32_t p) const { return p - rowOf(p) * stride; }

 private:
  // dst[x] = 1 for a free cell of a row of costs (blockedByte 0: cost 0 is
  // blocked) or of blocked bits (blockedByte 1), 8 bytes at a time (the
  // compiler left the byte loop scalar).
  static void freeRow(const uint8_t* src, uint8_t* dst, int n, uint8_t blockedByte) {
    constexpr uint64_t kLow7 = 0x7F7F7F7F7F7F7F7Full, kOnes = 0x0101010101010101ull;
    int x = 0;
    for (; x + 8 <= n; x += 8) {
      uint64_t v;
      std::memcpy(&v, src + x, 8);
      // Per byte: 1 if nonzero (costs), or 1 - bit (blocked bits are 0 or 1).
      const uint64_t out = blockedByte == 0 ? ((((v & kLow7) + kLow7) | v) >> 7) & kOnes : v ^ kOnes;
      std::memcpy(dst + x, &out, 8);
    }
    for (; x < n; ++x) dst[x] = blockedByte == 0 ? src[x] != 0 : src[x] == 0;
  }

  // Sized for the padded grid with the border cells 0; the inner cells are the caller's to write.
  void resizeWithBorder(GridVector<uint8_t>& v) const {
    v.resize(cells());
    const size_t s = static_cast<size_t>(stride);
    std::fill(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(s), uint8_t{0});
    std::fill(v.end() - static_cast<std::ptrdiff_t>(s), v.end(), uint8_t{0});
    for (int y = 0; y < height; ++y) {
      v[static_cast<size_t>(padded(0, y)) - 1] = 0;
      v[static_cast<size_t>(padded(width - 1, y)) + 1] = 0;
    }
  }

  uint64_t rowMagic_ = 1;
  unsigned rowShift_ = 0;
};

// Calls f.template operator()<H>() with h as a compile-time constant, so a
// search loop is instantiated per heuristic and has no switch inside.
template <class F>
decltype(auto) withHeuristicConstant(Heuristic h, F&& f) {
  switch (h) {
    case Heuristic::Manhattan: return f.template operator()<Heuristic::Manhattan>();
    case Heuristic::Octile: return f.template operator()<Heuristic::Octile>();
    case Heuristic::Euclidean: return f.template operator()<Heuristic::Euclidean>();
    case Heuristic::Chebyshev: return f.template operator()<Heuristic::Chebyshev>();
    case Heuristic::Zero: break;
  }
  return f.template operator()<Heuristic::Zero>();
}

}  // namespace replan::search
