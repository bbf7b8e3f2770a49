// The material part of the implicit scheme's consistent tangent: the directional derivative of
// the Kirchhoff stress with respect to the left Cauchy-Green tensor, dtau = (d tau / d b)[db],
// for an in-plane db (db.zz = 0: plane strain, F_zz = 1).
//   State-based isotropic models (Hencky, Drucker-Prager, Modified Cam-Clay):
//     tau = sum tau_A(eps^tr) n_A (x) n_A of the trial b = sum b_A n_A (x) n_A,
//     eps^tr_A = ln(b_A) / 2 (b_zz kept), tau_A the return map of the committed state. In the
//     principal frame of b (Q^T db Q = d):
//       (Q^T dtau Q)_AA = sum_B (d tau_A / d eps_B) d_BB / (2 b_B)            (the return's block)
//       (Q^T dtau Q)_12 = [(tau_1 - tau_2) / (eps_1 - eps_2)] [(eps_1 - eps_2) / (b_1 - b_2)] d_12
//     (the spin terms), the second factor the Daleckii-Krein divided difference of ln(b) / 2,
//     the first the divided difference of the returned stresses; at eps_1 = eps_2 its limit
//     d tau_1 / d eps_1 - d tau_1 / d eps_2 (the return map is symmetric under swapping the
//     principal values). For Hencky the block is lambda + 2 G delta_AB and the spin factor 2 G.
//   Neo-Hookean with compaction point (total, b = F F^T): tau = G (b - I) + f(J) I, so
//     dtau = G db + J f'(J) tr(b^-1 db) / 2 I.
//   Cauchy-Hencky (total): tau = J s(eps), s the Hencky map read as Cauchy stress, so
//     dtau = J tr(b^-1 db) / 2 s + J s(d eps).
#pragma once

#include <array>

#include "physics/materials/elastic_state.hpp"
#include "physics/materials/material.hpp"

namespace otm {

// The material tangent at one point as a linear map of an in-plane db to dtau:
// dtau_r = sum_c entry[r][c] db_c, r over (xx, yy, zz, xy), c over (xx, yy, xy), db.xy the
// tensor's component (db symmetric).
struct SpatialTangent {
  std::array<std::array<double, 3>, 4> entry{};
  SymTensor apply(const SymTensor& db) const {
    SymTensor t;
    double* out[4] = {&t.xx, &t.yy, &t.zz, &t.xy};
    for (int r = 0; r < 4; ++r)
      *out[r] = entry[r][0] * db.xx + entry[r][1] * db.yy + entry[r][2] * db.xy;
    return t;
  }
};

// Below this difference of two principal log strains the divided difference of the returned
// stresses takes its limit: above it the cancellation in tau_1 - tau_2 costs at most
// epsilon |tau| / 1e-8, 1e-8 of the stress over a strain of order 1, in the tangent.
inline constexpr double kEqualPrincipalStrains = 1e-8;

// The spatial tangent of a state-based isotropic model from its principal form: the frame of
// the trial b (spectrum_of), its principal values (in-plane pair, then zz), the trial principal
// log strains, the returned principal stresses and d tau_A / d eps_B (3x3, row-major).
SpatialTangent principal_spatial_tangent(const InPlaneSpectrum& frame,
                                         const std::array<double, 3>& b,
                                         const std::array<double, 3>& strain,
                                         const std::array<double, 3>& tau,
                                         const std::array<double, 9>& dtau_dstrain);

// dtau at b in the direction db (db.zz ignored: it is 0 in plane strain). For the state-based
// models b is the trial b^e = dF b^e_n dF^T with its b_zz and cohesion the committed c_n (the
// return map's; for Modified Cam-Clay the committed p'_c); for the total models b = F F^T with
// b_zz = 1 and cohesion is not used.
SymTensor kirchhoff_stress_derivative(const Material& m, const SymTensor& b, const SymTensor& db,
                                      double cohesion);

// The log strain's derivative alone, d eps = d ln(b)[db] / 2 (in-plane; d eps_zz = 0).
SymTensor log_strain_derivative(const SymTensor& b, const SymTensor& db);

// (ln a - ln b) / (a - b) for a, b > 0, accurate as b -> a.
double log_divided_difference(double a, double b);

}  // namespace otm
