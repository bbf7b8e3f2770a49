#include "physics/materials/stress_derivative.hpp"

#include <cmath>

#include "physics/materials/state_return.hpp"

namespace otm {

double log_divided_difference(double a, double b) {
  const double r = (a - b) / b;
  if (std::abs(r) < 1e-4) return (1.0 - r / 2.0 + r * r / 3.0) / b;
  return std::log(a / b) / (a - b);
}

namespace {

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

SpatialTangent principal_spatial_tangent(const InPlaneSpectrum& frame,
                                         const std::array<double, 3>& b,
                                         const std::array<double, 3>& strain,
                                         const std::array<double, 3>& tau,
                                         const std::array<double, 9>& C) {
  // The spin factor (tau_1 - tau_2) / (eps_1 - eps_2), or its limit, the trapezoidal mean of
  // the two one-sided derivatives (second order in eps_1 - eps_2).
  const double difference = strain[0] - strain[1];
  const double spin = std::abs(difference) > kEqualPrincipalStrains
                          ? (tau[0] - tau[1]) / difference
                          : 0.5 * ((C[0] - C[1]) + (C[4] - C[3]));
  const double shear = spin * 0.5 * log_divided_difference(b[0], b[1]);
  const double cc = frame.cc, ss = frame.ss, cs = frame.cs, c2 = cc - ss;
  SpatialTangent t;
  // Column by column: db = e_xx, e_yy, and the symmetric unit shear (db.xy = 1).
  const double columns[3][3] = {{cc, ss, -cs}, {ss, cc, cs}, {2.0 * cs, -2.0 * cs, c2}};
  for (int c = 0; c < 3; ++c) {
    const double d11 = columns[c][0], d22 = columns[c][1], d12 = columns[c][2];
    const double de1 = 0.5 * d11 / b[0], de2 = 0.5 * d22 / b[1];
    const double t11 = C[0] * de1 + C[1] * de2, t22 = C[3] * de1 + C[4] * de2;
    const double t33 = C[6] * de1 + C[7] * de2, t12 = shear * d12;
    t.entry[0][c] = cc * t11 - 2.0 * cs * t12 + ss * t22;
    t.entry[1][c] = ss * t11 + 2.0 * cs * t12 + cc * t22;
    t.entry[2][c] = t33;
    t.entry[3][c] = cs * (t11 - t22) + c2 * t12;
  }
  return t;
}

SymTensor kirchhoff_stress_derivative(const Material& m, const SymTensor& b, const SymTensor& db,
                                      double cohesion) {
  if (is_state_based(m)) {
    SpatialTangent t;
    state_return_of_trial(m, b, {b, cohesion, 0.0, cohesion}, &t);
    return t.apply(db);
  }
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
  return {};
}

}  // namespace otm
