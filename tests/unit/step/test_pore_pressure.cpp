// Phase 4, the pore pressure (step/pore_pressure.cpp, reference §6.4): dp = -Q(n) (d ln J +
// d div w) at every point with the storage modulus 1/Q = n / K_w + (1 - n) / K_s of its current
// porosity, div w accumulated; with nodal smoothing a uniform increment is kept exactly (the
// projection and the interpolation back both reproduce constants); and the permeability of
// each point from its J.
//
// The pressure projection of phase 4 (step/phases.hpp, phase 4''; docs/method.md "Pore-pressure
// stabilisation") on a saturated block at rest, one update from zero: a uniform strain gives the
// point update's -Q e at every point (the projection reproduces constants); the operator from
// the points' strains to their pressures, weighted by the volumes, is symmetric, to 1e-12 of its
// largest entry; and the stored energy of app/energy.cpp equals the work -1/2 sum V (p - p0) e
// of the pressure it produces, to 1e-12, where the point sum sum V (p - p0)^2 / 2Q of the plain
// update misses it by a clear fraction. For the full projection (M_f = 0) and a partial one
// (M_f = 200 G, so that alpha is about 0.9 on this block of Q of some 7 GPa).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/energy.hpp"
#include "physics/mixture.hpp"
#include "physics/permeability.hpp"
#include "step/model.hpp"
#include "step/phases.hpp"
#include "support/block_model.hpp"
#include "support/block_scene.hpp"

using namespace otm;

TEST(PermeabilityLaw, PhaseFourUpdatesEveryPointFromItsJ) {
  Points points;
  points.resize(3);
  points.J = {1.0, 0.5, 0.8};
  points.porosity0 = {0.75, 0.75, 0.6};
  points.permeability = {7.0, 7.0, 7.0};
  PermeabilityLaw law;
  update_permeability(points, law, 1e-3);  // constant: left alone
  EXPECT_EQ(points.permeability[1], 7.0);
  law.type = PermeabilityLaw::Type::power_of_J;
  law.exponent = 2.0;
  update_permeability(points, law, 1e-3);
  EXPECT_EQ(points.permeability[0], 1e-3);
  EXPECT_NEAR(points.permeability[1], 0.25e-3, 1e-18);
  EXPECT_NEAR(points.permeability[2], 0.64e-3, 1e-18);
}

TEST(PorePressure, IncrementIsMinusQTimesTheVolumetricIncrements) {
  Points p;
  p.resize(3);
  p.porosity = {0.3, 0.45, 0.05};
  p.pore_pressure = {1e5, 0.0, -2e3};
  p.div_w = {0.01, 0.0, 0.0};
  const Array d_ln_J = {-1e-4, 2e-5, 0.0}, d_div_w = {3e-5, -1e-5, 1e-6};
  const double Kw = 2.2e9, Ks = 3.6e10;
  const Array before = p.pore_pressure;
  update_pore_pressure(p, d_ln_J, d_div_w, Kw, Ks);
  for (std::size_t i = 0; i < 3; ++i) {
    const double Q = 1.0 / (p.porosity[i] / Kw + (1.0 - p.porosity[i]) / Ks);
    const double dp = -Q * (d_ln_J[i] + d_div_w[i]);
    EXPECT_NEAR(p.pore_pressure[i] - before[i], dp, 1e-9 * std::abs(dp) + 1e-9) << "point " << i;
  }
  EXPECT_NEAR(p.div_w[0], 0.01 + 3e-5, 1e-17);
  EXPECT_NEAR(p.div_w[2], 1e-6, 1e-20);
  // A compression (d ln J < 0) with no relative flow raises the pressure.
  EXPECT_GT(p.pore_pressure[0], before[0]);
}

