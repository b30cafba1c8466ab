// Options shared by the subcommands that run planners (solve, navigate,
// bench, ...): declare them on an Args, then turn the parsed values into
// core types. Every bad value is an ArgError (exit 2).
#pragma once

#include <string>

#include "args.h"
#include "replan/grid.h"
#include "replan/planner.h"
#include "replan/registry.h"

namespace replan::cli {

// --connectivity 4|8 (default 8).
void addConnectivityOption(Args& args);
Connectivity connectivityOf(const Args& args);

// --heuristic NAME, --tie-break larger-g|smaller-g, --order ULDR, and one option per planner parameter of the registry
// (today --lookahead N), named by ParamSpec::id.
void addSearchOptions(Args& args, const std::string& defaultTieBreak = "larger-g");
// The search options for `planner` from those values. strict: a parameter
// option the planner does not have is an error (for one planner); otherwise
// it is ignored (for commands running several planners).
SearchOptions searchOptionsOf(const Args& args, const PlannerInfo& planner, bool strict = true);

// The same options for a study of several planners: each parameter given is
// set for every planner that has it (e.g. --lookahead for rtaa and lrta).
SearchOptions studySearchOptionsOf(const Args& args);

// The registry entry for an id; ArgError listing the valid ids otherwise.
const PlannerInfo& plannerById(const std::string& id);

// ArgError unless the planner runs on grids of that connectivity, e.g.
// "jps needs 8-connected grids (--connectivity 8)".
void requireConnectivity(const PlannerInfo& planner, Connectivity connectivity);

// --costs FILE: a terrain costs file for --map ("LETTER COST" lines).
void addCostsOption(Args& args);
// The grid of --map, its letters' costs from --costs when given (MapError on a bad file).
Grid loadMapOf(const Args& args, Connectivity connectivity);

}  // namespace replan::cli
