// LME in a per-point metric (reference §6.5): the metric's algebra, the §6.1 properties with an
// anisotropic B, the gradient against central differences with B held fixed, affine covariance,
// the linearisation of the shape functions against central differences, and the ellipse query
// of both neighbour searches against brute force.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <vector>

#include "../support/node_grid.hpp"
#include "core/lme.hpp"
#include "core/neighbours.hpp"

namespace {

using otm::LmeSettings;
using otm::Metric;
using otm::test::grid;
using otm::test::NodeSet;
using otm::test::Shape;
using otm::test::solve;

Eigen::Matrix2d matrix(const Metric& b) {
  return (Eigen::Matrix2d() << b.xx, b.xy, b.xy, b.yy).finished();
}

// (gamma / h^2) R diag(1, a^2) R^T, R a rotation by theta.
Metric rotated_metric(double gamma, double h, double a, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  const Eigen::Matrix2d B =
      gamma / (h * h) * R * Eigen::Vector2d(1.0, a * a).asDiagonal() * R.transpose();
  return {B(0, 0), B(0, 1), B(1, 1)};
}

NodeSet within_ellipse(const NodeSet& all, double x, double y, const Metric& b, double level) {
  NodeSet s;
  for (int i = 0; i < all.size(); ++i) {
    const double dx = x - all.x[i], dy = y - all.y[i];
    if (dx * (b.xx * dx + 2.0 * b.xy * dy) + b.yy * dy * dy <= level) {
      s.x.push_back(all.x[i]);
      s.y.push_back(all.y[i]);
    }
  }
  return s;
}

LmeSettings tight_settings(double gamma, double h) {
  LmeSettings s;
  s.gamma = gamma;
  s.spacing = h;
  s.newton_tolerance = 1e-14;
  return s;
}

}  // namespace

TEST(LmeMetric, AlgebraMatchesDenseMatrices) {
  const Metric b{3.0, -1.2, 2.0};
  const double f[4] = {1.3, 0.4, -0.2, 0.9};  // xx, xy, yx, yy
  Eigen::Matrix2d F;
  F << f[0], f[1], f[2], f[3];
  const Eigen::Matrix2d pushed = F.inverse().transpose() * matrix(b) * F.inverse();
  const Metric p = otm::push_forward(b, f[0], f[1], f[2], f[3]);
  EXPECT_LE((matrix(p) - pushed).norm(), 1e-14 * pushed.norm());

  const Eigen::Matrix2d G = (Eigen::Matrix2d() << 2.5, 0.7, 0.7, 0.6).finished();
  const Metric root = otm::square_root(G(0, 0), G(0, 1), G(1, 1));
  EXPECT_LE((matrix(root) * matrix(root) - G).norm(), 1e-14 * G.norm());

  const Eigen::Matrix2d R = matrix(root);
  const Metric m = otm::metric_of_stretch(2.0, 1.7, -0.3, 0.8, R(0, 0), R(0, 1), R(1, 1));
  const Eigen::Matrix2d Gb = (Eigen::Matrix2d() << 1.7, -0.3, -0.3, 0.8).finished();
  EXPECT_LE((matrix(m) - 2.0 * R * Gb.inverse() * R).norm(), 1e-13 * matrix(m).norm());

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> e(matrix(b));
  EXPECT_NEAR(b.smallest(), e.eigenvalues()[0], 1e-14);
  EXPECT_NEAR(b.largest(), e.eigenvalues()[1], 1e-14);
  const otm::HalfWidths w = otm::support_half_widths(b, 2.0);
  EXPECT_NEAR(w.x, std::sqrt(2.0 * matrix(b).inverse()(0, 0)), 1e-14);
  EXPECT_NEAR(w.y, std::sqrt(2.0 * matrix(b).inverse()(1, 1)), 1e-14);
}

