// Finite-strain Modified Cam-Clay (physics/materials/modified_cam_clay.cpp; reference §7.3): the
// consistent principal tangent against central differences, and the element tests against the
// closed forms of §7.3 (isotropic, undrained, drained triaxial), the energy of an elastic cycle,
// objectivity, the report of non-convergence and the behaviour as p' -> 0. Units: kPa.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "physics/materials/modified_cam_clay.hpp"
#include "support/cam_clay_driver.hpp"
#include "support/plane_tensors.hpp"

using namespace otm;

namespace {

using Vector3 = std::array<double, 3>;
using Matrix3 = std::array<double, 9>;
using test::CamClayPoint;

// The §7.3 example soil: lambda* = 0.1, kappa* = 0.02, M = 1, with G = 3 MPa and p'_ref =
// p'_0 = 100 kPa.
ModifiedCamClay example_clay() {
  ModifiedCamClay m;
  m.lambda_star = 0.1;
  m.kappa_star = 0.02;
  m.critical_state_ratio = 1.0;
  m.shear_modulus = 3000.0;
  m.reference_pressure = 100.0;
  m.minimum_preconsolidation = 1e-3;
  return m;
}

// Trial log strains with trial p' and q along a deviatoric direction (normalised here).
Vector3 trial_strain(const ModifiedCamClay& m, double pressure, double q, Vector3 direction) {
  const double mean = (direction[0] + direction[1] + direction[2]) / 3.0;
  double norm = 0.0;
  for (double& d : direction) {
    d -= mean;
    norm += d * d;
  }
  norm = std::sqrt(norm);
  const double volumetric = -m.kappa_star * std::log(pressure / m.reference_pressure);
  const double deviator = norm > 0.0 ? q / (std::sqrt(6.0) * m.shear_modulus * norm) : 0.0;
  Vector3 strain{};
  for (int a = 0; a < 3; ++a) strain[a] = volumetric / 3.0 + deviator * direction[a];
  return strain;
}

const Vector3 kCompression{-2.0, 1.0, 1.0};
const Vector3 kGeneralLode{-0.8, 0.3, 0.5};

double max_abs(const Matrix3& C) {
  double result = 0.0;
  for (double v : C) result = std::max(result, std::abs(v));
  return result;
}

// max |C_FD - C| / max |C| with central differences of step h.
double tangent_error(const ModifiedCamClay& m, const Vector3& strain, double pc, double h) {
  Matrix3 C{};
  m.return_map_with_tangent(strain, pc, &C);
  Matrix3 fd{};
  for (int b = 0; b < 3; ++b) {
    Vector3 plus = strain, minus = strain;
    plus[b] += h;
    minus[b] -= h;
    const CamClayReturn rp = m.return_map(plus, pc), rm = m.return_map(minus, pc);
    EXPECT_TRUE(rp.converged && rm.converged);
    for (int a = 0; a < 3; ++a) fd[3 * a + b] = (rp.tau[a] - rm.tau[a]) / (2.0 * h);
  }
  double error = 0.0;
  for (int i = 0; i < 9; ++i) error = std::max(error, std::abs(fd[i] - C[i]));
  return error / max_abs(C);
}

Tensor2 stretch(double axial_log_strain) {  // isochoric plane strain diag(e^a, e^-a)
  return {std::exp(axial_log_strain), 0.0, 0.0, std::exp(-axial_log_strain)};
}

std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  return text;
}

