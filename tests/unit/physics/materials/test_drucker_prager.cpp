// Finite-strain Drucker-Prager (physics/materials/drucker_prager.cpp; reference §4.1 constants,
// §5 constants, §7.1 return map, reference table and tangents; seed slide "Elasto-plastic").
// Units in the tests: kPa, but for the elastic range of the footing soil at the end (SI).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "physics/materials/drucker_prager.hpp"
#include "physics/materials/elastic_state.hpp"
#include "physics/materials/hencky.hpp"
#include "support/plane_tensors.hpp"
#include "support/soil_models.hpp"

using namespace otm;

namespace {

using Vector3 = std::array<double, 3>;
using Matrix3 = std::array<double, 9>;

constexpr double kPi = 3.14159265358979323846;
double degrees(double angle) {
  return angle * kPi / 180.0;
}

// Footing soil of §4 / §7.1: K = 8333, G = 3846, c0 = 100, H = -10 kPa, phi = 20 deg.
DruckerPrager footing_soil(double psi_degrees, ConeMatching cone = ConeMatching::outer,
                           double phi_degrees = 20.0) {
  DruckerPragerParameters parameters;
  parameters.bulk_modulus = 8333.0;
  parameters.shear_modulus = 3846.0;
  parameters.cohesion = 100.0;
  parameters.hardening = -10.0;
  parameters.friction_angle = degrees(phi_degrees);
  parameters.dilatancy_angle = degrees(psi_degrees);
  parameters.cone = cone;
  return DruckerPrager::from(parameters);
}

void expect_relative(double actual, double expected, double tolerance, const char* what) {
  EXPECT_NEAR(actual, expected, tolerance * std::abs(expected)) << what;
}

double mean(const Vector3& v) {
  return (v[0] + v[1] + v[2]) / 3.0;
}
Vector3 deviator(const Vector3& v) {
  const double m = mean(v);
  return {v[0] - m, v[1] - m, v[2] - m};
}
double norm(const Vector3& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

// Trial log strains with a given trial pressure and deviator (kPa) for the material.
Vector3 strain_for(const DruckerPrager& m, double p, const Vector3& s) {
  const double volumetric = p / m.K;
  return {volumetric / 3.0 + s[0] / (2.0 * m.G), volumetric / 3.0 + s[1] / (2.0 * m.G),
          volumetric / 3.0 + s[2] / (2.0 * m.G)};
}

// Central finite differences of tau_A(eps^tr) (row-major d tau_A / d eps_B).
Matrix3 finite_difference_tangent(const DruckerPrager& m, const Vector3& strain, double c,
                                  double h) {
  Matrix3 C{};
  for (int b = 0; b < 3; ++b) {
    Vector3 plus = strain, minus = strain;
    plus[b] += h;
    minus[b] -= h;
    const PrincipalReturn rp = m.return_map(plus, c), rm = m.return_map(minus, c);
    for (int a = 0; a < 3; ++a) C[3 * a + b] = (rp.tau[a] - rm.tau[a]) / (2.0 * h);
  }
  return C;
}

double max_abs(const Matrix3& C) {
  double result = 0.0;
  for (double v : C) result = std::max(result, std::abs(v));
  return result;
}

// Returns max |C_FD - C| / max |C|, and checks the branch.
double tangent_error(const DruckerPrager& m, const Vector3& strain, double c, ReturnMode mode) {
  EXPECT_EQ(m.return_map(strain, c).mode, mode);
  const Matrix3 C = m.principal_tangent(strain, c);
  const Matrix3 fd = finite_difference_tangent(m, strain, c, 1e-8);
  double error = 0.0;
  for (int i = 0; i < 9; ++i) error = std::max(error, std::abs(fd[i] - C[i]));
  return error / max_abs(C);
}

// Plane-strain tensor helpers (support/plane_tensors.hpp).
using test::max_abs;
using test::max_diff;
using test::multiply;
using test::principal_values;
using test::rotate;
using test::rotation;

void expect_tensor_near(const SymTensor& a, const SymTensor& b, double tolerance) {
  EXPECT_NEAR(a.xx, b.xx, tolerance);
  EXPECT_NEAR(a.yy, b.yy, tolerance);
  EXPECT_NEAR(a.zz, b.zz, tolerance);
  EXPECT_NEAR(a.xy, b.xy, tolerance);
}

// A state loaded into plastic shear under compression: a rotated stretch from b = I.
PlasticState yielded_state(const DruckerPrager& m, ReturnMode* mode) {
  PlasticState state = m.initial_state();
  const Tensor2 stretch{0.94, 0.0, 0.0, 1.03};
  const Tensor2 Q = rotation(0.4);
  const Tensor2 Qt{Q.xx, Q.yx, Q.xy, Q.yy};
  m.update(multiply(Q, multiply(stretch, Qt)), state, mode);
  return state;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// §4.1 and §5 constants.

TEST(DruckerPragerConstants, FootingSoilTwentyDegreesAllCones) {
  const double tolerance = 5e-7;  // the table gives six decimals
  const DruckerPrager outer = footing_soil(20.0, ConeMatching::outer);
  EXPECT_NEAR(outer.alpha_F, 0.210128, tolerance);
  EXPECT_NEAR(outer.beta, 1.731968, tolerance);
  const DruckerPrager inner = footing_soil(20.0, ConeMatching::inner);
  EXPECT_NEAR(inner.alpha_F, 0.167119, tolerance);
  EXPECT_NEAR(inner.beta, 1.377471, tolerance);
  EXPECT_NEAR(inner.alpha_Q, inner.alpha_F, 1e-15);  // psi = phi
  const DruckerPrager plane = footing_soil(20.0, ConeMatching::plane_strain);
  EXPECT_NEAR(plane.alpha_F, 0.158175, tolerance);
  EXPECT_NEAR(plane.beta, 1.303751, tolerance);

  const double psi[4] = {-10.0, 0.0, 10.0, 20.0};
  const double outer_alpha_Q[4] = {-0.089350, 0.0, 0.100329, 0.210128};
  const double plane_alpha_Q[4] = {-0.081450, 0.0, 0.081450, 0.158175};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(footing_soil(psi[i], ConeMatching::outer).alpha_Q, outer_alpha_Q[i], tolerance)
        << "psi = " << psi[i];
    EXPECT_NEAR(footing_soil(psi[i], ConeMatching::plane_strain).alpha_Q, plane_alpha_Q[i],
                tolerance)
        << "psi = " << psi[i];
  }
  // Only the angles enter the constants, and the moduli pass through.
  EXPECT_EQ(outer.K, 8333.0);
  EXPECT_EQ(outer.G, 3846.0);
  EXPECT_EQ(outer.c0, 100.0);
  EXPECT_EQ(outer.H, -10.0);
}

TEST(DruckerPragerConstants, EmbankmentFifteenDegrees) {
  const double tolerance = 5e-7;
  const DruckerPrager outer_minus = footing_soil(-3.0, ConeMatching::outer, 15.0);
  const DruckerPrager outer_plus = footing_soil(5.0, ConeMatching::outer, 15.0);
  EXPECT_NEAR(outer_minus.alpha_F, 0.154185, tolerance);
  EXPECT_NEAR(outer_minus.beta, 1.726282, tolerance);
  EXPECT_NEAR(outer_minus.alpha_Q, -0.028000, tolerance);
  EXPECT_NEAR(outer_plus.alpha_Q, 0.048861, tolerance);
  const DruckerPrager plane_minus = footing_soil(-3.0, ConeMatching::plane_strain, 15.0);
  const DruckerPrager plane_plus = footing_soil(5.0, ConeMatching::plane_strain, 15.0);
  EXPECT_NEAR(plane_minus.alpha_F, 0.120669, tolerance);
  EXPECT_NEAR(plane_minus.beta, 1.351025, tolerance);
  EXPECT_NEAR(plane_minus.alpha_Q, -0.024660, tolerance);
  EXPECT_NEAR(plane_plus.alpha_Q, 0.041034, tolerance);
}

// ---------------------------------------------------------------------------------------------
// §7.1 reference table (1e-6 relative).

namespace {
struct ReferenceRow {
  double psi;
  Vector3 strain;
  ReturnMode mode;
  Vector3 tau;
  double delta_gamma1, delta_gamma, cohesion, delta_plastic_strain;
};
const ReferenceRow kReferenceRows[] = {
    {20.0, {-0.02, 0.004, 0.001}, ReturnMode::elastic, {-240.375, -55.767, -78.843}, 0, 0, 100, 0},
    {20.0,
     {-0.06, 0.02, 0.0},
     ReturnMode::classical,
     {-686.936609, -137.773012, -275.063912},
     0,
     6.333754e-3,
     99.932598,
     6.740202e-3},
    {10.0,
     {-0.06, 0.02, 0.0},
     ReturnMode::classical,
     {-665.304316, -128.510040, -262.708609},
     0,
     7.517266e-3,
     99.923701,
     7.629925e-3},
    {0.0,
     {-0.06, 0.02, 0.0},
     ReturnMode::classical,
     {-637.009930, -116.398622, -246.551449},
     0,
     9.065672e-3,
     99.909343,
     9.065672e-3},
    {-10.0,
     {-0.06, 0.02, 0.0},
     ReturnMode::classical,
     {-599.788360, -100.470326, -225.299835},
     0,
     1.110304e-2,
     99.887648,
     1.123521e-2},
    {20.0,
     {0.01, 0.01, 0.012},
     ReturnMode::classical,
     {260.093198, 260.093198, 269.079424},
     0,
     6.791160e-4,
     99.992773,
     7.226961e-4},
    {20.0,
     {0.02, 0.02, 0.0201},
     ReturnMode::apex,
     {274.316581, 274.316581, 274.316581},
     8.164966e-5,
     4.303598e-2,
     99.843070,
     1.569299e-2},
    {10.0,
     {0.02, 0.02, 0.0201},
     ReturnMode::apex,
     {274.316581, 274.316581, 274.316581},
     8.164966e-5,
     9.022316e-2,
     99.843070,
     1.569299e-2},
};
}  // namespace

TEST(DruckerPragerReturnMap, ReferenceTableRows) {
  const double tolerance = 1e-6;
  for (const ReferenceRow& row : kReferenceRows) {
    SCOPED_TRACE(::testing::Message() << "psi = " << row.psi << ", eps = (" << row.strain[0] << ", "
                                      << row.strain[1] << ", " << row.strain[2] << ")");
    const DruckerPrager m = footing_soil(row.psi);
    const PrincipalReturn r = m.return_map(row.strain, 100.0);
    EXPECT_EQ(r.mode, row.mode);
    for (int a = 0; a < 3; ++a) expect_relative(r.tau[a], row.tau[a], tolerance, "tau_A");
    expect_relative(r.cohesion, row.cohesion, tolerance, "c_{k+1}");
    if (row.mode == ReturnMode::elastic) {
      EXPECT_EQ(r.delta_gamma, 0.0);
      EXPECT_EQ(r.delta_plastic_strain, 0.0);
      EXPECT_EQ(r.cohesion, 100.0);
      expect_relative(m.yield(r.tau, 100.0), -109.7417, tolerance, "Phi_tr");
      continue;
    }
    expect_relative(r.delta_gamma, row.delta_gamma, tolerance, "delta_gamma (or delta_gamma_2)");
    expect_relative(r.delta_plastic_strain, row.delta_plastic_strain, tolerance,
                    "delta plastic strain");
    if (row.mode == ReturnMode::apex)
      expect_relative(r.delta_gamma1, row.delta_gamma1, tolerance, "delta_gamma_1");
  }
}

// The ordering of the principal values is irrelevant (isotropy).
TEST(DruckerPragerReturnMap, PermutedStrainsGivePermutedStresses) {
  const DruckerPrager m = footing_soil(10.0);
  const PrincipalReturn r = m.return_map({-0.06, 0.02, 0.0}, 100.0);
  const PrincipalReturn permuted = m.return_map({0.0, -0.06, 0.02}, 100.0);
  EXPECT_NEAR(permuted.tau[0], r.tau[2], 1e-12 * std::abs(r.tau[2]));
  EXPECT_NEAR(permuted.tau[1], r.tau[0], 1e-12 * std::abs(r.tau[0]));
  EXPECT_NEAR(permuted.tau[2], r.tau[1], 1e-12 * std::abs(r.tau[1]));
  EXPECT_NEAR(permuted.cohesion, r.cohesion, 1e-13 * r.cohesion);
}

// ---------------------------------------------------------------------------------------------
// Yield condition, direction of the deviator, apex and cut-off states.

TEST(DruckerPragerReturnMap, YieldConditionHoldsAfterEveryPlasticReturn) {
  int counts[4] = {0, 0, 0, 0};
  for (double psi : {20.0, 10.0, 0.0, -10.0}) {
    const DruckerPrager m = footing_soil(psi);
    // Trial states on a grid of pressures and deviator directions and sizes, plastic and not.
    for (int ip = 0; ip <= 20; ++ip) {
      const double p = -1000.0 + 70.0 * ip;  // -1000 .. 400 kPa (apex at 274.7)
      for (int is = 0; is <= 6; ++is) {
        const double s_norm = 80.0 * is;
        for (int it = 0; it < 6; ++it) {
          const double angle = 0.37 + 0.5 * it;  // Lode angle sweep
          Vector3 s{std::cos(angle), std::cos(angle - 2.0 * kPi / 3.0),
                    std::cos(angle + 2.0 * kPi / 3.0)};
          const double scale = s_norm / norm(s);
          for (double& v : s) v *= scale;
          const Vector3 strain = strain_for(m, p, s);
          const double c = 100.0;
          const PrincipalReturn r = m.return_map(strain, c);
          ++counts[static_cast<int>(r.mode)];
          const double phi = m.yield(r.tau, r.cohesion);
          SCOPED_TRACE(::testing::Message() << "psi " << psi << " p " << p << " |s| " << s_norm);
          if (r.mode == ReturnMode::elastic) {
            EXPECT_LE(phi, 0.0);
            continue;
          }
          EXPECT_LE(std::abs(phi), 1e-10 * m.beta * r.cohesion);
          EXPECT_GE(r.delta_plastic_strain, 0.0);
          EXPECT_NEAR(r.cohesion, c + m.H * r.delta_plastic_strain, 1e-13 * c);
          const Vector3 s_new = deviator(r.tau);
          if (r.mode == ReturnMode::classical) {
            // s = lambda s_tr with 0 <= lambda <= 1.
            const double lambda =
                (s_new[0] * s[0] + s_new[1] * s[1] + s_new[2] * s[2]) / (s_norm * s_norm);
            EXPECT_GE(lambda, 0.0);
            EXPECT_LE(lambda, 1.0);
            for (int a = 0; a < 3; ++a) EXPECT_NEAR(s_new[a], lambda * s[a], 1e-10 * s_norm);
            EXPECT_NEAR(r.delta_plastic_strain,
                        std::sqrt(1.0 + 3.0 * m.alpha_Q * m.alpha_Q) * r.delta_gamma,
                        1e-14 * r.delta_plastic_strain);
          } else {
            EXPECT_EQ(r.mode, psi > 0.0 ? ReturnMode::apex : ReturnMode::cutoff);
            EXPECT_LE(norm(s_new), 1e-12 * std::abs(r.tau[0]));
            const double p_new = mean(r.tau);
            EXPECT_NEAR(3.0 * m.alpha_F * p_new, m.beta * r.cohesion, 1e-10 * m.beta * c);
            EXPECT_GT(p, m.apex_limit_pressure(s_norm, c));
          }
          // Elastic strains after the return give the returned stress through Hencky.
          const Vector3 e = r.elastic_strain;
          const double ev = e[0] + e[1] + e[2];
          for (int a = 0; a < 3; ++a)
            EXPECT_NEAR(r.tau[a], m.K * ev + 2.0 * m.G * (e[a] - ev / 3.0), 1e-9 * 1000.0);
        }
      }
    }
  }
  // The grid visits every branch.
  EXPECT_GT(counts[0], 0);
  EXPECT_GT(counts[1], 0);
  EXPECT_GT(counts[2], 0);
  EXPECT_GT(counts[3], 0);
}

TEST(DruckerPragerReturnMap, IsotropicCompressionStaysElastic) {
  for (double psi : {20.0, -10.0}) {
    const DruckerPrager m = footing_soil(psi);
    const PrincipalReturn r = m.return_map({-0.1, -0.1, -0.1}, 100.0);
    EXPECT_EQ(r.mode, ReturnMode::elastic);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.tau[a], -2499.9, 1e-9);
    // Any amount of isotropic compression.
    const PrincipalReturn big = m.return_map({-2.0, -2.0, -2.0}, 100.0);
    EXPECT_EQ(big.mode, ReturnMode::elastic);
    EXPECT_NEAR(big.tau[0], -3.0 * m.K * 2.0, 1e-9);
  }
}

// ---------------------------------------------------------------------------------------------
// Consistent tangents against central finite differences of the return map (delta eps = 1e-8).

TEST(DruckerPragerTangent, ElasticIsHencky) {
  const DruckerPrager m = footing_soil(20.0);
  const Vector3 strain{-0.02, 0.004, 0.001};
  EXPECT_LE(tangent_error(m, strain, 100.0, ReturnMode::elastic), 1e-5);
  const Matrix3 C = m.principal_tangent(strain, 100.0);
  EXPECT_NEAR(C[0], m.K + 4.0 * m.G / 3.0, 1e-9);
  EXPECT_NEAR(C[1], m.K - 2.0 * m.G / 3.0, 1e-9);
}

TEST(DruckerPragerTangent, ClassicalMatchesFiniteDifferences) {
  for (double psi : {20.0, 10.0, 0.0, -10.0}) {
    SCOPED_TRACE(::testing::Message() << "psi = " << psi);
    const DruckerPrager m = footing_soil(psi);
    const double error = tangent_error(m, {-0.06, 0.02, 0.0}, 100.0, ReturnMode::classical);
    EXPECT_LE(error, 1e-5);
    // Three distinct principal values, different cohesion.
    EXPECT_LE(tangent_error(m, {-0.03, 0.011, 0.004}, 80.0, ReturnMode::classical), 1e-5);
  }
  // Plane-strain cone, tension side.
  const DruckerPrager plane = footing_soil(10.0, ConeMatching::plane_strain);
  EXPECT_LE(tangent_error(plane, {0.01, 0.003, 0.012}, 100.0, ReturnMode::classical), 1e-5);
  // Entries are of the size quoted in §7.1 (about 1.3e4 kPa).
  const Matrix3 C = footing_soil(20.0).principal_tangent({-0.06, 0.02, 0.0}, 100.0);
  EXPECT_GT(max_abs(C), 5e3);
}

TEST(DruckerPragerTangent, ApexMatchesFiniteDifferencesForNonAssociatedFlow) {
  // psi != phi, where the slide's c2 (3 alpha_Q K R in the denominator) is wrong (§7.1).
  const DruckerPrager m = footing_soil(10.0);
  const Vector3 strain{0.02, 0.02, 0.0201};
  EXPECT_LE(tangent_error(m, strain, 100.0, ReturnMode::apex), 1e-5);
  {
    // The check discriminates: the slide's c2 misses the finite differences by far.
    const PrincipalReturn r = m.return_map(strain, 100.0);
    const double gammaT = r.delta_gamma1 + r.delta_gamma, R = r.delta_plastic_strain;
    const double slide_c2 = m.alpha_Q * m.beta * m.H * gammaT /
                            (3.0 * m.alpha_Q * m.K * R + m.alpha_Q * m.beta * m.H * gammaT);
    const Matrix3 fd = finite_difference_tangent(m, strain, 100.0, 1e-8);
    const Vector3 e = deviator(strain);
    double slide_error = 0.0;
    for (int b = 0; b < 3; ++b) {
      const double slide =
          m.K * slide_c2 + m.K * slide_c2 / (2.0 * m.alpha_Q * m.G * gammaT) * 2.0 * m.G * e[b];
      slide_error = std::max(slide_error, std::abs(slide - fd[b]));
    }
    EXPECT_GT(slide_error, 0.1 * max_abs(fd));
  }
  const Vector3 generic{0.019, 0.0205, 0.0212};
  EXPECT_LE(tangent_error(m, generic, 100.0, ReturnMode::apex), 1e-5);
  // Associated flow too, and the tangent vanishes for perfect plasticity (c2 ~ H).
  EXPECT_LE(tangent_error(footing_soil(20.0), generic, 100.0, ReturnMode::apex), 1e-5);
  DruckerPrager perfect = m;
  perfect.H = 0.0;
  EXPECT_EQ(max_abs(perfect.principal_tangent(generic, 100.0)), 0.0);
}

TEST(DruckerPragerTangent, CutoffMatchesFiniteDifferences) {
  for (double psi : {0.0, -10.0}) {
    SCOPED_TRACE(::testing::Message() << "psi = " << psi);
    const DruckerPrager m = footing_soil(psi);
    const Vector3 strain = strain_for(m, 300.0, {300.0, -250.0, -50.0});
    EXPECT_LE(tangent_error(m, strain, 100.0, ReturnMode::cutoff), 1e-5);
  }
}

// ---------------------------------------------------------------------------------------------
// Cut-off branch (alpha_Q <= 0, p_tr > p_lim), §7.1 step 6 caveat.

TEST(DruckerPragerCutoff, WorkedExampleFootingSoilPsiMinusTen) {
  const DruckerPrager m = footing_soil(-10.0);
  const double c = 100.0, s_norm = 500.0, p_trial = 200.0;
  const Vector3 s{s_norm / std::sqrt(2.0), -s_norm / std::sqrt(2.0), 0.0};
  const Vector3 strain = strain_for(m, p_trial, s);

  // p_lim = 127.7 kPa < p_tr < apex 274.7 kPa.
  const double p_lim = m.apex_limit_pressure(s_norm, c);
  EXPECT_NEAR(p_lim, 127.7, 0.05);
  EXPECT_NEAR(m.apex_pressure(c), 274.7, 0.05);
  // p_lim against its formula written out (§7.1 step 4).
  const double gamma1 = s_norm / (2.0 * m.G);
  EXPECT_NEAR(p_lim,
              3.0 * m.alpha_Q * m.K * gamma1 +
                  m.beta / (3.0 * m.alpha_F) *
                      (c + m.H * std::sqrt(1.0 + 3.0 * m.alpha_Q * m.alpha_Q) * gamma1),
              1e-12 * p_lim);
  // A classical return here would scale the deviator by -0.11 (flip it).
  const double c1 = 9.0 * m.alpha_F * m.alpha_Q * m.K + 2.0 * m.G +
                    m.beta * m.H * std::sqrt(1.0 + 3.0 * m.alpha_Q * m.alpha_Q);
  const double classical_gamma = (s_norm + 3.0 * m.alpha_F * p_trial - m.beta * c) / c1;
  EXPECT_NEAR(1.0 - 2.0 * m.G * classical_gamma / s_norm, -0.11, 0.005);

  const PrincipalReturn r = m.return_map(strain, c);
  EXPECT_EQ(r.mode, ReturnMode::cutoff);
  // Deviator removed, not flipped; the state is the apex of the updated cone (Phi = 0).
  EXPECT_LE(norm(deviator(r.tau)), 1e-12 * r.tau[0]);
  const double p = mean(r.tau);
  EXPECT_LE(std::abs(m.yield(r.tau, r.cohesion)), 1e-10 * m.beta * r.cohesion);
  EXPECT_NEAR(p, m.apex_pressure(r.cohesion), 1e-10 * p);
  EXPECT_GT(p, p_lim);
  EXPECT_LT(p, m.apex_pressure(c));  // softening lowers the apex
  // Plastic strain = eps_tr - eps_e: deviatoric part e_tr, volumetric part (p_tr - p)/K;
  // delta eps-bar^p is its norm and hardens the cohesion.
  Vector3 plastic{};
  for (int a = 0; a < 3; ++a) plastic[a] = strain[a] - r.elastic_strain[a];
  const Vector3 plastic_deviator = deviator(plastic);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(plastic_deviator[a], s[a] / (2.0 * m.G), 1e-14);
  const double plastic_volume = plastic[0] + plastic[1] + plastic[2];
  EXPECT_NEAR(plastic_volume, (p_trial - p) / m.K, 1e-14);
  EXPECT_LT(plastic_volume, 0.0);  // compaction, as psi < 0 asks
  EXPECT_NEAR(r.delta_plastic_strain, norm(plastic), 1e-14);
  EXPECT_GE(r.delta_plastic_strain, gamma1);
  EXPECT_NEAR(r.cohesion, c + m.H * r.delta_plastic_strain, 1e-12 * c);
  EXPECT_NEAR(r.delta_gamma1, gamma1, 1e-15);
}

TEST(DruckerPragerCutoff, PsiZeroBeyondLimitPressure) {
  const DruckerPrager m = footing_soil(0.0);
  const double c = 100.0, s_norm = 500.0;
  // With psi = 0, p_lim is the apex of c_k + H ||s_tr||/(2G).
  const double p_lim = m.apex_limit_pressure(s_norm, c);
  EXPECT_NEAR(p_lim, m.apex_pressure(c + m.H * s_norm / (2.0 * m.G)), 1e-12 * p_lim);
  const Vector3 s{0.6 * s_norm, -0.8 * s_norm, 0.0};  // not a symmetric direction either
  const Vector3 shifted = deviator(s);
  const double scale = s_norm / norm(shifted);
  const Vector3 s_tr{shifted[0] * scale, shifted[1] * scale, shifted[2] * scale};
  for (double p_trial : {300.0, 500.0}) {
    const Vector3 strain = strain_for(m, p_trial, s_tr);
    const PrincipalReturn r = m.return_map(strain, c);
    EXPECT_EQ(r.mode, ReturnMode::cutoff);
    EXPECT_LE(norm(deviator(r.tau)), 1e-12 * r.tau[0]);
    EXPECT_LE(std::abs(m.yield(r.tau, r.cohesion)), 1e-10 * m.beta * r.cohesion);
    const double p = mean(r.tau);
    EXPECT_LT(p, p_trial);  // dilatant cut-off
    Vector3 plastic{};
    for (int a = 0; a < 3; ++a) plastic[a] = strain[a] - r.elastic_strain[a];
    EXPECT_NEAR(r.delta_plastic_strain, norm(plastic), 1e-14);
    EXPECT_NEAR(r.cohesion, c + m.H * r.delta_plastic_strain, 1e-12 * c);
  }
  // Just below p_lim the classical return still holds and the deviator shrinks to ~0.
  const PrincipalReturn below = m.return_map(strain_for(m, p_lim - 1e-6, s_tr), c);
  EXPECT_EQ(below.mode, ReturnMode::classical);
  EXPECT_LT(norm(deviator(below.tau)), 1e-2);
}

TEST(DruckerPragerCutoff, ContinuousWithClassicalReturnAtLimitPressure) {
  for (double psi : {0.0, -10.0, 10.0}) {
    SCOPED_TRACE(::testing::Message() << "psi = " << psi);
    const DruckerPrager m = footing_soil(psi);
    const double c = 100.0, s_norm = 500.0;
    const Vector3 s{s_norm / std::sqrt(2.0), -s_norm / std::sqrt(2.0), 0.0};
    const double p_lim = m.apex_limit_pressure(s_norm, c);
    const double dp = 1e-7;
    const PrincipalReturn below = m.return_map(strain_for(m, p_lim - dp, s), c);
    const PrincipalReturn above = m.return_map(strain_for(m, p_lim + dp, s), c);
    EXPECT_EQ(below.mode, ReturnMode::classical);
    EXPECT_EQ(above.mode, psi > 0.0 ? ReturnMode::apex : ReturnMode::cutoff);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(below.tau[a], above.tau[a], 1e-5);
    EXPECT_NEAR(below.cohesion, above.cohesion, 1e-9);
    EXPECT_NEAR(below.delta_plastic_strain, above.delta_plastic_strain, 1e-10);
  }
}

// With alpha_Q > 0 the cut-off equation and the apex return describe the same state: the ψ = 10
// and ψ = 20 apex rows of §7.1 coincide in tau, c, and delta eps-bar^p.
TEST(DruckerPragerCutoff, ApexStateDoesNotDependOnDilatancy) {
  const Vector3 strain{0.02, 0.02, 0.0201};
  const PrincipalReturn a = footing_soil(20.0).return_map(strain, 100.0);
  const PrincipalReturn b = footing_soil(10.0).return_map(strain, 100.0);
  EXPECT_NEAR(a.tau[0], b.tau[0], 1e-10 * a.tau[0]);
  EXPECT_NEAR(a.cohesion, b.cohesion, 1e-12 * a.cohesion);
  EXPECT_NEAR(a.delta_plastic_strain, b.delta_plastic_strain, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Finite-strain update: objectivity, pure stretch, equal eigenvalues.

TEST(DruckerPragerUpdate, RigidRotationOfYieldedStateChangesNothing) {
  const DruckerPrager m = footing_soil(10.0);
  ReturnMode mode;
  PlasticState state = yielded_state(m, &mode);
  ASSERT_EQ(mode, ReturnMode::classical);
  const SymTensor tau0 = m.stress_of(state.elastic_b);
  const Vector3 before = principal_values(tau0);
  const double c_before = state.cohesion, plastic_before = state.plastic_strain;
  const Tensor2 Q = rotation(0.9);
  const SymTensor tau = m.update(Q, state, &mode);
  const Vector3 after = principal_values(tau);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(after[a], before[a], 1e-10 * max_abs(tau0));
  EXPECT_NEAR(state.cohesion, c_before, 1e-12 * c_before);
  EXPECT_NEAR(state.plastic_strain, plastic_before, 1e-14);
  // The stress itself rotates with Q.
  expect_tensor_near(tau, rotate(Q, tau0), 1e-10 * max_abs(tau0));
}

TEST(DruckerPragerUpdate, RotatedIncrementGivesRotatedStress) {
  for (double psi : {20.0, -10.0}) {
    const DruckerPrager m = footing_soil(psi);
    ReturnMode mode;
    const PlasticState start = yielded_state(m, &mode);
    const Tensor2 increment{0.97, 0.05, -0.01, 1.02};  // large enough to yield again
    const Tensor2 Q = rotation(-1.3);
    PlasticState plain = start, rotated = start;
    ReturnMode plain_mode, rotated_mode;
    const SymTensor tau = m.update(increment, plain, &plain_mode);
    const SymTensor tau_rotated = m.update(multiply(Q, increment), rotated, &rotated_mode);
    EXPECT_NE(plain_mode, ReturnMode::elastic);
    EXPECT_EQ(plain_mode, rotated_mode);
    expect_tensor_near(tau_rotated, rotate(Q, tau), 1e-10 * max_abs(tau));
    expect_tensor_near(rotated.elastic_b, rotate(Q, plain.elastic_b), 1e-12);
    EXPECT_NEAR(rotated.cohesion, plain.cohesion, 1e-12 * plain.cohesion);
    EXPECT_NEAR(rotated.plastic_strain, plain.plastic_strain, 1e-14);
  }
}

TEST(DruckerPragerUpdate, PureStretchReproducesReturnMapOfLogStrains) {
  const DruckerPrager m = footing_soil(10.0);
  const double stretch1 = std::exp(-0.06), stretch2 = std::exp(0.02);
  for (double angle : {0.0, 0.3, kPi / 2.0}) {
    SCOPED_TRACE(::testing::Message() << "angle = " << angle);
    const Tensor2 Q = rotation(angle);
    const Tensor2 Qt{Q.xx, Q.yx, Q.xy, Q.yy};
    const Tensor2 V = multiply(Q, multiply(Tensor2{stretch1, 0.0, 0.0, stretch2}, Qt));
    PlasticState state = m.initial_state();
    ReturnMode mode;
    const SymTensor tau = m.update(V, state, &mode);
    const PrincipalReturn r = m.return_map({-0.06, 0.02, 0.0}, m.c0);
    EXPECT_EQ(mode, r.mode);
    EXPECT_EQ(mode, ReturnMode::classical);
    // Principal stresses: largest in-plane (eps 0.02), smallest (eps -0.06), zz.
    const Vector3 values = principal_values(tau);
    EXPECT_NEAR(values[0], r.tau[1], 1e-10 * std::abs(r.tau[1]));
    EXPECT_NEAR(values[1], r.tau[0], 1e-10 * std::abs(r.tau[0]));
    EXPECT_NEAR(values[2], r.tau[2], 1e-10 * std::abs(r.tau[2]));
    // ... along the stretch directions, and b^e = exp(2 eps^e) there.
    const SymTensor expected = rotate(Q, SymTensor{r.tau[0], r.tau[1], r.tau[2], 0.0});
    expect_tensor_near(tau, expected, 1e-10 * max_abs(expected));
    const SymTensor expected_b = rotate(
        Q, SymTensor{std::exp(2.0 * r.elastic_strain[0]), std::exp(2.0 * r.elastic_strain[1]),
                     std::exp(2.0 * r.elastic_strain[2]), 0.0});
    expect_tensor_near(state.elastic_b, expected_b, 1e-13);
    EXPECT_NEAR(state.cohesion, r.cohesion, 1e-12 * r.cohesion);
    EXPECT_NEAR(state.plastic_strain, r.delta_plastic_strain, 1e-14);
    // The stress returned equals the stress of the new elastic state.
    expect_tensor_near(m.stress_of(state.elastic_b), tau, 1e-9 * max_abs(tau));
  }
}

TEST(DruckerPragerUpdate, EqualInPlaneEigenvalues) {
  const DruckerPrager m = footing_soil(20.0);
  // Equal in-plane stretches (elastic, plastic and apex trials): the in-plane stress stays
  // isotropic and matches the return map of the log strains.
  for (double stretch : {0.98, 1.0, 1.02}) {
    PlasticState state = m.initial_state();
    state.elastic_b.zz = std::exp(2.0 * 0.02);
    ReturnMode mode;
    const SymTensor tau = m.update({stretch, 0.0, 0.0, stretch}, state, &mode);
    EXPECT_TRUE(std::isfinite(tau.xx) && std::isfinite(tau.xy));
    EXPECT_EQ(tau.xy, 0.0);
    EXPECT_NEAR(tau.xx, tau.yy, 1e-12 * max_abs(tau));
    EXPECT_EQ(state.elastic_b.xy, 0.0);
    const PrincipalReturn r = m.return_map({std::log(stretch), std::log(stretch), 0.02}, m.c0);
    EXPECT_EQ(mode, r.mode);
    EXPECT_NEAR(tau.xx, r.tau[0], 1e-10 * max_abs(tau));
    EXPECT_NEAR(tau.zz, r.tau[2], 1e-10 * max_abs(tau));
  }
  // Nearly equal eigenvalues: a rounding-size shear on an isotropic b^e stays accurate.
  PlasticState state = m.initial_state();
  const Tensor2 f{1.0, 1e-14, 0.0, 1.0};
  const SymTensor tau = m.update(f, state);
  // (b^e is stored as 1 + O(1e-14), so the log strains carry an absolute rounding of ~1e-16.)
  EXPECT_NEAR(tau.xy, 2.0 * m.G * 0.5e-14, 4.0 * m.G * 2.3e-16);
  EXPECT_NEAR(tau.xx, 0.0, 1e-12);
  EXPECT_NEAR(tau.yy, 0.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Elastic state of a stress, stored energy, dissipation.

TEST(DruckerPragerElasticState, StressRoundTrip) {
  const DruckerPrager m = footing_soil(10.0);
  const SymTensor stresses[] = {{-120.0, -60.0, -80.0, 15.0},
                                {-50.0, -50.0, -50.0, 0.0},
                                {30.0, -200.0, -10.0, -45.0},
                                {-4.0e4, -1.0e4, -2.0e4, 3.0e3}};
  for (const SymTensor& tau : stresses) {
    const SymTensor b = m.elastic_b_for_stress(tau);
    const SymTensor back = m.stress_of(b);
    expect_tensor_near(back, tau, 1e-10 * max_abs(tau));
    // b^e and tau are coaxial: their in-plane commutator (tau b - b tau)_xy vanishes.
    EXPECT_NEAR(tau.xx * b.xy + tau.xy * b.yy - (b.xx * tau.xy + b.xy * tau.yy), 0.0,
                1e-12 * max_abs(tau));
  }
  // Inverse Hencky in principal space: eps^e = p/(3K) + s/(2G).
  const SymTensor b = m.elastic_b_for_stress({-90.0, -30.0, -60.0, 0.0});
  EXPECT_NEAR(0.5 * std::log(b.xx), -60.0 / (3.0 * m.K) - 30.0 / (2.0 * m.G), 1e-15);
  EXPECT_NEAR(0.5 * std::log(b.zz), -60.0 / (3.0 * m.K), 1e-15);
}

TEST(DruckerPragerElasticState, StressIsDerivativeOfStoredEnergy) {
  const DruckerPrager m = footing_soil(10.0);
  const Vector3 strain{-0.013, 0.006, 0.002};
  // b^e with these principal log strains along a rotated frame.
  const Tensor2 Q = rotation(0.7);
  auto b_of = [&](const Vector3& e) {
    return rotate(Q, SymTensor{std::exp(2 * e[0]), std::exp(2 * e[1]), std::exp(2 * e[2]), 0.0});
  };
  const SymTensor tau = m.stress_of(b_of(strain));
  const Vector3 principal = principal_values(tau);
  const double tau_principal[3] = {principal[1], principal[0], principal[2]};  // e0 < e1
  const double h = 1e-7;
  for (int a = 0; a < 3; ++a) {
    Vector3 plus = strain, minus = strain;
    plus[a] += h;
    minus[a] -= h;
    const double fd = (m.stored_energy_of(b_of(plus)) - m.stored_energy_of(b_of(minus))) / (2 * h);
    EXPECT_NEAR(fd, tau_principal[a], 1e-6 * 100.0) << "component " << a;
  }
  EXPECT_NEAR(m.stored_energy_of(m.initial_state().elastic_b), 0.0, 1e-15);
}

// Along a compressive shearing path (soil under confinement), every step dissipates:
// D = tau : delta eps^p >= 0, with delta eps^p = eps^tr - eps^e in the common principal frame.
TEST(DruckerPragerDissipation, NonNegativeAlongConfinedShearPath) {
  for (double psi : {20.0, 10.0, 0.0, -10.0}) {
    SCOPED_TRACE(::testing::Message() << "psi = " << psi);
    const DruckerPrager m = footing_soil(psi);
    PlasticState state = m.initial_state();
    state.elastic_b = m.elastic_b_for_stress({-300.0, -300.0, -300.0, 0.0});
    double total = 0.0;
    int plastic_steps = 0;
    for (int step = 0; step < 200; ++step) {
      const Tensor2 f{1.0, 1e-3, 0.0, 1.0 - 1e-4};  // simple shear with slight compaction
      // Trial b^e, as the update forms it, for the principal trial strains.
      const Vector3 trial_values = principal_values(push_forward_elastic_b(f, state.elastic_b));
      ReturnMode mode;
      const SymTensor tau = m.update(f, state, &mode);
      const Vector3 new_values = principal_values(state.elastic_b);
      const Vector3 tau_values = principal_values(tau);
      double dissipation = 0.0;
      for (int a = 0; a < 3; ++a)
        dissipation += tau_values[a] * 0.5 * (std::log(trial_values[a]) - std::log(new_values[a]));
      EXPECT_GE(dissipation, -1e-12) << "step " << step;
      if (mode != ReturnMode::elastic) {
        ++plastic_steps;
        EXPECT_GT(dissipation, 0.0) << "step " << step;
      }
      total += dissipation;
    }
    EXPECT_GT(plastic_steps, 50);
    EXPECT_GT(total, 0.0);
    EXPECT_GT(state.plastic_strain, 0.0);
    EXPECT_LT(state.cohesion, 100.0);  // softening
  }
}

namespace {

// Footing soil with a residual cohesion c_r and a steep softening H = -2000 kPa, so that the
// floor c0 + H eps_p = c_r is reached after eps_p = (100 - c_r) / 2000.
DruckerPrager softening_soil(double psi_degrees, double residual) {
  DruckerPragerParameters parameters;
  parameters.bulk_modulus = 8333.0;
  parameters.shear_modulus = 3846.0;
  parameters.cohesion = 100.0;
  parameters.hardening = -2000.0;
  parameters.residual_cohesion = residual;
  parameters.friction_angle = degrees(20.0);
  parameters.dilatancy_angle = degrees(psi_degrees);
  return DruckerPrager::from(parameters);
}

}  // namespace

// Softening stops at the residual cohesion: along a confined shear path the cohesion follows
// c0 + H eps_p down to c_r and then stays there exactly, every plastic step ends on the yield
// surface of the cohesion it reports, and the dissipation stays positive. Without the floor the
// same path drives the cohesion below zero.
TEST(DruckerPragerResidualCohesion, SofteningStopsAtTheFloor) {
  for (double psi : {10.0, 0.0, -10.0}) {
    SCOPED_TRACE(::testing::Message() << "psi = " << psi);
    for (double residual : {0.0, 30.0}) {
      SCOPED_TRACE(::testing::Message() << "c_r = " << residual);
      const DruckerPrager m = softening_soil(psi, residual);
      PlasticState state = m.initial_state();
      state.elastic_b = m.elastic_b_for_stress({-300.0, -300.0, -300.0, 0.0});
      int floored_steps = 0;
      double worst_yield = 0.0;
      for (int step = 0; step < 400; ++step) {
        const Tensor2 f{1.0, 2e-3, 0.0, 1.0};  // simple shear
        const double before = state.plastic_strain;
        ReturnMode mode;
        const SymTensor tau = m.update(f, state, &mode);
        const double linear = 100.0 - 2000.0 * state.plastic_strain;
        if (linear > residual) {
          EXPECT_NEAR(state.cohesion, linear, 1e-9 * 100.0) << "step " << step;
        } else {
          EXPECT_EQ(state.cohesion, residual) << "step " << step;
          if (state.plastic_strain > before) ++floored_steps;
        }
        if (mode != ReturnMode::elastic) {
          worst_yield =
              std::max(worst_yield,
                       std::abs(m.yield(principal_values(tau), state.cohesion)) / (m.beta * 100.0));
        }
      }
      EXPECT_GT(floored_steps, 50);
      EXPECT_LE(worst_yield, 1e-10);
      EXPECT_GE(state.cohesion, residual);
    }
  }
  // The same path without a floor in the law (c_r = 0 is the floor, so compare the linear law
  // through the unfloored return): the cohesion would go negative.
  const DruckerPrager m = softening_soil(10.0, 0.0);
  const Vector3 trial = strain_for(m, -100.0, {400.0, -400.0, 0.0});
  EXPECT_LT(m.linear_return(trial, 5.0, nullptr).cohesion, 0.0);
  EXPECT_EQ(m.return_map(trial, 5.0).cohesion, 0.0);
}

// On the floor the return is the one with H = 0 and c = c_r; its tangent matches central
// finite differences (classical and apex branches, psi = 10 deg).
TEST(DruckerPragerResidualCohesion, TangentOnTheFloorMatchesFiniteDifferences) {
  const DruckerPrager m = softening_soil(10.0, 30.0);
  const Vector3 classical = strain_for(m, -100.0, {300.0, -300.0, 0.0});
  ASSERT_EQ(m.return_map(classical, 32.0).cohesion, 30.0);
  EXPECT_LE(tangent_error(m, classical, 32.0, ReturnMode::classical), 1e-5);
  // Apex on the floor: tau = beta c_r / (3 alpha_F) whatever the strain, so the tangent is zero.
  const Vector3 apex = strain_for(m, 150.0, {20.0, -20.0, 0.0});
  const PrincipalReturn r = m.return_map(apex, 30.0);
  ASSERT_EQ(r.mode, ReturnMode::apex);
  ASSERT_EQ(r.cohesion, 30.0);
  for (double tau : r.tau) EXPECT_NEAR(tau, m.apex_pressure(30.0), 1e-9 * m.apex_pressure(30.0));
  EXPECT_EQ(max_abs(m.principal_tangent(apex, 30.0)), 0.0);
  EXPECT_LE(max_abs(finite_difference_tangent(m, apex, 30.0, 1e-8)), 1e-6 * m.K);
}

// ---------------------------------------------------------------------------------------------
// The elastic range of the footing soil in SI units (reference §4.1, §7.1): Hencky with K and G.

TEST(DruckerPragerState, ConeConstantsOfReference41) {
  const DruckerPrager d = test::footing_drucker_prager();
  EXPECT_NEAR(d.alpha_F, 0.210128, 1e-6);
  EXPECT_NEAR(d.beta, 1.731968, 1e-6);
  EXPECT_NEAR(d.alpha_Q, 0.100329, 1e-6);
}

TEST(DruckerPragerState, ElasticStepInsideTheConeIsHenckyWithKAndG) {
  const DruckerPrager d = test::footing_drucker_prager();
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
  ASSERT_LT(d.yield(test::principal_values(tau), dp_state.cohesion), 0.0);
  EXPECT_LE(max_diff(tau, h.update(f, h_state)), 1e-9 * max_abs(tau));
  EXPECT_EQ(dp_state.cohesion, d.c0);
  EXPECT_EQ(dp_state.plastic_strain, 0.0);
  EXPECT_NEAR(d.stored_energy_of(dp_state.elastic_b), h.stored_energy_of(h_state.elastic_b),
              1e-10 * h.stored_energy_of(h_state.elastic_b));
}

// ---------------------------------------------------------------------------------------------
// Undrained shear of the embankment soil (reference §5): why its contractant twin localises.

namespace {

// The embankment soil in kPa (E = 50 MPa, nu = 0.3, c0 = 50 kPa, phi = 15 deg, plane-strain
// cone) without softening (H = 0).
DruckerPrager embankment_soil_without_softening(double psi_degrees) {
  DruckerPragerParameters parameters;
  parameters.bulk_modulus = 50000.0 / (3.0 * (1.0 - 2.0 * 0.3));
  parameters.shear_modulus = 50000.0 / (2.0 * 1.3);
  parameters.cohesion = 50.0;
  parameters.friction_angle = degrees(15.0);
  parameters.dilatancy_angle = degrees(psi_degrees);
  parameters.cone = ConeMatching::plane_strain;
  return DruckerPrager::from(parameters);
}

struct ShearResponse {
  double peak_deviator = 0.0;   // largest ||dev tau|| along the path [kPa]
  double final_deviator = 0.0;  // ||dev tau|| at gamma = 0.1 [kPa]
  double final_pressure = 0.0;  // mean Kirchhoff stress at gamma = 0.1 (tension positive) [kPa]
  bool monotone_after_yield = true;
};

// Isochoric simple shear (J = 1: the undrained limit of a stiff pore fluid) to gamma = 0.1 from
// a K0 state at 100 kPa vertical effective stress. With J = 1 the plastic volume change is made
// up by the elastic one, so a contractant flow (psi < 0) relieves the mean effective stress and
// with it the strength of the cone: the soil softens with H = 0.
ShearResponse undrained_simple_shear(const DruckerPrager& m, double sign_after_yield) {
  PlasticState state = m.initial_state();
  const double k0 = 1.0 - std::sin(degrees(15.0));
  state.elastic_b = m.elastic_b_for_stress({-100.0 * k0, -100.0, -100.0 * k0, 0.0});
  ShearResponse r;
  double previous = 0.0;
  bool yielded = false;
  for (int step = 0; step < 1000; ++step) {
    ReturnMode mode;
    const Vector3 tau = principal_values(m.update({1.0, 1e-4, 0.0, 1.0}, state, &mode));
    const double strength = norm(deviator(tau));
    if (yielded && sign_after_yield * (strength - previous) < -1e-9) r.monotone_after_yield = false;
    yielded = yielded || mode != ReturnMode::elastic;
    r.peak_deviator = std::max(r.peak_deviator, strength);
    r.final_deviator = strength;
    r.final_pressure = mean(tau);
    previous = strength;
  }
  return r;
}

}  // namespace

// The contractant embankment soil (psi = -3 deg) softens in undrained shear although H = 0: by
// gamma = 0.1 its strength ||dev tau|| falls from 97 to 19 kPa as the mean effective stress is
// relieved past zero towards the apex of the cone. So the continuum problem has no length scale
// to fix the width of a slip band, and refinement of the contractant embankment cannot converge
// (docs/decisions/0014). With psi = 0 the strength stays at its peak, and the dilatant main-job
// soil (psi = 5 deg) hardens. J = 1 is the stiff-fluid limit; with the embankment's pore fluid
// (Q / K = 0.75) the mean effective stress is relieved at the rate K Q / (K + Q) instead of K.
TEST(DruckerPragerUndrained, ContractantSoilSoftensInIsochoricShearWithoutHardening) {
  const double k0_pressure = -100.0 * (2.0 * (1.0 - std::sin(degrees(15.0))) + 1.0) / 3.0;
  const ShearResponse contractant =
      undrained_simple_shear(embankment_soil_without_softening(-3), -1);
  EXPECT_TRUE(contractant.monotone_after_yield);
  EXPECT_LT(contractant.final_deviator, 0.5 * contractant.peak_deviator);
  EXPECT_GT(contractant.final_pressure, k0_pressure + 20.0);  // p' relieved by > 20 kPa

  const ShearResponse isochoric = undrained_simple_shear(embankment_soil_without_softening(0), 1);
  EXPECT_NEAR(isochoric.final_deviator, isochoric.peak_deviator, 1e-6 * isochoric.peak_deviator);
  EXPECT_NEAR(isochoric.final_pressure, k0_pressure, 1e-6 * std::abs(k0_pressure));

  const ShearResponse dilatant = undrained_simple_shear(embankment_soil_without_softening(5), 1);
  EXPECT_TRUE(dilatant.monotone_after_yield);
  EXPECT_GT(dilatant.final_deviator, 1.2 * isochoric.final_deviator);
  EXPECT_LT(dilatant.final_pressure, k0_pressure - 20.0);
  std::printf(
      "undrained simple shear to gamma = 0.1, ||dev tau|| peak / final [kPa], mean tau "
      "[kPa]: psi = -3: %.2f / %.2f, %.2f; psi = 0: %.2f / %.2f, %.2f; psi = 5: %.2f / "
      "%.2f, %.2f (K0 start %.2f)\n",
      contractant.peak_deviator, contractant.final_deviator, contractant.final_pressure,
      isochoric.peak_deviator, isochoric.final_deviator, isochoric.final_pressure,
      dilatant.peak_deviator, dilatant.final_deviator, dilatant.final_pressure, k0_pressure);
}
