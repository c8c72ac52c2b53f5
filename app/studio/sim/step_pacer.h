#pragma once
// Real-time pacing of control steps: at speed f, one step is owed per control_period / f of
// wall time. Owed time is capped, so a stall is not repaid with a burst of steps.
namespace avt {

class StepPacer {
 public:
  explicit StepPacer(double control_period_s) : period_s_(control_period_s) {}
  void set_period(double control_period_s) { period_s_ = control_period_s; }
  void set_speed(double factor) { factor_ = factor; }
  // Forgets owed time (after a pause: paused time is not owed).
  void restart() { owed_steps_ = 0; }
  // Steps owed after `wall_dt_s` more seconds of playing.
  int due(double wall_dt_s);
  // s of wall time until the next step is owed.
  double wait_s() const;

 private:
  double period_s_;          // s, nominal control period
  double factor_ = 1.0;      // unitless speed
  double owed_steps_ = 0;    // fraction of a step owed so far
};

}  // namespace avt
