// Everything the explicit loop works on: node and point arrays, the shape table, the
// neighbour search, the material and the boundary data, built from a validated scene.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/integration_correction.hpp"
#include "core/lme.hpp"
#include "core/neighbours.hpp"
#include "core/shape_table.hpp"
#include "core/state.hpp"
#include "physics/materials/material.hpp"
#include "scene/geometry.hpp"
#include "scene/scene.hpp"

namespace otm {

struct PrescribedVelocity {
  double velocity = 0.0;  // [m/s]
  TimeFunction time_function;
  double at(double t) const { return velocity * time_function(t); }
};

struct TractionLoad {
  std::vector<std::array<int, 2>> segments;
  std::array<double, 2> traction{0.0, 0.0};  // [Pa]
  TimeFunction time_function;
};

struct PorePressureBoundary {
  std::vector<std::array<int, 2>> segments;
  double pore_pressure = 0.0;  // [Pa]
};

// Lysmer-Kuhlemeyer dashpots on the mixture equation: traction -Z_n (v.n) n - Z_t (v.t) t.
struct AbsorbingBoundary {
  std::vector<std::array<int, 2>> segments;
  double normal_impedance = 0.0;  // rho V_p, undrained V_p = sqrt((D + Q) / rho) [Pa s/m]
  double shear_impedance = 0.0;   // rho V_s, V_s = sqrt(G / rho) [Pa s/m]
};

struct Model {
  Nodes nodes;
  Points points;
  ShapeTable shape;
  LmeSettings lme;
  NeighbourSearch search{NeighbourSearch::Method::cell_list, 1.0, 0.1};

  Material material;
  // Dry single-phase scene (no "water" block): only u is integrated, no drag, p = 0, and the
  // point mass is the dry mass (1 - n) rho_s V (water_density is 0).
  bool dry = false;
  double water_density = 1000.0, solid_density = 0.0;
  double water_bulk_modulus = 0.0, grain_bulk_modulus = 1e34;
  std::array<double, 2> gravity{0.0, 0.0};
  std::optional<BaseAccelerationSpec> base_acceleration;
  double drag_gamma = 0.5;  // drag at wdot_pred + drag_gamma dt wddot (reference §6.3)
  bool nodal_pressure_smoothing = false;  // solver.pressure_smoothing = "nodal"

  PermeabilityLaw permeability_law;  // k of each point from its J (updated in phase 4)
  double permeability0 = 0.0;        // k0: the scene's water.permeability [m/s]
  double mass_damping = 0.0;         // alpha [1/s]: force -alpha M v at the predicted velocity
  // Drained settling (geostatic stage): pore pressure held, only the porosity follows J.
  bool hold_pore_pressure = false;

  std::vector<PrescribedVelocity> prescribed_velocities;
  std::vector<TractionLoad> loads;
  std::vector<PorePressureBoundary> pore_pressure_boundaries;
  std::vector<AbsorbingBoundary> absorbing_boundaries;
  // Tied node pairs (scene "tied"), sorted by the pair's elevation, boundary pair by boundary
  // pair: both nodes get the accelerations of the pair's summed masses and forces.
  std::vector<std::array<int, 2>> tied_pairs;

  // Per-point quantities handed from one phase to the next.
  Array delta_ln_J, delta_div_w;                                                   // phase 3 -> 4
  Array point_mass, point_water_mass, point_water_mass_over_n, point_drag;         // phase 6
  Array total_stress_xx_V, total_stress_yy_V, total_stress_xy_V, pore_pressure_V;  // phase 7

  // Phase 4 with nodal pressure smoothing: point dp V and the nodal projection of dp.
  Array pressure_increment_V, node_pressure_increment;
  Array plastic_dissipation;  // phase 7: V0 tau : delta eps^p of the step per point [J/m]

  // Drag force on the relative flow (x, y) of the current step, for the energy balance.
  std::array<Array, 2> drag_force;
  // Mass-damping force alpha M v per dof of the current step (u_x, u_y, w_x, w_y), likewise.
  std::array<Array, 4> damping_force;
  // Dashpot force of the absorbing boundaries on u (x, y) of the current step [N].
  std::array<Array, 2> dashpot_force;

  // solver.integration = "consistent" (core/integration_correction.hpp): the body's boundary
  // edges and the per-node correction of the current step (phase 5).
  bool consistent_integration = false;
  std::vector<std::array<int, 2>> boundary_edges;
  IntegrationCorrection integration;

  double time = 0.0;
  long step = 0;
  // Point-steps that needed the reconnect fallback (lme.hpp), and the first step that did.
  long lme_extended_point_steps = 0;
  long lme_first_extended_step = -1;
};

Model build_model(const Scene& scene, const Discretisation& mesh);

// Horizontal base acceleration at time t [m/s^2].
double base_acceleration_at(const Model& m, double t);

// Velocity of material point p, sum_a N_a v_a over its shape table entries [m/s].
std::array<double, 2> point_velocity(const Model& m, std::size_t p);

}  // namespace otm
