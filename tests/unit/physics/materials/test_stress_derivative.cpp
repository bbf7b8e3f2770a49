// The material part of the implicit tangent (physics/materials/stress_derivative.cpp): the
// derivative of the Kirchhoff stress in b, dtau = (d tau / d b)[db], of every elastic model
// against central differences of its stress (Hencky of b^e with b_zz != 1; the total models of
// F = b^(1/2), so that F F^T = b), at distinct and at nearly equal principal values; the log
// strain's derivative alone.
//
// The spatial tangent of the state-based models (physics/materials/stress_derivative.hpp,
// state_return.hpp): d tau / d b^e_tr against central differences of the return map's tau(b^e_tr)
// to 1e-6 of the largest entry, on every branch of the Drucker-Prager return (reference §7.1):
// elastic, classical (psi = 20, 0, -10 deg), apex, the cut-off beyond p_lim (psi = 0, -10) and the
// residual-cohesion floor, at states a margin away from every branch boundary (the branch is the
// same at every perturbed b), with distinct, nearly equal (eps_1 - eps_2 = 5e-10) and equal
// in-plane principal stretches (F = I on the footing's axis), and at a rotated frame. Each
// state is chosen so that the terms count: the spin term (the divided difference of the
// returned stresses) and the branch's own part of the principal block are each at least 1e-3
// of the largest entry (asserted), so that leaving either out fails the check. The footing
// soil (reference §4, SI units): K = 8.333 MPa, G = 3.846 MPa, c0 = 100 kPa, phi = 20 deg,
// plane-strain cone. Modified Cam-Clay through the same path (CamClay*): elastic, wet and dry
// side, the p'_c floor, nearly equal stretches, and a sheared non-coaxial step chained to dF.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "core/lme_metric.hpp"
#include "physics/materials/elastic_state.hpp"
#include "physics/materials/material.hpp"
#include "physics/materials/state_return.hpp"
#include "physics/materials/stress_derivative.hpp"
#include "support/plane_tensors.hpp"