Vector3 principal_of(const SymTensor& t) {
  return test::principal_values(t);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Consistent tangent d tau_A / d eps^tr_B against central differences. h = 1e-7: the truncation
// error (h/kappa*)^2 ~ 3e-11 of entries ~ p'/kappa*, and the Newton tolerance 1e-12 adds at
// most ~1e-12 p' / h ~ 1e-7 of them (measured: <= 2e-10, 5e-9 at small p').

TEST(ModifiedCamClayTangent, ElasticIsTheHyperelasticTangent) {
  const ModifiedCamClay m = example_clay();
  const Vector3 strain = trial_strain(m, 80.0, 30.0, kGeneralLode);
  const CamClayReturn r = m.return_map(strain, 100.0);
  EXPECT_EQ(r.branch, CamClayBranch::elastic);
  EXPECT_LE(tangent_error(m, strain, 100.0, 1e-7), 1e-7);
}

struct TangentCase {
  const char* name;
  double pressure, q, pc;
  Vector3 direction;
};

TEST(ModifiedCamClayTangent, PlasticMatchesFiniteDifferences) {
  const ModifiedCamClay m = example_clay();
  const TangentCase cases[] = {
      {"loose (wet), compression", 110.0, 40.0, 100.0, kCompression},
      {"loose (wet), general Lode angle", 95.0, 60.0, 100.0, kGeneralLode},
      {"dense (dry)", 20.0, 60.0, 100.0, kGeneralLode},
      {"near the critical state", 50.0, 70.0, 100.0, kCompression},
      {"isotropic trial", 150.0, 0.0, 100.0, kCompression},
      {"small p'", 0.01, 5.0, 100.0, kGeneralLode},
      {"large step", 400.0, 300.0, 100.0, kGeneralLode},
  };
  for (const TangentCase& c : cases) {
    const Vector3 strain = trial_strain(m, c.pressure, c.q, c.direction);
    const CamClayReturn r = m.return_map(strain, c.pc);
    ASSERT_EQ(r.branch, CamClayBranch::plastic) << c.name;
    ASSERT_TRUE(r.converged) << c.name;
    EXPECT_FALSE(r.on_floor) << c.name;
    const double error = tangent_error(m, strain, c.pc, 1e-7);
    EXPECT_LE(error, 1e-7) << c.name;
    RecordProperty(c.name, scientific(error));
  }
}

TEST(ModifiedCamClayTangent, OnTheFloorMatchesFiniteDifferences) {
  const ModifiedCamClay m = example_clay();
  // p'_c just above the floor and a dilating trial: the step softens past the floor.
  const double pc = 1.2 * m.minimum_preconsolidation;
  const Vector3 strain = trial_strain(m, 1e-7, 10.0, kGeneralLode);
  const CamClayReturn r = m.return_map(strain, pc);
  ASSERT_TRUE(r.converged);
  ASSERT_TRUE(r.on_floor);
  EXPECT_EQ(r.preconsolidation, m.minimum_preconsolidation);
  const double error = tangent_error(m, strain, pc, 1e-7);
  EXPECT_LE(error, 1e-7);
  RecordProperty("floor_tangent_error", scientific(error));
}

// ---------------------------------------------------------------------------------------------
// The return itself.

TEST(ModifiedCamClayReturnMap, EndsOnTheYieldSurfaceWithTheHardenedPreconsolidation) {
  const ModifiedCamClay m = example_clay();
  for (const TangentCase& c : {TangentCase{"wet", 110.0, 40.0, 100.0, kCompression},
                               TangentCase{"dry", 20.0, 60.0, 100.0, kGeneralLode},
                               TangentCase{"large", 400.0, 300.0, 100.0, kGeneralLode}}) {
    const CamClayReturn r = m.return_map(trial_strain(m, c.pressure, c.q, c.direction), c.pc);
    ASSERT_TRUE(r.converged) << c.name;
    const double p = ModifiedCamClay::mean_pressure(r.tau);
    EXPECT_LE(std::abs(m.yield(r.tau, r.preconsolidation)), 1e-10 * p * r.preconsolidation)
        << c.name;
    EXPECT_NEAR(r.preconsolidation,
                c.pc * std::exp(-r.delta_volumetric / (m.lambda_star - m.kappa_star)),
                1e-12 * r.preconsolidation)
        << c.name;
    // Elastic strains and stress agree (p' = p'_ref exp(-eps_v^e / kappa*)).
    const double volumetric = r.elastic_strain[0] + r.elastic_strain[1] + r.elastic_strain[2];
    EXPECT_NEAR(p, m.reference_pressure * std::exp(-volumetric / m.kappa_star), 1e-10 * p);
    // Associated flow: d eps_v^p = -d gamma (2 p' - p'_c), d eps_s^p = 2 d gamma q / M^2.
    EXPECT_NEAR(r.delta_volumetric, -r.delta_gamma * (2.0 * p - r.preconsolidation), 1e-12);
    EXPECT_GT(r.delta_gamma, 0.0);
    EXPECT_LE(r.iterations, 12) << c.name;
  }
}

TEST(ModifiedCamClayReturnMap, ConvergesOverAWideRangeOfTrialStates) {
  const ModifiedCamClay m = example_clay();
  int worst = 0;
  for (double pressure : {1e-4, 1e-2, 1.0, 30.0, 70.0, 100.0, 300.0, 3000.0}) {
    for (double q : {0.0, 1.0, 50.0, 500.0, 5000.0}) {
      for (double pc : {1e-2, 10.0, 100.0, 1000.0}) {
        const CamClayReturn r = m.return_map(trial_strain(m, pressure, q, kGeneralLode), pc);
        EXPECT_TRUE(r.converged) << pressure << " " << q << " " << pc;
        for (double t : r.tau) EXPECT_TRUE(std::isfinite(t));
        worst = std::max(worst, r.iterations);
      }
    }
  }
  EXPECT_LE(worst, 30);
  RecordProperty("most_iterations", worst);
}

TEST(ModifiedCamClayReturnMap, IterationLimitIsReportedNotCapped) {
  ModifiedCamClay m = example_clay();
  m.max_iterations = 1;
  const Vector3 strain = trial_strain(m, 400.0, 300.0, kGeneralLode);
  const CamClayReturn r = m.return_map(strain, 100.0);
  EXPECT_EQ(r.branch, CamClayBranch::plastic);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 1);
  // update() leaves the state as it was.
  CamClayState state = m.initial_state(100.0, 100.0);
  const CamClayState before = state;
  const CamClayStep step = m.update(stretch(-0.3), state);
  EXPECT_FALSE(step.principal.converged);
  EXPECT_EQ(state.preconsolidation, before.preconsolidation);
  EXPECT_EQ(state.elastic_b.xx, before.elastic_b.xx);
  EXPECT_EQ(state.elastic_b.yy, before.elastic_b.yy);
  // With the default limit the same step converges.
  m.max_iterations = ModifiedCamClay{}.max_iterations;
  EXPECT_TRUE(m.return_map(strain, 100.0).converged);
  EXPECT_TRUE(m.update(stretch(-0.3), state).principal.converged);
}

