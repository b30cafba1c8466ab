// One planner run in the GUI: a planner from the registry driven by a
// Navigator over a copy of the document's world, stepped by expansion or by
// agent move, with what the panels show: cells touched by the last steps,
// a narration of the events, the last step's kind (pseudo-code line) and the
// expansions of every search.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "replan/pseudo_code.h"
#include "replan/navigator.h"
#include "replan/planner.h"
#include "replan/registry.h"

namespace replan::ui {

struct RunConfig {
  std::string plannerId = defaultPlanner().id;
  std::vector<std::pair<std::string, double>> params;  // ParamSpec id -> value; missing = the spec's default
  std::optional<Heuristic> heuristic;                  // unset = default for the grid's connectivity
  TieBreak tieBreak = TieBreak::LargerG;
  int sensorRadius = 1;
  bool knownWorld = true;

  double param(const ParamSpec& spec) const;
  void setParam(const std::string& id, double value);
  SearchOptions searchOptions() const;
  NavigatorOptions navigatorOptions() const;
  friend bool operator==(const RunConfig&, const RunConfig&) = default;
};

enum class Granularity : uint8_t { Expansion, Move };

class RunController {
 public:
  static constexpr size_t kMaxLogLines = 2000;

  explicit RunController(RunConfig config = {});

  const RunConfig& config() const { return config_; }
  void setConfig(const RunConfig& c);  // ends the current run
  const PlannerInfo* info() const { return findPlanner(config_.plannerId); }
  std::string displayName() const;

  // Creates the planner and the navigator; false (and error()) if the planner
  // or the navigator refuses (unknown id, start/goal blocked, ...).
  bool start(const Grid& world, Point start, Point goal);
  void stop();  // back to no run: the editor shows the plain map
  bool active() const { return nav_ != nullptr; }
  bool done() const { return !nav_ || failed_ || nav_->done(); }
  bool failed() const { return failed_; }
  const std::string& error() const { return error_; }
  std::string statusText() const;

  void step(Granularity g);
  // Clears the "updated" highlight (cells touched by the steps since); the app
  // calls it before every step, so a fast run highlights only its last step.
  void beginTick() {
    updated_.clear();
    touch();
  }
  void setNarrate(bool on) { narrate_ = on; }

  // True if blocking p would hit the agent's cell or the goal (refused by the navigator).
  bool wouldRefuse(Point p) const;
  // Changes the run's true world (known world: the planner is told at once).
  void setTrueCell(Point p, bool blocked);
  // The same for a terrain cost (0 = blocked): Navigator::setTrueCost.
  void setTrueCost(Point p, uint8_t cost);
  // The goal moved mid-run: the agent stays, keeps what it knows, and searches
  // anew toward g (a finished run continues). False if the run refuses.
  bool moveGoal(Point g);
  // The start moved mid-run: the agent is put there and its trajectory begins
  // again; D* Lite / LPA* repair, RTAA* / LRTA* keep their learned h, the
  // others search again. False if the run refuses.
  bool relocateAgent(Point s);
  void markWorldChanged() { lastStep_ = StepKind::WorldChanged; hasLastStep_ = true; }

  const Navigator* navigator() const { return nav_.get(); }
  const Planner* planner() const { return planner_.get(); }
  NavigationResult result() const { return nav_ ? nav_->result() : NavigationResult{}; }
  const std::vector<Cell>& updated() const { return updated_; }
  const std::vector<Cell>& plan() const;  // the navigator's remaining plan, cached until the next step
  const std::deque<std::string>& log() const { return log_; }
  void note(std::string line);
  bool hasLastStep() const { return hasLastStep_; }
  StepKind lastStep() const { return lastStep_; }
  const std::vector<float>& expansionsPerSearch() const { return perSearch_; }
  uint64_t stepsTaken() const { return steps_; }
  // Changes whenever what the pane draws from this run may have changed
  // (render::GridScene::revision).
  uint64_t revision() const { return revision_; }

 private:
  void afterStep(uint64_t movesBefore, NavPhase phaseBefore);
  void touch();
  void afterWorldChange();  // after setTrueCell / setTrueCost: the planner's events
  // Runs a navigator call; an exception ends the run with its message.
  template <class F>
  bool guarded(F&& action);
  void narrateEvents(const std::vector<Event>& events);
  std::string cellText(Cell c) const;

  RunConfig config_;
  std::unique_ptr<Planner> planner_;
  std::unique_ptr<Navigator> nav_;
  bool failed_ = false;
  std::string error_;
  bool narrate_ = true;
  std::vector<Cell> updated_;
  mutable std::vector<Cell> plan_;
  mutable bool planDirty_ = true;
  std::deque<std::string> log_;
  std::vector<float> perSearch_;
  StepKind lastStep_ = StepKind::SearchStarted;
  bool hasLastStep_ = false;
  uint64_t steps_ = 0;
  uint64_t revision_ = 0;
};


}  // namespace replan::ui