namespace otm {
namespace {

// tau of the model at the left Cauchy-Green tensor b: of b^e for Hencky, of F = b^(1/2) for the
// total models (b_zz = 1).
SymTensor stress_at(const Material& m, const SymTensor& b) {
  if (const auto* h = std::get_if<Hencky>(&m)) return h->stress_of(b);
  const Metric root = square_root(b.xx, b.xy, b.yy);
  return kirchhoff_stress(m, Tensor2{root.xx, root.xy, root.xy, root.yy});
}

SymTensor combine(const SymTensor& b, double t, const SymTensor& db) {
  return {b.xx + t * db.xx, b.yy + t * db.yy, b.zz, b.xy + t * db.xy};
}

// max over the components of |dtau - central difference| / max |dtau|.
double derivative_error(const Material& m, const SymTensor& b, const SymTensor& db) {
  const double eps = 1e-6;
  const SymTensor plus = stress_at(m, combine(b, eps, db)),
                  minus = stress_at(m, combine(b, -eps, db));
  const SymTensor fd{(plus.xx - minus.xx) / (2 * eps), (plus.yy - minus.yy) / (2 * eps),
                     (plus.zz - minus.zz) / (2 * eps), (plus.xy - minus.xy) / (2 * eps)};
  const SymTensor d = kirchhoff_stress_derivative(m, b, db, 0.0);
  return test::max_diff(d, fd) / test::max_abs(fd);
}

}  // namespace

TEST(StressDerivative, EveryElasticModelMatchesCentralDifferencesOfItsStress) {
  const Material models[] = {Hencky{29e6, 7e6}, NeoHookeanCompaction{29e6, 7e6, 0.42},
                             HenckyCauchy{29e6, 7e6}};
  const char* names[] = {"hencky", "neo_hookean_compaction", "hencky_cauchy"};
  const SymTensor directions[] = {
      {0.3, -0.2, 0.0, 0.45}, {-0.1, 0.05, 0.0, 0.0}, {0.0, 0.0, 0.0, 0.2}};
  for (int k = 0; k < 3; ++k) {
    // Hencky is state-based: b^e keeps its own b_zz; the total models have b_zz = 1.
    const double zz = k == 0 ? 0.97 : 1.0;
    for (const SymTensor b : {SymTensor{1.3, 0.7, zz, 0.2}, SymTensor{0.8, 0.8 + 1e-9, zz, 0.0},
                              SymTensor{0.6, 0.9, zz, -0.25}}) {
      for (const SymTensor& db : directions) {
        SCOPED_TRACE(std::string(names[k]) + " at b = (" + std::to_string(b.xx) + ", " +
                     std::to_string(b.yy) + ", " + std::to_string(b.xy) + ")");
        EXPECT_LT(derivative_error(models[k], b, db), 1e-6);
      }
    }
  }
}

TEST(StressDerivative, ZeroDirectionGivesZero) {
  const Material hencky = Hencky{29e6, 7e6};
  const SymTensor d = kirchhoff_stress_derivative(hencky, {1.2, 0.9, 1.0, 0.1}, {0, 0, 0, 0}, 0.0);
  EXPECT_EQ(test::max_abs(d), 0.0);
}

// d ln(b)[db] / 2 against central differences of ln(b) / 2, with distinct and with nearly equal
// principal values (the divided difference's limit).
TEST(ImplicitTangent, LogStrainDerivative) {
  for (const SymTensor b : {SymTensor{1.3, 0.7, 1.0, 0.2}, SymTensor{1.1, 1.1 + 1e-9, 1.0, 0.0},
                            SymTensor{0.6, 0.9, 1.0, -0.25}}) {
    const SymTensor db{0.3, -0.2, 0.0, 0.45};
    const double eps = 1e-6;
    const SymTensor plus =
        log_strain_of_b({b.xx + eps * db.xx, b.yy + eps * db.yy, b.zz, b.xy + eps * db.xy});
    const SymTensor minus =
        log_strain_of_b({b.xx - eps * db.xx, b.yy - eps * db.yy, b.zz, b.xy - eps * db.xy});
    const SymTensor d = log_strain_derivative(b, db);
    EXPECT_NEAR(d.xx, (plus.xx - minus.xx) / (2 * eps), 1e-8);
    EXPECT_NEAR(d.yy, (plus.yy - minus.yy) / (2 * eps), 1e-8);
    EXPECT_NEAR(d.xy, (plus.xy - minus.xy) / (2 * eps), 1e-8);
    EXPECT_EQ(d.zz, 0.0);
  }
}

// The state-based models (Drucker-Prager), in their own namespace: helpers of the same names.
namespace plastic {
namespace {

using Vector3 = std::array<double, 3>;
constexpr double kPi = 3.14159265358979323846;

DruckerPrager footing_soil(double psi_degrees, double hardening = -1e4, double residual = 0.0) {
  DruckerPragerParameters p;
  p.bulk_modulus = 8.333e6;
  p.shear_modulus = 3.846e6;
  p.cohesion = 1e5;
  p.hardening = hardening;
  p.residual_cohesion = residual;
  p.friction_angle = 20.0 * kPi / 180.0;
  p.dilatancy_angle = psi_degrees * kPi / 180.0;
  p.cone = ConeMatching::plane_strain;
  return DruckerPrager::from(p);
}

// The trial b^e with principal Kirchhoff trial stresses p + s_A (Hencky with K, G), the
// in-plane pair (s_0, s_1) along directions at `angle` to x, s_2 out of plane.
SymTensor trial_b(const DruckerPrager& m, double p, const Vector3& s, double angle) {
  Vector3 b{};
  for (int a = 0; a < 3; ++a) b[a] = std::exp(2.0 * (p / (3.0 * m.K) + s[a] / (2.0 * m.G)));
  const double c = std::cos(angle), sn = std::sin(angle);
  return {b[0] * c * c + b[1] * sn * sn, b[0] * sn * sn + b[1] * c * c, b[2],
          (b[0] - b[1]) * c * sn};
}

struct Check {
  double error = 0.0;    // max |dtau - dtau_fd| / largest entry
  double largest = 0.0;  // largest entry of the tangent
  double spin = 0.0;     // the spin term (principal-frame shear response) / largest entry
  ReturnMode mode = ReturnMode::elastic;
};

SymTensor tau_of(const Material& m, const SymTensor& b, const PlasticState& committed,
                 ReturnMode* mode) {
  const StateReturn r = state_return_of_trial(m, b, committed);
  EXPECT_TRUE(r.converged);
  if (mode) *mode = r.mode;
  return r.tau;
}

// The tangent at b against central differences of tau(b) in the directions e_xx, e_yy and the
// symmetric shear; the branch must be the same at every perturbed b (a margin from its
// boundaries). The spin term is the response of the principal-frame shear to its own
// direction, n1 (x) n2 + n2 (x) n1, which only the spin term carries.
Check check(const Material& m, const SymTensor& b, const PlasticState& committed) {
  Check out;
  SpatialTangent t;
  const StateReturn r = state_return_of_trial(m, b, committed, &t);
  EXPECT_TRUE(r.converged);
  out.mode = r.mode;
  // std::max below would pass over a NaN entry (a divided difference 0/0): none may be one.
  for (const auto& row : t.entry)
    for (double v : row) {
      EXPECT_TRUE(std::isfinite(v));
      out.largest = std::max(out.largest, std::abs(v));
    }
  const double delta = 1e-7;
  const SymTensor directions[3] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 1}};
  for (const SymTensor& db : directions) {
    ReturnMode plus_mode, minus_mode;
    const SymTensor plus =
        tau_of(m, {b.xx + delta * db.xx, b.yy + delta * db.yy, b.zz, b.xy + delta * db.xy},
               committed, &plus_mode);
    const SymTensor minus =
        tau_of(m, {b.xx - delta * db.xx, b.yy - delta * db.yy, b.zz, b.xy - delta * db.xy},
               committed, &minus_mode);
    EXPECT_EQ(plus_mode, r.mode);
    EXPECT_EQ(minus_mode, r.mode);
    const SymTensor d = t.apply(db);
    const double fd[4] = {(plus.xx - minus.xx) / (2 * delta), (plus.yy - minus.yy) / (2 * delta),
                          (plus.zz - minus.zz) / (2 * delta), (plus.xy - minus.xy) / (2 * delta)};
    const double an[4] = {d.xx, d.yy, d.zz, d.xy};
    for (int k = 0; k < 4; ++k) out.error = std::max(out.error, std::abs(fd[k] - an[k]));
  }
  out.error /= out.largest;
  // Principal frame of b: n1 = (c, s), n2 = (-s, c); the shear direction and tau's response.
  const InPlaneSpectrum f = spectrum_of(b);
  const SymTensor shear{-2.0 * f.cs, 2.0 * f.cs, 0.0, f.cc - f.ss};
  const SymTensor d = t.apply(shear);
  const double tau12 = -f.cs * d.xx + f.cs * d.yy + (f.cc - f.ss) * d.xy;
  out.spin = std::abs(tau12) / out.largest;
  return out;
}

// The principal block's own part for a branch: its largest difference from the elastic
// (Hencky) block lambda + 2 G delta_AB, relative to the largest entry of the block.
double plastic_part(const DruckerPrager& m, const SymTensor& b, double cohesion) {
  const InPlaneSpectrum f = spectrum_of(b);
  const Vector3 strain{0.5 * std::log(f.value1), 0.5 * std::log(f.value2), 0.5 * std::log(b.zz)};
  const std::array<double, 9> C = m.principal_tangent(strain, cohesion);
  double largest = 0.0, difference = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) {
      const double elastic = m.K - 2.0 * m.G / 3.0 + (a == c ? 2.0 * m.G : 0.0);
      largest = std::max(largest, std::abs(C[3 * a + c]));
      difference = std::max(difference, std::abs(C[3 * a + c] - elastic));
    }
  return difference / largest;
}

