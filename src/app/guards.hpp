// The guards of the time loop (docs/method.md "Guards that report"), run after every step: a
// non-finite acceleration, pores closed at some point (step/pore_closure.hpp), a local
// instability (app/instability_detector.hpp), and every kEnergyCheckEvery steps the growth of
// the kinetic energy beyond solver.energy_growth_limit times the energy put in. Each throws
// Unstable with the scheme's message (step, time, dt, critical dt) and what it saw.
#pragma once

#include "app/energy.hpp"
#include "app/instability_detector.hpp"
#include "io/archive.hpp"
#include "schemes/scheme.hpp"

namespace otm {

inline constexpr int kEnergyCheckEvery = 10;

// The smallest porosity any point reached after a step of the run (saturated runs), where and
// when; point -1 before the first step.
struct SmallestPorosity {
  double porosity = 0.0;
  long point = -1;
  double time = 0.0;  // [s]
  long step = 0;
};

class Guards {
 public:
  explicit Guards(double energy_growth_limit) : energy_growth_limit_(energy_growth_limit) {}

  // After a step: its report, the pores and the volume changes of the step.
  void check_step(const Model& m, const Scheme& scheme, const StepReport& step);
  // The energy balance's levels of this step (when the energy monitor updated them).
  void check_energy(const EnergyBalance& e, const Scheme& scheme, const State& state) const;

  const SmallestPorosity& smallest_porosity() const { return smallest_porosity_; }

  // The detector's running averages and the smallest porosity, for checkpoints.
  template <class Archive, class Self>
  static void fields(Archive& ar, Self& self) {
    ar.part(self.detector_);
    ar(self.smallest_porosity_.porosity, self.smallest_porosity_.point,
       self.smallest_porosity_.time, self.smallest_porosity_.step);
  }
  void save(ArchiveWriter& ar) const { fields(ar, *this); }
  void load(ArchiveReader& ar) { fields(ar, *this); }

 private:
  double energy_growth_limit_;
  InstabilityDetector detector_;
  SmallestPorosity smallest_porosity_;
};

}  // namespace otm
