#include "physics/mixture.hpp"

#include <cmath>

namespace otm {

Derived derive(const Scene& scene) {
  const SoilSpec& s = scene.soil;
  const WaterSpec& w = scene.water;
  Derived d{};
  d.lame_lambda = s.lame_lambda;
  d.shear_modulus = s.shear_modulus;
  d.bulk_modulus = s.lame_lambda + 2.0 * s.shear_modulus / 3.0;
  d.poisson_ratio = s.lame_lambda / (2.0 * (s.lame_lambda + s.shear_modulus));
  d.constrained_modulus = s.lame_lambda + 2.0 * s.shear_modulus;
  if (!scene.has_water) {
    // Dry single-phase scene: no fluid (Q, c_v, drag 0); rho is the dry density (1 - n) rho_s
    // and the only P wave is the drained one, sqrt(D / rho).
    d.undrained_modulus = d.constrained_modulus;
    d.mixture_density = mixture_density(s.porosity, 0.0, s.solid_density);
    d.undrained_wave_speed = std::sqrt(d.constrained_modulus / d.mixture_density);
    d.shear_wave_speed = std::sqrt(s.shear_modulus / d.mixture_density);
    d.biot_fast_speed = d.undrained_wave_speed;
    return d;
  }
  d.storage_modulus = storage_modulus(s.porosity, w.bulk_modulus, s.grain_bulk_modulus);
  d.undrained_modulus = d.constrained_modulus + d.storage_modulus;
  d.mixture_density = mixture_density(s.porosity, w.density, s.solid_density);
  d.undrained_wave_speed = std::sqrt(d.undrained_modulus / d.mixture_density);
  d.shear_wave_speed = std::sqrt(s.shear_modulus / d.mixture_density);

  // Drag-free Biot waves: A v = c^2 M v, A = [[D+Q, Q], [Q, Q]], M = [[rho, rho_w], [rho_w,
  // rho_w/n]].
  const double D = d.constrained_modulus, Q = d.storage_modulus, rho = d.mixture_density;
  const double rw = w.density, mn = w.density / s.porosity;
  const double a = rho * mn - rw * rw;  // det M
  const double b = -((D + Q) * mn + Q * rho - 2.0 * Q * rw);
  const double c = D * Q;  // det A = (D + Q) Q - Q^2, without the cancellation
  const double root = std::sqrt(b * b - 4.0 * a * c);
  d.biot_fast_speed = std::sqrt((-b + root) / (2.0 * a));
  // The squared speeds multiply to c / a: the slow one from that product, free of the
  // cancellation in -b - root when D << Q (a soft skeleton gave nan).
  d.biot_slow_speed = std::sqrt(c / a) / d.biot_fast_speed;

  const double gamma_w = w.density * kStandardGravity;
  d.consolidation_coefficient = (w.permeability / gamma_w) / (1.0 / D + 1.0 / Q);
  d.drag = drag_coefficient(w.density, w.permeability);
  d.drag_rate = kStandardGravity / (w.permeability * (1.0 / s.porosity - w.density / rho));
  return d;
}

}  // namespace otm
