// MPGAA*, Multipath Generalized Adaptive A* (Hernández, Baier & Asín, "Making
// A* Run Faster than D*-Lite for Path-Planning in Partially Known Terrain",
// ICAPS 2014; "Reusing Previously Found A* Paths for Fast Goal-Directed
// Navigation in Dynamic Terrain", AAAI 2015). Repeated forward A* from the
// agent, with three additions:
// - Adaptive A* learning: after a search that stopped at s*, every closed s
//   gets h(s) = g(s*) + h(s*) - g(s) (consistent h stays consistent);
// - path reuse: each found path is stored as next pointers towards the goal,
//   and a search also stops when it is about to expand a cell whose pointers
//   still lead to the goal with h(s) = c(s, next(s)) + h(next(s)) on every
//   link (ReachableToGoal; the h equalities make the rest of the stored path
//   exactly h(s) long, so the joined path is optimal);
// - when cells become free (costs fall), the paper's Dijkstra-like
//   ReestablishConsistency lowers h where it broke consistency (InsertState),
//   giving cells whose new support still has a pointer a pointer to it.
// Cells that become blocked cut the pointers through them.
//
// Weighted terrain (Grid::unitCosts() false): the engine's weighted loop, h
// scaled by the smallest cost, links checked with the terrain's edge costs. A
// cell that got dearer cuts the pointers whose moves it prices, like a wall
// (the h equality would fail there anyway: costs only rose); a cheaper one
// counts as freed for ReestablishConsistency. When the smallest cost falls, or
// the terrain goes back to unit costs (a hair cheaper on diagonals), the
// heuristic itself fell everywhere, which the paper's repair does not cover
// (it keeps H fixed): learned h and stored paths are then dropped.
//
// The Navigator treats it as non-incremental (incremental() false), like
// Forward A*: it replans when the plan breaks or a cell becomes free. The
// paper's loop searches again after every observed change (the Navigator's
// Replan::EveryChange); the default rule only skips changes that leave the
// plan optimal. The incremental protocol (a repair after every change, moves
// from nextCell()) would buy nothing: each search is a whole A* that the
// stored paths cut short, and between changes the agent follows the path.
//
// On the best-first engine: the early stop is the engine's kEarlyGoal hook;
// ReachableToGoal remembers its answer per cell until the next search or
// change, so a search walks each stored pointer at most once.
#include <algorithm>
#include <array>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "engine/best_first_search.h"
#include "replan/registry.h"

namespace replan {

namespace {

using search::FixedCost;

class MpgaaPlanner;

// The learning ordering (A* on the learned h) without a lookahead, plus the
// early stop and the marks of stored paths, both answered by the planner:
// the engine hands its hooks itself, which is the MpgaaPlanner.
struct MpgaaPolicy {
  static constexpr bool kFifo = false, kUseG = true, kUseH = true, kReopen = true, kLearned = true,
                        kBudget = false;
  static constexpr bool kEarlyGoal = true, kExtraFlags = true;

  template <class S>
  void onSearchStarted(S& s);
  template <class S>
  bool reachesGoal(S& s, int32_t p);
  template <class S>
  uint8_t extraFlags(const S& s, int32_t p) const;
};

// Dir of the reverse move, by Dir.
constexpr std::array<uint8_t, 8> kOpposite = [] {
  std::array<uint8_t, 8> out{};
  for (size_t d = 0; d < 8; ++d)
    for (size_t e = 0; e < 8; ++e)
      if (kDirDx[e] == -kDirDx[d] && kDirDy[e] == -kDirDy[d]) out[d] = static_cast<uint8_t>(e);
  return out;
}();

class MpgaaPlanner final : public search::BestFirstPlanner<MpgaaPolicy> {
  friend MpgaaPolicy;

 public:
  MpgaaPlanner() : BestFirstPlanner("mpgaa-star") {}

  void reset(const Problem& problem) override {
    forget_ = true;  // learned h (the engine forgets it) and stored paths
    BestFirstPlanner::reset(problem);
  }

  // The search's part (start .. the cell it stopped at), then the stored rest.
  std::vector<Cell> path() const override {
    std::vector<Cell> p = BestFirstPlanner::path();
    if (!p.empty()) p.insert(p.end(), tail_.begin(), tail_.end());
    return p;
  }

  std::string liveText() const override {
    if (status_ != Status::Found || joinedAt_ < 0) return {};
    const Cell c = toUser(joinedAt_);
    const int w = problem_.grid->width();
    return "joined a stored path at (" + std::to_string(c % w) + "," + std::to_string(c / w) + ")";
  }

