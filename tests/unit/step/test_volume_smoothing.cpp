// Volume smoothing, phase 3' (solver.volume_smoothing = "nodal"; step/phases.hpp,
// docs/decisions/0021): after phase 3 each point's d ln J is replaced by the nodal projection of
// all of them interpolated back, and its F and dF are scaled in plane to match.
// - A uniform volume change is kept: under an affine map of the nodes F is left as it was.
// - The volume-weighted total of d ln J over the body is kept (the shape functions sum to one).
// - A checkerboard of volume changes is averaged out, and only the volumetric part of dF moves:
//   dF / sqrt(det dF) is the same before and after, and ln det dF is the smoothed d ln J.
#include <gtest/gtest.h>

#include <cmath>

#include "step/phases.hpp"
#include "support/block_model.hpp"

using namespace otm;

namespace {

Model smoothing_block() {
  Model m = test::saturated_block_model(1.0, 0.6, 0.1);
  m.settings.volume_smoothing = true;
  m.scratch.resize(m.state.points.count, m.state.nodes.count, false, false, true);
  return m;
}

struct Increments {
  Array dFxx, dFxy, dFyx, dFyy, start_volume;
};

Increments increments_of(const Points& p, const Array& delta_ln_J) {
  Increments c;
  for (std::size_t i = 0; i < p.count; ++i) {
    c.dFxx.push_back(p.dFxx[i]);
    c.dFxy.push_back(p.dFxy[i]);
    c.dFyx.push_back(p.dFyx[i]);
    c.dFyy.push_back(p.dFyy[i]);
    c.start_volume.push_back(p.volume[i] * std::exp(-delta_ln_J[i]));
  }
  return c;
}

}  // namespace

TEST(VolumeSmoothing, KeepsAUniformVolumeChange) {
  Model m = smoothing_block();
  const double A[2][2] = {{1.004, 0.003}, {-0.001, 0.998}};
  test::map_nodes(m, A, 0.01, -0.02);
  const Points& p = m.state.points;
  const Array F[4] = {p.Fxx, p.Fxy, p.Fyx, p.Fyy};
  const Array ln_J = m.scratch.delta_ln_J;
  smooth_volume_change(m.state.points, m.state.shape, m.scratch.delta_ln_J, m.scratch);
  const double expected = std::log(A[0][0] * A[1][1] - A[0][1] * A[1][0]);
  for (std::size_t i = 0; i < p.count; ++i) {
    EXPECT_NEAR(m.scratch.delta_ln_J[i], expected, 1e-12) << "point " << i;
    EXPECT_NEAR(m.scratch.delta_ln_J[i], ln_J[i], 1e-12) << "point " << i;
    EXPECT_NEAR(p.Fxx[i], F[0][i], 1e-12);
    EXPECT_NEAR(p.Fxy[i], F[1][i], 1e-12);
    EXPECT_NEAR(p.Fyx[i], F[2][i], 1e-12);
    EXPECT_NEAR(p.Fyy[i], F[3][i], 1e-12);
  }
}

TEST(VolumeSmoothing, AveragesACheckerboardAndKeepsTheTotalAndTheDeviator) {
  Model m = smoothing_block();
  Nodes& n = m.state.nodes;
  // Nodal increments that alternate from node to node: the points' volume changes scatter.
  for (std::size_t a = 0; a < n.count; ++a) {
    const double sign = (a % 2 == 0) ? 1.0 : -1.0;
    n.dux[a] = 1e-4 * sign + 2e-4 * n.x[a];
    n.duy[a] = -1e-4 * sign * std::cos(7.0 * n.x[a]);
    n.dwx[a] = n.dwy[a] = 0.0;
  }
  Points& p = m.state.points;
  move_and_deform(n, p, m.state.shape, m.scratch.delta_ln_J, m.scratch.delta_div_w, true,
                  LmeMetric::isotropic, false);
  const Array before = m.scratch.delta_ln_J;
  const Increments start = increments_of(p, before);
  smooth_volume_change(p, m.state.shape, m.scratch.delta_ln_J, m.scratch);
  const Array& after = m.scratch.delta_ln_J;

  double total_before = 0.0, total_after = 0.0, spread_before = 0.0, spread_after = 0.0, mean = 0.0,
         volume = 0.0;
  for (std::size_t i = 0; i < p.count; ++i) {
    total_before += start.start_volume[i] * before[i];
    total_after += start.start_volume[i] * after[i];
    mean += start.start_volume[i] * before[i];
    volume += start.start_volume[i];
  }
  mean /= volume;
  for (std::size_t i = 0; i < p.count; ++i) {
    spread_before += start.start_volume[i] * (before[i] - mean) * (before[i] - mean);
    spread_after += start.start_volume[i] * (after[i] - mean) * (after[i] - mean);
  }
  ASSERT_GT(spread_before, 0.0);
  EXPECT_NEAR(total_after, total_before, 1e-12 * std::abs(spread_before / mean) + 1e-15);
  EXPECT_LT(spread_after, 0.1 * spread_before);

  for (std::size_t i = 0; i < p.count; ++i) {
    const double det = p.dFxx[i] * p.dFyy[i] - p.dFxy[i] * p.dFyx[i];
    EXPECT_NEAR(std::log(det), after[i], 1e-12) << "point " << i;
    EXPECT_NEAR(std::log(p.J[i]), after[i], 1e-12) << "point " << i;  // F was I
    EXPECT_NEAR(p.volume[i], p.volume0[i] * p.J[i], 1e-15);
    const double det0 = start.dFxx[i] * start.dFyy[i] - start.dFxy[i] * start.dFyx[i];
    const double s0 = 1.0 / std::sqrt(det0), s1 = 1.0 / std::sqrt(det);
    EXPECT_NEAR(p.dFxx[i] * s1, start.dFxx[i] * s0, 1e-13);
    EXPECT_NEAR(p.dFxy[i] * s1, start.dFxy[i] * s0, 1e-13);
    EXPECT_NEAR(p.dFyx[i] * s1, start.dFyx[i] * s0, 1e-13);
    EXPECT_NEAR(p.dFyy[i] * s1, start.dFyy[i] * s0, 1e-13);
  }
}
