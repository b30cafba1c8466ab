// `replan-cli bench --plot`: the three metrics against grid size, one line per
// planner, drawn offscreen through the project's own ImGui/OSMesa path.
#pragma once

#include <string>
#include <vector>

#include "replan/study.h"

namespace replan::cli {

struct PlotSize {
  int width = 1200;
  int height = 900;
};
class Args;
PlotSize parsePlotSize(const Args& args);  // --plot-size WxH; ArgError if malformed or out of range

// Throws std::runtime_error if the image cannot be written.
void writeBenchPlot(const std::string& path, PlotSize size, const StudyConfig& config,
                    const std::vector<StudyRun>& runs);

}  // namespace replan::cli
