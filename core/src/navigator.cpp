#include "replan/navigator.h"

#include "replan/grid_geometry.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace replan {

std::string_view phaseName(NavPhase p) {
  switch (p) {
    case NavPhase::Planning: return "planning";
    case NavPhase::Moving: return "moving";
    case NavPhase::Reached: return "reached";
    case NavPhase::Unreachable: return "unreachable";
    case NavPhase::GaveUp: return "gave up";
  }
  return "?";
}

namespace {

// Adds the wall time of its scope to a total in milliseconds.
class PlanningClock {
 public:
  explicit PlanningClock(double& totalMillis) : total_(totalMillis), t0_(std::chrono::steady_clock::now()) {}
  ~PlanningClock() {
    total_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count();
  }
  PlanningClock(const PlanningClock&) = delete;
  PlanningClock& operator=(const PlanningClock&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point t0_;
};

std::string pointText(Point p) { return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")"; }

void addStats(PlannerStats& total, const PlannerStats& more) {
  total.expanded += more.expanded;
  total.generated += more.generated;
  total.searches += more.searches;
  total.heuristicUpdates += more.heuristicUpdates;
}

}  // namespace

Navigator::Navigator(const Grid& trueWorld, Point start, Point goal, Planner& planner, SearchOptions search,
                     NavigatorOptions options)
    : world_(trueWorld),
      belief_(trueWorld),
      start_(start),
      goal_(goal),
      agent_(start),
      planner_(planner),
      search_(search),
      options_(options) {
  for (const auto& [what, p] : {std::pair{"start", start}, std::pair{"goal", goal}}) {
    if (!world_.inBounds(p)) throw std::invalid_argument(std::string(what) + " " + pointText(p) + " is outside the grid");
    if (world_.blocked(p)) throw std::invalid_argument(std::string(what) + " " + pointText(p) + " is blocked");
  }
  options_.sensorRadius = std::max(1, options_.sensorRadius);
  maxMoves_ = options_.maxMoves ? options_.maxMoves : automaticMaxMoves(world_);
  sensed_.assign(static_cast<size_t>(world_.cellCount()), options_.knownWorld ? 1 : 0);
  trail_.push_back(world_.index(start));
  if (!options_.knownWorld) {
    belief_.clear();  // free-space assumption, at the map's lowest cost on terrain
    if (const uint8_t lowest = world_.minCost(); lowest > 1)
      for (Cell c = 0; c < belief_.cellCount(); ++c) belief_.setCost(c, lowest);
    for (Cell c : sense()) belief_.setCost(c, world_.cost(c));
  }
  const Problem problem{&belief_, start_, goal_, search_};
  {
    PlanningClock clock(planningMillis_);
    planner_.reset(problem);
  }
  if (isDone(planner_.status())) finishPlanning();
}

std::vector<Cell> Navigator::sense() {
  std::vector<Cell> changed;
  auto look = [&](int x, int y) {
    const Cell c = world_.index(x, y);
    ++cellsLookedAt_;
    sensed_[static_cast<size_t>(c)] = 1;
    if (belief_.cost(c) != world_.cost(c)) changed.push_back(c);  // blocked, freed, or another terrain cost
  };
  const int r = options_.sensorRadius;
  if (world_.connectivity() == Connectivity::Four && r == 1) {
    look(agent_.x, agent_.y);
    for (size_t d = 0; d < 4; ++d)
      if (world_.inBounds(agent_.x + kDirDx[d], agent_.y + kDirDy[d])) look(agent_.x + kDirDx[d], agent_.y + kDirDy[d]);
  } else {
    // The square clipped to the grid: a radius of 8192 on a 100x100 map looks
    // at 10,000 cells, not 16385^2. In 64 bits, since agent +- r may overflow int.
    const auto clip = [&](int centre, int size, int64_t d) {
      return static_cast<int>(std::clamp<int64_t>(static_cast<int64_t>(centre) + d, 0, size - 1));
    };
    const int x0 = clip(agent_.x, world_.width(), -r), x1 = clip(agent_.x, world_.width(), r);
    const int y0 = clip(agent_.y, world_.height(), -r), y1 = clip(agent_.y, world_.height(), r);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) look(x, y);
  }
  return changed;
}

