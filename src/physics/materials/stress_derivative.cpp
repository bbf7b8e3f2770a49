#include "physics/materials/stress_derivative.hpp"

#include <cmath>
#include <stdexcept>

namespace otm {

namespace {

// (ln a - ln b) / (a - b), accurate as b -> a.
double log_divided_difference(double a, double b) {
  const double r = (a - b) / b;
  if (std::abs(r) < 1e-4) return (1.0 - r / 2.0 + r * r / 3.0) / b;
  return std::log(a / b) / (a - b);
}

// tr(b^-1 db) over the in-plane block (b_zz does not change).
double relative_volume_rate(const SymTensor& b, const SymTensor& db) {
  const double det = b.xx * b.yy - b.xy * b.xy;
  return (b.yy * db.xx + b.xx * db.yy - 2.0 * b.xy * db.xy) / det;
}

SymTensor linear_map(double lambda, double G, const SymTensor& e) {
  const double volumetric = lambda * (e.xx + e.yy + e.zz);
  return {volumetric + 2.0 * G * e.xx, volumetric + 2.0 * G * e.yy, volumetric + 2.0 * G * e.zz,
          2.0 * G * e.xy};
}

}  // namespace

SymTensor log_strain_derivative(const SymTensor& b, const SymTensor& db) {
  const PrincipalPlane p = principal_plane(b);
  const double c = p.cos, s = p.sin;
  // db in the principal frame (columns of Q: (c, s) and (-s, c)).
  const double d11 = c * c * db.xx + 2.0 * c * s * db.xy + s * s * db.yy;
  const double d22 = s * s * db.xx - 2.0 * c * s * db.xy + c * c * db.yy;
  const double d12 = -c * s * db.xx + (c * c - s * s) * db.xy + c * s * db.yy;
  const double e11 = 0.5 * d11 / p.value1, e22 = 0.5 * d22 / p.value2;
  const double e12 = 0.5 * d12 * log_divided_difference(p.value1, p.value2);
  // Back: Q diag-and-offdiag Q^T.
  return {c * c * e11 - 2.0 * c * s * e12 + s * s * e22,
          s * s * e11 + 2.0 * c * s * e12 + c * c * e22, 0.0,
          c * s * (e11 - e22) + (c * c - s * s) * e12};
}

bool has_stress_derivative(const Material& m) {
  return !std::holds_alternative<DruckerPrager>(m);
}

SymTensor kirchhoff_stress_derivative(const Material& m, const SymTensor& b, const SymTensor& db) {
  if (const auto* h = std::get_if<Hencky>(&m))
    return linear_map(h->lambda, h->G, log_strain_derivative(b, db));
  if (const auto* nh = std::get_if<NeoHookeanCompaction>(&m)) {
    const double J = std::sqrt(b.xx * b.yy - b.xy * b.xy);
    const double df = 0.5 * nh->volumetric_stiffness(J) * relative_volume_rate(b, db);
    return {nh->G * db.xx + df, nh->G * db.yy + df, df, nh->G * db.xy};
  }
  if (const auto* hc = std::get_if<HenckyCauchy>(&m)) {
    const double J = std::sqrt(b.xx * b.yy - b.xy * b.xy);
    const SymTensor s = linear_map(hc->lambda, hc->G, log_strain_of_b(b));
    const SymTensor ds = linear_map(hc->lambda, hc->G, log_strain_derivative(b, db));
    const double dJ = 0.5 * J * relative_volume_rate(b, db);
    return {dJ * s.xx + J * ds.xx, dJ * s.yy + J * ds.yy, dJ * s.zz + J * ds.zz,
            dJ * s.xy + J * ds.xy};
  }
  throw std::invalid_argument("kirchhoff_stress_derivative: no tangent for Drucker-Prager yet");
}

}  // namespace otm