// Nodal smoothing projects the point increments onto the nodes and back with the shape
// functions of the step start: a uniform increment is kept exactly (both maps reproduce
// constants), a non-uniform one is averaged, and the volume-weighted total of dp is kept to
// the order of the field's variation.
TEST(PorePressure, NodalSmoothingKeepsAUniformIncrement) {
  Model m = test::saturated_block_model(1.0, 0.6, 0.1);
  m.settings.nodal_pressure_smoothing = true;
  m.scratch.resize(m.state.points.count, m.state.nodes.count, true);
  Points& p = m.state.points;
  for (std::size_t i = 0; i < p.count; ++i) {
    m.scratch.delta_ln_J[i] = -2e-5;
    m.scratch.delta_div_w[i] = 5e-6;
  }
  const Array before = p.pore_pressure;
  update_pore_pressure_nodal(p, m.state.shape, m.settings, m.scratch);
  const double Q = 1.0 / (0.3 / 2.2e9 + 0.7 / m.settings.grain_bulk_modulus);
  for (std::size_t i = 0; i < p.count; ++i)
    EXPECT_NEAR(p.pore_pressure[i] - before[i], Q * 1.5e-5, 1e-10 * Q * 1.5e-5) << "point " << i;
  // A checkerboard of +-1 in the two points of each cell is smoothed out.
  for (std::size_t i = 0; i < p.count; ++i) {
    m.scratch.delta_ln_J[i] = (i % 2 == 0 ? 1.0 : -1.0) * 1e-5;
    m.scratch.delta_div_w[i] = 0.0;
  }
  const Array start = p.pore_pressure;
  update_pore_pressure_nodal(p, m.state.shape, m.settings, m.scratch);
  double largest = 0.0;
  for (std::size_t i = 0; i < p.count; ++i)
    largest = std::max(largest, std::abs(p.pore_pressure[i] - start[i]));
  EXPECT_LT(largest, 0.5 * Q * 1e-5);
}

namespace otm {
namespace {

Model projected_block(double fluctuation_modulus) {
  Scene s = test::saturated_block(0.5, 0.4, 0.1);
  s.solver.pressure_smoothing = SolverSpec::PressureSmoothing::projection;
  s.solver.pressure_fluctuation_modulus = fluctuation_modulus;
  Model m = build_model(s, discretise(s.geometry, s.file));
  initialise(m);
  // Porosities that vary from point to point, so that Q and alpha do.
  Points& p = m.state.points;
  for (std::size_t i = 0; i < p.count; ++i)
    p.porosity[i] = 0.25 + 0.1 * std::sin(9.0 * p.x[i] + 4.0 * p.y[i]);
  return m;
}

// One update of the pore pressure from the initial pressure and zero parts with the strain
// e_p = ln J increment.
void apply_strain(Model& m, const std::vector<double>& strain) {
  m.state.points.pore_pressure = m.state.points.pore_pressure0;
  m.state.pressure_parts.nodal.assign(m.state.nodes.count, 0.0);
  m.state.pressure_parts.local.assign(m.state.points.count, 0.0);
  m.scratch.delta_ln_J = strain;
  m.scratch.delta_div_w.assign(strain.size(), 0.0);
  projection_weights(m.state.points, m.settings, m.scratch.projected_fraction,
                     m.scratch.projection_weight, m.scratch.projection_compliance);
  update_pore_pressure_projected(m.state.points, m.state.pressure_parts, m.state.shape, m.settings,
                                 m.scratch);
}

double Q_of(const Model& m, std::size_t i) {
  return storage_modulus(m.state.points.porosity[i], m.settings.water_bulk_modulus,
                         m.settings.grain_bulk_modulus);
}

class PressureProjection : public ::testing::TestWithParam<double> {};

TEST_P(PressureProjection, UniformStrainGivesThePointUpdate) {
  Model m = projected_block(GetParam());
  // Uniform Q (the block's own porosity), so that -Q e is uniform too.
  Points& p = m.state.points;
  p.porosity.assign(p.count, 0.3);
  apply_strain(m, std::vector<double>(p.count, -1e-4));
  const double expected = -Q_of(m, 0) * -1e-4;
  double worst = 0.0;
  for (std::size_t i = 0; i < p.count; ++i)
    worst = std::max(worst, std::abs(p.pore_pressure[i] - p.pore_pressure0[i] - expected));
  EXPECT_LT(worst, 1e-12 * std::abs(expected));
}

TEST_P(PressureProjection, OperatorIsSymmetric) {
  Model m = projected_block(GetParam());
  const Points& p = m.state.points;
  const std::size_t n = p.count;
  // Column j: the pressures of a unit strain at point j alone, times the volumes.
  std::vector<std::vector<double>> A(n, std::vector<double>(n));
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> e(n, 0.0);
    e[j] = 1e-6;
    apply_strain(m, e);
    for (std::size_t i = 0; i < n; ++i)
      A[i][j] = p.volume[i] * (p.pore_pressure[i] - p.pore_pressure0[i]) / 1e-6;
  }
  double largest = 0.0, asymmetry = 0.0, off_diagonal = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      largest = std::max(largest, std::abs(A[i][j]));
      asymmetry = std::max(asymmetry, std::abs(A[i][j] - A[j][i]));
      if (i != j) off_diagonal = std::max(off_diagonal, std::abs(A[i][j]));
    }
  }
  std::printf("  V dp/de: largest entry %.4g, largest off-diagonal %.4g, asymmetry %.2e\n", largest,
              off_diagonal, asymmetry / largest);
  EXPECT_GT(off_diagonal, 1e-3 * largest);  // the nodal part couples the points
  EXPECT_LT(asymmetry, 1e-12 * largest);
}

