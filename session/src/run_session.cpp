#include "replan/session/run_session.h"

#include <stdexcept>
#include <utility>

namespace replan::session {

// Scope of one call that changes the run. The outermost clears the events of
// the call before; every one, also when the call throws, collects the
// planner's new events and invalidates the plan and the scene's revision.
class RunSession::Change {
 public:
  explicit Change(RunSession& s) : s_(s) {
    if (s_.depth_++ == 0) s_.events_.clear();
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

RunSession::RunSession(const PlannerInfo& info, const Grid& world, Point start, Point goal, SearchOptions search,
                       NavigatorOptions options, std::vector<WorldChange> changes, RunMode mode)
    : info_(info), mode_(mode), planner_(info.make()), script_(std::move(changes)), updated_(world.cellCount()) {
  if (!planner_) throw std::invalid_argument("planner " + info.id + " cannot be created");
  if (!info.supports(world.connectivity())) throw std::invalid_argument(info.name + " needs 8-connected grids");
  planner_->setRecordEvents(true);
  options.keepPlanWhileReplanning = true;  // drawn dimmed while the planner repairs
  if (mode_ == RunMode::Search) options.knownWorld = true;
  nav_ = std::make_unique<Navigator>(world, start, goal, *planner_, search, options);
  Change change(*this);
  applyDueChanges();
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
    case StepSize::ToEnd:
      while (!done()) {  // move by move: the script's changes land at their move
        nav_->stepMove();
        afterWork();
      }
      break;
  }
}

// The same stops as Navigator::stepExpansion / stepMove, one unit at a time.
void RunSession::unitsUntil(StepSize size) {
  const uint64_t expanded = nav_->result().expanded, moves = nav_->moves();
  auto stop = [&] {
    if (done()) return true;
    if (size == StepSize::ToEnd) return false;
    if (nav_->moves() != moves) return true;
    return size == StepSize::Expansion && nav_->result().expanded != expanded;
  };
  do {
    nav_->step();
    afterWork();
  } while (!stop());
}

void RunSession::afterWork() {
  // The step's cells first, then the changes' cells and the events they
  // cause: the order an edit after the step (the GUI's painting) gives.
  collectEvents();
  applyDueChanges();
  collectEvents();
  if (hook_) hook_(*this);
}

void RunSession::applyDueChanges() {
  const std::vector<WorldChange>& all = script_.changes();  // sorted by atMove
  if (nextChange_ >= all.size() || all[nextChange_].atMove > nav_->moves()) return;
  // The cells as they were, to highlight those the due changes really change.
  const Grid& world = nav_->trueWorld();
  std::vector<std::pair<Cell, uint8_t>> before;
  for (; nextChange_ < all.size() && all[nextChange_].atMove <= nav_->moves(); ++nextChange_)
    if (world.inBounds(all[nextChange_].cell)) {
      const Cell c = world.index(all[nextChange_].cell);
      before.emplace_back(c, world.cost(c));
    }
  const AppliedChanges applied = script_.applyDue(*nav_);
  refused_.insert(refused_.end(), applied.refused.begin(), applied.refused.end());
  for (const auto& [c, cost] : before)
    if (world.cost(c) != cost) updated_.add(c);
}

void RunSession::collectEvents() {
  const size_t from = events_.size();
  std::vector<Event> fresh = planner_->takeEvents();
  events_.insert(events_.end(), fresh.begin(), fresh.end());
  for (size_t i = from; i < events_.size(); ++i)
    if (eventChangesCell(events_[i].type)) updated_.add(events_[i].cell);
}

bool RunSession::setTrueCell(Point p, bool blocked) {
  Change change(*this);
  const Grid& world = nav_->trueWorld();
  const uint8_t before = world.inBounds(p) ? world.cost(p) : 0;
  const bool ok = nav_->setTrueCell(p, blocked);
  if (ok && world.inBounds(p) && world.cost(p) != before) updated_.add(world.index(p));
  return ok;
}

bool RunSession::setTrueCost(Point p, uint8_t cost) {
  Change change(*this);
  const Grid& world = nav_->trueWorld();
  const uint8_t before = world.inBounds(p) ? world.cost(p) : 0;
  const bool ok = nav_->setTrueCost(p, cost);
  if (ok && world.inBounds(p) && world.cost(p) != before) updated_.add(world.index(p));
  return ok;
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
