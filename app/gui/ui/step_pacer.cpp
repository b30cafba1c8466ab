#include "step_pacer.h"

#include <algorithm>

namespace replan::ui {

int StepPacer::stepsOwed(double stepsPerSecond, float dt) {
  credit_ += stepsPerSecond * std::max(0.0f, dt);
  const int steps = static_cast<int>(std::min(credit_, 1e9));
  credit_ -= steps;
  return steps;
}

double StepPacer::budgetMillis() const {
  return std::clamp(kFrameMillis - kHostMillis - uiMillis_, kMinStepMillis, kMaxStepMillis);
}

void StepPacer::frameEnded(double frameMillis) {
  uiMillis_ += 0.2 * (std::max(0.0, frameMillis - stepMillis_) - uiMillis_);
}

}  // namespace replan::ui
