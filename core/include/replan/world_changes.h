// Scripted changes of the true world during a navigation run, one per line:
//
//   # comment (also after a change)
//   at 3 block 4,5     when the agent has made 3 moves, cell x=4, y=5 becomes blocked
//   at 10 free 4,5     ... and free again after 10 moves
//   at 12 cost 4,5 7   ... and costs 7 to enter after 12 moves (0 = blocked)
//
// On weighted terrain: `block` is cost 0; `free` makes a blocked cell
// passable at cost 1 and leaves a passable cell's cost as it is (it means
// "passable", as on a plain map); `cost X,Y C` sets the cost exactly (C in
// 0..255, 0 = blocked), so `cost X,Y 1` is the way to clear a costly cell.
//
// STEP is the agent's move count at which the change applies (0 = before the
// first move). Blank lines and CRLF line ends are accepted; anything else is a
// MapError "file:line: reason". Used by `replan-cli render --changes FILE`
// and the GUI.
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "replan/grid.h"
#include "replan/map_io.h"

namespace replan {

class Navigator;

struct WorldChange {
  uint64_t atMove = 0;
  Point cell;
  bool blocked = true;
  int line = 0;  // line number in the file, for messages
  // Set for a `cost` line: the exact cost (then blocked == (*cost == 0)).
  std::optional<uint8_t> cost;
  friend bool operator==(const WorldChange&, const WorldChange&) = default;
};

// At most this many changes per file.
inline constexpr size_t kMaxWorldChanges = 1'000'000;

// Changes in file order. If `grid` is given, cells outside it are errors.
std::vector<WorldChange> readWorldChanges(std::istream& in, const std::string& name, const Grid* grid = nullptr);
std::vector<WorldChange> loadWorldChanges(const std::string& path, const Grid* grid = nullptr);  // MapError on failure
void writeWorldChanges(std::ostream& out, const std::vector<WorldChange>& changes);

struct AppliedChanges {
  size_t applied = 0;                // accepted by Navigator::setTrueCell / setTrueCost
  std::vector<WorldChange> refused;  // e.g. blocking the agent's cell or the goal
};

// Applies, in file order, the changes whose atMove equals `moveCount`. A
// driver calls it exactly once per move count: with navigator.moves() before
// the run and after every move (e.g. after each Navigator::stepMove()).
AppliedChanges applyWorldChanges(Navigator& navigator, const std::vector<WorldChange>& changes, uint64_t moveCount);

// The same for drivers that call it at any rate (after every Navigator::step(),
// every frame): remembers what it applied and applies each change once, as
// soon as the navigator's move count has reached its step.
class WorldChangeScript {
 public:
  WorldChangeScript() = default;
  explicit WorldChangeScript(std::vector<WorldChange> changes);  // keeps file order within a step

  AppliedChanges applyDue(Navigator& navigator);
  bool finished() const { return next_ >= changes_.size(); }
  const std::vector<WorldChange>& changes() const { return changes_; }  // sorted by atMove
  void rewind() { next_ = 0; }

 private:
  std::vector<WorldChange> changes_;
  size_t next_ = 0;
};

}  // namespace replan
