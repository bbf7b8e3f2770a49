// The principal return maps on plastic trial states: ns per call of Modified Cam-Clay
// (reference §7.3; Newton on its unknowns) beside Drucker-Prager's (§7.1; classical closed
// form), each with and without the consistent tangent. The trial states cycle through a small
// set (wet, dry, near critical, a large step) so that branch prediction does not see one state.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

#include "physics/materials/drucker_prager.hpp"
#include "physics/materials/modified_cam_clay.hpp"

namespace {

using Vector3 = std::array<double, 3>;

otm::ModifiedCamClay clay() {
  otm::ModifiedCamClay m;
  m.lambda_star = 0.1;
  m.kappa_star = 0.02;
  m.critical_state_ratio = 1.0;
  m.shear_modulus = 3e6;
  m.reference_pressure = 1e5;
  m.minimum_preconsolidation = 1.0;
  return m;
}

// Trial strains at p'_tr, q_tr (Pa) along a fixed deviatoric direction.
Vector3 clay_trial(const otm::ModifiedCamClay& m, double pressure, double q) {
  const Vector3 direction{-0.8, 0.3, 0.5};  // deviatoric, norm sqrt(0.98)
  const double norm = std::sqrt(0.98);
  const double volumetric = -m.kappa_star * std::log(pressure / m.reference_pressure);
  const double scale = q / (std::sqrt(6.0) * m.shear_modulus * norm);
  return {volumetric / 3.0 + scale * direction[0], volumetric / 3.0 + scale * direction[1],
          volumetric / 3.0 + scale * direction[2]};
}

std::vector<Vector3> clay_trials(const otm::ModifiedCamClay& m) {
  return {clay_trial(m, 1.1e5, 4e4), clay_trial(m, 2e4, 6e4), clay_trial(m, 5e4, 7e4),
          clay_trial(m, 4e5, 3e5)};
}

otm::DruckerPrager footing_soil() {
  otm::DruckerPragerParameters p;
  p.bulk_modulus = 8.333e6;
  p.shear_modulus = 3.846e6;
  p.cohesion = 1e5;
  p.hardening = -1e4;
  p.friction_angle = 20.0 * 3.14159265358979323846 / 180.0;
  p.dilatancy_angle = p.friction_angle;
  p.cone = otm::ConeMatching::outer;
  return otm::DruckerPrager::from(p);
}

// Classical-return trial states of the §7.1 table.
std::vector<Vector3> drucker_prager_trials() {
  return {{-0.06, 0.02, 0.0}, {-0.05, 0.015, 0.002}, {-0.04, 0.03, -0.01}, {-0.07, 0.01, 0.02}};
}

void BM_ModifiedCamClayReturnMap(benchmark::State& state) {
  const otm::ModifiedCamClay m = clay();
  const std::vector<Vector3> trials = clay_trials(m);
  const bool with_tangent = state.range(0) != 0;
  std::array<double, 9> tangent{};
  std::size_t i = 0;
  long iterations = 0, calls = 0;
  for (auto _ : state) {
    const otm::CamClayReturn r =
        m.return_map_with_tangent(trials[i], 1e5, with_tangent ? &tangent : nullptr);
    benchmark::DoNotOptimize(r.tau.data());
    benchmark::DoNotOptimize(tangent.data());
    iterations += r.iterations;
    ++calls;
    i = (i + 1) % trials.size();
  }
  state.counters["newton_iterations"] =
      static_cast<double>(iterations) / static_cast<double>(calls);
}
BENCHMARK(BM_ModifiedCamClayReturnMap)->Arg(0)->Arg(1);

void BM_DruckerPragerReturnMap(benchmark::State& state) {
  const otm::DruckerPrager m = footing_soil();
  const std::vector<Vector3> trials = drucker_prager_trials();
  const bool with_tangent = state.range(0) != 0;
  std::array<double, 9> tangent{};
  std::size_t i = 0;
  for (auto _ : state) {
    const otm::PrincipalReturn r =
        m.return_map_with_tangent(trials[i], m.c0, with_tangent ? &tangent : nullptr);
    benchmark::DoNotOptimize(r.tau.data());
    benchmark::DoNotOptimize(tangent.data());
    i = (i + 1) % trials.size();
  }
}
BENCHMARK(BM_DruckerPragerReturnMap)->Arg(0)->Arg(1);

}  // namespace
