#include "incremental_search.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace replan::incremental {

namespace {

inline constexpr uint8_t kFlagMask = kClosed | kOnPath;

// h as an exact cost; not used for the euclidean heuristic.
Cost exactH(Heuristic h, int dx, int dy) {
  const int lo = std::min(dx, dy), hi = std::max(dx, dy);
  switch (h) {
    case Heuristic::Manhattan: return {dx + dy, 0};
    case Heuristic::Octile: return {hi - lo, lo};
    case Heuristic::Chebyshev: return {hi, 0};
    default: return {0, 0};
  }
}

void requireInside(const Grid& g, Point p, const char* what) {
  if (!g.inBounds(p))
    throw std::invalid_argument(std::string(what) + " (" + std::to_string(p.x) + "," + std::to_string(p.y) +
                                ") is outside the grid");
}

}  // namespace

template <class Policy>
void IncrementalPlanner<Policy>::reset(const Problem& problem) {
  if (problem.grid == nullptr) throw std::invalid_argument("planner reset without a grid");
  outside_ = !problem.grid->inBounds(problem.start) || !problem.grid->inBounds(problem.goal);
  Planner::reset(problem);
}

template <class Policy>
void IncrementalPlanner<Policy>::startSearch() {
  ++stats_.searches;
  if (outside_) return noProblem();
  status_ = Status::Searching;
  emit(EventType::SearchStarted, problem_.grid->index(problem_.goal));
  initialize();
  if (!free_[startP_] || !free_[goalP_]) {
    // Nothing to search, as for every planner; the state stays valid for a
    // repair once the cell is freed.
    status_ = Status::NoPath;
    emit(EventType::NoPath, kNoCell);
    return;
  }
  if (searchDone()) tryFinish();
}

// A start or goal outside the grid: NoPath, like every planner, and no state
// (the views show nothing until the next reset).
template <class Policy>
void IncrementalPlanner<Policy>::noProblem() {
  width_ = height_ = 0;
  path_.clear();
  pathBegin_ = 0;
  status_ = Status::NoPath;
  emit(EventType::SearchStarted, kNoCell);
  emit(EventType::NoPath, kNoCell);
}

template <class Policy>
void IncrementalPlanner<Policy>::initialize() {
  const Grid& grid = *problem_.grid;
  width_ = grid.width();
  height_ = grid.height();
  stride_ = width_ + 2;
  eight_ = grid.connectivity() == Connectivity::Eight;
  dirCount_ = eight_ ? 8 : 4;
  for (size_t d = 0; d < 8; ++d) offset_[d] = kDirDy[d] * stride_ + kDirDx[d];
  const auto order = problem_.options.order.all();
  for (size_t i = 0; i < 8; ++i) order_[i] = static_cast<uint8_t>(order[i]);
  heuristic_ = problem_.options.heuristicFor(grid);

  const size_t n = static_cast<size_t>(stride_) * static_cast<size_t>(height_ + 2);
  free_.assign(n, 0);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) free_[padded(x, y)] = grid.blocked(x, y) ? 0 : 1;
  g_.assign(n, Cost{});
  rhs_.assign(n, Cost{});
  flags_.assign(n, 0);
  deep_ = problem_.options.tieBreak == TieBreak::LargerG;
  open_.reset(n, deep_);
  closedList_.clear();
  closedOverflow_ = false;
  path_.clear();
  pathBegin_ = 0;

  zeroH_ = false;
  searchExpanded_ = 0;
  kmA_ = kmB_ = 0;
  kmD_ = 0.0;
  keyedStart_ = problem_.start;
  startP_ = padded(problem_.start.x, problem_.start.y);
  goalP_ = padded(problem_.goal.x, problem_.goal.y);
  rhs_[goalP_] = Cost{0, 0};
  updateVertex(goalP_);
}

template <class Policy>
bool IncrementalPlanner<Policy>::gridReshaped() const {
  const Grid& g = *problem_.grid;
  return g.width() != width_ || g.height() != height_ || (g.connectivity() == Connectivity::Eight) != eight_;
}

// Any key function keeps LPA*'s invariants (rhs from the neighbours' g, the
// open list = the inconsistent vertices) if the whole open list is re-keyed;
// h = 0 is consistent, so the search then ends correctly within two
// expansions per vertex. The next search goes back to the real heuristic.
template <class Policy>
void IncrementalPlanner<Policy>::useZeroHeuristic(bool on) {
  if (zeroH_ == on) return;
  zeroH_ = on;
  rekeyOpenList();
}

