#include "replan/session/run_session.h"

#include <stdexcept>
#include <utility>

namespace replan::session {

// Scope of one call that changes the run. The outermost clears the events of
// the call before; every one, also when the call throws, collects the
// planner's new events and invalidates the plan and the scene's revision.
class RunSession::Change {
 public:
  static constexpr bool kKeepEvents = true;  // the events join those of the call before
  explicit Change(RunSession& s, bool keepEvents = false) : s_(s) {
    if (s_.depth_++ == 0 && !keepEvents) s_.events_.clear();
  }
  ~Change() {
    --s_.depth_;
    s_.collectEvents();
    s_.planDirty_ = true;
    s_.touch();
  }
  Change(const Change&) = delete;
  Change& operator=(const Change&) = delete;

 private:
  RunSession& s_;
};

namespace {

const PlannerInfo& plannerOf(const RunSpec& spec, size_t pane) {
  if (pane >= spec.panes.size()) throw std::invalid_argument("the run has no pane " + std::to_string(pane + 1));
  const std::string& id = spec.panes[pane].planner;
  const PlannerInfo* info = findPlanner(id);
  if (!info) throw std::invalid_argument("unknown planner '" + id + "'");
  return *info;
}

}  // namespace

RunSession::RunSession(const RunSpec& spec, size_t pane, RunMode mode)
    : info_(plannerOf(spec, pane)), mode_(mode), planner_(info_.make()), updated_(spec.world.cellCount()) {
  if (!planner_) throw std::invalid_argument("planner " + info_.id + " cannot be created");
  if (!info_.supports(spec.world.connectivity())) throw std::invalid_argument(info_.name + " needs 8-connected grids");
  planner_->setRecordEvents(true);
  NavigatorOptions options = spec.navigation;
  options.keepPlanWhileReplanning = true;  // drawn dimmed while the planner repairs
  if (mode_ == RunMode::Search) options.knownWorld = true;
  nav_ = std::make_unique<Navigator>(spec.world, spec.start, spec.goal, *planner_, spec.panes[pane].search, options);
  Change change(*this);
}

RunSession::~RunSession() = default;

void RunSession::step(StepSize size) {
  if (done()) return;
  Change change(*this);
  if (hook_ || mode_ == RunMode::Search) {  // Search: a whole-search step would go on to move
    unitsUntil(size);
    return;
  }
  switch (size) {
    case StepSize::Expansion:
      nav_->stepExpansion();
      afterWork();
      break;
    case StepSize::Move:
      nav_->stepMove();
      afterWork();
      break;
    case StepSize::Search:
      unitsUntil(size);
      break;
    case StepSize::ToEnd:
      nav_->run();
      afterWork();
      break;
  }
}

// The same stops as Navigator::stepExpansion / stepMove, one unit at a time.
void RunSession::unitsUntil(StepSize size) {
  const uint64_t expanded = nav_->result().expanded, moves = nav_->moves();
  bool planning = nav_->phase() == NavPhase::Planning;
  auto stop = [&] {
    if (done()) return true;
    if (size == StepSize::ToEnd) return false;
    if (size == StepSize::Search) {  // a search ended: planning before this unit, not after it
      const bool ended = planning && nav_->phase() != NavPhase::Planning;
      planning = nav_->phase() == NavPhase::Planning;
      return ended;
    }
    if (nav_->moves() != moves) return true;
    return size == StepSize::Expansion && nav_->result().expanded != expanded;
  };
  do {
    nav_->step();
    afterWork();
  } while (!stop());
}

void RunSession::afterWork() {
  collectEvents();
  if (hook_) hook_(*this);
}

void RunSession::collectEvents() {
  const size_t from = events_.size();
  std::vector<Event> fresh = planner_->takeEvents();
  events_.insert(events_.end(), fresh.begin(), fresh.end());
  for (size_t i = from; i < events_.size(); ++i)
    if (eventChangesCell(events_[i].type)) updated_.add(events_[i].cell);
}

bool RunSession::setCost(Point p, const std::optional<uint8_t>& cost, bool blocked) {
  const Grid& world = nav_->trueWorld();
  const uint8_t before = world.inBounds(p) ? world.cost(p) : 0;
  const bool ok = cost ? nav_->setTrueCost(p, *cost) : nav_->setTrueCell(p, blocked);
  if (ok && world.inBounds(p) && world.cost(p) != before) updated_.add(world.index(p));
  return ok;
}

bool RunSession::setTrueCell(Point p, bool blocked) {
  Change change(*this);
  return setCost(p, std::nullopt, blocked);
}

bool RunSession::setTrueCost(Point p, uint8_t cost) {
  Change change(*this);
  return setCost(p, cost, cost == 0);
}

std::vector<WorldChange> RunSession::applyChanges(const std::vector<WorldChange>& changes) {
  Change change(*this, Change::kKeepEvents);
  std::vector<WorldChange> refused;
  for (const WorldChange& c : changes)
    if (!setCost(c.cell, c.cost, c.blocked)) refused.push_back(c);
  refused_.insert(refused_.end(), refused.begin(), refused.end());
  return refused;
}

bool RunSession::moveGoal(Point g) {
  Change change(*this);
  return nav_->setGoal(g);
}

bool RunSession::relocateAgent(Point s) {
  Change change(*this);
  return nav_->relocateAgent(s);
}

RunCounters RunSession::counters() const {
  const NavigationResult r = nav_->result();
  RunCounters c{r.expanded, r.searches, r.moves, r.cost, r.planningMillis};
  if (mode_ == RunMode::Search) {
    const double cost = done() ? planner_->pathCost() : kInf;
    c.cost = cost < kInf ? cost : 0.0;
  }
  return c;
}

void RunSession::clearUpdated() {
  if (updated_.cells().empty()) return;
  updated_.clear();
  touch();
}

std::string RunSession::statusText() const {
  std::string s = !nav_->previousPlan().empty()    ? std::string("repairing")
                  : mode_ == RunMode::Navigate     ? std::string(phaseName(nav_->phase()))
                  : nav_->phase() == NavPhase::Planning ? std::string("searching")
                                                   : std::string(statusName(planner_->status()));
  if (const std::string live = planner_->liveText(); !live.empty()) s += ", " + live;
  return s;
}

const std::vector<Cell>& RunSession::plan() const {
  if (planDirty_) {
    plan_ = nav_->plan();
    planDirty_ = false;
  }
  return plan_;
}

GridScene RunSession::scene() const {
  const Navigator& nav = *nav_;
  GridScene s;
  s.world = &nav.trueWorld();
  s.belief = &nav.belief();
  if (!nav.options().knownWorld) s.sensedMask = nav.sensedMask();
  s.planner = planner_.get();
  s.start = nav.start();
  s.goal = nav.goal();
  if (mode_ == RunMode::Navigate) {
    s.agent = nav.agent();
    s.trail = nav.trail();
  }
  s.plan = plan();
  s.previousPlan = nav.previousPlan();
  s.updated = updated_.cells();
  s.revision = revision_;
  s.title = info_.name;
  const RunCounters c = counters();
  s.counters = Counters{c.expansions, c.searches, c.moves, c.cost};
  s.status = statusText();
  return s;
}

void RunSession::touch() { revision_ = nextSceneRevision(); }

}  // namespace replan::session
