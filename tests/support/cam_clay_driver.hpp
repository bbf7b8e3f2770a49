// Material-point drivers for the Modified Cam-Clay element tests (reference §7.3): a point with
// fixed principal axes that takes principal log-strain increments through the return map, and
// the drained triaxial step that solves for the lateral strain holding the lateral Kirchhoff
// stress. With fixed axes the elastic log strains add up exactly, so ln J is the sum of the
// applied increments.
#pragma once

#include <array>
#include <cmath>

#include "physics/materials/modified_cam_clay.hpp"

namespace otm::test {

struct CamClayPoint {
  std::array<double, 3> elastic_strain{};  // principal elastic log strains (fixed axes)
  std::array<double, 3> strain{};          // total principal log strains
  double preconsolidation = 0.0;
  CamClayReturn last{};

  // A point at an isotropic p'_0 with p'_c0 = R0 p'_0.
  static CamClayPoint isotropic(const ModifiedCamClay& m, double pressure, double ratio) {
    CamClayPoint point;
    const double volumetric = -m.kappa_star * std::log(pressure / m.reference_pressure);
    point.elastic_strain = {volumetric / 3.0, volumetric / 3.0, volumetric / 3.0};
    point.preconsolidation = ratio * pressure;
    return point;
  }

  std::array<double, 3> trial(const std::array<double, 3>& increment) const {
    return {elastic_strain[0] + increment[0], elastic_strain[1] + increment[1],
            elastic_strain[2] + increment[2]};
  }

  // Applies the increment and commits the return (even a non-converged one: the tests check).
  const CamClayReturn& step(const ModifiedCamClay& m, const std::array<double, 3>& increment) {
    last = m.return_map(trial(increment), preconsolidation);
    for (int a = 0; a < 3; ++a) strain[a] += increment[a];
    elastic_strain = last.elastic_strain;
    preconsolidation = last.preconsolidation;
    return last;
  }

  double log_j() const { return strain[0] + strain[1] + strain[2]; }
  double pressure() const { return ModifiedCamClay::mean_pressure(last.tau); }
  double q() const { return ModifiedCamClay::deviatoric_stress(last.tau); }
};

// Drained triaxial step: axial increment d_axial on axis 0, and the common lateral increment
// (axes 1, 2) for which tau_1 = tau_2 = lateral_tau, by Newton with the consistent tangent.
// Returns the Newton iterations taken, or -1 if the lateral stress was not matched.
inline int drained_triaxial_step(const ModifiedCamClay& m, CamClayPoint& point, double d_axial,
                                 double lateral_tau, double* lateral_guess) {
  double lateral = *lateral_guess;
  const double scale = std::abs(lateral_tau);
  for (int iteration = 0; iteration < 30; ++iteration) {
    std::array<double, 9> C{};
    const CamClayReturn r = m.return_map_with_tangent(point.trial({d_axial, lateral, lateral}),
                                                      point.preconsolidation, &C);
    const double residual = r.tau[1] - lateral_tau;
    if (r.converged && std::abs(residual) <= 1e-12 * scale) {
      point.step(m, {d_axial, lateral, lateral});
      *lateral_guess = lateral;
      return iteration;
    }
    lateral -= residual / (C[3 * 1 + 1] + C[3 * 1 + 2]);
  }
  return -1;
}

}  // namespace otm::test