// ---------------------------------------------------------------------------------------------
// §7.3 item 1: isotropic compression on the NCL and unloading.

TEST(ModifiedCamClayIsotropic, NormalCompressionAndSwellingLines) {
  const ModifiedCamClay m = example_clay();
  const double p0 = 100.0;
  CamClayPoint point = CamClayPoint::isotropic(m, p0, 1.0);
  double worst = 0.0;
  const double d = -1e-3 / 3.0;
  for (int i = 0; i < 300; ++i) {  // ln J to -0.3
    point.step(m, {d, d, d});
    ASSERT_TRUE(point.last.converged);
    ASSERT_EQ(point.last.branch, CamClayBranch::plastic);
    worst =
        std::max(worst, std::abs(point.log_j() + m.lambda_star * std::log(point.pressure() / p0)));
    EXPECT_NEAR(point.q(), 0.0, 1e-9);
  }
  EXPECT_LE(worst, 1e-6);
  RecordProperty("ncl_error", scientific(worst));
  const double p1 = point.pressure(), log_j1 = point.log_j();
  EXPECT_NEAR(p1, p0 * std::exp(0.3 / m.lambda_star), 1e-6 * p1);
  worst = 0.0;
  for (int i = 0; i < 100; ++i) {  // unload by ln J = +0.1
    point.step(m, {-d, -d, -d});
    ASSERT_EQ(point.last.branch, CamClayBranch::elastic);
    worst = std::max(
        worst, std::abs(point.log_j() - log_j1 + m.kappa_star * std::log(point.pressure() / p1)));
  }
  EXPECT_LE(worst, 1e-6);
  RecordProperty("swelling_error", scientific(worst));
  // Reloading is elastic up to the preconsolidation, then rejoins the NCL.
  for (int i = 0; i < 150; ++i) point.step(m, {d, d, d});
  EXPECT_NEAR(point.log_j() + m.lambda_star * std::log(point.pressure() / p0), 0.0, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// §7.3 item 2: undrained (isochoric plane-strain F) compression through update().

namespace {
struct UndrainedResult {
  double pressure, q;
  double path_error;       // max |q - M sqrt(p'(p'_c - p'))| / q over the yielding steps
  double hardening_error;  // max |p'_c - p'_c0 (p'_0/p')^(kappa/(lambda-kappa))| / p'_c
  double elastic_drift;    // max |p' - p'_0| / p'_0 before the first yield
  double first_yield_q;
};

UndrainedResult undrained_compression(const ModifiedCamClay& m, double p0, double ratio, int steps,
                                      double step_strain) {
  CamClayState state = m.initial_state(p0, ratio * p0);
  const double pc0 = state.preconsolidation;
  const double exponent = m.kappa_star / (m.lambda_star - m.kappa_star);
  UndrainedResult result{0.0, 0.0, 0.0, 0.0, 0.0, -1.0};
  for (int i = 0; i < steps; ++i) {
    const CamClayStep step = m.update(stretch(-step_strain), state);
    EXPECT_TRUE(step.principal.converged);
    const Vector3 tau = principal_of(step.tau);
    const double p = ModifiedCamClay::mean_pressure(tau),
                 q = ModifiedCamClay::deviatoric_stress(tau);
    if (step.principal.branch == CamClayBranch::elastic) {
      result.elastic_drift = std::max(result.elastic_drift, std::abs(p - p0) / p0);
    } else {
      if (result.first_yield_q < 0.0) result.first_yield_q = q;
      const double pc = pc0 * std::pow(p0 / p, exponent);
      const double path_q = m.critical_state_ratio * std::sqrt(p * (pc - p));
      result.path_error = std::max(result.path_error, std::abs(q - path_q) / q);
      result.hardening_error =
          std::max(result.hardening_error, std::abs(state.preconsolidation - pc) / pc);
    }
    result.pressure = p;
    result.q = q;
  }
  return result;
}
}  // namespace

TEST(ModifiedCamClayUndrained, CriticalStateAndStressPathForThreeOverconsolidationRatios) {
  ModifiedCamClay m = example_clay();
  const double p0 = 100.0;
  m.reference_pressure = p0;
  const double Lambda = 1.0 - m.kappa_star / m.lambda_star;
  for (double ratio : {1.0, 1.5, 4.0}) {
    // 2000 steps of 5e-4 in axial log strain: to -1.0.
    const UndrainedResult r = undrained_compression(m, p0, ratio, 2000, 5e-4);
    const double pf = p0 * std::pow(ratio / 2.0, Lambda);
    const double qf = m.critical_state_ratio * pf;
    EXPECT_NEAR(r.pressure, pf, 5e-3 * pf) << "R0 = " << ratio;
    EXPECT_NEAR(r.q, qf, 5e-3 * qf) << "R0 = " << ratio;
    EXPECT_LE(r.path_error, 1e-9) << "R0 = " << ratio;
    EXPECT_LE(r.hardening_error, 1e-9) << "R0 = " << ratio;
    EXPECT_LE(r.elastic_drift, 1e-12) << "R0 = " << ratio;
    if (ratio > 1.0) {
      // Elastic up to q_y = M sqrt(p'_0 (p'_c0 - p'_0)); the first plastic step passes it.
      const double qy = m.critical_state_ratio * std::sqrt(p0 * (ratio * p0 - p0));
      EXPECT_GE(r.first_yield_q, qy * (1.0 - 1e-3)) << "R0 = " << ratio;
      EXPECT_LE(r.first_yield_q, qy * 1.05) << "R0 = " << ratio;
    }
    const std::string key = "R0_" + std::to_string(ratio).substr(0, 3);
    RecordProperty(key + "_pf_error", scientific(r.pressure / pf - 1.0));
    RecordProperty(key + "_qf_error", scientific(r.q / qf - 1.0));
    RecordProperty(key + "_path_error", scientific(r.path_error));
  }
}

// Example of §7.3 item 2: p'_f = 57.43 kPa for R0 = 1.
TEST(ModifiedCamClayUndrained, ReferenceExampleValue) {
  const ModifiedCamClay m = example_clay();
  const UndrainedResult r = undrained_compression(m, 100.0, 1.0, 2000, 5e-4);
  EXPECT_NEAR(r.pressure, 57.43, 5e-3 * 57.43);
}

// ---------------------------------------------------------------------------------------------
// §7.3 item 3: drained triaxial compression, lateral Kirchhoff stress held at -p'_0.
// Every converged state lies exactly on q = 3 (p' - p'_0) (the driver holds it) and on f = 0
// with the hardening law, so -ln J = kappa* ln(p'/p'_0) + (lambda* - kappa*) ln(p'_c/p'_0) at
// each step, whatever the step size. Only the approach to eta = M is gradual, and that sets the
// tolerance: at -1.0 axial log strain in steps of 1e-3 the measured gap in p' is below 1e-4 of
// p'_f, so 1e-3 on p'_f and 2e-4 on -ln J_f (d(-ln J)/d ln p' = lambda* near failure) leave
// a margin of ten.

TEST(ModifiedCamClayDrained, TriaxialFailureAndVolumetricStrain) {
  const ModifiedCamClay m = example_clay();
  const double p0 = 100.0, M = m.critical_state_ratio;
  CamClayPoint point = CamClayPoint::isotropic(m, p0, 1.0);
  double lateral = 0.0, path_error = 0.0, volume_error = 0.0;
  int most_iterations = 0;
  for (int i = 0; i < 1000; ++i) {
    const int iterations = test::drained_triaxial_step(m, point, -1e-3, -p0, &lateral);
    ASSERT_GE(iterations, 0) << "step " << i;
    most_iterations = std::max(most_iterations, iterations);
    const double p = point.pressure(), q = point.q();
    path_error = std::max(path_error, std::abs(q - 3.0 * (p - p0)) / p0);
    if (point.last.branch == CamClayBranch::plastic) {
      const double pc = p + q * q / (M * M * p);
      const double expected =
          m.kappa_star * std::log(p / p0) + (m.lambda_star - m.kappa_star) * std::log(pc / p0);
      volume_error = std::max(volume_error, std::abs(-point.log_j() - expected));
    }
  }
  const double pf = 3.0 * p0 / (3.0 - M);
  const double volumetric_f =
      m.kappa_star * std::log(pf / p0) + (m.lambda_star - m.kappa_star) * std::log(2.0 * pf / p0);
  EXPECT_NEAR(volumetric_f, 0.09600, 5e-6);
  EXPECT_LE(path_error, 1e-11);
  EXPECT_LE(volume_error, 1e-10);
  EXPECT_NEAR(point.pressure(), pf, 1e-3 * pf);
  EXPECT_NEAR(point.q(), M * pf, 1e-3 * pf);
  EXPECT_NEAR(-point.log_j(), volumetric_f, 2e-4);
  RecordProperty("pf_error", scientific(point.pressure() / pf - 1.0));
  RecordProperty("volumetric_error", scientific(-point.log_j() - volumetric_f));
  RecordProperty("most_lateral_iterations", most_iterations);
}

// ---------------------------------------------------------------------------------------------
// Hyperelasticity: the elastic stress is the derivative of the stored energy, and a closed
// elastic strain cycle (volumetric, then shear, then both undone: it encloses an area, so a
// law without a potential, such as G proportional to p', would not close) gives back its work.

TEST(ModifiedCamClayEnergy, ElasticCycleClosesItsWork) {
  const ModifiedCamClay m = example_clay();
  CamClayState state = m.initial_state(100.0, 1000.0);
  const double start_energy = m.stored_energy_of(state.elastic_b);
  // Legs in in-plane log strains (x, y), fixed axes, trapezoidal work tau : d eps.
  const std::array<std::array<double, 2>, 4> legs{
      {{-0.01, -0.01}, {-0.01, 0.01}, {0.01, 0.01}, {0.01, -0.01}}};
  const int steps = 2000;
  SymTensor tau = m.stress_of(state.elastic_b);
  double work = 0.0, loading_work = 0.0;
  for (std::size_t leg = 0; leg < legs.size(); ++leg) {
    const double dx = legs[leg][0] / steps, dy = legs[leg][1] / steps;
    for (int i = 0; i < steps; ++i) {
      const CamClayStep step = m.update({std::exp(dx), 0.0, 0.0, std::exp(dy)}, state);
      ASSERT_EQ(step.principal.branch, CamClayBranch::elastic);
      work += 0.5 * ((tau.xx + step.tau.xx) * dx + (tau.yy + step.tau.yy) * dy);
      tau = step.tau;
    }
    if (leg == 1) {
      loading_work = work;
      const double energy_change = m.stored_energy_of(state.elastic_b) - start_energy;
      EXPECT_NEAR(work, energy_change, 1e-6 * std::abs(work));
      RecordProperty("work_minus_energy", scientific((work - energy_change) / work));
    }
  }
  EXPECT_NEAR(work, 0.0, 1e-6 * std::abs(loading_work));
  RecordProperty("cycle_work_relative", scientific(work / loading_work));
}

TEST(ModifiedCamClayEnergy, StressRoundTripAndDerivativeOfStoredEnergy) {
  const ModifiedCamClay m = example_clay();
  const SymTensor tau{-130.0, -80.0, -95.0, 25.0};
  const SymTensor b = m.elastic_b_for_stress(tau);
  EXPECT_LE(test::max_diff(m.stress_of(b), tau), 1e-10 * 130.0);
  // tau_A = d psi / d eps_A on the principal log strains (the frame here is the x, y, z axes).
  const Vector3 strain{-0.01, 0.004, -0.002};
  const auto b_of = [](const Vector3& e) {
    return SymTensor{std::exp(2.0 * e[0]), std::exp(2.0 * e[1]), std::exp(2.0 * e[2]), 0.0};
  };
  const SymTensor stress = m.stress_of(b_of(strain));
  const double stresses[3] = {stress.xx, stress.yy, stress.zz};
  for (int a = 0; a < 3; ++a) {
    Vector3 plus = strain, minus = strain;
    plus[a] += 1e-6;
    minus[a] -= 1e-6;
    const double fd = (m.stored_energy_of(b_of(plus)) - m.stored_energy_of(b_of(minus))) / 2e-6;
    EXPECT_NEAR(fd, stresses[a], 1e-7 * 300.0);
  }
}

// ---------------------------------------------------------------------------------------------
// Objectivity of update().

TEST(ModifiedCamClayUpdate, RotatedIncrementGivesRotatedStress) {
  const ModifiedCamClay m = example_clay();
  CamClayState start = m.initial_state(100.0, 120.0);
  const Tensor2 Q0 = test::rotation(0.4);
  const Tensor2 Q0t{Q0.xx, Q0.yx, Q0.xy, Q0.yy};
  ASSERT_TRUE(
      m.update(test::multiply(Q0, test::multiply(stretch(-0.05), Q0t)), start).principal.converged);
  const Tensor2 increment{0.97, 0.05, -0.01, 1.02};
  const Tensor2 Q = test::rotation(-1.3);
  CamClayState plain = start, rotated = start;
  const CamClayStep a = m.update(increment, plain);
  const CamClayStep b = m.update(test::multiply(Q, increment), rotated);
  ASSERT_EQ(a.principal.branch, CamClayBranch::plastic);
  EXPECT_LE(test::max_diff(b.tau, test::rotate(Q, a.tau)), 1e-10 * test::max_abs(a.tau));
  EXPECT_LE(test::max_diff(rotated.elastic_b, test::rotate(Q, plain.elastic_b)), 1e-12);
  EXPECT_NEAR(rotated.preconsolidation, plain.preconsolidation, 1e-12 * plain.preconsolidation);
  // A rigid rotation alone changes neither the principal stresses nor p'_c.
  CamClayState spun = plain;
  const CamClayStep c = m.update(Q, spun);
  ASSERT_TRUE(c.principal.converged);
  const Vector3 before = principal_of(a.tau), after = principal_of(c.tau);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(after[i], before[i], 1e-10 * test::max_abs(a.tau));
  EXPECT_NEAR(spun.preconsolidation, plain.preconsolidation, 1e-12 * plain.preconsolidation);
}

// ---------------------------------------------------------------------------------------------
// p' -> 0: the elastic law keeps p' > 0, and p'_c stops at its floor.

TEST(ModifiedCamClayLowPressure, LargeDilationGivesFinitePositivePressure) {
  const ModifiedCamClay m = example_clay();
  // eps_v = +0.5 (J = 1.65): p'_tr = 100 e^-25 ~ 1.4e-9 kPa, with a shear trial.
  for (double q : {0.0, 1e-6, 10.0}) {
    const Vector3 strain = trial_strain(m, 100.0 * std::exp(-25.0), q, kGeneralLode);
    const CamClayReturn r = m.return_map(strain, 100.0);
    EXPECT_TRUE(r.converged) << q;
    const double p = ModifiedCamClay::mean_pressure(r.tau);
    EXPECT_GT(p, 0.0) << q;
    EXPECT_TRUE(std::isfinite(p) && std::isfinite(ModifiedCamClay::deviatoric_stress(r.tau)));
    EXPECT_LE(ModifiedCamClay::deviatoric_stress(r.tau),
              m.critical_state_ratio * std::sqrt(p * r.preconsolidation) * (1.0 + 1e-9));
  }
}

TEST(ModifiedCamClayLowPressure, RepeatedDilatantShearStopsAtTheFloor) {
  const ModifiedCamClay m = example_clay();
  // A dense, lightly stressed point sheared back and forth in extension (J grows each cycle).
  CamClayState state = m.initial_state(1.0, 100.0);
  bool reached_floor = false;
  for (int cycle = 0; cycle < 200; ++cycle) {
    for (double sign : {1.0, -1.0}) {
      const Tensor2 f{std::exp(sign * 0.02 + 0.002), 0.0, 0.0, std::exp(-sign * 0.02 + 0.002)};
      const CamClayStep step = m.update(f, state);
      ASSERT_TRUE(step.principal.converged) << cycle;
      for (double t : principal_of(step.tau)) ASSERT_TRUE(std::isfinite(t));
      ASSERT_GT(ModifiedCamClay::mean_pressure(principal_of(step.tau)), 0.0);
      ASSERT_GE(state.preconsolidation, m.minimum_preconsolidation);
      reached_floor = reached_floor || step.principal.on_floor;
    }
  }
  EXPECT_TRUE(reached_floor);
  EXPECT_EQ(state.preconsolidation, m.minimum_preconsolidation);
}

TEST(ModifiedCamClayLowPressure, TensileStressHasAFiniteElasticStateAtTheFloor) {
  const ModifiedCamClay m = example_clay();
  const SymTensor b = m.elastic_b_for_stress({10.0, 5.0, 0.0, 2.0});  // p' = -5 kPa
  for (double v : {b.xx, b.yy, b.zz, b.xy}) EXPECT_TRUE(std::isfinite(v));
  const Vector3 tau = principal_of(m.stress_of(b));
  EXPECT_NEAR(ModifiedCamClay::mean_pressure(tau), m.minimum_preconsolidation,
              1e-9 * m.minimum_preconsolidation);
  EXPECT_NEAR(ModifiedCamClay::deviatoric_stress(tau),
              ModifiedCamClay::deviatoric_stress(principal_of({10.0, 5.0, 0.0, 2.0})), 1e-9);
}