Check check(const Material& m, const SymTensor& b, double cohesion) {
  return check(m, b, PlasticState{b, cohesion, 0.0});
}

void expect_matches(const char* label, const Material& m, const SymTensor& b, double cohesion,
                    ReturnMode mode, bool spin_counts = true) {
  const Check c = check(m, b, cohesion);
  std::printf("  %-44s error %.2e of %.3e, spin term %.3f\n", label, c.error, c.largest, c.spin);
  EXPECT_EQ(c.mode, mode) << label;
  EXPECT_LT(c.error, 1e-6) << label;
  if (spin_counts) {
    EXPECT_GT(c.spin, 1e-3) << label;
  }
}

TEST(StressDerivative, HenckyIsTheElasticCase) {
  const Hencky h{8.333e6 - 2.0 * 3.846e6 / 3.0, 3.846e6};
  const Material m = h;
  const SymTensor b{1.06, 0.93, 0.97, 0.05};
  expect_matches("Hencky", m, b, 0.0, ReturnMode::elastic);
  // The spin factor is 2 G exactly: the same tangent as lambda tr(d eps) I + 2 G d eps.
  SpatialTangent t;
  state_return_of_trial(m, b, {b, 0.0, 0.0}, &t);
  const SymTensor db{0.3, -0.2, 0.0, 0.45};
  const SymTensor de = log_strain_derivative(b, db);
  const SymTensor d = t.apply(db);
  const double tr = de.xx + de.yy;
  EXPECT_NEAR(d.xx, h.lambda * tr + 2 * h.G * de.xx, 1e-9 * h.G);
  EXPECT_NEAR(d.xy, 2 * h.G * de.xy, 1e-9 * h.G);
  EXPECT_NEAR(d.zz, h.lambda * tr, 1e-9 * h.G);
}

