// One pane of the GUI: the options the panels set (RunConfig), the pane's
// run (pane `i` of a session::Playback, the driver the exporter uses:
// stepping, the timeline, edits, counters, highlighted cells, the scene), and
// what only the panels show: a narration of the events, the last step's kind
// (pseudo-code line), the expansions of every search, and a planner error
// ending the run. The scheduler attaches every pane to its playback; a
// controller on its own (start/step) plays a one-pane playback of its own.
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
#include "replan/session/playback.h"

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
  // The pane of a run spec these options make, and back.
  session::PaneSpec paneSpec() const { return {plannerId, searchOptions()}; }
  static RunConfig of(const session::PaneSpec& pane, const NavigatorOptions& navigation);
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

  // Why these options cannot run on `world` ("unknown planner 'x'", "needs
  // 8-connected grids ..."), or "".
  std::string startError(const Grid& world) const;
  // Shows pane `index` of `playback` (the scheduler's, which outlives the
  // attachment); a pane that cannot run is failed() with error().
  void attach(session::Playback* playback, size_t index);
  // On its own: a one-pane playback of these options on `world` (the
  // scheduler's runs go through attach). False and error() if it cannot start.
  bool start(const Grid& world, Point start, Point goal);
  void stop();  // back to no run: the editor shows the plain map
  bool active() const { return session() != nullptr; }
  bool done() const { return !session() || failed() || session()->done(); }
  bool failed() const { return !error_.empty() || (playback_ && playback_->failed(index_)); }
  const std::string& error() const { return error_.empty() && playback_ ? playback_->error(index_) : error_; }
  std::string statusText() const;

  // On its own: one step of its playback (by expansion or agent move).
  void step(Granularity g);
  // The playback made a step of this pane (Playback::Observer::stepped), or
  // its planner failed: the narration, the search counts, the step's line.
  void stepped(uint64_t movesBefore, NavPhase phaseBefore);
  void noteFailure();
  void setNarrate(bool on) { narrate_ = on; }

  // True if blocking p would hit the agent's cell or the goal (refused by the navigator).
  bool wouldRefuse(Point p) const { return session() && session()->wouldRefuse(p); }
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

  // The run; nullptr before start() / attach(), after stop() and when it could not start.
  const session::RunSession* session() const { return playback_ ? playback_->session(index_) : nullptr; }
  const Navigator* navigator() const { return session() ? &session()->navigator() : nullptr; }
  const Planner* planner() const { return session() ? &session()->planner() : nullptr; }
  NavigationResult result() const { return session() ? session()->navigator().result() : NavigationResult{}; }
  const std::vector<Cell>& updated() const;
  const std::vector<Cell>& plan() const;  // the navigator's remaining plan, cached until the next step
  const std::deque<std::string>& log() const { return log_; }
  void note(std::string line);
  bool hasLastStep() const { return hasLastStep_; }
  StepKind lastStep() const { return lastStep_; }
  const std::vector<float>& expansionsPerSearch() const { return perSearch_; }
  // Expansion steps this pane's run made (Playback::paneSteps).
  uint64_t stepsTaken() const { return playback_ ? playback_->paneSteps(index_) : 0; }
  // Changes whenever what the pane draws from this run may have changed
  // (session::GridScene::revision).
  uint64_t revision() const { return session() ? session()->revision() : revision_; }

 private:
  void countSearches(const std::vector<Event>& events);
  // Applies an edit through the playback (logged at its step); false if the run refused it.
  bool edit(const session::RunEdit& e);
  void narrateEvents(const std::vector<Event>& events);
  std::string cellText(Cell c) const;

  RunConfig config_;
  session::Playback* playback_ = nullptr;    // the scheduler's, or own_
  size_t index_ = 0;                         // this pane in it
  std::unique_ptr<session::Playback> own_;  // start() on its own
  std::string error_;                       // why it could not start
  bool narrate_ = true;
  std::deque<std::string> log_;
  std::vector<float> perSearch_;
  StepKind lastStep_ = StepKind::SearchStarted;
  bool hasLastStep_ = false;
  uint64_t revision_ = 0;  // while there is no session
};


}  // namespace replan::ui
