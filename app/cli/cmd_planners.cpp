// replan-cli planners: the planner registry, one planner per line, or one
// planner's pseudo-code.
#include <cstdio>
#include <string>
#include <utility>

#include "args.h"
#include "commands.h"
#include "load.h"
#include "output.h"
#include "replan/registry.h"

namespace replan::cli {

namespace {
std::string paramsText(const PlannerInfo& p) {
  if (p.params.empty()) return "-";
  std::string out;
  char buf[160];
  for (const ParamSpec& s : p.params) {
    std::snprintf(buf, sizeof buf, "%s%s=%g [%g..%g]", out.empty() ? "" : " ", s.id.c_str(), s.defaultValue, s.min,
                  s.max);
    out += buf;
  }
  return out;
}

std::string optimalityText(const PlannerInfo& p) {
  switch (p.optimality) {
    case Optimality::Optimal: return "yes";
    case Optimality::Bounded: return "bounded by " + p.optimalityBound;
    case Optimality::None: return "no";
  }
  return "?";
}

std::string capabilitiesText(const PlannerInfo& p) {
  static const std::pair<Capability, const char*> names[] = {
      {kCapIncremental, "incremental"}, {kCapLearnsH, "learns-h"},           {kCapAnytime, "anytime"},
      {kCapAnyAngle, "any-angle"},      {kCapBidirectional, "bidirectional"}, {kCapHasRhs, "rhs"},
      {kCapJumps, "jumps"},             {kCapEightOnly, "8-connected-only"},
      {kCapTerrain, "terrain"},         {kCapCostBlind, "terrain-cost-blind"},
  };
  std::string out;
  for (const auto& [cap, name] : names)
    if (p.has(cap)) out += (out.empty() ? "" : ",") + std::string(name);
  return out.empty() ? "-" : out;
}
}  // namespace

int cmdPlanners(int argc, char** argv) {
  Args args("planners", "Lists the planner ids accepted by --planner, one per line.");
  args.flag("long", "TSV with a header: id, display name, kind (static/dynamic), optimal (yes/no/bounded by "
                    "PARAM), capabilities, parameters as id=default [min..max], summary")
      .optional("pseudo", "ID", "print the pseudo-code of planner ID instead (its paper's listing)");
  return runCommand(args, argc, argv, [&] {
    if (args.has("pseudo")) {
      const PlannerInfo& p = plannerById(args.str("pseudo"));
      print("%s\n\n", p.pseudo.title.c_str());
      for (const std::string& line : p.pseudo.lines) print("%s\n", line.c_str());
      return 0;
    }
    const bool full = args.isSet("long");
    if (full) print("id\tname\tkind\toptimal\tcapabilities\tparams\tsummary\n");
    for (const PlannerInfo& p : plannerRegistry()) {
      if (!full) {
        print("%s\n", p.id.c_str());
        continue;
      }
      print("%s\t%s\t%s\t%s\t%s\t%s\t%s\n", p.id.c_str(), p.name.c_str(),
            p.kind == PlannerKind::Static ? "static" : "dynamic", optimalityText(p).c_str(),
            capabilitiesText(p).c_str(), paramsText(p).c_str(), p.summary.c_str());
    }
    return 0;
  });
}

}  // namespace replan::cli