TEST(StressDerivative, DruckerPragerElastic) {
  const DruckerPrager m = footing_soil(20.0);
  const SymTensor b = trial_b(m, -1e5, {5e4, -3e4, -2e4}, 0.3);
  expect_matches("DP elastic", m, b, 1e5, ReturnMode::elastic);
}

TEST(StressDerivative, DruckerPragerClassical) {
  for (const double psi : {20.0, 0.0, -10.0}) {
    const DruckerPrager m = footing_soil(psi);
    const SymTensor b = trial_b(m, -2e5, {3e5, -2.5e5, -5e4}, 0.3);
    char label[64];
    std::snprintf(label, sizeof label, "DP classical, psi = %g", psi);
    expect_matches(label, m, b, 1e5, ReturnMode::classical);
    EXPECT_GT(plastic_part(m, b, 1e5), 1e-3) << label;
  }
}

// eps_1 - eps_2 = 5e-10 in plane: below kEqualPrincipalStrains, the spin factor's limit.
TEST(StressDerivative, DruckerPragerClassicalNearlyEqualStretches) {
  const DruckerPrager m = footing_soil(10.0);
  const double split = 2.0 * m.G * 5e-10;
  const SymTensor b = trial_b(m, -2e5, {1.5e5 + split, 1.5e5, -3e5}, 0.7);
  const InPlaneSpectrum f = spectrum_of(b);
  ASSERT_LT(0.5 * std::log(f.value1 / f.value2), kEqualPrincipalStrains);
  ASSERT_GT(f.value1, f.value2);
  expect_matches("DP classical, eps_1 - eps_2 = 5e-10", m, b, 1e5, ReturnMode::classical);
  EXPECT_GT(plastic_part(m, b, 1e5), 1e-3);
}

// b = diag(b_1, b_1, b_zz): F = I on the footing's axis, the frame undefined (spectrum_of takes x).
TEST(StressDerivative, DruckerPragerClassicalEqualStretches) {
  const DruckerPrager m = footing_soil(20.0);
  const SymTensor b = trial_b(m, -2e5, {1.5e5, 1.5e5, -3e5}, 0.0);
  ASSERT_EQ(b.xx, b.yy);
  ASSERT_EQ(b.xy, 0.0);
  expect_matches("DP classical, equal in-plane stretches", m, b, 1e5, ReturnMode::classical);
}

// Apex (psi > 0): with the footing's softening H = -10 kPa and with hardening H = 1 MPa, where
// c2 (proportional to H) gives the tangent a size; the returned stress is isotropic, so the spin
// factor is 0 and only the principal block remains.
TEST(StressDerivative, DruckerPragerApex) {
  for (const double H : {-1e4, 1e6}) {
    const DruckerPrager m = footing_soil(10.0, H);
    const SymTensor b = trial_b(m, 4e5, {2e4, -1.5e4, -5e3}, 0.3);
    char label[64];
    std::snprintf(label, sizeof label, "DP apex, psi = 10, H = %g", H);
    expect_matches(label, m, b, 1e5, ReturnMode::apex, false);
  }
}

// Cut-off beyond p_lim (psi <= 0): s = 0, p on the apex of the updated cone.
TEST(StressDerivative, DruckerPragerCutoff) {
  for (const double psi : {0.0, -10.0}) {
    const DruckerPrager m = footing_soil(psi, 1e6);
    const SymTensor b = trial_b(m, 4e5, {1e5, -8e4, -2e4}, 0.3);
    char label[64];
    std::snprintf(label, sizeof label, "DP cut-off, psi = %g", psi);
    expect_matches(label, m, b, 1e5, ReturnMode::cutoff, false);
  }
}

