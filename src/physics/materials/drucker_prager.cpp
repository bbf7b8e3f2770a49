// TEMPORARY elastic stand-in, replaced by the return-map implementation
// (Hencky elasticity with K and G on the principal elastic log strains; the yield function and
// the cone constants follow reference §4.1, but no step ever returns to the cone).
#include "physics/materials/drucker_prager.hpp"

#include <cmath>

#include "physics/materials/elastic_state.hpp"

namespace otm {

namespace {

std::array<double, 3> elastic_principal_stress(double K, double G,
                                               const std::array<double, 3>& eps) {
  const double volumetric = eps[0] + eps[1] + eps[2];
  std::array<double, 3> tau{};
  for (int a = 0; a < 3; ++a) tau[a] = K * volumetric + 2.0 * G * (eps[a] - volumetric / 3.0);
  return tau;
}

}  // namespace

DruckerPrager DruckerPrager::from(const DruckerPragerParameters& q) {
  DruckerPrager d;
  d.K = q.bulk_modulus;
  d.G = q.shear_modulus;
  d.H = q.hardening;
  d.c0 = q.cohesion;
  const double root = std::sqrt(2.0 / 3.0);
  auto friction = [&](double angle) {
    switch (q.cone) {
      case ConeMatching::outer:
        return root * 2.0 * std::sin(angle) / (3.0 - std::sin(angle));
      case ConeMatching::inner:
        return root * 2.0 * std::sin(angle) / (3.0 + std::sin(angle));
      case ConeMatching::plane_strain:
        break;
    }
    const double t = std::tan(angle);
    return root * t / std::sqrt(3.0 + 4.0 * t * t);
  };
  d.alpha_F = friction(q.friction_angle);
  d.alpha_Q = friction(q.dilatancy_angle);
  const double phi = q.friction_angle, t = std::tan(phi);
  switch (q.cone) {
    case ConeMatching::outer:
      d.beta = root * 6.0 * std::cos(phi) / (3.0 - std::sin(phi));
      break;
    case ConeMatching::inner:
      d.beta = root * 6.0 * std::cos(phi) / (3.0 + std::sin(phi));
      break;
    case ConeMatching::plane_strain:
      d.beta = root * 3.0 / std::sqrt(3.0 + 4.0 * t * t);
      break;
  }
  return d;
}

double DruckerPrager::yield(const std::array<double, 3>& tau, double c) const {
  const double p = (tau[0] + tau[1] + tau[2]) / 3.0;
  double norm2 = 0.0;
  for (double t : tau) norm2 += (t - p) * (t - p);
  return std::sqrt(norm2) + 3.0 * alpha_F * p - beta * c;
}

PrincipalReturn DruckerPrager::return_map(const std::array<double, 3>& trial_strain,
                                          double cohesion) const {
  PrincipalReturn r;
  r.tau = elastic_principal_stress(K, G, trial_strain);
  r.elastic_strain = trial_strain;
  r.cohesion = cohesion;
  return r;
}

std::array<double, 9> DruckerPrager::principal_tangent(const std::array<double, 3>&, double) const {
  std::array<double, 9> c{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) c[3 * a + b] = K - 2.0 * G / 3.0 + (a == b ? 2.0 * G : 0.0);
  return c;
}

SymTensor DruckerPrager::update(const Tensor2& f, PlasticState& state, ReturnMode* mode) const {
  state.elastic_b = push_forward_elastic_b(f, state.elastic_b);
  if (mode) *mode = ReturnMode::elastic;
  return stress_of(state.elastic_b);
}

SymTensor DruckerPrager::elastic_b_for_stress(const SymTensor& tau) const {
  const double trace = (tau.xx + tau.yy + tau.zz) / (9.0 * K);  // tr eps / 3
  const double inv_2G = 0.5 / G;
  const double p = (tau.xx + tau.yy + tau.zz) / 3.0;
  return b_of_log_strain({(tau.xx - p) * inv_2G + trace, (tau.yy - p) * inv_2G + trace,
                          (tau.zz - p) * inv_2G + trace, tau.xy * inv_2G});
}

SymTensor DruckerPrager::stress_of(const SymTensor& elastic_b) const {
  const SymTensor e = log_strain_of_b(elastic_b);
  const double volumetric = e.xx + e.yy + e.zz, lambda = K - 2.0 * G / 3.0;
  return {lambda * volumetric + 2.0 * G * e.xx, lambda * volumetric + 2.0 * G * e.yy,
          lambda * volumetric + 2.0 * G * e.zz, 2.0 * G * e.xy};
}

double DruckerPrager::stored_energy_of(const SymTensor& elastic_b) const {
  const SymTensor e = log_strain_of_b(elastic_b);
  const double volumetric = e.xx + e.yy + e.zz;
  const double dev = double_contraction(e, e) - volumetric * volumetric / 3.0;
  return 0.5 * K * volumetric * volumetric + G * dev;
}

}  // namespace otm
