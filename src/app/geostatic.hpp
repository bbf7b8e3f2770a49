// Geostatic initial stage (reference §5, "Decision: the initial state"; §9): hydrostatic pore
// pressure below the water table, K0 effective stresses from the overburden of the soil column
// above each point, a drained settling stage with mass damping until the body is at rest, and a
// reset of the reference configuration to the settled one that keeps the stress state.
#pragma once

#include <string>

#include "scene/geometry.hpp"
#include "scene/scene.hpp"
#include "step/model.hpp"

namespace otm {

struct GeostaticSummary {
  GeostaticSpec::Settling method = GeostaticSpec::Settling::damped;
  double K0 = 0.0;
  double water_table = 0.0;  // [m]
  double min_time = 0.0;     // settling time required before the velocity test [s]
  long settling_steps = 0;
  double settling_time = 0.0;  // [s]
  double max_velocity = 0.0;   // max |v| over the nodes at the end of settling [m/s]
  double dt = 0.0;             // last settling step [s]
  bool converged = false;      // max |v| < velocity_tolerance reached within max_time
  bool finite = true;          // false: non-finite values during settling
  double wall_seconds = 0.0;   // of the settling or the static solve
  // method static (schemes/implicit/static_gravity.hpp): load steps taken (halved ones included),
  // those retried, equilibrium passes, Newton iterations, |R| / |W| at the end.
  int load_steps = 0, load_step_retries = 0, equilibrium_passes = 0;
  long newton_iterations = 0;
  double equilibrium_residual = 0.0;
};

// K0 of the scene: given, else 1 - sin(phi) for Drucker-Prager, 1 - sin(phi_cs) with
// sin(phi_cs) = 3 M / (6 + M) for Modified Cam-Clay, and nu / (1 - nu) otherwise.
double geostatic_K0(const Scene& scene);

// Modified Cam-Clay's floor of the geostatic p' as a fraction of soil.reference_pressure (its
// elastic law has no stress-free state): a point whose K0 stress has a smaller p' (at or next
// to the surface) gets the floor by an isotropic compression added to it.
inline constexpr double kCamClayPressureFloor = 1e-3;

// Hydrostatic p0 = rho_w g (y_wt - y) below the water table (0 above) at the current point
// positions; sets pore_pressure and pore_pressure0.
void set_hydrostatic_pore_pressure(Model& m, double water_table);

// Vertical effective stress [Pa, compression positive] from the soil column between y and the
// top of the body above x: total unit weight rho g above the water table, buoyant
// (rho - rho_w) g below. `surface` is the body's upward-facing boundary.
struct TopSurface {
  std::vector<std::array<double, 4>> segments;  // x_a, y_a, x_b, y_b
  std::vector<double> node_x, node_y;           // fallback where no segment spans x
  double spacing = 0.0;
  double top_at(double x) const;
};
TopSurface top_surface(const Discretisation& mesh);

// Sets p0, the K0 stress (sigma'_v from the overburden, sigma'_h = sigma'_zz = K0 sigma'_v) and
// the elastic state b^e consistent with it at every point. Modified Cam-Clay: p' raised to the
// floor where below it, and with soil.overconsolidation_ratio each point's p'_c =
// OCR (p' + q^2 / (M^2 p')) of that stress.
void apply_k0_state(Model& m, const Scene& scene, const TopSurface& surface);

// Drained settling: w held, p held at p0, loads, base shaking and prescribed velocities off,
// gravity on, mass damping on; steps until max |v| < tolerance after min_time (or max_time).
GeostaticSummary settle(Model& m, const Scene& scene, bool progress);

// The static alternative (settling.method = "static"): on the same boundaries, the drained
// quasi-static equilibrium under gravity with Newton in settling.load_steps load steps
// (schemes/implicit/static_gravity.hpp; the solver block's newton_* keys). Throws Unstable (exit 3)
// if a load step fails at its floor.
GeostaticSummary settle_static(Model& m, const Scene& scene, bool progress);

// Reference configuration := current one: u, w, velocities, accelerations zero; x0, volume0,
// F = I, J = 1, porosity0; p = p0 at the settled positions; sigma' kept (b^e re-derived from
// it so that tau = sigma' with J = 1), cohesion and plastic strain kept; time and step zero.
void reset_to_settled(Model& m, const Scene& scene);

// The whole stage: apply_k0_state, settle or settle_static, reset_to_settled (if converged).
GeostaticSummary run_geostatic_stage(Model& m, const Scene& scene, const Discretisation& mesh,
                                     bool progress);

}  // namespace otm