  // The paper drops the pointer out of the cell the agent leaves along its path.
  void moveStart(Point s) override {
    if (layoutValid() && inside(problem_.start) && inside(s)) {
      const int32_t from = padded(problem_.start.x, problem_.start.y);
      if (hasNext(from) && from + offset(nextDir(from)) == padded(s.x, s.y)) {
        clearNext(from);
        forgetAnswers();
      }
    }
    Planner::moveStart(s);
  }

  void cellsChanged(std::span<const Cell> cells) override {
    // The costs before the change, from the engine's copy.
    const bool wasWeighted = weightedTerrain();
    const int wasMinCost = minCellCost();
    oldCost_.clear();
    for (Cell c : cells) oldCost_.push_back(c >= 0 && c < width() * height() ? cellCost(padded(c % width(), c / width())) : 0);
    BestFirstPlanner::cellsChanged(cells);
    if (!layoutValid()) {
      forget_ = true;  // the grid changed size: the engine forgot h, the pointers go at the next search
      return;
    }
    if (wasWeighted && (!weightedTerrain() || minCellCost() < wasMinCost)) {
      forgetLearnedH();  // the heuristic fell under the learned values (see the file comment)
      forget_ = true;
      return;
    }
    forgetAnswers();
    freed_.clear();
    for (size_t i = 0; i < cells.size(); ++i) {
      const Cell c = cells[i];
      if (c < 0 || c >= width() * height()) continue;
      const int32_t p = padded(c % width(), c / width());
      if (!freeCells()[p]) cutPointersAt(p);
      else if (!weightedTerrain() || oldCost_[i] == 0 || cellCost(p) <= oldCost_[i]) freed_.push_back(p);
      else cutPointersThrough(p);
    }
    if (!freed_.empty()) reestablishConsistency();
  }

 protected:
  void startSearch() override {
    tail_.clear();
    joinedAt_ = -1;
    if (layoutValid()) {
      forgetAnswers();
      for (int32_t p : current_) cell_[static_cast<size_t>(p)] &= static_cast<uint8_t>(~kCurrent);
    }
    current_.clear();
    BestFirstPlanner::startSearch();
  }

  void onSearchFinished(int32_t best) override {
    const FixedCost fBest = node(best).g + runtimeH(best);
    // The stored rest of the path, validated by reachesGoal in this search.
    for (int32_t u = best; u != goalCell();) {
      u += offset(nextDir(u));
      tail_.push_back(toUser(u));
      markCurrent(u);
    }
    if (best != goalCell()) joinedAt_ = best;
    for (int32_t s : closedList())
      if (node(s).meta & kClosed) raiseH(s, fBest - node(s).g);
    // BuildPath: next(parent(t)) <- t back to the start.
    markCurrent(best);
    for (int32_t u = best; u != startCell();) {
      const int32_t parent = parentOf(u);
      setNext(parent, node(u).parentDir());
      markCurrent(parent);
      u = parent;
    }
  }

 private:
  // cell_ bits: the next pointer (Dir | kHasNext), ReachableToGoal's answer
  // since the last search start or change (kKnown, kReachable; the cells are
  // listed in answered_), on the current path (kCurrent; listed in current_).
  static constexpr uint8_t kDirMask = 7, kHasNext = 8, kKnown = 16, kReachable = 32, kCurrent = 64;

  bool hasNext(int32_t p) const { return (cell_[static_cast<size_t>(p)] & kHasNext) != 0; }
  unsigned nextDir(int32_t p) const { return cell_[static_cast<size_t>(p)] & kDirMask; }
  void setNext(int32_t p, unsigned d) {
    uint8_t& c = cell_[static_cast<size_t>(p)];
    c = static_cast<uint8_t>((c & ~(kDirMask | kHasNext)) | kHasNext | d);
  }
  void clearNext(int32_t p) { cell_[static_cast<size_t>(p)] &= static_cast<uint8_t>(~(kDirMask | kHasNext)); }
  void markCurrent(int32_t p) {
    cell_[static_cast<size_t>(p)] |= kCurrent;
    current_.push_back(p);
  }
  void forgetAnswers() {
    for (int32_t p : answered_) cell_[static_cast<size_t>(p)] &= static_cast<uint8_t>(~(kKnown | kReachable));
    answered_.clear();
  }

  bool layoutValid() const {
    return problem_.grid != nullptr && cell_.size() == nodeCount() && layoutW_ == problem_.grid->width() &&
           layoutH_ == problem_.grid->height() && layoutW_ == width() && layoutH_ == height();
  }
  bool inside(Point p) const { return p.x >= 0 && p.y >= 0 && p.x < width() && p.y < height(); }

