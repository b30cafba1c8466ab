// How much a playing run steps per frame: the steps owed at the chosen speed
// (the fraction carries over), and the time a frame may spend on them (what
// is left of a 60 Hz frame after the rest of the UI), so a big run stays responsive.
#pragma once

namespace replan::ui {

class StepPacer {
 public:
  static constexpr double kFrameMillis = 1000.0 / 60.0, kHostMillis = 3.0;
  static constexpr double kMinStepMillis = 2.0, kMaxStepMillis = 12.0;

  // Whole steps owed after `dt` seconds at `stepsPerSecond`; the rest carries over.
  int stepsOwed(double stepsPerSecond, float dt);
  // Drops what is owed (a new run, or more asked than the machine gives).
  void dropOwed() { credit_ = 0.0; }
  // A 60 Hz frame minus what the rest of the UI took lately, minus a few
  // milliseconds for the host to render and swap; never starves the run.
  double budgetMillis() const;

  void frameStarted() { stepMillis_ = 0.0; }
  void stepped(double millis) { stepMillis_ = millis; }
  // The whole frame took `frameMillis`: the part without stepping, smoothed,
  // so one slow frame (a file dialog) does not stall the run.
  void frameEnded(double frameMillis);

  double stepMillis() const { return stepMillis_; }  // the last frame's stepping
  double uiMillis() const { return uiMillis_; }      // smoothed non-stepping part of a frame

 private:
  double credit_ = 0.0;
  double stepMillis_ = 0.0;
  double uiMillis_ = 0.0;
};

}  // namespace replan::ui
