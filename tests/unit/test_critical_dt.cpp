// The bound behind the time step's distortion tracking (run.cpp, shape_table.hpp): with the
// lumped mass M_a = sum_p m_p N_a(p) and the elastic stiffness K = sum_p V_p B_p^T D B_p,
// omega_max^2 <= max_p (2 (lambda + mu) / rho_p) tr J_p^-1 in plane strain, by Cauchy-Schwarz
// with grad N_a = -N_a J^-1 d_a (so sum_a |grad N_a|^2 / N_a = tr J^-1) and 2 (lambda + mu) the
// largest eigenvalue of D. The power iteration of CriticalTimeStep stays below it, on a regular
// block and on one where the surface nodes over a top-row point are brought down next to it:
// that point's tr J^-1 grows (it becomes the table's stiffest point), and omega_max with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../support/block_scene.hpp"
#include "scene/geometry.hpp"
#include "solver/critical_dt.hpp"
#include "solver/explicit_step.hpp"

using namespace otm;

namespace {

struct Estimate {
  double omega2_power = 0.0;  // from CriticalTimeStep, many iterations
  double omega2_bound = 0.0;  // max_p 2 (lambda + mu) / rho_p tr J_p^-1
  int stiffest_point = -1;
};

Estimate estimate(const Model& m, double lambda, double mu) {
  Estimate e;
  const double dt = CriticalTimeStep().estimate(m, 400, true);
  e.omega2_power = 4.0 / (dt * dt);
  e.stiffest_point = m.shape.stiffest.point;
  const ShapeTable& s = m.shape;
  for (std::size_t p = 0; p < m.points.count; ++p) {
    double jxx = 0.0, jxy = 0.0, jyy = 0.0;
    for (int k = s.offset[p]; k < s.offset[p + 1]; ++k) {
      const double dx = m.points.x[p] - m.nodes.x[s.node[k]];
      const double dy = m.points.y[p] - m.nodes.y[s.node[k]];
      jxx += s.N[k] * dx * dx;
      jxy += s.N[k] * dx * dy;
      jyy += s.N[k] * dy * dy;
    }
    const double trace_inverse = (jxx + jyy) / (jxx * jyy - jxy * jxy);
    // The table's maximum is the maximum over the points.
    EXPECT_LE(trace_inverse, m.shape.stiffest.inverse_metric_trace * (1.0 + 1e-9));
    const double rho = m.point_mass[p] / m.points.volume[p];
    e.omega2_bound = std::max(e.omega2_bound, 2.0 * (lambda + mu) / rho * trace_inverse);
  }
  return e;
}

}  // namespace

TEST(CriticalTimeStepBound, PowerIterationStaysBelowTheMetricBound) {
  Scene s = test::saturated_block(1.0, 1.0, 0.1);
  s.has_water = false;  // dry: the bound above is for the single-phase solid
  Model m = build_model(s, discretise(s.geometry, s.file));
  initialise(m);
  const double lambda = s.soil.lame_lambda, mu = s.soil.shear_modulus;
  const Estimate regular = estimate(m, lambda, mu);

  // Bring the surface nodes above a top-row point down to 0.02 h above it: the point is then
  // next to the edge of its neighbours' hull, as in a sliver beside a footing edge.
  std::size_t p = 0;
  for (std::size_t i = 0; i < m.points.count; ++i) {
    if (m.points.y[i] > m.points.y[p] + 1e-12 ||
        (std::abs(m.points.y[i] - m.points.y[p]) <= 1e-12 &&
         std::abs(m.points.x[i] - 0.5) < std::abs(m.points.x[p] - 0.5)))
      p = i;
  }
  for (std::size_t a = 0; a < m.nodes.count; ++a) {
    if (m.nodes.y[a] > m.points.y[p] && std::abs(m.nodes.x[a] - m.points.x[p]) < 0.15)
      m.nodes.y[a] = m.points.y[p] + 0.002;
  }
  initialise(m);
  const Estimate distorted = estimate(m, lambda, mu);

  std::printf(
      "omega^2 power / bound: regular %.4g / %.4g (ratio %.3f), distorted %.4g / %.4g "
      "(ratio %.3f); stiffest point %d (squeezed: %zu)\n",
      regular.omega2_power, regular.omega2_bound, regular.omega2_power / regular.omega2_bound,
      distorted.omega2_power, distorted.omega2_bound,
      distorted.omega2_power / distorted.omega2_bound, distorted.stiffest_point, p);

  EXPECT_LE(regular.omega2_power, regular.omega2_bound * (1.0 + 1e-9));
  EXPECT_LE(distorted.omega2_power, distorted.omega2_bound * (1.0 + 1e-9));
  // The stiffest point is one of the squeezed top-row points.
  const int q = distorted.stiffest_point;
  ASSERT_GE(q, 0);
  EXPECT_NEAR(m.points.y[q], m.points.y[p], 0.05);
  EXPECT_LT(std::abs(m.points.x[q] - m.points.x[p]), 0.15);
  EXPECT_GT(distorted.omega2_bound, 4.0 * regular.omega2_bound);
  EXPECT_GT(distorted.omega2_power, 1.2 * regular.omega2_power);
  // The bound is loose (by 4 on the regular block, more when distorted): the time loop uses
  // only its growth between two power-iteration estimates, capped at 25% by a re-estimate.
}