TEST_P(PressureProjection, StoredEnergyIsTheWorkOfItsPressure) {
  Model m = projected_block(GetParam());
  const Points& p = m.state.points;
  std::vector<double> e(p.count);
  for (std::size_t i = 0; i < p.count; ++i) e[i] = 1e-4 * std::cos(11.0 * p.x[i] - 7.0 * p.y[i]);
  apply_strain(m, e);
  double work = 0.0, point_sum = 0.0;
  for (std::size_t i = 0; i < p.count; ++i) {
    const double excess = p.pore_pressure[i] - p.pore_pressure0[i];
    work -= 0.5 * p.volume[i] * excess * e[i];
    point_sum += 0.5 * p.volume[i] * excess * excess / Q_of(m, i);
  }
  // The block is at rest and unstrained: its stored energy is the fluid's alone.
  const double stored = stored_energy(m);
  std::printf("  stored %.10g J/m, work of the pressure %.10g J/m, point sum %.10g J/m\n", stored,
              work, point_sum);
  EXPECT_GT(work, 0.0);
  EXPECT_NEAR(stored, work, 1e-12 * work);
  EXPECT_GT(std::abs(point_sum - work), 0.02 * work);
}

// A reconnect changes the shape functions but not the point pressures: the points keep their
// pressure and take only the interpolated increment of the nodal part. Interpolating the whole
// nodal part instead remaps it at every reconnect, and under large strain that scattered the
// point pressures (docs/decisions/0014, "Increments": the §3.2 plate failed at T_v = 0.1).
TEST_P(PressureProjection, ReconnectLeavesThePointPressures) {
  Model m = projected_block(GetParam());
  Points& p = m.state.points;
  std::vector<double> e(p.count);
  for (std::size_t i = 0; i < p.count; ++i) e[i] = 1e-4 * std::cos(11.0 * p.x[i] - 7.0 * p.y[i]);
  apply_strain(m, e);
  const std::vector<double> before = p.pore_pressure;
  // Move the nodes non-affinely, so that every point's functions change.
  Nodes& n = m.state.nodes;
  for (std::size_t a = 0; a < n.count; ++a) {
    n.x[a] += 0.01 * std::sin(13.0 * n.y[a]);
    n.y[a] += 0.01 * std::cos(17.0 * n.x[a]);
  }
  const std::vector<double> N_before = m.state.shape.N;
  reconnect(m.state, m.settings, m.boundaries);
  double change = 0.0;
  for (std::size_t k = 0; k < std::min(N_before.size(), m.state.shape.N.size()); ++k)
    change = std::max(change, std::abs(m.state.shape.N[k] - N_before[k]));
  ASSERT_GT(change, 1e-3);
  // A step with no strain.
  m.scratch.delta_ln_J.assign(p.count, 0.0);
  projection_weights(p, m.settings, m.scratch.projected_fraction, m.scratch.projection_weight,
                     m.scratch.projection_compliance);
  update_pore_pressure_projected(p, m.state.pressure_parts, m.state.shape, m.settings, m.scratch);
  double largest = 0.0, moved = 0.0;
  for (std::size_t i = 0; i < p.count; ++i) {
    largest = std::max(largest, std::abs(before[i] - p.pore_pressure0[i]));
    moved = std::max(moved, std::abs(p.pore_pressure[i] - before[i]));
  }
  EXPECT_EQ(moved, 0.0) << "largest excess pressure " << largest;
}

INSTANTIATE_TEST_SUITE_P(FluctuationModulus, PressureProjection, ::testing::Values(0.0, 200.0),
                         [](const ::testing::TestParamInfo<double>& modulus) {
                           return modulus.param == 0.0 ? std::string("Full")
                                                       : std::string("Partial");
                         });

TEST(ProjectedFraction, FollowsTheFluidAndTheFluctuationModulus) {
  EXPECT_EQ(projected_fraction(3e7, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(projected_fraction(3e7, 1e7), 0.75);
  // The fluctuation's modulus (1 - alpha) Q is Q and M_f in series.
  const double Q = 5e8, M = 4e7, alpha = projected_fraction(Q, M);
  EXPECT_NEAR((1.0 - alpha) * Q, 1.0 / (1.0 / Q + 1.0 / M), 1e-9 * M);
}

}  // namespace
}  // namespace otm
