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

RunConfig RunConfig::of(const session::PaneSpec& pane, const NavigatorOptions& navigation) {
  RunConfig c;
  c.plannerId = pane.planner;
  c.heuristic = pane.search.heuristic;
  c.tieBreak = pane.search.tieBreak;
  c.sensorRadius = navigation.sensorRadius;
  c.knownWorld = navigation.knownWorld;
  for (const auto& [id, value] : pane.params()) c.setParam(id, value);
  return c;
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

std::string RunController::startError(const Grid& world) const {
  const PlannerInfo* described = info();
  if (!described) return "unknown planner '" + config_.plannerId + "'";
  if (!described->supports(world.connectivity())) return "needs 8-connected grids (set Moves to 8)";
  return "";
}

void RunController::attach(session::Playback* playback, size_t index) {
  stop();
  playback_ = playback;
  index_ = index;
  error_ = startError(playback->spec().world);
  if (!error_.empty() || playback->failed(index)) {
    note("cannot start " + displayName() + ": " + error());
    return;
  }
  const NavigatorOptions& navigation = playback->spec().navigation;
  note(displayName() + (navigation.knownWorld ? " starts (known world)" : " starts (unknown world, sensor radius " +
                                                                               std::to_string(navigation.sensorRadius) + ")"));
  stepped(0, NavPhase::Planning);
}

bool RunController::start(const Grid& world, Point start, Point goal) {
  stop();
  session::Playback::Observer observer;
  observer.stepped = [this](size_t, uint64_t moves, NavPhase phase) { stepped(moves, phase); };
  observer.failed = [this](size_t) { noteFailure(); };
  auto own = std::make_unique<session::Playback>(
      session::RunSpec::plain(world, start, goal, {config_.paneSpec()}, config_.navigatorOptions()), observer);
  attach(own.get(), 0);
  own_ = std::move(own);
  if (failed()) {  // nothing to show: the editor's map, and the error
    const std::string why = error();
    playback_ = nullptr;
    own_.reset();
    error_ = why;
    return false;
  }
  return true;
}

void RunController::stop() {
  revision_ = session::nextSceneRevision();
  playback_ = nullptr;
  own_.reset();
  error_.clear();
  log_.clear();
  perSearch_.clear();
  hasLastStep_ = false;
}

std::string RunController::statusText() const {
  if (failed()) return "error";
  if (!session()) return "ready";
  return session()->statusText();
}

void RunController::step(Granularity g) {
  if (!own_ || done()) return;
  own_->clearUpdated();
  own_->advance(g == Granularity::Expansion ? session::PlayUnit::Expansion : session::PlayUnit::Move);
}

void RunController::noteFailure() { note("error: " + error()); }

void RunController::countSearches(const std::vector<Event>& events) {
  for (const Event& e : events) {
    if (e.type == EventType::SearchStarted) perSearch_.push_back(0.0f);
    if (e.type == EventType::Expanded && !perSearch_.empty()) perSearch_.back() += 1.0f;
  }
}

void RunController::stepped(uint64_t movesBefore, NavPhase phaseBefore) {
  const session::RunSession* run = session();
  if (!run) return;
  const Navigator& nav = run->navigator();
  const std::vector<Event>& events = run->lastEvents();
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
    else if (run->planner().status() == Status::WorkBound)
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
  return session() ? session()->plan() : none;
}

const std::vector<Cell>& RunController::updated() const {
  static const std::vector<Cell> none;
  return session() ? session()->updated() : none;
}

std::string RunController::cellText(Cell c) const {
  if (!session() || c == kNoCell) return "-";
  const Point p = session()->navigator().trueWorld().point(c);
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
        note("gave up: the work bound of " + std::to_string(session()->planner().stats().expanded) +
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

bool RunController::edit(const session::RunEdit& e) { return playback_ && playback_->edit(index_, e); }

bool RunController::moveGoal(Point g) {
  if (!session() || failed()) return false;
  const Navigator& nav = session()->navigator();
  const NavPhase phase = nav.phase();
  const bool ok = edit({session::RunEdit::Kind::MoveGoal, g});
  if (ok)
    note("goal moved to " + cellText(nav.trueWorld().index(g)) + ": " + displayName() +
         " searches anew from the agent at " + cellText(nav.trueWorld().index(nav.agent())) +
         ", keeping what it has sensed");
  stepped(nav.moves(), phase);
  return ok;
}

bool RunController::relocateAgent(Point s) {
  if (!session() || failed()) return false;
  const Navigator& nav = session()->navigator();
  const NavPhase phase = nav.phase();
  const bool ok = edit({session::RunEdit::Kind::RelocateAgent, s});
  if (ok) {
    const PlannerInfo* info = findPlanner(config_.plannerId);
    const std::string how = info ? info->replanText() : "searches again from there";
    note("agent put on " + cellText(nav.trueWorld().index(s)) + " (a new trajectory): " + displayName() + " " + how);
  }
  stepped(nav.moves(), phase);  // moves restarted at 0: narrated as no move
  return ok;
}

void RunController::setTrueCell(Point p, bool blocked) {
  if (!session() || failed()) return;
  edit({session::RunEdit::Kind::Block, p, blocked});
  markWorldChanged();
  countSearches(session()->lastEvents());
}

void RunController::setTrueCost(Point p, uint8_t cost) {
  if (!session() || failed()) return;
  edit({session::RunEdit::Kind::Cost, p, false, cost});
  markWorldChanged();
  countSearches(session()->lastEvents());
}

}  // namespace replan::ui
