// The consistent tangent of the implicit scheme's frozen step (schemes/implicit/frozen_step.cpp)
// against central differences of its residual, to 1e-6 of the largest entry, at a deformed
// state: the step start compressed and sheared (F_n, or b^e_n with b_zz != 1 for the
// state-based model), a pore pressure of 150 kPa, moving and accelerating nodes, gravity, a
// base acceleration, a traction and a boundary pore pressure on the top, dashpots (absorbing
// boundaries) on the bottom and the right side (all large, so that their terms count); the
// iterate's
// increments of 1-3% of h shear and stretch and vary from node to node, in u and in w. For
// every elastic model, dry and saturated, and each permeability law (the log strain's
// derivative alone is in test_stress_derivative.cpp). The quasi-static modes (u alone, no inertia)
// for every elastic model, saturated: drained (p held) and undrained (p = p_n - Q ln J_d); there
// the pore pressure is 30 MPa, so that the pressure's dV and geometric terms (V p h h, against the
// largest entry V Q h h of the undrained case) stand out by more than two decades, and gravity 1000
// g, so that the water mass's dependence on V (m g, against the skeleton's stiffness) does too.
// Dropping the dV p term, the dp term or its dQ/dn part of the undrained pressure, or the mass's dV
// term, fails the check.
//
// The implicit scheme's consistent tangent with Drucker-Prager (schemes/implicit/frozen_step.hpp,
// the state-based path of physics/materials/state_return.hpp) against central differences of
// the frozen step's residual, to 1e-6 of the largest entry, on every branch of the return map
// (reference §7.1): elastic, classical, apex, the cut-off beyond p_lim and the residual-cohesion
// floor (a point that stays on it), and at equal and nearly equal in-plane principal stretches.
// A block of the footing soil (reference §4: K = 8.333 MPa, G = 3.846 MPa, c0 = 100 kPa,
// phi = 20 deg, plane-strain cone) whose points all start from one committed state b^e_n (with
// b_zz != 1) deep in the branch, the nodes moving and accelerating, a traction on the top.
// Every point is on the branch at the iterate and at every perturbed iterate (asserted), so the
// differences never cross a branch boundary. Three settings: dry and dynamic at dt = 0.05 s
// (the drained footing; the inertia then does not hide the skeleton), saturated and dynamic at
// dt = 2e-3 s, and the drained quasi-static step of the static gravity solve. The committed
// return of the converged iterate is in tests/physics/test_implicit_plastic.cpp. Mass damping's
// terms are checked on the same block, and Modified Cam-Clay's tangent (elastic, wet and dry
// side; CamClay*) on it too.
#include <gtest/gtest.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "schemes/explicit/explicit_step.hpp"
#include "schemes/implicit/frozen_step.hpp"
#include "step/model.hpp"
#include "step/phases.hpp"
#include "support/block_scene.hpp"
#include "support/frozen_tangent_check.hpp"

