#include "load.h"

#include "replan/map_io.h"

#include <cmath>
#include <set>

#include "replan/heuristic.h"

namespace replan::cli {

namespace {
constexpr Heuristic kHeuristics[] = {Heuristic::Manhattan, Heuristic::Octile, Heuristic::Euclidean,
                                     Heuristic::Chebyshev, Heuristic::Zero};

std::vector<std::string> heuristicNames() {
  std::vector<std::string> out;
  for (Heuristic h : kHeuristics) out.emplace_back(heuristicName(h));
  return out;
}
}  // namespace

void addConnectivityOption(Args& args) {
  args.optional("connectivity", "4|8", "4: cardinal moves only; 8: also diagonals (cost sqrt 2, no corner cutting)",
                "8");
}

Connectivity connectivityOf(const Args& args) {
  return args.choice("connectivity", {"4", "8"}) == "4" ? Connectivity::Four : Connectivity::Eight;
}

void addSearchOptions(Args& args, const std::string& defaultTieBreak) {
  std::string names;
  for (const std::string& n : heuristicNames()) names += (names.empty() ? "" : ", ") + n;
  args.optional("heuristic", "NAME", names + " (default: octile when 8-connected, manhattan when 4-connected)");
  args.optional("tie-break", "larger-g|smaller-g", "among equal f, expand the deeper (larger g) or shallower cell first",
                defaultTieBreak);
  args.optional("order", "ULDR", "order of the cardinal neighbours (U, L, D, R); diagonals follow", "ULDR");
  // One option per parameter id, listing the planners that take it.
  std::set<std::string> seen;
  for (const PlannerInfo& p : plannerRegistry())
    for (const ParamSpec& spec : p.params) {
      if (!seen.insert(spec.id).second) continue;
      std::string users;
      for (const PlannerInfo& q : plannerRegistry())
        for (const ParamSpec& s : q.params)
          if (s.id == spec.id) users += (users.empty() ? "" : ", ") + q.id;
      args.optional(spec.id, spec.integer ? "N" : "X", spec.help + " [" + users + "]");
    }
}

namespace {
SearchOptions sharedSearchOptionsOf(const Args& args) {
  SearchOptions options;
  if (args.has("heuristic")) options.heuristic = parseHeuristic(args.choice("heuristic", heuristicNames()));
  options.tieBreak =
      args.choice("tie-break", {"larger-g", "smaller-g"}) == "larger-g" ? TieBreak::LargerG : TieBreak::SmallerG;
  try {
    options.order = NeighborOrder::parse(args.str("order"));
  } catch (const std::invalid_argument& e) {
    throw ArgError("--order: " + std::string(e.what()));
  }
  return options;
}
}  // namespace

SearchOptions studySearchOptionsOf(const Args& args) {
  SearchOptions options = sharedSearchOptionsOf(args);
  for (const PlannerInfo& p : plannerRegistry())
    for (const ParamSpec& spec : p.params)
      if (args.has(spec.id))
        setParam(options, spec.id,
                 spec.integer ? static_cast<double>(args.integer(spec.id, std::llround(spec.min), std::llround(spec.max)))
                              : args.number(spec.id, spec.min, spec.max));
  return options;
}

SearchOptions searchOptionsOf(const Args& args, const PlannerInfo& planner, bool strict) {
  SearchOptions options = sharedSearchOptionsOf(args);
  std::set<std::string> seen;
  for (const PlannerInfo& p : plannerRegistry())
    for (const ParamSpec& spec : p.params) {
      if (!seen.insert(spec.id).second || !args.has(spec.id)) continue;
      const ParamSpec* own = nullptr;
      for (const ParamSpec& s : planner.params)
        if (s.id == spec.id) own = &s;
      if (!own) {
        if (strict) throw ArgError("--" + spec.id + ": planner " + planner.id + " has no such parameter");
        continue;
      }
      const double v = own->integer ? static_cast<double>(args.integer(spec.id, std::llround(own->min),
                                                                        std::llround(own->max)))
                                    : args.number(spec.id, own->min, own->max);
      setParam(options, spec.id, v);
    }
  return options;
}

const PlannerInfo& plannerById(const std::string& id) {
  if (const PlannerInfo* p = findPlanner(id)) return *p;
  std::string ids;
  for (const PlannerInfo& p : plannerRegistry()) ids += (ids.empty() ? "" : ", ") + p.id;
  throw ArgError("unknown planner '" + id + "' (known: " + ids + ")");
}

void requireConnectivity(const PlannerInfo& planner, Connectivity connectivity) {
  if (!planner.supports(connectivity))
    throw ArgError(planner.id + " needs 8-connected grids (--connectivity 8)");
}

void addCostsOption(Args& args) {
  args.optional("costs", "FILE",
                "terrain costs for the map's letters, one 'LETTER COST' line each (cost 1..255, 0 = blocked)");
}

Grid loadMapOf(const Args& args, Connectivity connectivity) {
  if (args.has("costs")) return loadMap(args.str("map"), args.str("costs"), connectivity);
  return loadMap(args.str("map"), connectivity);
}

}  // namespace replan::cli