// Reference §6.5 checks: the §6.1 properties and central differences (B held fixed) at
// B = (gamma / h^2) R diag(1, a^2) R^T, a = 1, 2, 5, on the 11 x 11 grid at x = (4.3, 5.7) h, with
// all nodes (at gamma = 4, a = 5 the support ellipse is 0.37 h across: on this grid it holds
// one row of nodes, whose hull has no interior).
TEST(LmeMetric, AnisotropicPriorKeepsTheLmeProperties) {
  const double h = 0.5;
  const NodeSet all = grid(11, 11, h);
  const double x = 4.3 * h, y = 5.7 * h;
  for (const double gamma : {0.8, 1.8, 4.0}) {
    for (const double a : {1.0, 2.0, 5.0}) {
      const LmeSettings settings = tight_settings(gamma, h);
      const Metric b = rotated_metric(gamma, h, a, 0.5);
      const NodeSet& nodes = all;
      SCOPED_TRACE("gamma " + std::to_string(gamma) + ", a " + std::to_string(a));
      const Shape s = solve(nodes, x, y, settings, b);
      ASSERT_GE(s.iterations, 0);
      double sum = 0.0, sx = 0.0, sy = 0.0, gx = 0.0, gy = 0.0;
      double xgx = 0.0, xgy = 0.0, ygx = 0.0, ygy = 0.0;
      for (int i = 0; i < nodes.size(); ++i) {
        sum += s.N[i];
        sx += s.N[i] * nodes.x[i];
        sy += s.N[i] * nodes.y[i];
        gx += s.dNdx[i];
        gy += s.dNdy[i];
        xgx += nodes.x[i] * s.dNdx[i];
        xgy += nodes.x[i] * s.dNdy[i];
        ygx += nodes.y[i] * s.dNdx[i];
        ygy += nodes.y[i] * s.dNdy[i];
        EXPECT_GE(s.N[i], 0.0);
      }
      EXPECT_LE(std::abs(sum - 1.0), 1e-13);
      EXPECT_LE(std::hypot(sx - x, sy - y) / h, 1e-12);
      EXPECT_LE(std::hypot(gx, gy) * h, 1e-12);
      EXPECT_LE(std::max({std::abs(xgx - 1.0), std::abs(xgy), std::abs(ygx), std::abs(ygy - 1.0)}),
                1e-12);
      // grad N against central differences, the same nodes and B.
      const double delta = 1e-6 * h;
      double error = 0.0;
      for (int dir = 0; dir < 2; ++dir) {
        const double ex = dir == 0 ? delta : 0.0, ey = dir == 1 ? delta : 0.0;
        const Shape plus = solve(nodes, x + ex, y + ey, settings, b);
        const Shape minus = solve(nodes, x - ex, y - ey, settings, b);
        for (int i = 0; i < nodes.size(); ++i) {
          const double fd = (plus.N[i] - minus.N[i]) / (2.0 * delta);
          error = std::max(error, std::abs(fd - (dir == 0 ? s.dNdx[i] : s.dNdy[i])) * h);
        }
      }
      EXPECT_LE(error, 1e-7);
    }
  }
}