// On the residual-cohesion floor and staying on it: c_n = c_r = 30 kPa with softening
// H = -100 kPa, so that the floor's tangent (the return with H = 0) differs from the softening
// one by more than 1e-3; classical, distinct and nearly equal stretches.
TEST(StressDerivative, DruckerPragerOnTheResidualCohesionFloor) {
  const double floor = 3e4;
  const DruckerPrager m = footing_soil(10.0, -1e5, floor);
  for (const double split : {1e5, 2.0 * 3.846e6 * 5e-10}) {
    const SymTensor b = trial_b(m, -1e5, {1.5e5 + split, 1.5e5, -3e5 - split}, 0.3);
    const InPlaneSpectrum f = spectrum_of(b);
    const Vector3 strain{0.5 * std::log(f.value1), 0.5 * std::log(f.value2), 0.5 * std::log(b.zz)};
    // Without the floor the step would soften below c_r by a margin; with it, c stays c_r.
    ASSERT_LT(m.linear_return(strain, floor, nullptr).cohesion, 0.99 * floor);
    ASSERT_EQ(m.return_map(strain, floor).cohesion, floor);
    expect_matches(split > 1.0 ? "DP floor, classical" : "DP floor, eps_1 - eps_2 = 5e-10", m, b,
                   floor, ReturnMode::classical);
    // The floor's block against the softening return's: they differ by more than 1e-3.
    std::array<double, 9> softening{};
    m.linear_return(strain, floor, &softening);
    const std::array<double, 9> on_floor = m.principal_tangent(strain, floor);
    double largest = 0.0, difference = 0.0;
    for (int k = 0; k < 9; ++k) {
      largest = std::max(largest, std::abs(on_floor[k]));
      difference = std::max(difference, std::abs(on_floor[k] - softening[k]));
    }
    EXPECT_GT(difference / largest, 1e-3);
  }
}

// Modified Cam-Clay (reference §7.3) through the same path: its principal return with the
// committed p'_c, the block d tau_A / d eps_B of its return map, the spin term and the log
// strain's derivative. The block soil of tests/support/cam_clay_block.hpp (lambda* = 0.1,
// kappa* = 0.02, M = 1, G = 3 MPa, p'_ref = 100 kPa), at trial states a margin from the yield
// surface and from the critical state line (the branch and the side of the CSL are the same at
// every perturbed b), with rotated principal frames: elastic, plastic on the wet side (the cap,
// p' > p'_c / 2 at the end of the return: compaction, hardening) and on the dry side (p' <
// p'_c / 2: dilation, softening), on the p'_c floor, nearly equal and equal in-plane stretches
// (F = I on an axis: the frame undefined, spectrum_of takes x). The
// spin term and the return's own part of the block are each at least 1e-3 of the largest entry.
ModifiedCamClay block_clay(double floor = 1e2) {
  ModifiedCamClay m;
  m.lambda_star = 0.1;
  m.kappa_star = 0.02;
  m.critical_state_ratio = 1.0;
  m.shear_modulus = 3e6;
  m.reference_pressure = 1e5;
  m.minimum_preconsolidation = floor;
  return m;
}

// The trial b^e with trial p' and principal deviatoric Kirchhoff stresses s_A (in-plane pair at
// `angle` to x, then zz).
SymTensor clay_trial_b(const ModifiedCamClay& m, double pressure, const Vector3& s, double angle) {
  const double volumetric = -m.kappa_star * std::log(pressure / m.reference_pressure);
  const double mean = (s[0] + s[1] + s[2]) / 3.0;
  Vector3 b{};
  for (int a = 0; a < 3; ++a)
    b[a] = std::exp(2.0 * (volumetric / 3.0 + (s[a] - mean) / (2.0 * m.shear_modulus)));
  const double c = std::cos(angle), sn = std::sin(angle);
  return {b[0] * c * c + b[1] * sn * sn, b[0] * sn * sn + b[1] * c * c, b[2],
          (b[0] - b[1]) * c * sn};
}

Vector3 principal_strain(const SymTensor& b) {
  const InPlaneSpectrum f = spectrum_of(b);
  return {0.5 * std::log(f.value1), 0.5 * std::log(f.value2), 0.5 * std::log(b.zz)};
}

