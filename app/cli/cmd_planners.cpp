// replan-cli planners: the planner registry, one planner per line.
#include <cstdio>

#include "args.h"
#include "commands.h"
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
}  // namespace

int cmdPlanners(int argc, char** argv) {
  Args args("planners", "Lists the planner ids accepted by --planner, one per line.");
  args.flag("long", "TSV with a header: id, display name, kind (static/dynamic), optimal (yes/no), parameters "
                    "as id=default [min..max]");
  return runCommand(args, argc, argv, [&] {
    const bool full = args.isSet("long");
    if (full) print("id\tname\tkind\toptimal\tparams\n");
    for (const PlannerInfo& p : plannerRegistry()) {
      if (!full) {
        print("%s\n", p.id.c_str());
        continue;
      }
      print("%s\t%s\t%s\t%s\t%s\n", p.id.c_str(), p.name.c_str(),
                  p.kind == PlannerKind::Static ? "static" : "dynamic", p.optimal ? "yes" : "no",
                  paramsText(p).c_str());
    }
    return 0;
  });
}

}  // namespace replan::cli
