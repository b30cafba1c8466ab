// The paper's dynamic experiment: an agent walks from start to goal on a true
// world it only partly knows. It believes unknown cells are free (free-space
// assumption) unless told everything (known world), senses the cells within
// its sensor radius after every move, follows its planner's current path, and
// when a sensed cell differs from its belief it updates the belief, tells the
// planner (cellsChanged) and lets it repair (LPA*, D* Lite) or search again
// (the others, when the change invalidates or may shorten the plan).
// On weighted terrain unknown cells are believed free at the map's lowest cost
// (never dearer than the truth when the run starts) and sensing learns each cell's cost: a sensed cost that
// differs from the belief is a change like a wall (a passable one may shorten
// the plan, so the others search again).
//
// The true world may change during the run (setTrueCell); the agent notices
// a change only when it senses it (known-world mode: at once). The goal may
// move (setGoal) and the agent may be carried elsewhere (relocateAgent) mid-run.
#pragma once

#include <chrono>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "replan/grid.h"
#include "replan/planner.h"

namespace replan {

struct NavigatorOptions {
  // Radius 1 in a 4-connected world senses the four neighbours (the paper);
  // otherwise the (2r+1)^2 square around the agent. Minimum 1.
  int sensorRadius = 1;
  bool knownWorld = false;  // the agent starts knowing the true world
  // Safety bound on moves since the start, the last goal move or relocation:
  // the run ends in GaveUp instead of making more.
  // 0 = automatic, 20 * cells + 1000 (Navigator::automaticMaxMoves).
  uint64_t maxMoves = 0;
  // When a non-incremental planner searches again after a sensed change.
  // WhenInvalidated: only if the rest of the plan is blocked or a cell became
  // free (the plan may no longer be shortest); EveryChange: after any change,
  // like the incremental planners' repairs.
  enum class Replan : uint8_t { WhenInvalidated, EveryChange };
  Replan replan = Replan::WhenInvalidated;
  // Keep the plan being followed when a sensed change starts a replan, for
  // display while the planner works (previousPlan()). Off for benchmarks: it
  // walks the plan at every change.
  bool keepPlanWhileReplanning = false;
};

struct NavigationResult {
  bool reached = false;
  bool unreachable = false;    // the planner proved the goal unreachable
  uint64_t moves = 0;          // since start() (a relocation begins a new trajectory)
  double cost = 0.0;           // trajectory cost in the true world, since start()
  // The rest is cumulative over the whole run, goal moves and relocations included.
  uint64_t expanded = 0;
  uint64_t generated = 0;
  uint64_t searches = 0;       // the first search plus every replan / repair
  double planningMillis = 0.0; // wall time spent inside the planner
};

enum class NavPhase : uint8_t { Planning, Moving, Reached, Unreachable, GaveUp };
std::string_view phaseName(NavPhase p);  // "planning", "moving", "reached", "unreachable", "gave up"

class Navigator {
 public:
  // The planner is owned by the caller and must outlive the navigator.
  // Throws std::invalid_argument if start or goal is out of bounds or blocked
  // in the true world. Senses around the start and begins the first search
  // (planner.reset) on the belief; the planner keeps a pointer to belief(),
  // so a navigator is neither copied nor moved.
  Navigator(const Grid& trueWorld, Point start, Point goal, Planner& planner,
            SearchOptions search = {}, NavigatorOptions options = {});
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  // One unit of work: a planner expansion while planning, else one move.
  NavPhase step();
  // Steps until the planner expands once more or the agent moves once more.
  NavPhase stepExpansion();
  // Steps until the agent has made one more move (or the run ends).
  NavPhase stepMove();
  // Steps until the run ends.
  NavigationResult run();

  NavPhase phase() const { return phase_; }
  bool done() const { return phase_ == NavPhase::Reached || phase_ == NavPhase::Unreachable || phase_ == NavPhase::GaveUp; }
  NavigationResult result() const;

  // Change the true world. Blocking the agent's own cell or the goal is refused
  // (returns false), as is a cell out of bounds; setting a cell to what it
  // already is returns true and does nothing. In known-world mode the belief
  // and the planner are updated at once; otherwise the agent notices when it
  // senses the cell.
  bool setTrueCell(Point p, bool blocked);
  // The same for a terrain cost (Grid::cost: 1..255, 0 = blocked): a changed
  // cost is an edge-cost change the planner hears of as a wall flip is.
  bool setTrueCost(Point p, uint8_t cost);