// The block's difference from the elastic block at the trial (a p'_c that keeps it elastic),
// relative to its largest entry.
double clay_plastic_part(const ModifiedCamClay& m, const SymTensor& b, double pc) {
  const Vector3 strain = principal_strain(b);
  std::array<double, 9> C{}, elastic{};
  m.return_map_with_tangent(strain, pc, &C);
  m.return_map_with_tangent(strain, 1e30, &elastic);
  double largest = 0.0, difference = 0.0;
  for (int k = 0; k < 9; ++k) {
    largest = std::max(largest, std::abs(C[k]));
    difference = std::max(difference, std::abs(C[k] - elastic[k]));
  }
  return difference / largest;
}

struct ClayCase {
  const char* name;
  double pressure;  // p'_tr [Pa]
  Vector3 s;        // trial deviator [Pa]
  double angle;
  double pc;      // committed p'_c [Pa]
  int side;       // 0 elastic, +1 wet (p' > p'_c / 2 after the return), -1 dry
  bool on_floor;  // the step ends with p'_c on its floor
};

void expect_clay_matches(const ModifiedCamClay& m, const ClayCase& c) {
  SCOPED_TRACE(c.name);
  const SymTensor b = clay_trial_b(m, c.pressure, c.s, c.angle);
  const CamClayReturn r = m.return_map(principal_strain(b), c.pc);
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.on_floor, c.on_floor);
  const ReturnMode mode = c.side == 0 ? ReturnMode::elastic : ReturnMode::classical;
  if (c.side != 0) {
    // The side of the critical state line, with a margin of 2% of p'_c.
    const double p = ModifiedCamClay::mean_pressure(r.tau);
    EXPECT_GT(c.side * (p - 0.5 * r.preconsolidation), 0.02 * r.preconsolidation);
    EXPECT_GT(clay_plastic_part(m, b, c.pc), 1e-3);
    EXPECT_GT(c.side * (r.preconsolidation - c.pc), 0.0);  // hardens wet, softens dry
  }
  const Check k = check(m, b, PlasticState{b, 0.0, 0.0, c.pc});
  std::printf("  %-44s error %.2e of %.3e, spin term %.3f\n", c.name, k.error, k.largest, k.spin);
  EXPECT_EQ(k.mode, mode);
  EXPECT_LT(k.error, 1e-6);
  EXPECT_GT(k.spin, 1e-3);
}

TEST(StressDerivative, CamClayElasticAndPlastic) {
  const ModifiedCamClay m = block_clay();
  const double split = 2.0 * 3e6 * 5e-10;  // eps_1 - eps_2 = 5e-10
  const ClayCase cases[] = {
      {"MCC elastic", 1e5, {2e4, -1.5e4, -5e3}, 0.3, 1.5e5, 0, false},
      {"MCC wet side (cap), p'_c hardens", 1.2e5, {6e4, -4e4, -2e4}, 0.3, 1e5, 1, false},
      {"MCC wet side, large step", 2.5e5, {1.5e5, -1e5, -5e4}, -0.8, 1e5, 1, false},
      {"MCC dry side, p'_c softens", 3e4, {8e4, -6e4, -2e4}, 0.3, 1.5e5, -1, false},
      {"MCC wet side, eps_1 - eps_2 = 5e-10", 1.2e5, {4e4 + split, 4e4, -8e4}, 0.7, 1e5, 1, false},
      {"MCC wet side, equal in-plane stretches", 1.2e5, {4e4, 4e4, -8e4}, 0.0, 1e5, 1, false},
      {"MCC dry side, eps_1 - eps_2 = 5e-10",
       3e4,
       {-5e4 - split, -5e4, 1e5},
       0.7,
       1.5e5,
       -1,
       false},
  };
  for (const ClayCase& c : cases) expect_clay_matches(m, c);
}

// The floor of p'_c (minimum_preconsolidation): a dry-side step that would soften p'_c below
// it is the return with p'_c held there (no hardening term in its Jacobian).
TEST(StressDerivative, CamClayOnThePreconsolidationFloor) {
  const ModifiedCamClay m = block_clay(2e4);
  expect_clay_matches(m, {"MCC on the p'_c floor", 4e3, {9e4, -6e4, -3e4}, 0.3, 2.1e4, -1, true});
}

