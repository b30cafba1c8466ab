// One planner run in the GUI: the options the panels set (RunConfig), the
// run itself (a session::RunSession, the same the exporter uses: stepping,
// edits, counters, highlighted cells, the pane's scene), and what only the
// panels show: a narration of the events, the last step's kind (pseudo-code
// line), the expansions of every search, and a planner error ending the run.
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
#include "replan/session/run_session.h"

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
  // The same with options and scripted changes given (a lesson's pane: its
  // options are more than RunConfig holds); config() only names the planner.
  bool start(const Grid& world, Point start, Point goal, const SearchOptions& search,
             const NavigatorOptions& navigation, std::vector<WorldChange> changes);
  void stop();  // back to no run: the editor shows the plain map
  bool active() const { return session_ != nullptr; }
  bool done() const { return !session_ || failed_ || session_->done(); }
  bool failed() const { return failed_; }
  const std::string& error() const { return error_; }
  std::string statusText() const;

  void step(Granularity g);
  // Clears the "updated" highlight (cells touched by the steps since); the app
  // calls it before every step, so a fast run highlights only its last step.
  void beginTick() {
    if (session_) session_->clearUpdated();
  }
  void setNarrate(bool on) { narrate_ = on; }

  // True if blocking p would hit the agent's cell or the goal (refused by the navigator).
  bool wouldRefuse(Point p) const { return session_ && session_->wouldRefuse(p); }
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

  // The run; nullptr before start() and after stop() or a failed start.
  const session::RunSession* session() const { return session_.get(); }
  // For the lesson player, which applies a lesson's changes through the session.
  session::RunSession* lessonSession() { return session_.get(); }
  const Navigator* navigator() const { return session_ ? &session_->navigator() : nullptr; }
  const Planner* planner() const { return session_ ? &session_->planner() : nullptr; }
  NavigationResult result() const { return session_ ? session_->navigator().result() : NavigationResult{}; }
  const std::vector<Cell>& updated() const;
  const std::vector<Cell>& plan() const;  // the navigator's remaining plan, cached until the next step
  const std::deque<std::string>& log() const { return log_; }
  void note(std::string line);
  bool hasLastStep() const { return hasLastStep_; }
  StepKind lastStep() const { return lastStep_; }
  const std::vector<float>& expansionsPerSearch() const { return perSearch_; }
  uint64_t stepsTaken() const { return steps_; }
  // Changes whenever what the pane draws from this run may have changed
  // (session::GridScene::revision).
  uint64_t revision() const { return session_ ? session_->revision() : revision_; }

 private:
  void afterStep(uint64_t movesBefore, NavPhase phaseBefore);
  void countSearches(const std::vector<Event>& events);
  // Runs a session call; an exception ends the run with its message.
  template <class F>
  bool guarded(F&& action);
  void narrateEvents(const std::vector<Event>& events);
  std::string cellText(Cell c) const;

  RunConfig config_;
  std::unique_ptr<session::RunSession> session_;
  bool failed_ = false;
  std::string error_;
  bool narrate_ = true;
  std::deque<std::string> log_;
  std::vector<float> perSearch_;
  StepKind lastStep_ = StepKind::SearchStarted;
  bool hasLastStep_ = false;
  uint64_t steps_ = 0;
  uint64_t revision_ = 0;  // while there is no session
};


}  // namespace replan::ui
