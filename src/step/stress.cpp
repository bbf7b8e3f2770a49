#include <algorithm>

#include "core/format.hpp"
#include "physics/materials/elastic_state.hpp"
#include "physics/materials/state_return.hpp"
#include "step/phases.hpp"
#include "step/return_map_failure.hpp"

namespace otm {

namespace {

// Kirchhoff stress of point i: of F for the total model; for the state-based models the point
// state advances by the step's incremental gradient, which is then consumed (reset to I), and
// the plastic dissipation V0 tau : delta eps^p of the step is recorded. A return map that did
// not converge (Modified Cam-Clay) leaves the point as it was and gives converged = false.
StateStep point_kirchhoff_stress(Points& p, const Material& material, Scratch& scratch, long i) {
  if (!is_state_based(material))
    return {kirchhoff_stress(material, Tensor2{p.Fxx[i], p.Fxy[i], p.Fyx[i], p.Fyy[i]})};
  const Tensor2 f{p.dFxx[i], p.dFxy[i], p.dFyx[i], p.dFyy[i]};
  PlasticState state{
      {p.be_xx[i], p.be_yy[i], p.be_zz[i], p.be_xy[i]}, p.cohesion[i], p.plastic_strain[i]};
  const SymTensor previous_b = state.elastic_b;
  ReturnMode mode = ReturnMode::elastic;
  const StateStep step = advance_state(material, f, state, p.preconsolidation[i], &mode);
  if (!step.converged) return step;
  const SymTensor& tau = step.tau;
  p.be_xx[i] = state.elastic_b.xx;
  p.be_yy[i] = state.elastic_b.yy;
  p.be_zz[i] = state.elastic_b.zz;
  p.be_xy[i] = state.elastic_b.xy;
  p.cohesion[i] = state.cohesion;
  p.plastic_strain[i] = state.plastic_strain;
  p.return_mode[i] = static_cast<std::int8_t>(mode);
  p.dFxx[i] = p.dFyy[i] = 1.0;
  p.dFxy[i] = p.dFyx[i] = 0.0;
  double dissipation = 0.0;
  if (mode != ReturnMode::elastic) {
    // delta eps^p = eps_tr - eps^e_{k+1} (coaxial, reference §7.1 step 7).
    // The trial state is recomputed only for the (few) plastic points of the step.
    const SymTensor trial_b = push_forward_elastic_b(f, previous_b);
    const SymTensor e_tr = log_strain_of_b(trial_b), e = log_strain_of_b(state.elastic_b);
    const SymTensor plastic{e_tr.xx - e.xx, e_tr.yy - e.yy, e_tr.zz - e.zz, e_tr.xy - e.xy};
    dissipation = p.volume0[i] * double_contraction(tau, plastic);
  }
  scratch.plastic_dissipation[i] = dissipation;
  return step;
}

// Point i takes the return r its step has already evaluated (the implicit scheme's converged
// iterate, so r.converged): the state (p'_c too), mode and dissipation of r, the step's
// incremental gradient consumed.
SymTensor commit_return(Points& p, Scratch& scratch, long i, const StateReturn& r) {
  p.be_xx[i] = r.state.elastic_b.xx;
  p.be_yy[i] = r.state.elastic_b.yy;
  p.be_zz[i] = r.state.elastic_b.zz;
  p.be_xy[i] = r.state.elastic_b.xy;
  p.cohesion[i] = r.state.cohesion;
  p.plastic_strain[i] = r.state.plastic_strain;
  p.preconsolidation[i] = r.state.preconsolidation;
  p.return_mode[i] = static_cast<std::int8_t>(r.mode);
  p.dFxx[i] = p.dFyy[i] = 1.0;
  p.dFxy[i] = p.dFyx[i] = 0.0;
  scratch.plastic_dissipation[i] = p.volume0[i] * r.dissipation;
  return r.tau;
}

// V (sigma' - p I) and V p of point i for the gather of phase 8.
void store_stress_resultants(const Points& p, long i, bool with_water, Caches& caches) {
  const double V = p.volume[i], pw = p.pore_pressure[i];
  caches.total_stress_xx_V[i] = V * (p.sxx[i] - pw);
  caches.total_stress_yy_V[i] = V * (p.syy[i] - pw);
  caches.total_stress_xy_V[i] = V * p.sxy[i];
  if (with_water) caches.pore_pressure_V[i] = V * pw;
}

}  // namespace

void effective_stress(Points& p, const Settings& settings, Caches& caches, Scratch& scratch,
                      const std::vector<StateReturn>* committed) {
  const long np = static_cast<long>(p.count);
  const bool with_water = !settings.dry;
  // The elastic metric follows b^e (lme_metric.hpp); for the total-F models b^e = F F^T, which
  // the push-forward of phase 3 already gives.
  const bool elastic_metric =
      settings.lme.metric == LmeMetric::elastic && is_state_based(settings.material);
  const double beta = settings.lme.beta();
  long first_failure = np;  // the lowest point whose return map did not converge
#pragma omp parallel for schedule(static) reduction(min : first_failure)
  for (long i = 0; i < np; ++i) {
    const StateStep step = committed && !committed->empty()
                               ? StateStep{commit_return(p, scratch, i, (*committed)[i])}
                               : point_kirchhoff_stress(p, settings.material, scratch, i);
    if (!step.converged) {
      first_failure = std::min(first_failure, i);
      continue;
    }
    const SymTensor& tau = step.tau;
    if (elastic_metric) {
      const Metric b = bounded_size(
          metric_of_stretch(beta, p.be_xx[i], p.be_xy[i], p.be_yy[i], p.reference_stretch_xx[i],
                            p.reference_stretch_xy[i], p.reference_stretch_yy[i]),
          beta, p.J[i], settings.lme.max_size_ratio);
      p.metric_xx[i] = b.xx;
      p.metric_xy[i] = b.xy;
      p.metric_yy[i] = b.yy;
    }
    const double inv_J = 1.0 / p.J[i];
    p.sxx[i] = tau.xx * inv_J;
    p.syy[i] = tau.yy * inv_J;
    p.szz[i] = tau.zz * inv_J;
    p.sxy[i] = tau.xy * inv_J;
    store_stress_resultants(p, i, with_water, caches);
  }
  if (first_failure < np) {
    const auto i = static_cast<std::size_t>(first_failure);
    throw ReturnMapFailure(
        i, format("the return map of %s did not converge (J = %.6g, p'_c = %.6g Pa; its state "
                  "and stress are left as they were); a smaller time.cfl or time.dt takes "
                  "smaller strain increments",
                  point_label(p, i).c_str(), p.J[i], p.preconsolidation[i]));
  }
}

void stress_resultants(const Points& points, bool with_water, Caches& caches) {
  const long np = static_cast<long>(points.count);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < np; ++i) store_stress_resultants(points, i, with_water, caches);
}

}  // namespace otm