bool Navigator::planStillValid() const {
  for (size_t i = planPos_ + 1; i < plan_.size(); ++i)
    if (belief_.edgeCost(plan_[i - 1], plan_[i]) <= 0) return false;  // covers blocked cells and cut corners
  return true;
}

void Navigator::applyChanges(const std::vector<Cell>& changed) {
  if (options_.keepPlanWhileReplanning && phase_ == NavPhase::Moving) previousPlan_ = plan();
  bool freed = false;
  for (Cell c : changed) {
    belief_.setCost(c, world_.cost(c));
    freed = freed || !world_.blocked(c);
  }
  {
    PlanningClock clock(planningMillis_);
    planner_.cellsChanged(changed);
  }
  // A search in progress ran on the old belief; incremental planners repair
  // after every change; the others search again only when the plan broke or
  // a freed cell may offer a shortcut.
  const bool always = planner_.incremental() || options_.replan == NavigatorOptions::Replan::EveryChange;
  if (phase_ == NavPhase::Planning || always || freed || !planStillValid()) beginReplan();
  if (phase_ != NavPhase::Planning) previousPlan_.clear();  // kept its plan, or the replan ended at once
}

void Navigator::beginReplan() {
  plan_.clear();
  planPos_ = 0;
  phase_ = NavPhase::Planning;
  {
    PlanningClock clock(planningMillis_);
    planner_.replan();
  }
  if (isDone(planner_.status())) finishPlanning();
}

void Navigator::finishPlanning() {
  previousPlan_.clear();
  const Status status = planner_.status();
  plan_.clear();
  planPos_ = 0;
  if (status == Status::NoPath) {
    phase_ = NavPhase::Unreachable;
    return;
  }
  if (status == Status::WorkBound) {
    phase_ = NavPhase::GaveUp;
    return;
  }
  // A lookahead-bounded search (RTAA*, LRTA*) cannot prove the goal
  // unreachable unless it exhausts the agent's region in one search; in a
  // small enclosure it would wander while its learned h rises. So at the
  // first plan at or after 0, 1, 2, 4, 8, ... moves since the start, goal move
  // or relocation (amortised O(cells log moves)) the agent checks its belief
  // itself. A partial plan may cover several moves, so "at or after".
  const uint64_t legMoves = moves_ - legStartMoves_;
  if (status == Status::Partial && legMoves >= nextReachCheck_) {
    nextReachCheck_ = legMoves == 0 ? 1 : 2 * legMoves;
    if (!goalReachableInBelief()) {
      phase_ = NavPhase::Unreachable;
      return;
    }
  }
  const Cell here = world_.index(agent_);
  if (planner_.incremental()) {
    // Incremental planners give one move at a time from their g-values
    // (nextCell); the whole path is built only when someone asks (plan()).
    if (status == Status::Found && agent_ != goal_ && planner_.nextCell() == kNoCell)
      throw std::logic_error("planner " + std::string(planner_.id()) + " reported Found without a next move");
    phase_ = agent_ == goal_ ? NavPhase::Reached : NavPhase::Moving;
    return;
  }
  // Segments (jump points, any-angle paths) are walked one cell at a time.
  DensePath dense = densePath(belief_, planner_.path());
  plan_ = std::move(dense.cells);
  planCost_ = std::move(dense.cost);
  if (plan_.empty() || plan_.front() != here)
    throw std::logic_error("planner " + std::string(planner_.id()) + " returned a path that does not start at the agent");
  if (status == Status::Found && plan_.back() != world_.index(goal_))
    throw std::logic_error("planner " + std::string(planner_.id()) + " reported Found with a path that misses the goal");
  if (agent_ == goal_) {
    phase_ = NavPhase::Reached;
  } else if (plan_.size() < 2) {
    // A partial plan that goes nowhere: searching again from the same state
    // would return it again, so the run cannot progress.
    phase_ = NavPhase::GaveUp;
  } else {
    phase_ = NavPhase::Moving;
  }
}

