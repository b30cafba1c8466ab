// The engine behind LPA* and D* Lite: one incremental search (Koenig &
// Likhachev's ComputeShortestPath, optimized version) rooted at the goal and
// searching towards the agent, templated on a policy that fixes how the open
// list follows a moving start:
//   D* Lite (kUsesKm)  adds h(s_last, s_start) to k_m, old keys stay valid lower
//                      bounds and are refreshed lazily when they reach the top;
//   LPA*     (!kUsesKm) recomputes every key in the open list and rebuilds the
//                      heap before the next repair.
// Both are the same code otherwise, so a single search gives identical results.
//
// Representation, chosen for exactness and memory (<= 22 bytes per cell plus
// 24 bytes per open-list entry):
// - g and rhs are Cost pairs a + b*sqrt(2) in integers, so equal path costs
//   reached along different routes are bit-identical: the g == rhs tests and
//   the key ties are exact, and no 1-ulp differences ripple through repairs.
//   Keys (k1, k2) are doubles computed from exact integers too (except with
//   the euclidean heuristic, whose h is irrational).
// - cells are indexed in a copy of the grid padded with a blocked border, so
//   neighbour tests need no bounds checks; legal moves come from an 8-bit mask
//   of free neighbours through a table (no corner cutting).
//
// Tie-breaking on equal k1 follows SearchOptions::tieBreak:
//   SmallerG  the papers' order: smaller k2 first, then FIFO.
//   LargerG   (default, like A*'s larger-g-first): underconsistent vertices
//             first (smaller k2 first among them), then overconsistent ones
//             with larger k2 first (deeper, towards the agent), then FIFO.
// Plain "larger k2 first" would be wrong: an underconsistent vertex whose
// stale g still supports the start has the start's k1 and a smaller k2, and
// must be processed before the search may stop. With underconsistent vertices
// first it is, and every overconsistent vertex is still expanded with its
// final g (a better route would show as a strictly smaller k1, h being
// consistent). On an open 4-connected grid this turns the first search from a
// sweep of the whole plateau of equal k1 into a straight dive to the agent.
//
// Counting (planner.h): every vertex popped and processed, over- or
// underconsistent, is one expansion and one step(); a key change or insertion
// in the open list (UpdateVertex, D* Lite's lazy key refresh, LPA*'s re-key
// on a start move) is one generation.
//
// Termination is the optimized one: the loop ends once the top key is not
// below the start's key and the start is not underconsistent, so the start
// itself may stay overconsistent (g = inf, rhs = its cost); every other cell
// of path() has g == rhs == its distance to the goal.
//
// The guarantees (at most two expansions per vertex and search, exact costs)
// need a consistent heuristic. With an inconsistent one (manhattan on an
// 8-connected grid) a search that runs past 2 expansions per cell, or stops
// with no walkable path, re-keys its open list with h = 0 and finishes as
// Dijkstra would: legal paths, bounded work, possibly longer paths.
#pragma once

#include <array>
#include <climits>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "incremental_heap.h"
#include "legal_moves.h"
#include "replan/planner.h"

namespace replan::incremental {

// An exact path cost a + b*sqrt(2): a unit moves, b diagonal moves.
struct Cost {
  static constexpr int32_t kInfA = INT32_MAX;
  int32_t a = kInfA;
  int32_t b = 0;

  bool finite() const { return a != kInfA; }
  double value() const { return finite() ? double(a) + double(b) * kSqrt2 : kInf; }
  friend bool operator==(const Cost&, const Cost&) = default;
  friend Cost operator+(Cost x, Cost y) { return x.finite() && y.finite() ? Cost{x.a + y.a, x.b + y.b} : Cost{}; }
  friend bool operator<(const Cost& x, const Cost& y) { return x.value() < y.value(); }
};


struct LpaPolicy {
  static constexpr bool kUsesKm = false;
  static constexpr std::string_view kId = "lpa";
};

struct DStarLitePolicy {
  static constexpr bool kUsesKm = true;
  static constexpr std::string_view kId = "dstar-lite";
};

template <class Policy>
class IncrementalPlanner final : public Planner {
 public:
  std::string_view id() const override { return Policy::kId; }
  bool incremental() const override { return true; }
  bool hasRhs() const override { return true; }