// For an affine map x -> A x + c of nodes and point with B' = A^-T B A^-1: N' = N to 1e-12 and
// grad' N = A^-T grad N to 1e-10 (reference §6.5), det A in [0.4, 2].
TEST(LmeMetric, PushedMetricIsAffineCovariant) {
  const double h = 1.0;
  const NodeSet all = grid(11, 11, h);
  const double x = 4.3, y = 5.7;
  const LmeSettings settings = tight_settings(1.8, h);
  const Metric b = rotated_metric(1.8, h, 2.0, 0.3);
  const NodeSet nodes = within_ellipse(all, x, y, b, settings.support_level());
  const Shape s = solve(nodes, x, y, settings, b);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> entry(-0.6, 0.6);
  int maps = 0;
  while (maps < 20) {
    Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
    A += (Eigen::Matrix2d() << entry(random), entry(random), entry(random), entry(random))
             .finished();
    if (A.determinant() < 0.4 || A.determinant() > 2.0) continue;
    ++maps;
    const Eigen::Vector2d c(3.0 * entry(random), -2.0 * entry(random));
    NodeSet mapped;
    for (int i = 0; i < nodes.size(); ++i) {
      const Eigen::Vector2d p = A * Eigen::Vector2d(nodes.x[i], nodes.y[i]) + c;
      mapped.x.push_back(p[0]);
      mapped.y.push_back(p[1]);
    }
    const Eigen::Vector2d xp = A * Eigen::Vector2d(x, y) + c;
    const Eigen::Matrix2d Ai = A.inverse();
    const Eigen::Matrix2d Bp = Ai.transpose() * matrix(b) * Ai;
    const Shape t = solve(mapped, xp[0], xp[1], settings, {Bp(0, 0), Bp(0, 1), Bp(1, 1)});
    ASSERT_GE(t.iterations, 0);
    double value = 0.0, gradient = 0.0;
    for (int i = 0; i < nodes.size(); ++i) {
      value = std::max(value, std::abs(t.N[i] - s.N[i]));
      const Eigen::Vector2d g = Ai.transpose() * Eigen::Vector2d(s.dNdx[i], s.dNdy[i]);
      gradient = std::max(gradient, std::hypot(t.dNdx[i] - g[0], t.dNdy[i] - g[1]) * h);
    }
    EXPECT_LE(value, 1e-12);
    EXPECT_LE(gradient, 1e-10);
  }
}

// lme_linearisation against central differences of the shape functions when the nodes, the
// point and the metric all move: delta N and delta grad N to 1e-6 of their scale.
TEST(LmeMetric, LinearisationMatchesCentralDifferences) {
  const double h = 1.0;
  const NodeSet all = grid(11, 11, h);
  const double x = 4.3, y = 5.7;
  const LmeSettings settings = tight_settings(1.8, h);
  const Metric b = rotated_metric(1.8, h, 1.6, 0.9);
  const NodeSet nodes = within_ellipse(all, x, y, b, settings.support_level());
  const int n = nodes.size();
  const Shape s = solve(nodes, x, y, settings, b);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> vx(n), vy(n);
  for (int i = 0; i < n; ++i) vx[i] = unit(random), vy[i] = unit(random);
  const double ux = 0.3, uy = -0.7;  // the point's own motion
  const Metric db{0.4 * b.xx, -0.3 * b.xx, 0.2 * b.yy};
  std::vector<double> dx(n), dy(n), ddx(n), ddy(n), dN(n), ddNdx(n), ddNdy(n);
  for (int i = 0; i < n; ++i) {
    dx[i] = x - nodes.x[i];
    dy[i] = y - nodes.y[i];
    ddx[i] = ux - vx[i];
    ddy[i] = uy - vy[i];
  }
  otm::lme_linearisation(dx.data(), dy.data(), s.N.data(), n, s.lambda, b, ddx.data(), ddy.data(),
                         db, dN.data(), ddNdx.data(), ddNdy.data());
  const double eps = 1e-6;
  auto moved = [&](double t) {
    NodeSet m;
    for (int i = 0; i < n; ++i) {
      m.x.push_back(nodes.x[i] + t * vx[i]);
      m.y.push_back(nodes.y[i] + t * vy[i]);
    }
    return solve(m, x + t * ux, y + t * uy, settings,
                 {b.xx + t * db.xx, b.xy + t * db.xy, b.yy + t * db.yy});
  };
  const Shape plus = moved(eps), minus = moved(-eps);
  double scale_N = 0.0, scale_G = 0.0, error_N = 0.0, error_G = 0.0;
  for (int i = 0; i < n; ++i) {
    const double fN = (plus.N[i] - minus.N[i]) / (2.0 * eps);
    const double fx = (plus.dNdx[i] - minus.dNdx[i]) / (2.0 * eps);
    const double fy = (plus.dNdy[i] - minus.dNdy[i]) / (2.0 * eps);
    scale_N = std::max(scale_N, std::abs(fN));
    scale_G = std::max(scale_G, std::hypot(fx, fy));
    error_N = std::max(error_N, std::abs(fN - dN[i]));
    error_G = std::max(error_G, std::hypot(fx - ddNdx[i], fy - ddNdy[i]));
  }
  EXPECT_GT(scale_N, 1e-3);
  EXPECT_LE(error_N, 1e-6 * scale_N);
  EXPECT_LE(error_G, 1e-6 * scale_G);
}