template <class Policy>
void IncrementalPlanner<Policy>::rekeyOpenList() {
  stats_.generated += open_.rekeyAll([this](uint32_t p) { return keyFor(p); },
                                     [this](uint32_t p, Key k) {
                                       if (recordEvents_) emit(EventType::Generated, toUser(p), k.k2, cellView(toUser(p)).h);
                                     });
}

template <class Policy>
Key IncrementalPlanner<Policy>::keyFor(uint32_t p) const {
  const Cost m = rhs_[p] < g_[p] ? rhs_[p] : g_[p];
  if (!m.finite()) return {};
  if (zeroH_) return {m.value(), m.value()};
  const int y = int(p) / stride_ - 1, x = int(p) % stride_ - 1;
  const int dx = std::abs(x - keyedStart_.x), dy = std::abs(y - keyedStart_.y);
  const double k2 = m.value();
  if (heuristic_ == Heuristic::Euclidean) return {k2 + heuristicValue(heuristic_, dx, dy) + kmD_, k2};
  const Cost h = exactH(heuristic_, dx, dy);
  const int64_t a = int64_t(m.a) + h.a + kmA_, b = int64_t(m.b) + h.b + kmB_;
  return {double(a) + double(b) * kSqrt2, k2};
}

template <class Policy>
void IncrementalPlanner<Policy>::syncStart() {
  const Point s = problem_.start;
  if (s == keyedStart_) return;
  if constexpr (Policy::kUsesKm) {
    const int dx = std::abs(s.x - keyedStart_.x), dy = std::abs(s.y - keyedStart_.y);
    if (heuristic_ == Heuristic::Euclidean) {
      kmD_ += heuristicValue(heuristic_, dx, dy);
    } else {
      const Cost h = exactH(heuristic_, dx, dy);
      kmA_ += h.a;
      kmB_ += h.b;
    }
  }
  keyedStart_ = s;
  startP_ = padded(s.x, s.y);
  if constexpr (!Policy::kUsesKm) rekeyOpenList();
}

template <class Policy>
void IncrementalPlanner<Policy>::updateVertex(uint32_t s) {
  if (!(g_[s] == rhs_[s])) {
    const Key k = keyFor(s);
    const bool over = rhs_[s] < g_[s];
    if (open_.contains(s)) {
      const IndexedHeap::Entry& e = open_.entryOf(s);
      if (k.k1 == e.k1 && k.k2 == e.k2 && over == bool(e.over)) return;
      open_.update(s, k, over);
    } else {
      open_.push(s, k, over);
    }
    ++stats_.generated;
    if (recordEvents_) emit(EventType::Generated, toUser(s), k.k2, cellView(toUser(s)).h);
  } else if (open_.contains(s)) {
    open_.remove(s);
  }
}

template <class Policy>
Cost IncrementalPlanner<Policy>::lowestRhs(uint32_t s) const {
  const unsigned legal = legalMoves(s);
  Cost best;
  for (int i = 0; i < dirCount_; ++i) {
    const unsigned d = order_[static_cast<size_t>(i)];
    if (!((legal >> d) & 1u)) continue;
    const Cost c = g_[s + offset_[d]] + moveCost(d);
    if (c < best) best = c;
  }
  return best;
}

// The loop condition of ComputeShortestPath, negated. Classic order: stop
// when U.TopKey() >= key(start) and the start is not underconsistent. Deep
// order: the same, except that on a tie in k1 only an underconsistent top
// keeps the search going (an overconsistent vertex with the start's k1
// cannot lower the start's cost: it would reach the start at >= that cost).
template <class Policy>
bool IncrementalPlanner<Policy>::searchDone() const {
  if (g_[startP_] < rhs_[startP_]) return false;
  if (open_.empty()) return true;
  const Key ks = keyFor(startP_);
  const IndexedHeap::Entry& top = open_.topEntry();
  if (deep_ && top.k1 == ks.k1) return top.over;
  return !(Key{top.k1, top.k2} < ks);
}

