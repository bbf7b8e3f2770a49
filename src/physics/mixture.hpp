// Saturated mixture relations (seed slide "Biot's equations"; reference §0):
// storage modulus Q, mixture density, drag coefficient, and the derived quantities that
// `otmsoil check` prints (moduli, Biot wave speeds, c_v, drag rate, zones).
#pragma once

#include "scene/scene.hpp"

namespace otm {

// Standard gravity used to turn hydraulic conductivity into the drag coefficient; it does not
// depend on the scene's gravity (which may be off).
inline constexpr double kStandardGravity = 9.81;

// 1/Q = n/K_w + (1-n)/K_s (Biot coefficient 1).
inline double storage_modulus(double porosity, double water_bulk, double grain_bulk) {
  return 1.0 / (porosity / water_bulk + (1.0 - porosity) / grain_bulk);
}
inline double mixture_density(double porosity, double water_density, double solid_density) {
  return porosity * water_density + (1.0 - porosity) * solid_density;
}
// Coefficient of dw/dt in the fluid momentum equation, mu_w / k_int = rho_w g / k_hyd (§0.2).
inline double drag_coefficient(double water_density, double hydraulic_conductivity) {
  return water_density * kStandardGravity / hydraulic_conductivity;
}
// Porosity from solid mass conservation with incompressible grains: n = 1 - (1 - n0)/J.
inline double porosity_from_J(double porosity0, double J) {
  return 1.0 - (1.0 - porosity0) / J;
}

struct Derived {
  double lame_lambda, shear_modulus, bulk_modulus, poisson_ratio;
  double constrained_modulus;               // D = lambda + 2G (drained, oedometric)
  double storage_modulus;                   // Q
  double undrained_modulus;                 // D + Q
  double mixture_density;                   // rho
  double undrained_wave_speed;              // V_c = sqrt((D + Q) / rho)
  double shear_wave_speed;                  // sqrt(G / rho)
  double biot_fast_speed, biot_slow_speed;  // drag-free, reference §2.5
  double consolidation_coefficient;         // c_v = (k / gamma_w) / (1/D + 1/Q)
  double drag;                              // rho_w g / k [Pa s / m^2]
  double drag_rate;                         // alpha = g / (k (1/n - rho_w / rho)) [1/s]
};

// For a dry scene (no "water" block) the fluid quantities are 0, rho is the dry density and
// the P-wave speeds are the drained one sqrt(D / rho).
Derived derive(const Scene& scene);

// Throws SceneError "<file>: <key>: <value> gives <quantity> = <x>; allowed ..." when a
// quantity of derive() (each one `otmsoil check` prints) is not finite or not positive. The
// key named is the first input whose replacement by a typical value makes the quantity
// finite and positive: soil.porosity 5e-324 makes rho_w / n, and with it the Biot waves,
// infinite; water.density 1e308 the drag.
void check_derived(const Scene& scene);

}  // namespace otm