  // --- moving the goal or the agent; also after the run ended ---------------
  // The goal moves to g. Refused (false, nothing changes) if g is outside or
  // blocked in the true world; g == goal() does nothing and returns true.
  // The agent stays where it is and keeps its belief, sensed cells, trail,
  // moves and cost; the planner gets moveGoal(g) (its problem: from the agent,
  // on the belief; the default resets it) and the run plans again, or is
  // Reached at once if the agent stands on g. The goal move's search is one
  // more search in result().
  bool setGoal(Point g);
  // The agent is picked up and put on s ("kidnapped robot"). Refused (false,
  // nothing changes) if s is outside or blocked in the true world. The agent
  // keeps its belief and the planner its state: moveStart(s), sensing around
  // s (cellsChanged), then replan() (LPA*/D* Lite repair, the others search
  // again, RTAA*/LRTA* keep their learned h). A new trajectory begins, also
  // when s == agent(): start() = s, trail() = {s}, moves and cost restart at 0.
  bool relocateAgent(Point s);

  const Grid& trueWorld() const { return world_; }
  const Grid& belief() const { return belief_; }
  // Cells the agent has sensed at least once (for dimming unknown cells).
  bool sensed(Cell c) const { return sensed_[static_cast<size_t>(c)] != 0; }
  // Cells looked at by all sensings so far (the sensor's work): each sensing
  // looks only at the part of its square inside the grid, so a radius larger
  // than the map costs at most one look per cell.
  uint64_t cellsLookedAt() const { return cellsLookedAt_; }
  std::span<const uint8_t> sensedMask() const { return sensed_; }  // one byte per cell, nonzero = sensed
  Point agent() const { return agent_; }
  Point start() const { return start_; }
  Point goal() const { return goal_; }
  const std::vector<Cell>& trail() const { return trail_; }  // every cell visited, in order
  // Remaining cells of the plan the agent is following (from the agent on);
  // empty while a new plan is being searched and after Unreachable.
  std::vector<Cell> plan() const;
  // While a replan after a sensed change runs (phase Planning): the plan the
  // agent was following, from the agent on, as it was before the change;
  // empty otherwise and unless NavigatorOptions::keepPlanWhileReplanning.
  const std::vector<Cell>& previousPlan() const { return previousPlan_; }
  const Planner& planner() const { return planner_; }
  const NavigatorOptions& options() const { return options_; }
  uint64_t moves() const { return moves_; }
  uint64_t maxMoves() const { return maxMoves_; }
  // The automatic move bound used when NavigatorOptions::maxMoves is 0.
  static uint64_t automaticMaxMoves(const Grid& g) { return 20 * static_cast<uint64_t>(g.cellCount()) + 1000; }

 private:
  // Senses around the agent: marks the cells sensed and returns those whose
  // belief differs from the true world (the belief is not yet updated).
  std::vector<Cell> sense();
  // Updates the belief, tells the planner and replans when the rule says so.
  void applyChanges(const std::vector<Cell>& changed);
  bool planStillValid() const;
  bool goalReachableInBelief() const;
  // planner.replan(), then Planning (or straight on if the planner is done).
  void beginReplan();
  // The agent stands on the goal after a goal move or relocation: the planner
  // finishes its (trivial) search and the run is Reached.
  void reachedWithoutMoving();
  // Takes the finished search's outcome: a plan to follow, or Unreachable.
  void finishPlanning();
  void moveOnce();
  // The cell the agent moves to next while Moving; kNoCell if none.
  Cell nextPlanned() const;
  // One unit of work; a whole search at once if wholeSearch.
  void advance(bool wholeSearch);

  Grid world_;
  Grid belief_;
  std::vector<uint8_t> sensed_;
  uint64_t cellsLookedAt_ = 0;
  Point start_, goal_, agent_;
  Planner& planner_;
  SearchOptions search_;
  NavigatorOptions options_;
  NavPhase phase_ = NavPhase::Planning;
  std::vector<Cell> plan_;      // the planner's path, segments walked cell by cell
  std::vector<double> planCost_;  // cost from plan_[0] to each plan_ cell (densePath)
  size_t planPos_ = 0;
  std::vector<Cell> trail_;
  std::vector<Cell> previousPlan_;
  uint64_t moves_ = 0;
  double cost_ = 0.0;
  uint64_t maxMoves_ = 0;
  double planningMillis_ = 0.0;
  // Planner counts from before the planner last reset them (moveGoal), so
  // result() stays cumulative.
  PlannerStats statsOffset_;
  // Cells whose belief changed while the run was over, not yet told to the planner.
  std::vector<Cell> untold_;
  uint64_t legStartMoves_ = 0;   // moves_ at the start, the last goal move or relocation
  uint64_t nextReachCheck_ = 0;  // moves since legStartMoves_ at which finishPlanning checks the belief
};

}  // namespace replan
