// State-based skeleton models (b^e advanced by the incremental deformation gradient): the
// state-based Hencky reproduces the total-F Hencky along a stretch + rotation path, the inverse
// maps b^e(tau) invert the stress maps, and the Drucker-Prager elastic range (reference §4.1,
// §7.1) behaves as Hencky with K and G. Only header-documented semantics are used, so these
// tests hold for the return-map implementation too.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/materials/elastic_state.hpp"
#include "physics/materials/material.hpp"

using namespace otm;

namespace {

Tensor2 multiply(const Tensor2& a, const Tensor2& b) {
  return {a.xx * b.xx + a.xy * b.yx, a.xx * b.xy + a.xy * b.yy, a.yx * b.xx + a.yy * b.yx,
          a.yx * b.xy + a.yy * b.yy};
}

double max_abs(const SymTensor& t) {
  return std::max({std::abs(t.xx), std::abs(t.yy), std::abs(t.zz), std::abs(t.xy)});
}

double max_diff(const SymTensor& a, const SymTensor& b) {
  return max_abs({a.xx - b.xx, a.yy - b.yy, a.zz - b.zz, a.xy - b.xy});
}

// Footing soil of reference §4 (K = 8333 kPa, G = 3846 kPa), phi = 20, psi = 10, outer cone.
DruckerPrager footing_soil() {
  DruckerPragerParameters q;
  q.bulk_modulus = 8.333e6;
  q.shear_modulus = 3.846e6;
  q.cohesion = 1e5;
  q.hardening = -1e4;
  q.friction_angle = 20.0 * M_PI / 180.0;
  q.dilatancy_angle = 10.0 * M_PI / 180.0;
  q.cone = ConeMatching::outer;
  return DruckerPrager::from(q);
}

std::array<double, 3> principal(const SymTensor& t) {
  const PrincipalPlane p = principal_plane(t);
  return {p.value1, p.value2, t.zz};
}

}  // namespace

TEST(StateBasedHencky, AgreesWithTotalFAlongStretchAndRotationPath) {
  const Hencky h{10e6, 4e6};
  Tensor2 F;  // identity
  PlasticState state;
  const int steps = 400;
  double worst = 0.0;
  for (int k = 1; k <= steps; ++k) {
    // Stretch 30% in x, compress 20% in y, shear 0.25 and rotate by 1.2 rad over the path.
    const double s = static_cast<double>(k) / steps, s0 = static_cast<double>(k - 1) / steps;
    auto total = [](double t) {
      const double angle = 1.2 * t, c = std::cos(angle), sn = std::sin(angle);
      const Tensor2 U{1.0 + 0.3 * t, 0.25 * t, 0.0, 1.0 - 0.2 * t};
      return multiply(Tensor2{c, -sn, sn, c}, U);
    };
    const Tensor2 now = total(s), before = total(s0);
    const double det = before.det();
    const Tensor2 inverse{before.yy / det, -before.xy / det, -before.yx / det, before.xx / det};
    const Tensor2 f = multiply(now, inverse);  // Delta F = F_{k+1} F_k^-1
    F = multiply(f, F);
    const SymTensor tau_state = h.update(f, state);
    const SymTensor tau_total = h.kirchhoff_stress(F);
    worst = std::max(worst, max_diff(tau_state, tau_total) / max_abs(tau_total));
    EXPECT_NEAR(h.stored_energy_of(state.elastic_b), h.stored_energy(F),
                1e-11 * h.stored_energy(F));
  }
  std::printf("state-based vs total-F Hencky: max relative difference %.3e over %d steps\n", worst,
              steps);
  EXPECT_LE(worst, 1e-12);
  EXPECT_DOUBLE_EQ(state.elastic_b.zz, 1.0);  // plane strain: f_zz = 1
}

TEST(StateBasedHencky, ElasticStateOfAStressInvertsTheStress) {
  const Hencky h{10e6, 4e6};
  const SymTensor tau{-1.2e5, -2.0e5, -0.9e5, 3.0e4};
  const SymTensor b = h.elastic_b_for_stress(tau);
  EXPECT_LE(max_diff(h.stress_of(b), tau), 1e-9 * max_abs(tau));
  // A K0 state (no shear): b_zz differs from 1, and the state keeps it under plane strain.
  PlasticState state{b, 0.0, 0.0};
  const SymTensor kept = h.update(Tensor2{}, state);
  EXPECT_LE(max_diff(kept, tau), 1e-9 * max_abs(tau));
  EXPECT_NE(b.zz, 1.0);
}

