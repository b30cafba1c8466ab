#include "replan/pseudo_code.h"

#include <utility>

namespace replan {

PseudoCodeBuilder::PseudoCodeBuilder(std::string title) {
  code_.title = std::move(title);
  code_.lineFor.fill(-1);
}

PseudoCodeBuilder& PseudoCodeBuilder::line(std::string text, std::initializer_list<StepKind> steps) {
  for (StepKind k : steps) code_.lineFor[static_cast<size_t>(k)] = static_cast<int>(code_.lines.size());
  code_.lines.push_back(std::move(text));
  return *this;
}

PseudoCodeBuilder& PseudoCodeBuilder::agentLoop(const std::string& planLine) {
  line("");
  line("procedure Navigate(start, goal)");
  line("  while agent != goal");
  line("    " + planLine);
  line("    move agent one cell along the path; sense", {StepKind::Moved});
  line("    if a sensed cell differs: update belief, replan", {StepKind::WorldChanged});
  return *this;
}

PseudoCode PseudoCodeBuilder::build() && { return std::move(code_); }

}  // namespace replan
