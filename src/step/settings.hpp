// The fixed settings of the explicit step: the material, the LME parameters, the fluid and
// solid constants and the solver options, resolved from the scene. A stage that runs with other
// options (the geostatic settling) takes a modified copy.
#pragma once

#include "core/lme.hpp"
#include "physics/materials/material.hpp"
#include "physics/permeability.hpp"

namespace otm {

struct Settings {
  Material material;
  LmeSettings lme;
  // Dry single-phase scene (no "water" block): only u is integrated, no drag, p = 0, and the
  // point mass is the dry mass (1 - n) rho_s V (water_density is 0).
  bool dry = false;
  double water_density = 1000.0, solid_density = 0.0;          // [kg/m^3]
  double water_bulk_modulus = 0.0, grain_bulk_modulus = 1e34;  // [Pa]
  PermeabilityLaw permeability_law;  // k of each point from its J (updated in phase 4)
  double permeability0 = 0.0;        // k0: the scene's water.permeability [m/s]

  double drag_gamma = 0.5;  // drag at wdot_pred + drag_gamma dt wddot (reference §6.3)
  bool nodal_pressure_smoothing = false;  // solver.pressure_smoothing = "nodal"
  bool volume_smoothing = false;          // solver.volume_smoothing = "nodal"
  // solver.pressure_smoothing = "projection": p = p0 + local part + alpha sum N (nodal part)
  // (State::pressure_parts), alpha = Q / (Q + fluctuation_modulus), 1 when it is 0.
  bool pressure_projection = false;
  double fluctuation_modulus = 0.0;     // M_f = solver.pressure_fluctuation_modulus x G [Pa]
  bool consistent_integration = false;  // solver.integration = "consistent"
  double mass_damping = 0.0;            // alpha [1/s]: force -alpha M v at the predicted velocity
  // Drained settling (geostatic stage): pore pressure held, only the porosity follows J.
  bool hold_pore_pressure = false;
};

}  // namespace otm