template <class Policy>
Status IncrementalPlanner<Policy>::step() {
  if (status_ != Status::Searching) return status_;
  syncStart();
  for (;;) {
    if (searchDone() && tryFinish()) return status_;
    const uint32_t u = open_.top();
    if constexpr (Policy::kUsesKm) {
      // A key computed before k_m grew is only a lower bound: refresh it first.
      const Key kOld = open_.topKey(), kNew = keyFor(u);
      if (kOld < kNew) {
        open_.update(u, kNew, open_.topEntry().over);
        ++stats_.generated;
        if (recordEvents_) emit(EventType::Generated, toUser(u), kNew.k2, cellView(toUser(u)).h);
        continue;
      }
    }
    expand(u);
    // With a consistent heuristic no vertex is expanded more than twice per search.
    if (!zeroH_ && ++searchExpanded_ > 2 * flags_.size()) useZeroHeuristic();
    break;
  }
  if (searchDone()) tryFinish();
  return status_;
}

template <class Policy>
void IncrementalPlanner<Policy>::expand(uint32_t u) {
  ++stats_.expanded;
  if (!(flags_[u] & kClosed)) {
    flags_[u] |= kClosed;
    if (closedList_.size() < std::max<size_t>(1024, flags_.size() / 16)) closedList_.push_back(u);
    else closedOverflow_ = true;
  }
  const unsigned legal = legalMoves(u);
  if (rhs_[u] < g_[u]) {
    // Overconsistent: settle g and lower the rhs of the neighbours.
    g_[u] = rhs_[u];
    open_.remove(u);
    if (recordEvents_) emit(EventType::Expanded, toUser(u), g_[u].value(), cellView(toUser(u)).h);
    for (int i = 0; i < dirCount_; ++i) {
      const unsigned d = order_[static_cast<size_t>(i)];
      if (!((legal >> d) & 1u)) continue;
      const uint32_t s = u + offset_[d];
      if (s != goalP_) {
        const Cost c = g_[u] + moveCost(d);
        if (c < rhs_[s]) rhs_[s] = c;
      }
      updateVertex(s);
    }
  } else {
    // Underconsistent: forget g; neighbours whose rhs came from u look again.
    const Cost gOld = g_[u];
    g_[u] = Cost{};
    if (recordEvents_) emit(EventType::Expanded, toUser(u), kInf, cellView(toUser(u)).h);
    for (int i = 0; i < dirCount_; ++i) {
      const unsigned d = order_[static_cast<size_t>(i)];
      if (!((legal >> d) & 1u)) continue;
      const uint32_t s = u + offset_[d];
      if (s != goalP_ && rhs_[s] == gOld + moveCost(d)) rhs_[s] = lowestRhs(s);
      updateVertex(s);
    }
    updateVertex(u);
  }
}

// With a consistent heuristic the walk of path() always reaches the goal
// here. An inconsistent one (manhattan, 8-connected) can stop the search with
// stale g-values next to the start, or keep re-expanding vertices for a long
// time; then the rest of this search runs with h = 0 (see useZeroHeuristic).
template <class Policy>
bool IncrementalPlanner<Policy>::tryFinish() {
  const bool found = free_[startP_] && rhs_[startP_].finite();
  status_ = found ? Status::Found : Status::NoPath;
  refreshPath();
  if (found && path_.empty() && !zeroH_ && !open_.empty()) {
    status_ = Status::Searching;
    useZeroHeuristic();
    return false;
  }
  if (found) emit(EventType::PathFound, toUser(goalP_), rhs_[startP_].value(), cellView(toUser(goalP_)).h);
  else emit(EventType::NoPath, kNoCell);
  return true;
}