  void reset(const Problem& problem) override;
  Status step() override;
  std::vector<Cell> path() const override {
    return {path_.begin() + static_cast<std::ptrdiff_t>(pathBegin_), path_.end()};
  }
  CellView cellView(Cell c) const override;
  uint8_t cellFlags(Cell c) const override;
  void allCellFlags(std::span<uint8_t> out) const override;

  void moveStart(Point s) override;
  void cellsChanged(std::span<const Cell> cells) override;
  void replan() override;

 protected:
  void startSearch() override;

 private:
  // Initialize() of the papers: every g and rhs infinite, rhs(goal) = 0, U = {goal}.
  void initialize();
  void noProblem();
  bool gridReshaped() const;
  // Brings k_m (D* Lite) or the open list's keys (LPA*) up to the current start.
  void syncStart();
  bool searchDone() const;
  void useZeroHeuristic(bool on = true);
  void rekeyOpenList();
  bool tryFinish();
  void expand(uint32_t u);
  void updateVertex(uint32_t s);
  Cost lowestRhs(uint32_t s) const;
  Key keyFor(uint32_t p) const;
  void refreshPath();
  void clearClosed();
  Cost edge(uint32_t from, uint32_t to) const;
  void applyEdgeChange(uint32_t u, uint32_t v, Cost before, Cost after);

  unsigned legalMoves(uint32_t p) const {
    if (!free_[p]) return 0;
    unsigned mask = 0;
    for (int d = 0; d < dirCount_; ++d) mask |= unsigned(free_[p + offset_[static_cast<size_t>(d)]]) << d;
    return eight_ ? kLegalMoves8[mask] : mask;
  }
  static Cost moveCost(unsigned d) { return d < 4 ? Cost{1, 0} : Cost{0, 1}; }

  uint32_t padded(int x, int y) const { return static_cast<uint32_t>((y + 1) * stride_ + (x + 1)); }
  uint32_t toPadded(Cell c) const { return padded(c % width_, c / width_); }
  Cell toUser(uint32_t p) const { return (int(p) / stride_ - 1) * width_ + (int(p) % stride_ - 1); }

  // Grid copy and per-cell state, all indexed by padded cell.
  int width_ = 0, height_ = 0, stride_ = 0;
  bool eight_ = true;
  int dirCount_ = 8;
  std::array<int32_t, 8> offset_{};  // by Dir
  std::array<uint8_t, 8> order_{};   // SearchOptions::order as Dir indices
  Heuristic heuristic_ = Heuristic::Octile;
  std::vector<uint8_t> free_;
  std::vector<Cost> g_, rhs_;
  std::vector<uint8_t> flags_;  // kClosed, kOnPath
  IndexedHeap open_;
  bool deep_ = true;  // SearchOptions::tieBreak == LargerG
  std::vector<uint32_t> closedList_;  // cells with kClosed set, unless it overflowed
  bool closedOverflow_ = false;

  bool outside_ = false;  // the problem's start or goal is outside the grid
  uint32_t goalP_ = 0;
  Point keyedStart_;  // s_last: the start the keys were computed for
  uint32_t startP_ = 0;
  int64_t kmA_ = 0, kmB_ = 0;  // k_m as an exact cost (exact heuristics)
  double kmD_ = 0.0;           // k_m for the euclidean heuristic
  bool zeroH_ = false;  // keys with h = 0 for the rest of this search (tryFinish)
  size_t searchExpanded_ = 0;
  std::vector<Cell> path_;  // path() is path_ from pathBegin_ on
  size_t pathBegin_ = 0;
};

extern template class IncrementalPlanner<LpaPolicy>;
extern template class IncrementalPlanner<DStarLitePolicy>;

}  // namespace replan::incremental
