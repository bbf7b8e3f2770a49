// The implicit tangent with the pressure projection (schemes/implicit/frozen_step.hpp; docs/
// method.md "Pore-pressure stabilisation") against central differences of the residual, to
// 1e-6 of the largest entry, on the deformed, moving block of the implicit tangent tests
// (compressed and sheared step start, pore pressure of 150 kPa with nodal and point parts that
// vary, gravity, base acceleration, a traction and a boundary pore pressure, increments of 1-3%
// of h in u and w): the projection's nodal block G1^T diag(1 / m) G2, which couples each point
// to the points of its nodes, and the point part's modulus (1 - alpha) Q with its porosity
// derivative. Dynamic (u and w) with the full and a partial projection, with consistent
// integration, and the quasi-static undrained mode (u alone) with a pore pressure of 30 MPa;
// the partial one at M_f = 1000 G, so that alpha (about 0.9 here) leaves both parts their share.
// Dropping the nodal block fails every case: 8.1 (full), 1.6 (partial) of the largest entry.
#include <gtest/gtest.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics/mixture.hpp"
#include "schemes/implicit/frozen_step.hpp"
#include "step/model.hpp"
#include "step/phases.hpp"
#include "support/block_scene.hpp"
#include "support/frozen_tangent_check.hpp"

namespace otm {
namespace {

Model deformed_block(double fluctuation_modulus, double pore_pressure, bool consistent) {
  Scene s = test::saturated_block(0.4, 0.3, 0.1);
  s.solver.pressure_smoothing = SolverSpec::PressureSmoothing::projection;
  s.solver.pressure_fluctuation_modulus = fluctuation_modulus;
  if (consistent) s.solver.integration = SolverSpec::Integration::consistent;
  s.gravity = {0.0, -9.81};
  BaseAccelerationSpec base;
  base.amplitude = 0.7;
  s.base_acceleration = base;
  s.loads.push_back({"top", {2e8, -8e8}, TimeFunction{}});
  s.boundaries["top"].pore_pressure = 5e8;
  Model m = build_model(s, discretise(s.geometry, s.file));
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
    p.pore_pressure0[i] = 0.2 * pore_pressure;
    m.state.pressure_parts.local[i] = 0.1 * pore_pressure * std::cos(5.0 * p.x[i]);
  }
  Nodes& n = m.state.nodes;
  for (std::size_t a = 0; a < n.count; ++a) {
    m.state.pressure_parts.nodal[a] = pore_pressure * (0.8 + 0.5 * n.x[a] * n.y[a]);
    n.vx[a] = 0.01 * n.y[a], n.vy[a] = -0.02 * n.x[a];
    n.ax[a] = 0.3 * n.x[a], n.ay[a] = -0.1;
    n.wvx[a] = 1e-3 * n.x[a], n.wvy[a] = -2e-3 * n.y[a];
    n.wax[a] = 0.05, n.way[a] = -0.02 * n.x[a];
  }
  for (std::size_t i = 0; i < p.count; ++i) {  // p = p0 + local + alpha sum N nodal
    double nodal = 0.0;
    for (int e = m.state.shape.offset[i]; e < m.state.shape.offset[i + 1]; ++e)
      nodal += m.state.shape.N[e] * m.state.pressure_parts.nodal[m.state.shape.node[e]];
    const double Q = storage_modulus(p.porosity[i], m.settings.water_bulk_modulus,
                                     m.settings.grain_bulk_modulus);
    p.pore_pressure[i] = p.pore_pressure0[i] + m.state.pressure_parts.local[i] +
                         projected_fraction(Q, m.settings.fluctuation_modulus) * nodal;
  }
  return m;
}

void expect_tangent_matches_differences(double fluctuation_modulus, FrozenMode mode,
                                        bool consistent = false) {
  const bool dynamic = mode == FrozenMode::dynamic;
  const Model m = deformed_block(fluctuation_modulus, dynamic ? 1.5e5 : 3e7, consistent);
  ASSERT_TRUE(m.settings.pressure_projection);
  const FrozenStep step{m.state, m.settings, m.boundaries, 2e-3, {0.6, 0.3025}, mode};
  const int per = dofs_per_node(step);
  const double h = m.settings.lme.spacing;
  test::expect_frozen_tangent_matches(step, m.state.nodes, h, per);
}

TEST(ImplicitTangent, HenckySaturatedFullProjection) {
  expect_tangent_matches_differences(0.0, FrozenMode::dynamic);
}

TEST(ImplicitTangent, HenckySaturatedPartialProjection) {
  expect_tangent_matches_differences(1000.0, FrozenMode::dynamic);
}

TEST(ImplicitTangent, HenckySaturatedPartialProjectionConsistentIntegration) {
  expect_tangent_matches_differences(1000.0, FrozenMode::dynamic, true);
}

TEST(ImplicitTangent, HenckyUndrainedQuasiStaticPartialProjection) {
  expect_tangent_matches_differences(1000.0, FrozenMode::undrained);
}

}  // namespace
}  // namespace otm