// path(): from the current start, always to the neighbour s' minimising
// c(s, s') + g(s'), the first in SearchOptions::order on ties.
template <class Policy>
void IncrementalPlanner<Policy>::refreshPath() {
  for (size_t k = pathBegin_; k < path_.size(); ++k) flags_[toPadded(path_[k])] &= static_cast<uint8_t>(~kOnPath);
  path_.clear();
  pathBegin_ = 0;
  if (status_ != Status::Found) return;
  uint32_t cur = padded(problem_.start.x, problem_.start.y);
  if (!free_[cur]) return;
  path_.push_back(toUser(cur));
  // g must fall strictly along the walk (it does on consistent cells), which
  // also rules out cycles through stale values.
  double bound = rhs_[cur].value();
  while (cur != goalP_) {
    const unsigned legal = legalMoves(cur);
    Cost best;
    uint32_t next = cur;
    for (int i = 0; i < dirCount_; ++i) {
      const unsigned d = order_[static_cast<size_t>(i)];
      if (!((legal >> d) & 1u)) continue;
      const Cost c = g_[cur + offset_[d]] + moveCost(d);
      if (c < best) {
        best = c;
        next = cur + offset_[d];
      }
    }
    const double g = g_[next].value();
    if (!best.finite() || !(g < bound)) {  // g-values not (yet) repaired around this start
      path_.clear();
      return;
    }
    bound = g;
    cur = next;
    path_.push_back(toUser(cur));
  }
  for (Cell c : path_) flags_[toPadded(c)] |= kOnPath;
}

template <class Policy>
void IncrementalPlanner<Policy>::clearClosed() {
  if (closedOverflow_) {
    for (uint8_t& f : flags_) f &= static_cast<uint8_t>(~kClosed);
  } else {
    for (uint32_t p : closedList_) flags_[p] &= static_cast<uint8_t>(~kClosed);
  }
  closedList_.clear();
  closedOverflow_ = false;
}

template <class Policy>
CellView IncrementalPlanner<Policy>::cellView(Cell c) const {
  CellView v;
  if (status_ == Status::Idle || problem_.grid == nullptr || c < 0 || c >= width_ * height_) return v;
  const uint32_t p = toPadded(c);
  v.g = g_[p].value();
  v.rhs = rhs_[p].value();
  v.h = heuristicValue(heuristic_, c % width_ - problem_.start.x, c / width_ - problem_.start.y);
  if (open_.contains(p)) {
    v.key = open_.keyOf(p);
    v.flags |= kOpen;
  }
  if (!(g_[p] == rhs_[p])) v.flags |= kInconsistent;
  v.flags |= flags_[p] & kFlagMask;
  return v;
}

template <class Policy>
uint8_t IncrementalPlanner<Policy>::cellFlags(Cell c) const {
  if (status_ == Status::Idle || problem_.grid == nullptr || c < 0 || c >= width_ * height_) return 0;
  const uint32_t p = toPadded(c);
  uint8_t flags = flags_[p] & kFlagMask;
  if (open_.contains(p)) flags |= kOpen;
  if (!(g_[p] == rhs_[p])) flags |= kInconsistent;
  return flags;
}

template <class Policy>
void IncrementalPlanner<Policy>::allCellFlags(std::span<uint8_t> out) const {
  if (status_ == Status::Idle || problem_.grid == nullptr ||
      out.size() != static_cast<size_t>(width_) * static_cast<size_t>(height_))
    return Planner::allCellFlags(out);
  for (int y = 0; y < height_; ++y) {
    uint8_t* dst = out.data() + static_cast<size_t>(y) * static_cast<size_t>(width_);
    for (uint32_t x = 0, p = padded(0, y); x < static_cast<uint32_t>(width_); ++x, ++p) {
      uint8_t flags = flags_[p] & kFlagMask;
      if (open_.contains(p)) flags |= kOpen;
      if (!(g_[p] == rhs_[p])) flags |= kInconsistent;
      dst[x] = flags;
    }
  }
}

template <class Policy>
void IncrementalPlanner<Policy>::moveStart(Point s) {
  if (status_ == Status::Idle || problem_.grid == nullptr || outside_) return Planner::moveStart(s);
  requireInside(*problem_.grid, s, "start");
  problem_.start = s;
  if (status_ != Status::Found) return;
  // The agent usually steps along path(): the walk from there is the rest of it.
  const Cell c = problem_.grid->index(s);
  for (size_t k = pathBegin_; k < path_.size() && k < pathBegin_ + 8; ++k) {
    if (path_[k] != c) continue;
    for (size_t j = pathBegin_; j < k; ++j) flags_[toPadded(path_[j])] &= static_cast<uint8_t>(~kOnPath);
    pathBegin_ = k;
    return;
  }
  refreshPath();
}