// A sheared, non-coaxial step: b^e_n with principal axes at 0.4 rad, dF a simple shear with a
// stretch whose axes are neither b^e_n's nor x-y, so that b^e_tr = dF b^e_n dF^T has axes of its
// own. The tangent, chained to dF (db = dl b + b dl^T with dl = d(dF) dF^-1, as the frozen
// step's tangent does), against central differences of tau(dF) of state_return, on the wet and
// the dry side.
TEST(StressDerivative, CamClayShearedNonCoaxialStep) {
  const ModifiedCamClay m = block_clay();
  struct Step {
    const char* name;
    double pressure;
    Vector3 s;
    double pc;
    int side;
  };
  for (const Step& c : {Step{"MCC sheared step, wet side", 1.05e5, {2e4, -1e4, -1e4}, 1e5, 1},
                        Step{"MCC sheared step, dry side", 3e4, {4e4, -3e4, -1e4}, 1.5e5, -1}}) {
    SCOPED_TRACE(c.name);
    const SymTensor be = clay_trial_b(m, c.pressure, c.s, 0.4);
    const Tensor2 dF{1.0 - 0.004, 0.012, -0.003, 1.0 + 0.002};
    const PlasticState committed{be, 0.0, 0.0, c.pc};
    SpatialTangent t;
    const StateReturn r = state_return(m, dF, committed, &t);
    ASSERT_TRUE(r.converged);
    ASSERT_EQ(r.mode, ReturnMode::classical);
    // Non-coaxial: b^e_tr's axes differ from b^e_n's by more than 1e-3 rad.
    const double angle_n = 0.5 * std::atan2(2.0 * be.xy, be.xx - be.yy);
    const double angle_tr = 0.5 * std::atan2(2.0 * r.trial_b.xy, r.trial_b.xx - r.trial_b.yy);
    EXPECT_GT(std::abs(angle_tr - angle_n), 1e-3);
    const double p = -(r.tau.xx + r.tau.yy + r.tau.zz) / 3.0;
    EXPECT_GT(c.side * (p - 0.5 * r.state.preconsolidation), 0.02 * r.state.preconsolidation);
    const double inverse = 1.0 / dF.det();
    const Tensor2 dF_inv{dF.yy * inverse, -dF.xy * inverse, -dF.yx * inverse, dF.xx * inverse};
    const SymTensor& b = r.trial_b;
    const double delta = 1e-7;
    double error = 0.0, largest = 0.0;
    const Tensor2 directions[4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
    for (const Tensor2& d : directions) {
      const Tensor2 plus{dF.xx + delta * d.xx, dF.xy + delta * d.xy, dF.yx + delta * d.yx,
                         dF.yy + delta * d.yy};
      const Tensor2 minus{dF.xx - delta * d.xx, dF.xy - delta * d.xy, dF.yx - delta * d.yx,
                          dF.yy - delta * d.yy};
      const StateReturn rp = state_return(m, plus, committed),
                        rm = state_return(m, minus, committed);
      ASSERT_TRUE(rp.converged && rm.converged);
      ASSERT_EQ(rp.mode, ReturnMode::classical);
      ASSERT_EQ(rm.mode, ReturnMode::classical);
      // dl = d dF^-1; db = dl b + b dl^T.
      const double lxx = d.xx * dF_inv.xx + d.xy * dF_inv.yx,
                   lxy = d.xx * dF_inv.xy + d.xy * dF_inv.yy;
      const double lyx = d.yx * dF_inv.xx + d.yy * dF_inv.yx,
                   lyy = d.yx * dF_inv.xy + d.yy * dF_inv.yy;
      const double lb_xx = lxx * b.xx + lxy * b.xy, lb_xy = lxx * b.xy + lxy * b.yy;
      const double lb_yx = lyx * b.xx + lyy * b.xy, lb_yy = lyx * b.xy + lyy * b.yy;
      const SymTensor db{2.0 * lb_xx, 2.0 * lb_yy, 0.0, lb_xy + lb_yx};
      const SymTensor an = t.apply(db);
      const double fd[4] = {
          (rp.tau.xx - rm.tau.xx) / (2 * delta), (rp.tau.yy - rm.tau.yy) / (2 * delta),
          (rp.tau.zz - rm.tau.zz) / (2 * delta), (rp.tau.xy - rm.tau.xy) / (2 * delta)};
      const double a[4] = {an.xx, an.yy, an.zz, an.xy};
      for (int k = 0; k < 4; ++k) {
        error = std::max(error, std::abs(fd[k] - a[k]));
        largest = std::max(largest, std::abs(a[k]));
      }
    }
    std::printf("  %-44s error %.2e of %.3e (d tau / d dF)\n", c.name, error / largest, largest);
    EXPECT_LT(error / largest, 1e-6);
  }
}

}  // namespace
}  // namespace plastic
}  // namespace otm