// query_ellipse of the cell list and the kd-tree against brute force, for metrics of aspect
// ratio 1 to 6 in any orientation, before and after the nodes move within the skin.
TEST(NeighbourSearch, EllipseQueryMatchesBruteForce) {
  const double h = 0.25, radius = 2.77 * h;
  NodeSet nodes = grid(30, 24, h);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.2 * h, 0.2 * h), where(0.0, 7.0);
  for (int i = 0; i < nodes.size(); ++i) nodes.x[i] += jitter(random), nodes.y[i] += jitter(random);
  for (const auto method :
       {otm::NeighbourSearch::Method::cell_list, otm::NeighbourSearch::Method::kd_tree}) {
    otm::NeighbourSearch search(method, radius, 0.3 * radius);
    search.update(nodes.x, nodes.y);
    std::vector<double> x = nodes.x, y = nodes.y;
    for (int round = 0; round < 2; ++round) {
      if (round == 1) {
        for (std::size_t i = 0; i < x.size(); ++i)
          x[i] += 0.5 * jitter(random), y[i] += 0.5 * jitter(random);
        search.update(x, y);
      }
      std::vector<int> got, expected;
      for (int q = 0; q < 200; ++q) {
        const Metric b = rotated_metric(1.8, h, 1.0 + 5.0 * (q % 6) / 5.0, 0.37 * q);
        const double qx = where(random), qy = 0.8 * where(random);
        search.query_ellipse(qx, qy, b, 13.8155, got);
        otm::brute_force_neighbours(x, y, qx, qy, b, 13.8155, expected);
        ASSERT_EQ(got, expected) << "query " << q << ", round " << round;
      }
    }
  }
}

// The elastic metric's size bound (bounded_size): B unchanged while the node cloud's area J and
// the support's, 1 / sqrt(det B) in units of beta, stay within a factor c of each other; beyond,
// det B follows J at the bound (s = c or 1 / c), the shape kept, continuously in J.
TEST(LmeMetric, BoundedSizeKeepsTheSupportWithinAFactorOfTheNodeCloud) {
  const double gamma = 1.8, h = 0.1, beta = gamma / (h * h), c = 1.5;
  const Metric b = rotated_metric(gamma, h, 1.3, 0.4);     // det B = beta^2 1.69
  const double support = 1.0 / std::sqrt(b.det()) * beta;  // 1 / 1.3
  const auto ratio = [&](const Metric& m, double J) { return J * std::sqrt(m.det()) / beta; };
  for (double J : {support / 1.49, support, support * 1.49}) {
    const Metric m = otm::bounded_size(b, beta, J, c);
    EXPECT_EQ(m.xx, b.xx);
    EXPECT_EQ(m.xy, b.xy);
    EXPECT_EQ(m.yy, b.yy);
  }
  for (double J : {support * 1.51, support * 3.0, support * 40.0}) {
    const Metric m = otm::bounded_size(b, beta, J, c);
    EXPECT_NEAR(ratio(m, J), c, 1e-12);
    EXPECT_NEAR(m.anisotropy(), b.anisotropy(), 1e-12);
    EXPECT_NEAR(m.xy / m.xx, b.xy / b.xx, 1e-14);
  }
  for (double J : {support / 1.51, support / 3.0}) {
    EXPECT_NEAR(ratio(otm::bounded_size(b, beta, J, c), J), 1.0 / c, 1e-12);
  }
  // Continuous at the bound: the scale at J just beyond it differs from 1 by the step.
  const Metric just = otm::bounded_size(b, beta, support * c * (1.0 + 1e-9), c);
  EXPECT_NEAR(just.xx / b.xx, 1.0, 2e-9);
  // c = 1: the size follows J exactly, det B = beta^2 / J^2.
  EXPECT_NEAR(otm::bounded_size(b, beta, 0.7, 1.0).det(), beta * beta / 0.49, 1e-9 * beta * beta);
}
