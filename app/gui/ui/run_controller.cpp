#include "run_controller.h"

#include <cstdio>
#include <exception>

#include "replan/session/scene.h"

namespace replan::ui {

double RunConfig::param(const ParamSpec& spec) const {
  for (const auto& [id, v] : params)
    if (id == spec.id) return v;
  return spec.defaultValue;
}

void RunConfig::setParam(const std::string& id, double value) {
  for (auto& [pid, v] : params)
    if (pid == id) {
      v = value;
      return;
    }
  params.emplace_back(id, value);
}

SearchOptions RunConfig::searchOptions() const {
  SearchOptions o;
  o.heuristic = heuristic;
  o.tieBreak = tieBreak;
  if (const PlannerInfo* info = findPlanner(plannerId))
    for (const ParamSpec& spec : info->params) spec.set(o, param(spec));
  return o;
}

NavigatorOptions RunConfig::navigatorOptions() const {
  NavigatorOptions o;
  o.sensorRadius = sensorRadius;
  o.knownWorld = knownWorld;
  o.keepPlanWhileReplanning = true;  // drawn dimmed while the planner repairs
  return o;
}

RunController::RunController(RunConfig config) : config_(std::move(config)) {}

void RunController::setConfig(const RunConfig& c) {
  if (c == config_) return;
  stop();
  config_ = c;
}

std::string RunController::displayName() const {
  const PlannerInfo* i = info();
  return i ? i->name : config_.plannerId;
}

bool RunController::start(const Grid& world, Point start, Point goal) {
  return this->start(world, start, goal, config_.searchOptions(), config_.navigatorOptions(), {});
}

bool RunController::start(const Grid& world, Point start, Point goal, const SearchOptions& search,
                          const NavigatorOptions& navigation, std::vector<WorldChange> changes) {
  stop();
  try {
    const PlannerInfo* described = info();
    if (!described) throw std::invalid_argument("unknown planner '" + config_.plannerId + "'");
    if (!described->supports(world.connectivity()))
      throw std::invalid_argument("needs 8-connected grids (set Moves to 8)");
    session_ = std::make_unique<session::RunSession>(*described, world, start, goal, search, navigation,
                                                    std::move(changes));
  } catch (const std::exception& e) {
    session_.reset();
    error_ = e.what();
    failed_ = true;
    note("cannot start " + displayName() + ": " + error_);
    return false;
  }
  note(displayName() + (navigation.knownWorld ? " starts (known world)" : " starts (unknown world, sensor radius " +
                                                                               std::to_string(navigation.sensorRadius) + ")"));
  afterStep(0, NavPhase::Planning);
  return true;
}

template <class F>
bool RunController::guarded(F&& action) {
  try {
    return action();
  } catch (const std::exception& e) {  // a planner bug must not take the editor down: show it, end the run
    failed_ = true;
    error_ = e.what();
    note("error: " + error_);
    return false;
  }
}

void RunController::stop() {
  revision_ = session::nextSceneRevision();
  session_.reset();
  failed_ = false;
  error_.clear();
  log_.clear();
  perSearch_.clear();
  hasLastStep_ = false;
  steps_ = 0;
}

std::string RunController::statusText() const {
  if (failed_) return "error";
  if (!session_) return "ready";
  return session_->statusText();
}

void RunController::step(Granularity g) {
  if (done()) return;
  const uint64_t moves = session_->navigator().moves();
  const NavPhase phase = session_->navigator().phase();
  guarded([&] {
    session_->step(g == Granularity::Expansion ? session::StepSize::Expansion : session::StepSize::Move);
    return true;
  });
  ++steps_;
  afterStep(moves, phase);
}

void RunController::countSearches(const std::vector<Event>& events) {
  for (const Event& e : events) {
    if (e.type == EventType::SearchStarted) perSearch_.push_back(0.0f);
    if (e.type == EventType::Expanded && !perSearch_.empty()) perSearch_.back() += 1.0f;
  }
}

void RunController::afterStep(uint64_t movesBefore, NavPhase phaseBefore) {
  if (!session_) return;
  const Navigator& nav = session_->navigator();
  const std::vector<Event>& events = session_->lastEvents();
  countSearches(events);
  if (!events.empty()) {
    // The line to highlight: the step's last event other than the Generated
    // ones that trail every expansion (those only when nothing else happened).
    lastStep_ = stepKindOf(events.back().type);
    for (auto it = events.rbegin(); it != events.rend(); ++it)
      if (it->type != EventType::Generated) {
        lastStep_ = stepKindOf(it->type);
        break;
      }
    hasLastStep_ = true;
  }
  if (narrate_) narrateEvents(events);
  if (nav.moves() > movesBefore) {
    lastStep_ = StepKind::Moved;
    hasLastStep_ = true;
    if (narrate_) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "agent moves to %s (move %llu, cost so far %s)",
                    cellText(nav.trueWorld().index(nav.agent())).c_str(),
                    static_cast<unsigned long long>(nav.moves()), session::formatValue(nav.result().cost).c_str());
      note(buf);
    }
  }
  if (nav.phase() != phaseBefore && nav.done()) {
    const NavigationResult r = nav.result();
    char buf[200];
    if (nav.phase() == NavPhase::Reached)
      std::snprintf(buf, sizeof buf, "goal reached: %llu moves, cost %s, %llu expansions in %llu searches",
                    static_cast<unsigned long long>(r.moves), session::formatValue(r.cost).c_str(),
                    static_cast<unsigned long long>(r.expanded), static_cast<unsigned long long>(r.searches));
    else if (nav.phase() == NavPhase::Unreachable)
      std::snprintf(buf, sizeof buf, "the goal is unreachable: %llu moves made", static_cast<unsigned long long>(r.moves));
    else if (session_->planner().status() == Status::WorkBound)
      std::snprintf(buf, sizeof buf, "gave up: the search hit its work bound (max expansions %llu) after %llu moves",
                    static_cast<unsigned long long>(config_.searchOptions().maxExpansions),
                    static_cast<unsigned long long>(r.moves));
    else
      std::snprintf(buf, sizeof buf, "gave up after %llu moves", static_cast<unsigned long long>(r.moves));
    note(buf);
  }
}