TEST(StateBasedMaterial, OedometricK0StateHasNoLateralStrain) {
  // K0 = nu / (1 - nu) is the oedometric ratio: eps_xx = eps_zz = 0 (reference §5).
  const double lambda = 10e6, G = 4e6, nu = lambda / (2 * (lambda + G)), K0 = nu / (1 - nu);
  const Hencky h{lambda, G};
  const double sv = 1.5e5;
  const SymTensor e = log_strain_of_b(h.elastic_b_for_stress({-K0 * sv, -sv, -K0 * sv, 0.0}));
  EXPECT_NEAR(e.xx, 0.0, 1e-15);
  EXPECT_NEAR(e.zz, 0.0, 1e-15);
  EXPECT_NEAR(e.yy, -sv / (lambda + 2 * G), 1e-9 * sv / (lambda + 2 * G));
}

TEST(DruckerPragerState, ConeConstantsOfReference41) {
  const DruckerPrager d = footing_soil();
  EXPECT_NEAR(d.alpha_F, 0.210128, 1e-6);
  EXPECT_NEAR(d.beta, 1.731968, 1e-6);
  EXPECT_NEAR(d.alpha_Q, 0.100329, 1e-6);
}

TEST(DruckerPragerState, ElasticStepInsideTheConeIsHenckyWithKAndG) {
  const DruckerPrager d = footing_soil();
  const Hencky h{d.K - 2.0 * d.G / 3.0, d.G};
  // Start from a compressive K0-like state well inside the cone, then a small shear step.
  const SymTensor tau0{-1.0e5, -2.0e5, -1.0e5, 0.0};
  PlasticState dp_state{d.elastic_b_for_stress(tau0), d.c0, 0.0};
  PlasticState h_state{h.elastic_b_for_stress(tau0), 0.0, 0.0};
  EXPECT_LE(max_diff(dp_state.elastic_b, h_state.elastic_b), 1e-14);
  EXPECT_LE(max_diff(d.stress_of(dp_state.elastic_b), tau0), 1e-9 * max_abs(tau0));
  const Tensor2 f{1.0, 2e-3, 0.0, 1.0 - 1e-3};
  ReturnMode mode = ReturnMode::apex;
  const SymTensor tau = d.update(f, dp_state, &mode);
  EXPECT_EQ(mode, ReturnMode::elastic);
  ASSERT_LT(d.yield(principal(tau), dp_state.cohesion), 0.0);
  EXPECT_LE(max_diff(tau, h.update(f, h_state)), 1e-9 * max_abs(tau));
  EXPECT_EQ(dp_state.cohesion, d.c0);
  EXPECT_EQ(dp_state.plastic_strain, 0.0);
  EXPECT_NEAR(d.stored_energy_of(dp_state.elastic_b), h.stored_energy_of(h_state.elastic_b),
              1e-10 * h.stored_energy_of(h_state.elastic_b));
}

TEST(DruckerPragerState, MaterialInterfaceUsesTheElasticTrialAndTheState) {
  const Material m = footing_soil();
  EXPECT_TRUE(is_state_based(m));
  EXPECT_TRUE(is_state_based(Material{Hencky{1e6, 1e6}}));
  EXPECT_FALSE(is_state_based(Material{NeoHookeanCompaction{1e6, 1e6, 0.3}}));
  const Tensor2 F{1.1, 0.0, 0.0, 1.0};  // J = 1.1
  // The trial stress of the critical time step is the elastic one, without the return map: of
  // f b f^T for Drucker-Prager (here a shear far beyond yield), of f F for the total models.
  const Tensor2 shear{1.0, 0.2, 0.0, 1.0};
  const SymTensor b0{1.0, 1.0, 1.0, 0.0};
  const SymTensor trial = trial_kirchhoff_stress(m, shear, F, b0);
  EXPECT_LE(
      max_diff(trial, std::get<DruckerPrager>(m).stress_of(push_forward_elastic_b(shear, b0))),
      0.0);
  PlasticState yielding;
  yielding.cohesion = 1e5;
  ReturnMode mode = ReturnMode::elastic;
  const SymTensor returned = advance_state(m, shear, yielding, &mode);
  EXPECT_NE(mode, ReturnMode::elastic);
  EXPECT_GT(std::abs(trial.xy), 2.0 * std::abs(returned.xy));
  const Material total = NeoHookeanCompaction{29e6, 7e6, 0.42};
  const Tensor2 fF{1.1, 0.2, 0.0, 1.0};  // shear F
  EXPECT_LE(max_diff(trial_kirchhoff_stress(total, shear, F, b0), kirchhoff_stress(total, fF)),
            0.0);
  PlasticState state;
  state.cohesion = 1e5;
  const SymTensor tau = advance_state(m, Tensor2{1.0, 0.0, 0.0, 1.0 - 1e-3}, state, nullptr);
  EXPECT_LT(tau.yy, 0.0);
  EXPECT_NEAR(stored_energy(m, F, state.elastic_b),
              std::get<DruckerPrager>(m).stored_energy_of(state.elastic_b), 0.0);
}
