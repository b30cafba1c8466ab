// Lesson texts several tests play: an open room's map_ascii, and a lesson
// with a pause and a change at the same move in either order.
#pragma once

#include <string>

namespace lesson_text {

// "map_ascii = '''" and `height` rows of `width` free cells.
inline std::string openRoom(int width, int height) {
  std::string s = "map_ascii = '''\n";
  for (int y = 0; y < height; ++y) s += std::string(static_cast<size_t>(width), '.') + "\n";
  return s + "'''\n";
}

// A 15x9 room, the agent from (1,4) to (13,4), `panes` ([[pane]] tables),
// and at move 2 a pause and a wall on column 8 (rows 2, 3, 5, 6: not across
// the agents' row), the pause first in the file or the change.
inline std::string pauseAndChange(bool pauseFirst, const std::string& panes, const std::string& world) {
  const std::string pause = "[[pause]]\nat_move = 2\ntext = \"P\"\n";
  const std::string change = "[[change]]\nat_move = 2\ndo = [\"block 8,2\", \"block 8,3\", \"block 8,5\", \"block 8,6\"]\n";
  return openRoom(15, 9) + "start = [1, 4]\ngoal = [13, 4]\nworld = \"" + world + "\"\nconnectivity = 4\n" + panes +
         (pauseFirst ? pause + change : change + pause);
}

inline const std::string kThreePanes =
    "[[pane]]\nplanner = \"forward-astar\"\n[[pane]]\nplanner = \"mpgaa-star\"\n[[pane]]\nplanner = \"dstar-lite\"\n";

}  // namespace lesson_text
