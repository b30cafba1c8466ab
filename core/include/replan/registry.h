// The planner descriptors: the only place that knows a planner. The CLI, the
// GUI, the narration, the benchmarks and the registry-wide tests read these
// and nothing else, so a new planner is one file in core/src/planners/ (its
// class or policy and its describe function) plus one line in
// core/src/planners/list.h.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "replan/planner.h"
#include "replan/pseudo_code.h"

namespace replan {

// A tunable parameter. set/get reach the SearchOptions field it names, so
// clients configure planners without knowing any of them.
struct ParamSpec {
  std::string id;    // CLI option name (--weight) and settings key
  std::string name;  // display name
  double defaultValue;
  double min;
  double max;
  bool integer;
  std::string help;
  void (*set)(SearchOptions&, double);
  double (*get)(const SearchOptions&);
};

enum class PlannerKind : uint8_t { Static, Dynamic };

// What the paths cost on a fully known map.
enum class Optimality : uint8_t {
  Optimal,  // always shortest
  Bounded,  // at most a parameter (optimalityBound) times the shortest
  None,     // valid, no bound
};

enum Capability : uint32_t {
  kCapIncremental = 1,     // repairs after changes instead of searching again
  kCapLearnsH = 2,         // keeps a learned heuristic across searches
  kCapAnytime = 4,         // improves its solution over time
  kCapAnyAngle = 8,        // paths are straight segments between any cells
  kCapBidirectional = 16,  // two frontiers (kReverse marks the backward one)
  kCapHasRhs = 32,         // per-cell view carries rhs and key
  kCapJumps = 64,          // paths join jump points; kScanned marks passed cells
  kCapEightOnly = 128,     // needs an 8-connected grid
  kCapTerrain = 256,       // plans on weighted terrain (Grid::cost) with its optimality kept
  kCapCostBlind = 512,     // runs on terrain choosing as if every move cost the same (BFS's
                           // fewest moves): valid paths priced by the terrain, no optimality
};

// One number of the per-cell view as a planner names it: the renderer writes
// a planner's fields top to bottom in a cell, the legend and tooltips use the labels.
enum class CellValue : uint8_t { F, G, H, Rhs, KeyK1, KeyK2 };
struct CellField {
  CellValue value;
  std::string label;
  friend bool operator==(const CellField&, const CellField&) = default;
};
double cellValue(const CellView& v, CellValue which);

struct PlannerInfo {
  std::string id;    // used by the CLI and the GUI, e.g. "dstar-lite"
  std::string name;  // display name, e.g. "D* Lite"
  PlannerKind kind = PlannerKind::Static;
  Optimality optimality = Optimality::None;
  std::string optimalityBound;  // Bounded: the ParamSpec id of the factor, e.g. "weight"
  uint32_t capabilities = 0;
  std::string summary;  // one line for listings and tooltips
  std::vector<ParamSpec> params;
  PseudoCode pseudo;
  // The per-cell numbers, top to bottom; empty = f / g / h, or f / g / rhs / h
  // with kCapHasRhs (see fields()).
  std::vector<CellField> cellFields;
  std::function<std::unique_ptr<Planner>()> make;

  bool optimal() const { return optimality == Optimality::Optimal; }
  bool has(Capability c) const { return (capabilities & c) != 0; }
  bool supports(Connectivity c) const { return !(has(kCapEightOnly) && c != Connectivity::Eight); }
  bool runsOnTerrain() const { return has(kCapTerrain) || has(kCapCostBlind); }
  std::vector<CellField> fields() const;
  // How a replan keeps earlier work, for narration ("repairs its plan, keeping g and rhs").
  std::string replanText() const;
};

const std::vector<PlannerInfo>& plannerRegistry();
// nullptr if unknown.
const PlannerInfo* findPlanner(std::string_view id);
std::unique_ptr<Planner> makePlanner(std::string_view id);  // nullptr if unknown
// The descriptor of a planner object (by its id()); nullptr if unregistered.
const PlannerInfo* describe(const Planner& planner);

// The fields of a planner object: its descriptor's, or the defaults for an
// unregistered planner.
std::vector<CellField> cellFieldsOf(const Planner& planner);
// "f / g / rhs / h"
std::string fieldLabels(const std::vector<CellField>& fields);

// Defaults that clients use instead of naming planners themselves.
const PlannerInfo& defaultPlanner();                       // the GUI's first planner (A*)
std::vector<std::string> defaultComparePlanners();          // compare mode's panes
std::vector<std::string> dynamicPlannerIds();               // bench's default set
const PlannerInfo& studyBaseline();                         // bench's ratio column base (Forward A*)
const PlannerInfo& demoPlanner();                           // render's demo run (D* Lite)
std::string joinIds(const std::vector<std::string>& ids);   // "a,b,c"

// The shared parameters, for descriptors.
ParamSpec lookaheadParam();
ParamSpec weightParam();
ParamSpec maxExpansionsParam();
ParamSpec epsilonParam();      // SearchOptions::epsilon
ParamSpec epsilonStepParam();  // SearchOptions::epsilonStep

// Looks a parameter up over all planners; false if no planner has it.
bool setParam(SearchOptions& options, std::string_view paramId, double value);

}  // namespace replan