const std::vector<Cell>& RunController::plan() const {
  static const std::vector<Cell> none;
  return session_ ? session_->plan() : none;
}

const std::vector<Cell>& RunController::updated() const {
  static const std::vector<Cell> none;
  return session_ ? session_->updated() : none;
}

std::string RunController::cellText(Cell c) const {
  if (!session_ || c == kNoCell) return "-";
  const Point p = session_->navigator().trueWorld().point(c);
  return "(" + std::to_string(p.x) + "," + std::to_string(p.y) + ")";
}

void RunController::narrateEvents(const std::vector<Event>& events) {
  // An expansion and the Generated events that follow it form one sentence.
  std::string pending;
  int generated = 0, scanned = 0;
  size_t raised = 0;
  Event lastRaise{};
  auto flush = [&] {
    if (!pending.empty()) {
      if (scanned > 0) pending += "; jumps scanned " + std::to_string(scanned) + (scanned == 1 ? " cell" : " cells");
      if (generated > 0) pending += "; " + std::to_string(generated) + (generated == 1 ? " neighbour" : " neighbours") + " updated";
      note(pending);
      pending.clear();
    }
    generated = 0;
    scanned = 0;
    if (raised > 0) {
      note("h raised on " + std::to_string(raised) + (raised == 1 ? " cell" : " cells") + " (e.g. " +
           cellText(lastRaise.cell) + " to h=" + session::formatValue(lastRaise.h) + ")");
      raised = 0;
    }
  };
  for (const Event& e : events) {
    switch (e.type) {
      case EventType::Generated:
        if (!pending.empty()) ++generated;
        else note("open " + cellText(e.cell) + ": g=" + session::formatValue(e.g) + ", h=" + session::formatValue(e.h));
        break;
      case EventType::HeuristicUpdated:
        if (!pending.empty()) flush();
        ++raised;
        lastRaise = e;
        break;
      case EventType::Expanded:
        flush();
        pending = "expand " + cellText(e.cell) + ": g=" + session::formatValue(e.g) + ", h=" + session::formatValue(e.h) +
                  ", f=" + session::formatValue(e.g + e.h);
        break;
      case EventType::SearchStarted:
        flush();
        note("search #" + std::to_string(perSearch_.size()) + " starts at " + cellText(e.cell));
        break;
      case EventType::PathFound:
        flush();
        // The event carries the cost: by the time the log is written the
        // planner may have started its next repair.
        note("path found to " + cellText(e.cell) + ": cost " + session::formatValue(e.g));
        break;
      case EventType::NoPath:
        flush();
        note("no path: the goal is unreachable on the known map");
        break;
      case EventType::Scanned:
        ++scanned;
        break;
      case EventType::FrontiersMet:
        flush();
        note("the frontiers meet at " + cellText(e.cell) + ": a path of cost " + session::formatValue(e.g));
        break;
      case EventType::IterationStarted:
        flush();
        note("new iteration: depth-first search up to f = " + session::formatValue(e.g));
        break;
      case EventType::SolutionImproved:
        flush();
        note("solution of cost " + session::formatValue(e.g) + " (at most " + session::formatValue(e.h) +
             " x optimal)");
        break;
      case EventType::WorkBoundReached:
        flush();
        note("gave up: the work bound of " + std::to_string(session_->planner().stats().expanded) +
             " expansions is spent");
        break;
    }
  }
  flush();
}

void RunController::note(std::string line) {
  log_.push_back(std::move(line));
  while (log_.size() > kMaxLogLines) log_.pop_front();
}

bool RunController::moveGoal(Point g) {
  if (!session_ || failed_) return false;
  const Navigator& nav = session_->navigator();
  const NavPhase phase = nav.phase();
  const bool ok = guarded([&] { return session_->moveGoal(g); });
  if (ok)
    note("goal moved to " + cellText(nav.trueWorld().index(g)) + ": " + displayName() +
         " searches anew from the agent at " + cellText(nav.trueWorld().index(nav.agent())) +
         ", keeping what it has sensed");
  afterStep(nav.moves(), phase);
  return ok;
}

bool RunController::relocateAgent(Point s) {
  if (!session_ || failed_) return false;
  const Navigator& nav = session_->navigator();
  const NavPhase phase = nav.phase();
  const bool ok = guarded([&] { return session_->relocateAgent(s); });
  if (ok) {
    const PlannerInfo* info = findPlanner(config_.plannerId);
    const std::string how = info ? info->replanText() : "searches again from there";
    note("agent put on " + cellText(nav.trueWorld().index(s)) + " (a new trajectory): " + displayName() + " " + how);
  }
  afterStep(nav.moves(), phase);  // moves restarted at 0: narrated as no move
  return ok;
}

void RunController::setTrueCell(Point p, bool blocked) {
  if (!session_) return;
  guarded([&] { return session_->setTrueCell(p, blocked); });
  markWorldChanged();
  countSearches(session_->lastEvents());
}

void RunController::setTrueCost(Point p, uint8_t cost) {
  if (!session_) return;
  guarded([&] { return session_->setTrueCost(p, cost); });
  markWorldChanged();
  countSearches(session_->lastEvents());
}

}  // namespace replan::ui
