#include "physics/materials/state_return.hpp"

#include <cmath>

namespace otm {

namespace {

// The principal return of any state-based model from the committed state: Hencky's and
// Drucker-Prager's through principal_return, Modified Cam-Clay's through its own return map,
// whose p'_c goes to preconsolidation and its plastic shear strain to delta_plastic_strain.
struct Principal {
  PrincipalReturn r;
  double preconsolidation = 0.0;
  bool converged = true;
};

Principal principal_of(const Material& m, const std::array<double, 3>& strain,
                       const PlasticState& committed, std::array<double, 9>* tangent) {
  Principal out;
  if (const auto* mcc = std::get_if<ModifiedCamClay>(&m)) {
    const CamClayReturn c =
        mcc->return_map_with_tangent(strain, committed.preconsolidation, tangent);
    out.r.tau = c.tau;
    out.r.elastic_strain = c.elastic_strain;
    out.r.delta_gamma = c.delta_gamma;
    out.r.cohesion = committed.cohesion;
    out.r.delta_plastic_strain = c.delta_shear;
    out.r.mode = c.branch == CamClayBranch::plastic ? ReturnMode::classical : ReturnMode::elastic;
    out.preconsolidation = c.preconsolidation;
    out.converged = c.converged;
    return out;
  }
  out.r = principal_return(m, strain, committed.cohesion, tangent);
  out.preconsolidation = committed.preconsolidation;
  return out;
}

}  // namespace

StateReturn state_return(const Material& m, const Tensor2& dF, const PlasticState& committed,
                         SpatialTangent* tangent) {
  return state_return_of_trial(m, push_forward_elastic_b(dF, committed.elastic_b), committed,
                               tangent);
}

StateReturn state_return_of_trial(const Material& m, const SymTensor& trial_b,
                                  const PlasticState& committed, SpatialTangent* tangent) {
  StateReturn out;
  out.trial_b = trial_b;
  const InPlaneSpectrum frame = spectrum_of(trial_b);
  const std::array<double, 3> b{frame.value1, frame.value2, trial_b.zz};
  const std::array<double, 3> strain{0.5 * std::log(b[0]), 0.5 * std::log(b[1]),
                                     0.5 * std::log(b[2])};
  std::array<double, 9> dtau{};
  const Principal principal = principal_of(m, strain, committed, tangent ? &dtau : nullptr);
  const PrincipalReturn& r = principal.r;
  out.tau = compose(r.tau[0], r.tau[1], r.tau[2], frame);
  out.mode = r.mode;
  out.converged = principal.converged;
  if (tangent) *tangent = principal_spatial_tangent(frame, b, strain, r.tau, dtau);
  if (!out.converged) {
    out.state = committed;
    return out;
  }
  const std::array<double, 3>& e = r.elastic_strain;
  out.state.elastic_b =
      compose(std::exp(2.0 * e[0]), std::exp(2.0 * e[1]), std::exp(2.0 * e[2]), frame);
  out.state.cohesion = r.cohesion;
  out.state.plastic_strain = committed.plastic_strain + r.delta_plastic_strain;
  out.state.preconsolidation = principal.preconsolidation;
  // delta eps^p = eps^tr - eps^e, coaxial with tau (reference §7.1 step 7).
  if (r.mode != ReturnMode::elastic) {
    for (int a = 0; a < 3; ++a) out.dissipation += r.tau[a] * (strain[a] - e[a]);
  }
  return out;
}

}  // namespace otm