  // Before the start is opened (the engine has sized and configured itself).
  void prepareSearch() {
    if (!forget_ && layoutValid()) return;
    cell_.assign(nodeCount(), 0);
    support_.clear();
    answered_.clear();
    current_.clear();
    layoutW_ = width();
    layoutH_ = height();
    forget_ = false;
  }

  // ReachableToGoal(p): do p's pointers lead to the goal with h(u) =
  // c(u, next(u)) + h(next(u)) on every link? Every cell walked keeps the
  // answer (the chain from it passes where the answer was decided).
  bool reachableToGoal(int32_t p) {
    if (!hasNext(p)) return false;
    const int32_t goal = goalCell();
    const size_t first = answered_.size();
    int32_t u = p;
    bool ok = false;
    for (;;) {
      if (u == goal) {
        ok = true;
        break;
      }
      const uint8_t c = cell_[static_cast<size_t>(u)];
      if (c & kKnown) {
        ok = (c & kReachable) != 0;
        break;
      }
      answered_.push_back(u);
      const unsigned d = c & kDirMask;
      if (!(c & kHasNext) || !((legalMoves(u) >> d) & 1u)) break;
      const int32_t v = u + offset(d);
      if (runtimeH(u) != edgeCost(u, d) + runtimeH(v)) break;  // h strictly falls along links: no cycles
      u = v;
    }
    const uint8_t answer = ok ? kKnown | kReachable : kKnown;
    for (size_t i = first; i < answered_.size(); ++i) cell_[static_cast<size_t>(answered_[i])] |= answer;
    return ok;
  }

  // A cell became blocked: its pointer goes, and so does every pointer of a
  // neighbour whose move it made illegal (into it, or a diagonal past it).
  void cutPointersAt(int32_t b) {
    clearNext(b);
    for (unsigned d = 0; d < 8; ++d) {
      const int32_t q = b + offset(d);
      if (hasNext(q) && !((legalMoves(q) >> nextDir(q)) & 1u)) clearNext(q);  // border cells never have one
    }
  }

  // A cell got dearer: its pointer goes, and so does every neighbour's whose
  // move it prices (into it, or a diagonal past it).
  void cutPointersThrough(int32_t b) {
    clearNext(b);
    for (unsigned k = 0; k < 8; ++k) {
      const int32_t q = b + offset(k);
      if (!hasNext(q)) continue;  // border cells never have one
      const unsigned d = nextDir(q);
      bool prices = q + offset(d) == b;
      if (d >= 4) prices = prices || q + kDirDx[d] == b || q + kDirDy[d] * stride() == b;
      if (prices) clearNext(q);
    }
  }

  // InsertState(s, s', Q) with s' = s + offset(d).
  void insertState(int32_t s, unsigned d) {
    const int32_t t = s + offset(d);
    const FixedCost h = edgeCost(s, d) + runtimeH(t);
    if (runtimeH(s) <= h) return;
    setLearnedH(s, h);
    ++stats_.heuristicUpdates;
    if (recordEvents_) emit(EventType::HeuristicUpdated, toUser(s), touched(s) ? gValue(node(s).g) : kInf, hValue(h));
    clearNext(s);
    support_[static_cast<size_t>(s)] = static_cast<uint8_t>(d);
    queue_.emplace_back(h, s);
    std::push_heap(queue_.begin(), queue_.end(), std::greater<>());
  }

  // ReestablishConsistency after the cells in freed_ became free: every move
  // whose cost fell starts or ends within one cell of a freed cell.
  void reestablishConsistency() {
    if (support_.size() != cell_.size()) support_.assign(cell_.size(), 0);
    queue_.clear();
    for (int32_t f : freed_)
      for (unsigned k = 0; k <= 8; ++k) {
        const int32_t s = k == 8 ? f : f + offset(k);
        if (!freeCells()[s]) continue;
        const unsigned legal = legalMoves(s);
        for (unsigned d = 0; d < dirCount(); ++d)
          if ((legal >> d) & 1u) insertState(s, d);
      }
    const int32_t goal = goalCell();
    while (!queue_.empty()) {
      std::pop_heap(queue_.begin(), queue_.end(), std::greater<>());
      const FixedCost h = queue_.back().first;
      const int32_t t = queue_.back().second;
      queue_.pop_back();
      if (h != runtimeH(t)) continue;  // lowered again since
      const unsigned sd = support_[static_cast<size_t>(t)];
      const int32_t support = t + offset(sd);
      if (support == goal || hasNext(support)) setNext(t, sd);
      const unsigned legal = legalMoves(t);
      for (unsigned d = 0; d < dirCount(); ++d)
        if ((legal >> d) & 1u) insertState(t + offset(d), kOpposite[d]);
    }
  }