bool Navigator::goalReachableInBelief() const {
  std::vector<uint8_t> seen(static_cast<size_t>(belief_.cellCount()), 0);
  std::vector<Cell> queue{belief_.index(agent_)};
  seen[static_cast<size_t>(queue.front())] = 1;
  const Cell goal = belief_.index(goal_);
  for (size_t head = 0; head < queue.size(); ++head) {
    if (queue[head] == goal) return true;
    belief_.forEachNeighbor(queue[head], [&](Cell n, double) {
      if (!seen[static_cast<size_t>(n)]) {
        seen[static_cast<size_t>(n)] = 1;
        queue.push_back(n);
      }
    });
  }
  return false;
}

void Navigator::moveOnce() {
  if (moves_ - legStartMoves_ >= maxMoves_) {
    phase_ = NavPhase::GaveUp;
    return;
  }
  const Cell here = world_.index(agent_);
  const bool incremental = planner_.incremental();
  const Cell next = nextPlanned();
  if (next == kNoCell) throw std::logic_error("navigator: no next move while moving");
  if (world_.edgeCost(here, next) <= 0) {
    // The true world changed next to the agent after it last sensed
    // (setTrueCell). It looks again instead of walking into the obstacle.
    const std::vector<Cell> changed = sense();
    if (changed.empty()) throw std::logic_error("navigator: plan leads through a cell known to be blocked");
    applyChanges(changed);
    if (phase_ == NavPhase::Moving && world_.edgeCost(here, nextPlanned()) <= 0)
      throw std::logic_error("navigator: kept a plan through a sensed obstacle");
    return;
  }
  cost_ += incremental ? world_.edgeCost(here, next) : planCost_[planPos_ + 1] - planCost_[planPos_];
  agent_ = world_.point(next);
  trail_.push_back(next);
  ++moves_;
  if (!incremental) ++planPos_;
  {
    PlanningClock clock(planningMillis_);
    planner_.moveStart(agent_);
  }
  const std::vector<Cell> changed = options_.knownWorld ? std::vector<Cell>{} : sense();
  if (agent_ == goal_) {
    // Done: keep the belief truthful for display, but start no more planner
    // work; the planner hears of the changes if the run goes on.
    for (Cell c : changed) belief_.setCost(c, world_.cost(c));
    untold_.insert(untold_.end(), changed.begin(), changed.end());
    phase_ = NavPhase::Reached;
    return;
  }
  if (!changed.empty()) {
    applyChanges(changed);
    if (phase_ != NavPhase::Moving) return;
  }
  if (!incremental && planPos_ + 1 >= plan_.size()) beginReplan();  // a partial plan used up before the goal
  else if (planner_.improvable()) beginReplan();  // anytime planners improve their plan after every move
}

void Navigator::advance(bool wholeSearch) {
  if (done()) return;
  if (phase_ == NavPhase::Planning) {
    Status status;
    {
      PlanningClock clock(planningMillis_);
      status = wholeSearch ? planner_.run() : planner_.step();
    }
    if (status == Status::Idle) throw std::logic_error("planner " + std::string(planner_.id()) + " has no problem");
    if (isDone(status)) finishPlanning();
  } else {
    moveOnce();
  }
}

NavPhase Navigator::step() {
  advance(false);
  return phase_;
}

NavPhase Navigator::stepExpansion() {
  const uint64_t expanded = planner_.stats().expanded, moves = moves_;
  do advance(false);
  while (!done() && planner_.stats().expanded == expanded && moves_ == moves);
  return phase_;
}

NavPhase Navigator::stepMove() {
  const uint64_t moves = moves_;
  while (!done() && moves_ == moves) advance(true);
  return phase_;
}

NavigationResult Navigator::run() {
  while (!done()) advance(true);
  return result();
}

NavigationResult Navigator::result() const {
  NavigationResult r;
  r.reached = phase_ == NavPhase::Reached;
  r.unreachable = phase_ == NavPhase::Unreachable;
  r.moves = moves_;
  r.cost = cost_;
  r.expanded = statsOffset_.expanded + planner_.stats().expanded;
  r.generated = statsOffset_.generated + planner_.stats().generated;
  r.searches = statsOffset_.searches + planner_.stats().searches;
  r.planningMillis = planningMillis_;
  return r;
}