namespace otm {
namespace {

// The nodes' motion at the step start: velocities and accelerations that vary over the block
// (no relative flow in a dry one), so that every inertia, damping and drag term counts.
void set_start_motion(Nodes& n, bool dry) {
  for (std::size_t a = 0; a < n.count; ++a) {
    n.vx[a] = 0.01 * n.y[a], n.vy[a] = -0.02 * n.x[a];
    n.ax[a] = 0.3 * n.x[a], n.ay[a] = -0.1;
    n.wvx[a] = dry ? 0.0 : 1e-3 * n.x[a], n.wvy[a] = dry ? 0.0 : -2e-3 * n.y[a];
    n.wax[a] = dry ? 0.0 : 0.05, n.way[a] = dry ? 0.0 : -0.02 * n.x[a];
  }
}

// Point i's b^e of principal stretches b (in-plane pair, zz) with its in-plane axes at `angle`.
void set_elastic_b(Points& p, std::size_t i, const std::array<double, 3>& b, double angle) {
  const double c = std::cos(angle), sn = std::sin(angle);
  p.be_xx[i] = b[0] * c * c + b[1] * sn * sn;
  p.be_yy[i] = b[0] * sn * sn + b[1] * c * c;
  p.be_xy[i] = (b[0] - b[1]) * c * sn;
  p.be_zz[i] = b[2];
}

Model deformed_block(SoilSpec::Model model, bool dry, PermeabilityLaw::Type law,
                     double pore_pressure, double gravity, bool consistent) {
  Scene s = test::saturated_block(0.4, 0.3, 0.1);
  if (consistent) s.solver.integration = SolverSpec::Integration::consistent;
  s.soil.model = model;
  s.has_water = !dry;
  s.water.permeability_law.type = law;
  s.water.permeability_law.exponent = 3.0;
  s.gravity = {0.0, -gravity};
  BaseAccelerationSpec base;
  base.amplitude = 0.7;
  s.base_acceleration = base;
  // Boundary values far above a soil's, so that their terms stand out against the stiffest
  // entries (V Q grad N . grad N) by more than the tolerance.
  s.loads.push_back({"top", {2e8, -8e8}, TimeFunction{}});
  if (!dry) s.boundaries["top"].pore_pressure = 5e8;
  s.boundaries["bottom"].absorbing = true;
  s.boundaries["right"].absorbing = true;
  Model m = build_model(s, discretise(s.geometry, s.file));
  // Impedances of a stiffer medium than the block's, the normal and the shear ones apart (their
  // difference carries the normal's direction), so that the dashpots' velocity and geometry
  // terms stand out against the stiffest entries.
  for (AbsorbingBoundary& bc : m.boundaries.absorbing_boundaries) {
    bc.normal_impedance = 3e8;
    bc.shear_impedance = 1e8;
  }
  initialise(m);
  Points& p = m.state.points;
  const Tensor2 Fn{0.92, 0.18, -0.05, 0.81};  // compressed (J = 0.754) and sheared
  for (std::size_t i = 0; i < p.count; ++i) {
    p.Fxx[i] = Fn.xx, p.Fxy[i] = Fn.xy, p.Fyx[i] = Fn.yx, p.Fyy[i] = Fn.yy;
    p.J[i] = Fn.det();
    p.volume[i] = p.J[i] * p.volume0[i];
    p.porosity[i] = 1.0 - (1.0 - p.porosity0[i]) / p.J[i];
    const SymTensor b = left_cauchy_green(Fn);
    p.be_xx[i] = b.xx, p.be_yy[i] = b.yy, p.be_xy[i] = b.xy, p.be_zz[i] = 0.97;
    p.pore_pressure[i] = dry ? 0.0 : pore_pressure + pore_pressure / 15.0 * p.x[i];
  }
  set_start_motion(m.state.nodes, dry);
  return m;
}

void expect_tangent_matches_differences(SoilSpec::Model model, bool dry,
                                        PermeabilityLaw::Type law = PermeabilityLaw::Type::constant,
                                        FrozenMode mode = FrozenMode::dynamic,
                                        bool consistent = false) {
  const bool dynamic = mode == FrozenMode::dynamic;
  const Model m =
      deformed_block(model, dry, law, dynamic ? 1.5e5 : 3e7, dynamic ? 9.81 : 9.81e3, consistent);
  if (consistent) {  // the corrections are there to be differentiated with
    ASSERT_TRUE(m.settings.consistent_integration);
    const auto& xi = m.state.integration.xi_x;
    ASSERT_GT(
        std::abs(*std::max_element(xi.begin(), xi.end(),
                                   [](double a, double b) { return std::abs(a) < std::abs(b); })),
        1.0);
  }
  ASSERT_EQ(m.boundaries.loads.size(), 1u);
  ASSERT_EQ(m.boundaries.pore_pressure_boundaries.size(), dry ? 0u : 1u);
  ASSERT_EQ(m.boundaries.absorbing_boundaries.size(), 2u);
  const FrozenStep step{m.state, m.settings, m.boundaries, 2e-3, {0.6, 0.3025}, mode};
  const int per = dofs_per_node(step);
  ASSERT_EQ(per, dynamic ? dofs_per_node(m.settings) : 2);
  const double h = m.settings.lme.spacing;
  test::expect_frozen_tangent_matches(step, m.state.nodes, h, per);
}

}  // namespace

TEST(ImplicitTangent, HenckyDry) {
  expect_tangent_matches_differences(SoilSpec::Model::hencky, true);
}

TEST(ImplicitTangent, HenckySaturated) {
  expect_tangent_matches_differences(SoilSpec::Model::hencky, false);
}

TEST(ImplicitTangent, HenckySaturatedPowerLawPermeability) {
  expect_tangent_matches_differences(SoilSpec::Model::hencky, false,
                                     PermeabilityLaw::Type::power_of_J);
}

TEST(ImplicitTangent, NeoHookeanCompactionSaturatedKozenyCarman) {
  expect_tangent_matches_differences(SoilSpec::Model::neo_hookean_compaction, false,
                                     PermeabilityLaw::Type::kozeny_carman);
}

TEST(ImplicitTangent, NeoHookeanCompactionDry) {
  expect_tangent_matches_differences(SoilSpec::Model::neo_hookean_compaction, true);
}

TEST(ImplicitTangent, CauchyHenckySaturated) {
  expect_tangent_matches_differences(SoilSpec::Model::hencky_cauchy, false);
}

// Consistent integration: the forces' test gradients dF^-T (grad N_a + xi_a N_a), xi of the step
// start (core/integration_correction.hpp).
TEST(ImplicitTangent, HenckySaturatedConsistentIntegration) {
  expect_tangent_matches_differences(SoilSpec::Model::hencky, false,
                                     PermeabilityLaw::Type::constant, FrozenMode::dynamic, true);
}

TEST(ImplicitTangent, CauchyHenckySaturatedPowerLawConsistentIntegration) {
  expect_tangent_matches_differences(SoilSpec::Model::hencky_cauchy, false,
                                     PermeabilityLaw::Type::power_of_J, FrozenMode::dynamic, true);
}

TEST(ImplicitTangent, CauchyHenckyDry) {
  expect_tangent_matches_differences(SoilSpec::Model::hencky_cauchy, true);
}

void expect_quasi_static_tangent_matches_differences(SoilSpec::Model model, FrozenMode mode) {
  expect_tangent_matches_differences(model, false, PermeabilityLaw::Type::constant, mode);
}

TEST(ImplicitTangent, HenckyDrainedQuasiStatic) {
  expect_quasi_static_tangent_matches_differences(SoilSpec::Model::hencky, FrozenMode::drained);
}

TEST(ImplicitTangent, HenckyUndrainedQuasiStatic) {
  expect_quasi_static_tangent_matches_differences(SoilSpec::Model::hencky, FrozenMode::undrained);
}

TEST(ImplicitTangent, NeoHookeanCompactionDrainedQuasiStatic) {
  expect_quasi_static_tangent_matches_differences(SoilSpec::Model::neo_hookean_compaction,
                                                  FrozenMode::drained);
}

TEST(ImplicitTangent, NeoHookeanCompactionUndrainedQuasiStatic) {
  expect_quasi_static_tangent_matches_differences(SoilSpec::Model::neo_hookean_compaction,
                                                  FrozenMode::undrained);
}

TEST(ImplicitTangent, CauchyHenckyDrainedQuasiStatic) {
  expect_quasi_static_tangent_matches_differences(SoilSpec::Model::hencky_cauchy,
                                                  FrozenMode::drained);
}

TEST(ImplicitTangent, CauchyHenckyUndrainedQuasiStatic) {
  expect_quasi_static_tangent_matches_differences(SoilSpec::Model::hencky_cauchy,
                                                  FrozenMode::undrained);
}

// The state-based models (Drucker-Prager), in their own namespace: helpers of the same names.
namespace plastic {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Branch {
  const char* name;
  ReturnMode mode;
  double psi_degrees;
  double hardening;         // H [Pa]
  double residual;          // c_r [Pa]
  double cohesion;          // the committed c_n [Pa]
  double p;                 // trial pressure of b^e_n [Pa]
  std::array<double, 3> s;  // trial principal deviator of b^e_n [Pa] (in-plane pair, zz)
  double angle;             // in-plane principal direction of b^e_n
  double increment;         // the iterate's increments over the test pattern's (0: x = 0)
};

Model plastic_block(const Branch& branch, bool dry, double damping = 0.0) {
  Scene s = test::saturated_block(0.4, 0.3, 0.1);
  s.soil.model = SoilSpec::Model::drucker_prager;
  s.soil.shear_modulus = 3.846e6;
  s.soil.lame_lambda = 8.333e6 - 2.0 * 3.846e6 / 3.0;
  s.soil.cohesion = 1e5;
  s.soil.hardening = branch.hardening;
  s.soil.residual_cohesion = branch.residual;
  s.soil.friction_angle = 20.0 * kPi / 180.0;
  s.soil.dilatancy_angle = branch.psi_degrees * kPi / 180.0;
  s.soil.cone = ConeMatching::plane_strain;
  s.soil.porosity = 0.33;
  s.water.bulk_modulus = 5e7;
  s.has_water = !dry;
  s.gravity = {0.0, -9.81};
  s.loads.push_back({"top", {2e4, -8e4}, TimeFunction{}});
  s.solver.mass_damping = damping;
  Model m = build_model(s, discretise(s.geometry, s.file));
  initialise(m);
  const DruckerPrager& dp = std::get<DruckerPrager>(m.settings.material);
  std::array<double, 3> b{};
  for (int a = 0; a < 3; ++a)
    b[a] = std::exp(2.0 * (branch.p / (3.0 * dp.K) + branch.s[a] / (2.0 * dp.G)));
  Points& p = m.state.points;
  for (std::size_t i = 0; i < p.count; ++i) {
    set_elastic_b(p, i, b, branch.angle);
    p.cohesion[i] = branch.cohesion;
    p.pore_pressure[i] = dry ? 0.0 : 5e4 + 1e4 * p.x[i];
  }
  set_start_motion(m.state.nodes, dry);
  return m;
}

// Every point's return at x is on the branch.
void expect_branch(const FrozenStep& step, const Eigen::VectorXd& x, ReturnMode mode,
                   const char* where) {
  Eigen::VectorXd R;
  std::vector<StateReturn> returns;
  frozen_residual(step, x, R, nullptr, &returns);
  ASSERT_EQ(returns.size(), step.start.points.count);
  int off = 0;
  for (const StateReturn& r : returns) off += r.mode != mode;
  EXPECT_EQ(off, 0) << where << ": points off the branch";
}

// The check on a block m whose points are all on branch at the iterate (increment times the
// test pattern) and at every seventh perturbed one.
void expect_tangent_matches(const char* name, const Model& m, ReturnMode branch, double increment,
                            bool dry, FrozenMode mode, double damping) {
  const double dt = mode != FrozenMode::dynamic ? 1.0 : dry ? 0.05 : 2e-3;
  const FrozenStep step{m.state, m.settings, m.boundaries, dt, {0.6, 0.3025}, mode};
  const int per = dofs_per_node(step);
  const double h = m.settings.lme.spacing;
  const Eigen::VectorXd x = test::frozen_iterate(m.state.nodes, h, per, increment);
  expect_branch(step, x, branch, "iterate");
  const test::TangentCheck check =
      test::check_frozen_tangent(step, x, h, [&](Eigen::Index j, const Eigen::VectorXd& xj) {
        if (j % 7 == 0) expect_branch(step, xj, branch, "perturbed iterate");
      });
  std::printf("  %-34s %-9s%s max |K - K_fd| / max |K| = %.2e (max |K| %.3e)\n", name,
              mode == FrozenMode::dynamic ? (dry ? "dry" : "saturated") : "drained",
              damping > 0.0 ? ", damped" : "", check.relative_error, check.largest_entry);
  EXPECT_LT(check.relative_error, 1e-6);
}

void expect_tangent_matches(const Branch& branch, bool dry, FrozenMode mode, double damping = 0.0) {
  SCOPED_TRACE(branch.name);
  expect_tangent_matches(branch.name, plastic_block(branch, dry, damping), branch.mode,
                         branch.increment, dry, mode, damping);
}

const Branch kBranches[] = {
    {"elastic", ReturnMode::elastic, 20, -1e4, 0, 1e5, -1e5, {4e4, -3e4, -1e4}, 0.3, 0.05},
    {"classical, psi = 20",
     ReturnMode::classical,
     20,
     -1e4,
     0,
     1e5,
     -2e5,
     {3e5, -2.5e5, -5e4},
     0.3,
     0.05},
    {"classical, psi = -10",
     ReturnMode::classical,
     -10,
     -1e4,
     0,
     1e5,
     -2e5,
     {3e5, -2.5e5, -5e4},
     0.3,
     0.05},
    // x = 0: dF = I, the trial is b^e_n with its equal (or nearly equal) in-plane pair.
    {"classical, equal stretches",
     ReturnMode::classical,
     20,
     -1e4,
     0,
     1e5,
     -2e5,
     {1.5e5, 1.5e5, -3e5},
     0.0,
     0.0},
    {"classical, eps_1 - eps_2 = 5e-10",
     ReturnMode::classical,
     10,
     -1e4,
     0,
     1e5,
     -2e5,
     {1.5e5 + 2 * 3.846e6 * 5e-10, 1.5e5, -3e5},
     0.7,
     0.0},
    {"apex, psi = 10, H = 1 MPa",
     ReturnMode::apex,
     10,
     1e6,
     0,
     1e5,
     4e5,
     {2e4, -1.5e4, -5e3},
     0.3,
     0.05},
    {"cut-off, psi = -10, H = 1 MPa",
     ReturnMode::cutoff,
     -10,
     1e6,
     0,
     1e5,
     4e5,
     {1e5, -8e4, -2e4},
     0.3,
     0.05},
    {"floor c_r = 30 kPa, classical",
     ReturnMode::classical,
     10,
     -1e5,
     3e4,
     3e4,
     -1e5,
     {2.5e5, 5e4, -3e5},
     0.3,
     0.05},
};

TEST(ImplicitPlasticTangent, DruckerPragerDryDynamic) {
  for (const Branch& b : kBranches) expect_tangent_matches(b, true, FrozenMode::dynamic);
}

TEST(ImplicitPlasticTangent, DruckerPragerSaturatedDynamic) {
  for (const Branch& b : kBranches) expect_tangent_matches(b, false, FrozenMode::dynamic);
}

TEST(ImplicitPlasticTangent, DruckerPragerDrainedQuasiStatic) {
  for (const Branch& b : kBranches) expect_tangent_matches(b, false, FrozenMode::drained);
}

// Mass damping alpha M [v; wdot] (solver.mass_damping) at Newmark's velocities, alpha = 400 1/s
// so that its terms, alpha M gamma / (beta dt) and the masses' dependence on the volume times
// alpha v, stand out: dry and saturated, elastic and classical.
TEST(ImplicitPlasticTangent, MassDampingDryAndSaturated) {
  for (const Branch& b : {kBranches[0], kBranches[1]}) {
    expect_tangent_matches(b, true, FrozenMode::dynamic, 400.0);
    expect_tangent_matches(b, false, FrozenMode::dynamic, 400.0);
  }
}

// Modified Cam-Clay (reference §7.3; the block soil of tests/support/cam_clay_block.hpp:
// lambda* = 0.1, kappa* = 0.02, M = 1, G = 3 MPa, p'_ref = p'_c0 = 100 kPa) on the same
// block: every point from one committed b^e_n (trial p' and principal deviator, axes at 0.3
// rad) and p'_c, elastic, on the wet side (compacting, p'_c hardens) and on the dry side
// (dilating, p'_c softens), each a margin from the yield surface and from the critical state
// line.
struct ClayBranch {
  const char* name;
  ReturnMode mode;
  double pressure;          // trial p' of b^e_n [Pa]
  std::array<double, 3> s;  // trial principal deviator of b^e_n [Pa]
  double preconsolidation;  // the committed p'_c [Pa]
};

Model clay_block(const ClayBranch& branch, bool dry) {
  Scene s = test::saturated_block(0.4, 0.3, 0.1);
  s.soil.model = SoilSpec::Model::modified_cam_clay;
  s.soil.lambda_star = 0.1;
  s.soil.kappa_star = 0.02;
  s.soil.critical_state_ratio = 1.0;
  s.soil.shear_modulus = 3e6;
  s.soil.preconsolidation_pressure = 1e5;
  s.soil.lame_lambda = 1e5 / 0.02 - 2.0 * 3e6 / 3.0;
  s.soil.reference_pressure = 1e5;  // p'_ref = p'_c0, as the reader sets it
  s.soil.porosity = 0.4;
  s.water.bulk_modulus = 5e7;
  s.has_water = !dry;
  s.gravity = {0.0, -9.81};
  s.loads.push_back({"top", {2e4, -8e4}, TimeFunction{}});
  Model m = build_model(s, discretise(s.geometry, s.file));
  initialise(m);
  const ModifiedCamClay& clay = std::get<ModifiedCamClay>(m.settings.material);
  const double volumetric = -clay.kappa_star * std::log(branch.pressure / clay.reference_pressure);
  std::array<double, 3> b{};
  for (int a = 0; a < 3; ++a)
    b[a] = std::exp(2.0 * (volumetric / 3.0 + branch.s[a] / (2.0 * clay.shear_modulus)));
  Points& p = m.state.points;
  for (std::size_t i = 0; i < p.count; ++i) {
    set_elastic_b(p, i, b, 0.3);
    p.preconsolidation[i] = branch.preconsolidation;
    p.pore_pressure[i] = dry ? 0.0 : 5e4 + 1e4 * p.x[i];
  }
  set_start_motion(m.state.nodes, dry);
  return m;
}

const ClayBranch kClayBranches[] = {
    {"MCC elastic", ReturnMode::elastic, 1e5, {2e4, -1.5e4, -5e3}, 1.5e5},
    {"MCC wet side", ReturnMode::classical, 1.2e5, {6e4, -4e4, -2e4}, 1e5},
    {"MCC dry side", ReturnMode::classical, 3e4, {8e4, -6e4, -2e4}, 1.5e5},
};

TEST(ImplicitPlasticTangent, CamClayDrySaturatedAndDrained) {
  for (const ClayBranch& b : kClayBranches) {
    SCOPED_TRACE(b.name);
    expect_tangent_matches(b.name, clay_block(b, true), b.mode, 0.05, true, FrozenMode::dynamic,
                           0.0);
    expect_tangent_matches(b.name, clay_block(b, false), b.mode, 0.05, false, FrozenMode::dynamic,
                           0.0);
    expect_tangent_matches(b.name, clay_block(b, false), b.mode, 0.05, false, FrozenMode::drained,
                           0.0);
  }
}

}  // namespace
}  // namespace plastic
}  // namespace otm
