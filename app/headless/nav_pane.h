// One pane of an exported run: a planner driven by a Navigator over its own
// copy of the world, with its scripted world changes, turned into the
// render::GridScene of each frame. Used by `replan-cli render` and the tests.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "replan/navigator.h"
#include "replan/registry.h"
#include "replan/render/draw.h"
#include "replan/world_changes.h"

namespace replan::headless {

class NavPane {
 public:
  // Throws std::invalid_argument (bad start/goal) like Navigator.
  NavPane(const PlannerInfo& info, const Grid& world, Point start, Point goal, SearchOptions search,
          NavigatorOptions options, std::vector<WorldChange> changes = {});
  NavPane(const NavPane&) = delete;
  NavPane& operator=(const NavPane&) = delete;

  // One expansion or one move (Navigator::stepExpansion), then the world
  // changes that became due. No-op when done.
  void step();
  bool done() const { return nav_->done(); }

  // The scene of the current state; valid until the next step(). The cells
  // touched since the last clearUpdated() are highlighted.
  render::GridScene scene();
  void clearUpdated();

  Navigator& navigator() { return *nav_; }
  const Planner& planner() const { return *planner_; }
  const PlannerInfo& info() const { return info_; }
  // Changes refused so far (blocking the agent's cell or the goal).
  const std::vector<WorldChange>& refused() const { return refused_; }

 private:
  void applyDueChanges();
  void collectEvents();

  const PlannerInfo& info_;
  std::unique_ptr<Planner> planner_;
  std::unique_ptr<Navigator> nav_;
  WorldChangeScript script_;
  size_t nextChange_ = 0;  // script_.changes()[nextChange_..] not yet applied
  std::vector<WorldChange> refused_;
  std::vector<Cell> plan_;
  std::vector<Cell> updated_;
  std::vector<uint8_t> isUpdated_;
};

}  // namespace replan::headless