template <class Policy>
void IncrementalPlanner<Policy>::replan() {
  if (status_ == Status::Idle || problem_.grid == nullptr) return;
  ++stats_.searches;
  if (outside_) return noProblem();
  status_ = Status::Searching;
  searchExpanded_ = 0;
  emit(EventType::SearchStarted, toUser(goalP_));
  if (gridReshaped()) {
    initialize();
  } else {
    useZeroHeuristic(false);
    syncStart();
    clearClosed();
    refreshPath();  // Searching: clears the old path
  }
  if (searchDone()) tryFinish();
}

template <class Policy>
Cost IncrementalPlanner<Policy>::edge(uint32_t from, uint32_t to) const {
  const int32_t delta = int32_t(to) - int32_t(from);
  const unsigned legal = legalMoves(from);
  for (int d = 0; d < dirCount_; ++d)
    if (offset_[static_cast<size_t>(d)] == delta) return ((legal >> d) & 1u) ? moveCost(unsigned(d)) : Cost{};
  return Cost{};
}

// The edge-cost update of D* Lite's main loop for the directed edge (u, v).
template <class Policy>
void IncrementalPlanner<Policy>::applyEdgeChange(uint32_t u, uint32_t v, Cost before, Cost after) {
  if (u != goalP_) {
    if (after < before) {
      const Cost c = after + g_[v];
      if (c < rhs_[u]) rhs_[u] = c;
    } else if (rhs_[u].finite() && rhs_[u] == before + g_[v]) {
      rhs_[u] = lowestRhs(u);
    }
  }
  updateVertex(u);
}

// A cell that turns blocked or free changes the cost of every edge touching
// it and, 8-connected, of the diagonals between its orthogonal neighbours,
// which pass its corner. The old costs are read from our copy of the grid
// before it is updated.
template <class Policy>
void IncrementalPlanner<Policy>::cellsChanged(std::span<const Cell> cells) {
  if (status_ == Status::Idle || problem_.grid == nullptr || outside_) return;
  const Grid& grid = *problem_.grid;
  if (gridReshaped()) {
    initialize();
    status_ = Status::Searching;
    return;
  }
  syncStart();
  std::vector<uint32_t> flipped;
  for (Cell c : cells) {
    if (c < 0 || c >= width_ * height_) continue;
    const uint32_t p = toPadded(c);
    if (free_[p] != (grid.blocked(c) ? 0 : 1)) flipped.push_back(p);
  }
  if (flipped.empty()) return;
  std::sort(flipped.begin(), flipped.end());
  flipped.erase(std::unique(flipped.begin(), flipped.end()), flipped.end());

  // Undirected edges as (lower cell << 2 | kind), kind = which of these
  // offsets leads to the higher cell.
  const std::array<int32_t, 4> up = {1, stride_, stride_ - 1, stride_ + 1};
  std::vector<uint64_t> edges;
  auto add = [&](uint32_t a, uint32_t b) {
    const uint32_t lo = std::min(a, b), hi = std::max(a, b);
    const int32_t delta = int32_t(hi - lo);
    for (uint64_t k = 0; k < 4; ++k)
      if (up[k] == delta) edges.push_back(uint64_t(lo) << 2 | k);
  };
  for (uint32_t p : flipped) {
    for (int d = 0; d < dirCount_; ++d) add(p, p + offset_[static_cast<size_t>(d)]);
    if (eight_) {
      const uint32_t l = p - 1, r = p + 1, t = p - stride_, b = p + stride_;
      add(l, t);
      add(t, r);
      add(r, b);
      add(b, l);
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  auto ends = [&](uint64_t e) {
    const uint32_t lo = uint32_t(e >> 2);
    return std::pair<uint32_t, uint32_t>{lo, lo + uint32_t(up[e & 3])};
  };

  std::vector<Cost> before(edges.size());
  for (size_t i = 0; i < edges.size(); ++i) {
    const auto [lo, hi] = ends(edges[i]);
    before[i] = edge(lo, hi);
  }
  for (uint32_t p : flipped) free_[p] ^= 1;
  for (size_t i = 0; i < edges.size(); ++i) {
    const auto [lo, hi] = ends(edges[i]);
    const Cost after = edge(lo, hi);
    if (after == before[i]) continue;
    applyEdgeChange(lo, hi, before[i], after);
    applyEdgeChange(hi, lo, before[i], after);
  }
}

template class IncrementalPlanner<LpaPolicy>;
template class IncrementalPlanner<DStarLitePolicy>;

}  // namespace replan::incremental
