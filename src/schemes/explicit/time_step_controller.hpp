// The time step of the explicit loop: time.cfl times the critical time step of the power
// iteration (or time.dt), re-estimated every time.critical_dt_every steps, when some point's
// volume has changed by 5% since the last estimate, or when the largest LME gradients
// (tr J^-1 of the stiffest point) have grown by 25%, or, for Modified Cam-Clay (K = p'/kappa*),
// when some point's mean effective pressure has changed by 10%; between estimates dt follows
// the growth of tr J^-1.
// The guards of docs/method.md "Guards that report": below 0.1 of the first dt the log and
// summary.json name the point; below 0.01 the run stops as unstable.
#pragma once

#include <optional>

#include "io/archive.hpp"
#include "scene/scene.hpp"
#include "step/critical_dt.hpp"
#include "step/model.hpp"

namespace otm {

// The first step below kLowDtFraction of the first dt, and the point with the largest tr J^-1.
struct LowTimeStep {
  long step = 0;
  double time = 0.0, dt = 0.0;
  int point = -1;
  double x = 0.0, y = 0.0;
};

class TimeStepController {
 public:
  TimeStepController(const TimeSpec& time, bool progress) : time_(time), progress_(progress) {}

  // The first estimate at the initial configuration (after initialise()).
  void start(const Model& m);
  // dt of the step about to be taken from m's state (re-estimating dt_crit when due).
  // Throws Unstable when it falls below kSmallestDtFraction of the first.
  double next(const Model& m);
  // A message for a run stopped at the step about to be taken: step, time, dt, critical dt.
  std::string unstable_message(const State& state, const std::string& why) const;

  double dt() const { return dt_; }
  double first_dt() const { return first_dt_; }
  double smallest_fraction() const { return smallest_fraction_; }
  const std::optional<LowTimeStep>& low_dt() const { return low_dt_; }
  const CriticalTimeStep& critical() const { return critical_; }

  // Everything above and the estimate's reference J, tr J^-1 and p', for checkpoints.
  void save(ArchiveWriter& ar) const { fields(ar, *this); }
  void load(ArchiveReader& ar) { fields(ar, *this); }

 private:
  template <class Archive, class Self>
  static void fields(Archive& ar, Self& self) {
    ar.part(self.critical_);
    ar(self.J_at_estimate_, self.metric_at_estimate_, self.pressure_at_estimate_, self.dt_,
       self.first_dt_, self.smallest_fraction_, self.low_dt_);
  }

  double chosen_dt() const;

  const TimeSpec& time_;
  bool progress_;
  CriticalTimeStep critical_;
  Array J_at_estimate_;
  Array pressure_at_estimate_;  // p' of every point (Modified Cam-Clay only, else empty)
  double metric_at_estimate_ = 0.0;
  double dt_ = 0.0, first_dt_ = 0.0, smallest_fraction_ = 1.0;
  double step_dt_ = 0.0, dt_scale_ = 1.0;  // of the step being taken
  std::optional<LowTimeStep> low_dt_;
};

}  // namespace otm
