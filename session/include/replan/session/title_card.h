// What a lesson's title card says: the GUI shows it when a lesson opens
// (Space starts the lesson) and `replan-cli render --lesson` holds it as the
// first frames; render::drawTitleCard draws it over the panes.
#pragma once

#include <string>
#include <vector>

#include "replan/session/playback.h"

namespace replan::session {

struct TitleCard {
  std::string title;               // the lesson's title, or its file's name
  std::vector<std::string> lines;  // the map, how the agent navigates, one line per pane
  std::string caption;             // the first caption, live values filled
  std::string hint;                // what starts the lesson ("" in exports)
};

// "1 RTAA* (lookahead 1)": the pane's number, the planner and its parameters.
std::string paneLabel(const RunSpec& spec, size_t pane);
TitleCard titleCardOf(const Playback& playback);

}  // namespace replan::session
