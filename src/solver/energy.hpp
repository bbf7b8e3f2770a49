// The run's own verification figure: kinetic + stored + drag-dissipated energy against the
// work of the external forces (loads, body forces, supports) and the initial energy.
#pragma once

#include <array>

#include "solver/model.hpp"

namespace otm {

struct EnergyBalance {
  double kinetic = 0.0;           // 1/2 sum (m v.v + 2 m_w v.wdot + m_n wdot.wdot) [J/m]
  double stored = 0.0;            // skeleton strain energy + fluid storage (p - p0)^2 V / 2Q [J/m]
  double drag_dissipation = 0.0;  // integral of drag force . dw [J/m]
  double plastic_dissipation = 0.0;  // sum over steps and points of V0 tau : delta eps^p [J/m]
  double damping_dissipation = 0.0;  // integral of the mass-damping force . (du, dw) [J/m]
  double absorbed = 0.0;             // -integral of dashpot force . du (absorbing boundaries) [J/m]
  double external_work = 0.0;        // integral of (external + support forces) . du, dw [J/m]
  double initial = 0.0;              // kinetic + stored at the start [J/m]
  double input = 0.0;                // initial + sum of |work increments|: the energy budget [J/m]

  // |kinetic + stored + dissipations + absorbed - work - initial| / max(budget, kinetic + stored).
  double relative_error() const;
};

double kinetic_energy(const Model& m);
double stored_energy(const Model& m);

class EnergyMonitor {
 public:
  void start(const Model& m);            // after initialise()
  void accumulate_work(const Model& m);  // after every step: work and dissipation increments
  void update_levels(const Model& m);    // kinetic and stored energy now
  const EnergyBalance& balance() const { return balance_; }

 private:
  EnergyBalance balance_;
  std::array<Array, 4> previous_external_;
  std::array<Array, 2> previous_drag_;
  std::array<Array, 4> previous_damping_;
  std::array<Array, 2> previous_dashpot_;
};

}  // namespace otm
