// Structure-of-arrays state of the OTM discretisation: nodes carry the unknowns,
// material points carry mass, volume, deformation and stress. SI units throughout.
// Plane strain: in-plane components are stored, F_zz = 1 and sigma_zz is kept for output.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace otm {

using Array = std::vector<double>;

// Degrees of freedom of a node, in the order used by per-dof arrays.
enum Dof : int { kUx = 0, kUy = 1, kWx = 2, kWy = 3 };

// What is imposed on one nodal degree of freedom.
enum class Constraint : std::uint8_t { free = 0, prescribed = 1 };

struct Nodes {
  std::size_t count = 0;
  Array x, y;      // current position [m]
  Array x0, y0;    // initial position [m]
  Array ux, uy;    // solid displacement u [m]
  Array wx, wy;    // relative water displacement w = n (U - u) [m]
  Array vx, vy;    // solid velocity du/dt [m/s]
  Array wvx, wvy;  // relative water velocity dw/dt [m/s]
  Array ax, ay;    // solid acceleration [m/s^2]
  Array wax, way;  // relative water acceleration [m/s^2]
  Array dux, duy;  // solid displacement increment of the current step [m]
  Array dwx, dwy;  // relative water displacement increment of the current step [m]

  // Lumped nodal quantities (reference §6.4), gathered from the points every step.
  Array mass_mixture;       // sum N rho V [kg]
  Array mass_water;         // sum N rho_w V [kg]
  Array mass_water_over_n;  // sum N rho_w / n V [kg]
  Array drag;               // sum N rho_w g / k V [kg/s]

  // Nodal forces of the current step [N]: total (internal + external) per dof, and
  // the external part alone (for the work balance).
  std::array<Array, 4> force;
  std::array<Array, 4> external_force;
  std::array<Array, 4> reaction;  // support force on prescribed dofs [N]

  void resize(std::size_t n);
  // Every array above, in declaration order (checkpoints write them all).
  std::vector<const Array*> arrays() const;
  std::vector<Array*> arrays();
};

// The per-dof arrays of the nodes in dof order (u_x, u_y, w_x, w_y): displacement, increment
// of the step, velocity and acceleration.
struct DofArrays {
  std::array<Array*, 4> disp, inc, vel, acc;
};
DofArrays dof_arrays(Nodes& n);

struct Points {
  std::size_t count = 0;
  Array x, y;                // current position [m]
  Array x0, y0;              // initial position [m]
  Array volume, volume0;     // current and initial volume (area x 1 m) [m^3]
  Array Fxx, Fxy, Fyx, Fyy;  // deformation gradient (in-plane), F_zz = 1
  Array J;                   // det F
  Array porosity, porosity0;
  Array density;             // mixture density n rho_w + (1 - n) rho_s [kg/m^3]
  Array permeability;        // hydraulic conductivity k [m/s]
  Array pore_pressure;       // p_w, positive in compression [Pa]
  Array pore_pressure0;      // initial (reference) pore pressure p_w0 [Pa]
  Array sxx, syy, szz, sxy;  // effective Cauchy stress sigma', tension positive [Pa]
  Array div_w;               // accumulated div w (log measure), for output
  Array lambda_x, lambda_y;  // LME Lagrange multipliers (warm start) [1/m]
  // LME reuse (LmeSettings::reuse_tolerance): steps since the point's shape functions were last
  // solved (-1: solve at the next reconnect), and the inverse covariance J^-1 and the metric of
  // that solve, both pushed forward with the point since, B <- dF^-T B dF^-1 (as its gradients
  // are) [1/m^2].
  Array reuse_age;
  Array solved_inverse_covariance_xx, solved_inverse_covariance_xy, solved_inverse_covariance_yy;
  Array solved_metric_xx, solved_metric_xy, solved_metric_yy;
  // LME metric B of the point's prior (core/lme_metric.hpp) [1/m^2], and for the elastic
  // metric R0 = (b^e at the reference configuration)^(1/2), in-plane (I for a stress-free start).
  Array metric_xx, metric_xy, metric_yy;
  Array reference_stretch_xx, reference_stretch_xy, reference_stretch_yy;

  // State of the state-based skeleton models (Hencky, Drucker-Prager, Modified Cam-Clay; seed
  // slide "Elasto-plastic"): elastic left Cauchy-Green tensor b^e (plane strain, b_zz kept),
  // current cohesion c [Pa] (Drucker-Prager) and plastic strain: Drucker-Prager's equivalent
  // plastic strain, Cam-Clay's accumulated plastic shear strain sum d eps_s^p. Initially
  // b^e = I, c = c0, 0.
  Array be_xx, be_yy, be_zz, be_xy;
  Array cohesion;
  Array plastic_strain;
  Array preconsolidation;                // p'_c of Modified Cam-Clay [Pa] (0 for the other models)
  std::vector<std::int8_t> return_mode;  // otm::ReturnMode of the last update (0: elastic)
  // Incremental deformation gradient of the current step, composed by phase 3 (deform) and
  // consumed (reset to I) by phase 7 (effective_stress).
  Array dFxx, dFxy, dFyx, dFyy;

  void resize(std::size_t n);
  // Every double array above, in declaration order (checkpoints write them all, and
  // return_mode beside them).
  std::vector<const Array*> arrays() const;
  std::vector<Array*> arrays();
};

// "material point P at (x, y)" at its current position, for messages.
std::string point_label(const Points& points, std::size_t p);

}  // namespace otm
