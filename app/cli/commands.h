// replan-cli subcommands, one file each (cmd_<name>.cpp). Each returns the
// process exit code: 0 success, 2 bad input (message already on stderr).
#pragma once

#include <string>
#include <vector>

#include "bench_plot.h"
#include "replan/study.h"

namespace replan::cli {
int cmdPlanners(int argc, char** argv);
int cmdSolve(int argc, char** argv);
int cmdNavigate(int argc, char** argv);
int cmdLesson(int argc, char** argv);
int cmdPaintTerrain(int argc, char** argv);

// Draws `bench --plot` (writeBenchPlot in replan-cli-render). Null in
// replan-cli: a bench with --plot is then handed over to replan-cli-render
// as a whole (handover.h) once the options parse, before any value is checked.
using PlotWriter = void (*)(const std::string& path, PlotSize size, const StudyConfig& config,
                            const std::vector<StudyRun>& runs);
int cmdBench(int argc, char** argv, PlotWriter drawPlot);

// gl/cmd_render.cpp, in replan-cli-render only.
int cmdRender(int argc, char** argv);
}  // namespace replan::cli
