// Per-step scratch: what one phase hands to a later one of the same step, and the step's
// damping, drag and dashpot forces and volume changes for the monitors that read them right
// after it (energy balance, instability detector). Every entry is rewritten within a step
// before it is read, so all of it may be thrown away at a step boundary: none of it is state
// (step/state.hpp) or a cache (step/caches.hpp).
#pragma once

#include <array>

#include "core/fields.hpp"

namespace otm {

struct Scratch {
  Array delta_ln_J, delta_div_w;                                            // phase 3 -> 4
  Array point_mass, point_water_mass, point_water_mass_over_n, point_drag;  // phase 6

  // Phase 4 with nodal pressure smoothing: point dp V and the nodal projection of dp; with the
  // pressure projection, the nodal part's increment of the step.
  Array pressure_increment_V, node_pressure_increment;
  // Phase 4 with the pressure projection, per point from the step start (before phase 3):
  // alpha, V alpha and V alpha / Q; then V alpha (d ln J + d div w) of the step.
  Array projected_fraction, projection_weight, projection_compliance, projection_strain;
  // Phase 3' (volume smoothing): point volumes at the step start, their V d ln J, and its
  // nodal projection.
  Array start_volume, volume_change_V, node_volume_change;
  Array plastic_dissipation;  // phase 7: V0 tau : delta eps^p of the step per point [J/m]

  // Drag force on the relative flow (x, y) of the current step, for the energy balance.
  std::array<Array, 2> drag_force;
  // Mass-damping force alpha M v per dof of the current step (u_x, u_y, w_x, w_y), likewise.
  std::array<Array, 4> damping_force;
  // Dashpot force of the absorbing boundaries on u (x, y) of the current step [N].
  std::array<Array, 2> dashpot_force;

  // Sized for np points and nn nodes, zero.
  void resize(std::size_t np, std::size_t nn, bool nodal_pressure_smoothing,
              bool pressure_projection = false, bool volume_smoothing = false);
};

}  // namespace otm
