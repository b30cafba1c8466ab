// A planner's algorithm as pseudo-code (after the figures of its paper), and
// which line each kind of step corresponds to, so a client can highlight the
// line the last step executed from the event stream alone. Every planner's
// descriptor (registry.h) carries one.
#pragma once

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "replan/planner.h"

namespace replan {

// What a step did: a planner event (the first kEventTypes values are the
// EventType values, in the same order), or the agent's part (Navigator).
enum class StepKind : uint8_t {
  SearchStarted,
  Expanded,
  Generated,
  HeuristicUpdated,
  PathFound,
  NoPath,
  Scanned,
  FrontiersMet,
  IterationStarted,
  SolutionImproved,
  WorkBoundReached,
  Moved,
  WorldChanged,
};
inline constexpr size_t kStepKinds = 13;
static_assert(static_cast<size_t>(StepKind::Moved) == kEventTypes, "StepKind must start with every EventType");
inline StepKind stepKindOf(EventType t) { return static_cast<StepKind>(t); }

struct PseudoCode {
  std::string title;
  std::vector<std::string> lines;
  std::array<int, kStepKinds> lineFor{};  // index into lines, -1 = none
  int line(StepKind k) const { return lineFor[static_cast<size_t>(k)]; }
};

// Builds a listing line by line:
//   PseudoCodeBuilder b("A*");
//   b.line("procedure A*(start, goal)");
//   b.line("  g(start) <- 0; OPEN <- {start}", {StepKind::SearchStarted});
//   b.agentLoop("path <- A*(agent, goal)");   // the Navigator's loop around it
//   PseudoCode code = b.build();
class PseudoCodeBuilder {
 public:
  explicit PseudoCodeBuilder(std::string title);
  PseudoCodeBuilder& line(std::string text, std::initializer_list<StepKind> steps = {});
  // The agent loop a non-incremental planner runs inside (move, sense, replan).
  PseudoCodeBuilder& agentLoop(const std::string& planLine);
  PseudoCode build() &&;

 private:
  PseudoCode code_;
};

}  // namespace replan
