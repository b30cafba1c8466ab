// One planner run as a pane shows it, without GL: pane `i` of a RunSpec, a
// planner from the registry driven by a Navigator over its own copy of the
// world (known or unknown world, sensor radius), with edits during the run
// (painting, moving the goal or the agent, a timeline's changes), its
// counters, and the GridScene of its current state. The GUI
// (ui::RunController), the exporter (`replan-cli render`) and `lesson --run`
// all run it through session::Playback, which applies the spec's timeline,
// so the same run shows the same counters and the same cells everywhere.
//
// Highlighted ("changed") cells: those whose drawing an event changed
// (eventChangesCell) and the cells of the true world that a change or an
// edit changed, each once, since the last clearUpdated().
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "replan/navigator.h"
#include "replan/registry.h"
#include "replan/session/changed_cells.h"
#include "replan/session/run_spec.h"
#include "replan/session/scene.h"
#include "replan/world_changes.h"

namespace replan::session {

enum class RunMode : uint8_t {
  Navigate,  // the agent walks to the goal (NavigatorOptions: known or unknown world)
  // The planner's search only, on the known world: the run is done when the
  // search ends and the agent never moves; an edit or a goal or start move
  // searches again (repairs, for the incremental planners).
  Search,
};

// How far one step() goes.
enum class StepSize : uint8_t {
  Expansion,  // until the planner expands once more or the agent moves once (Navigator::stepExpansion)
  Move,       // until the agent has moved once more (Navigator::stepMove)
  Search,     // until a search ends (the one under way, or the next one)
  ToEnd,      // until the run ends
};

struct RunCounters {
  uint64_t expansions = 0;  // over the whole run, goal moves and relocations included
  uint64_t searches = 0;    // the first search and every replan or repair
  uint64_t moves = 0;       // since the start or the last relocation
  double cost = 0.0;        // trajectory cost in the true world, since the same (Search: the path's cost)
  double planningMillis = 0.0;  // wall time inside the planner (differs run to run)
};

class RunSession {
 public:
  // Called after every unit of work (one expansion while the planner searches,
  // one move while the agent walks). It may change the world (setTrueCell,
  // setTrueCost). While a hook is set every step size runs unit by unit.
  using WorkHook = std::function<void(RunSession&)>;

  // Pane `pane` of `spec`: its planner (recording events) and options, the
  // spec's world, start, goal and navigation; the timeline is the Playback's.
  // Throws std::invalid_argument if the planner is unknown, does not support
  // the grid's connectivity, or start/goal are bad.
  RunSession(const RunSpec& spec, size_t pane, RunMode mode = RunMode::Navigate);
  RunSession(const RunSession&) = delete;
  RunSession& operator=(const RunSession&) = delete;
  ~RunSession();

  // No-op when done.
  void step(StepSize size = StepSize::Expansion);
  bool done() const { return nav_->done() || (mode_ == RunMode::Search && nav_->phase() != NavPhase::Planning); }
  RunMode mode() const { return mode_; }
  void setWorkHook(WorkHook hook) { hook_ = std::move(hook); }

  // --- edits during the run (also after it ended) ---------------------------
  // Navigator::setTrueCell / setTrueCost: false if refused (the agent's cell or
  // the goal, out of bounds). A changed cell is highlighted.
  bool setTrueCell(Point p, bool blocked);
  bool setTrueCost(Point p, uint8_t cost);
  // True if blocking p would be refused (the agent's cell or the goal).
  bool wouldRefuse(Point p) const { return p == nav_->agent() || p == nav_->goal(); }
  bool moveGoal(Point g);       // Navigator::setGoal
  bool relocateAgent(Point s);  // Navigator::relocateAgent
  // A timeline's changes, in order, as one edit: what they change is
  // highlighted, the refused ones (blocking the agent's cell or the goal) are
  // added to refused() and returned. The events they cause join those of the
  // step before (lastEvents), as when a change lands inside a step.
  std::vector<WorldChange> applyChanges(const std::vector<WorldChange>& changes);

  // --- what happened -----------------------------------------------------------
  RunCounters counters() const;
  // The planner's events during the last call that changed the run (the
  // constructor, step, an edit); for narration and per-search counts.
  const std::vector<Event>& lastEvents() const { return events_; }
  const std::vector<Cell>& updated() const { return updated_.cells(); }
  void clearUpdated();
  // Changes refused so far (blocking the agent's cell or the goal).
  const std::vector<WorldChange>& refused() const { return refused_; }
  // "planning", "moving", "repairing", ... then the planner's live text.
  std::string statusText() const;

  // --- the pane ------------------------------------------------------------------
  // The scene of the current state; its pointers and spans stay valid until
  // the session next changes. Revision: changes whenever the cell colours may.
  GridScene scene() const;
  const std::vector<Cell>& plan() const;  // Navigator::plan(), cached until the run changes
  uint64_t revision() const { return revision_; }

  const Navigator& navigator() const { return *nav_; }
  const Planner& planner() const { return *planner_; }
  const PlannerInfo& info() const { return info_; }

 private:
  class Change;  // one call that changes the run: collects its events and highlights
  void unitsUntil(StepSize size);
  void afterWork();
  void collectEvents();
  void touch();
  bool setCost(Point p, const std::optional<uint8_t>& cost, bool blocked);

  const PlannerInfo& info_;
  RunMode mode_;
  std::unique_ptr<Planner> planner_;
  std::unique_ptr<Navigator> nav_;
  std::vector<WorldChange> refused_;
  WorkHook hook_;
  int depth_ = 0;  // nested Change scopes (an edit from the work hook)
  std::vector<Event> events_;
  ChangedCells updated_;
  mutable std::vector<Cell> plan_;
  mutable bool planDirty_ = true;
  uint64_t revision_ = 0;
};

}  // namespace replan::session