  // kOnPath on the stored rest of the current path; kMarked on the other
  // cells of stored paths.
  uint8_t extraFlags(int32_t p) const {
    if (static_cast<size_t>(p) >= cell_.size()) return 0;
    const uint8_t c = cell_[static_cast<size_t>(p)];
    if (c & kCurrent) return kOnPath;
    return (c & kHasNext) ? kMarked : 0;
  }

  search::GridVector<uint8_t> cell_;     // by padded cell, see kHasNext
  search::GridVector<uint8_t> support_;  // ReestablishConsistency: Dir of the cell that lowered h (sized at the first)
  std::vector<int32_t> answered_;        // cells with kKnown
  std::vector<int32_t> current_;         // cells with kCurrent
  std::vector<Cell> tail_;               // the current path after the cell the search stopped at
  std::vector<int32_t> freed_;
  std::vector<int> oldCost_;  // cellsChanged: each cell's cost before the change
  std::vector<std::pair<FixedCost, int32_t>> queue_;  // min-heap on h
  int32_t joinedAt_ = -1;  // the stored path's cell where the last search stopped, if not the goal
  int layoutW_ = -1, layoutH_ = -1;
  bool forget_ = true;
};

template <class S>
void MpgaaPolicy::onSearchStarted(S& s) {
  static_cast<MpgaaPlanner&>(s).prepareSearch();
}
template <class S>
bool MpgaaPolicy::reachesGoal(S& s, int32_t p) {
  return static_cast<MpgaaPlanner&>(s).reachableToGoal(p);
}
template <class S>
uint8_t MpgaaPolicy::extraFlags(const S& s, int32_t p) const {
  return static_cast<const MpgaaPlanner&>(s).extraFlags(p);
}

}  // namespace

PlannerInfo describeMpgaaStar() {
  using K = StepKind;
  PlannerInfo info;
  info.id = "mpgaa-star";
  info.name = "MPGAA*";
  info.kind = PlannerKind::Dynamic;
  info.optimality = Optimality::Optimal;
  info.capabilities = kCapLearnsH | kCapTerrain;
  info.summary = "A* that learns h and stops where an earlier path still leads to the goal";
  PseudoCodeBuilder b("MPGAA*");
  b.line("procedure MPGAA*(s_agent, goal)")
      .line("  counter++; g(s_agent) <- 0; OPEN <- {s_agent}   // g, parents reset lazily", {K::SearchStarted})
      .line("  while OPEN is not empty")
      .line("    s <- OPEN.pop()   // smallest f = g + h (h learned)")
      .line("    if s = goal or ReachableToGoal(s): stop the search at s")
      .line("    CLOSED <- CLOSED + {s}", {K::Expanded})
      .line("    for each neighbour s': if g(s) + c(s,s') < g(s'): update g, parent, OPEN", {K::Generated})
      .line("  if OPEN is empty: return no path", {K::NoPath})
      .line("  for each s' in CLOSED: h(s') <- g(s) + h(s) - g(s')", {K::HeuristicUpdated})
      .line("  for t from s back to s_agent: next(parent(t)) <- t   // store the path")
      .line("  return parents s_agent .. s, then next pointers s .. goal", {K::PathFound})
      .line("function ReachableToGoal(s)")
      .line("  while next(s) != null and h(s) = c(s,next(s)) + h(next(s)): s <- next(s)")
      .line("  return s = goal")
      .line("when cells become blocked: next(t) <- null where the move to next(t) is gone")
      .line("when cells become free: ReestablishConsistency")
      .line("  for each move (s,s') that got cheaper: InsertState(s, s')")
      .line("  while Q is not empty: s' <- Q.pop()   // smallest h")
      .line("    if support(s') = goal or next(support(s')) != null: next(s') <- support(s')")
      .line("    for each neighbour s of s': InsertState(s, s')")
      .line("  InsertState(s, s'): if h(s) > c(s,s') + h(s'):")
      .line("    h(s) <- c(s,s') + h(s'); next(s) <- null; support(s) <- s'; Q.insert(s)")
      .agentLoop("path <- MPGAA*(agent, goal)");
  info.pseudo = std::move(b).build();
  info.make = [] { return std::make_unique<MpgaaPlanner>(); };
  return info;
}

}  // namespace replan