Cell Navigator::nextPlanned() const {
  if (planner_.incremental()) return planner_.nextCell();
  return planPos_ + 1 < plan_.size() ? plan_[planPos_ + 1] : kNoCell;
}

std::vector<Cell> Navigator::plan() const {
  if (planner_.incremental() && phase_ == NavPhase::Moving) return planner_.path();
  if (planner_.incremental() && phase_ == NavPhase::Reached) return {world_.index(agent_)};
  if (plan_.empty()) return {};
  return {plan_.begin() + static_cast<std::ptrdiff_t>(planPos_), plan_.end()};
}

bool Navigator::setTrueCell(Point p, bool blocked) {
  if (!world_.inBounds(p)) return false;
  const Cell c = world_.index(p);
  if (world_.blocked(c) == blocked) return true;  // a free cell keeps its cost
  return setTrueCost(p, blocked ? 0 : 1);
}

bool Navigator::setTrueCost(Point p, uint8_t cost) {
  if (!world_.inBounds(p)) return false;
  if (cost == 0 && (p == agent_ || p == goal_)) return false;
  const Cell c = world_.index(p);
  if (world_.cost(c) == cost) return true;
  world_.setCost(c, cost);
  if (!options_.knownWorld) return true;  // noticed when sensed
  if (done()) {
    belief_.setCost(c, cost);
    untold_.push_back(c);
    return true;
  }
  applyChanges({c});
  return true;
}

bool Navigator::setGoal(Point g) {
  if (!world_.inBounds(g) || world_.blocked(g)) return false;
  if (g == goal_) return true;
  goal_ = g;
  plan_.clear();
  previousPlan_.clear();  // a plan to the old goal is not shown as being repaired
  planPos_ = 0;
  phase_ = NavPhase::Planning;
  legStartMoves_ = moves_;
  nextReachCheck_ = 0;
  const PlannerStats before = planner_.stats();
  {
    PlanningClock clock(planningMillis_);
    if (!untold_.empty()) planner_.cellsChanged(untold_);
    untold_.clear();
    if (planner_.problem().start != agent_) planner_.moveStart(agent_);
    planner_.moveGoal(g);
  }
  // The default moveGoal resets the planner, which restarts its counts with
  // this search; a planner that keeps its state counts one more search.
  if (planner_.stats().searches <= before.searches) addStats(statsOffset_, before);
  const Problem& p = planner_.problem();
  if (p.grid != &belief_ || p.start != agent_ || p.goal != g)
    throw std::logic_error("planner " + std::string(planner_.id()) + " lost its problem in moveGoal");
  if (agent_ == goal_) reachedWithoutMoving();
  else if (isDone(planner_.status())) finishPlanning();
  return true;
}

bool Navigator::relocateAgent(Point s) {
  if (!world_.inBounds(s) || world_.blocked(s)) return false;
  agent_ = start_ = s;
  trail_.assign(1, world_.index(s));
  previousPlan_.clear();
  moves_ = 0;
  cost_ = 0.0;
  legStartMoves_ = 0;
  nextReachCheck_ = 0;
  std::vector<Cell> changed = options_.knownWorld ? std::vector<Cell>{} : sense();
  for (Cell c : changed) belief_.setCost(c, world_.cost(c));
  for (Cell c : untold_)
    if (std::find(changed.begin(), changed.end(), c) == changed.end()) changed.push_back(c);
  untold_.clear();
  {
    PlanningClock clock(planningMillis_);
    planner_.moveStart(s);
    if (!changed.empty()) planner_.cellsChanged(changed);
  }
  beginReplan();  // the whole old plan is void, whatever the phase
  if (agent_ == goal_ && phase_ != NavPhase::Reached) reachedWithoutMoving();
  return true;
}

void Navigator::reachedWithoutMoving() {
  {
    PlanningClock clock(planningMillis_);
    planner_.run();
  }
  plan_.assign(1, world_.index(agent_));
  planCost_.assign(1, 0.0);
  planPos_ = 0;
  phase_ = NavPhase::Reached;
}

}  // namespace replan
