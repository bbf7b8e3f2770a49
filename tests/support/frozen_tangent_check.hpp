// The frozen-step tangent against central differences of the residual
// (schemes/implicit/frozen_step.hpp), at an iterate that varies from node to node.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "schemes/implicit/frozen_step.hpp"

namespace otm::test {

// Increments that vary from node to node (a deterministic pattern), times scale.
inline Eigen::VectorXd frozen_iterate(const Nodes& n, double h, int per_node, double scale = 1.0) {
  Eigen::VectorXd x(per_node * static_cast<Eigen::Index>(n.count));
  for (std::size_t a = 0; a < n.count; ++a) {
    const Eigen::Index i = per_node * static_cast<Eigen::Index>(a);
    x[i] = scale * (0.03 * n.y[a] + 0.01 * h * std::sin(7.0 * n.x[a] + 3.0 * n.y[a]));
    x[i + 1] = scale *
               (-0.02 * n.y[a] + 0.015 * n.x[a] + 0.01 * h * std::cos(5.0 * n.x[a] - 2.0 * n.y[a]));
    if (per_node == 4) {
      x[i + 2] = scale * 0.004 * h * std::sin(3.0 * n.x[a] + 11.0 * n.y[a]);
      x[i + 3] = -scale * 0.006 * h * std::cos(9.0 * n.x[a] - n.y[a]);
    }
  }
  return x;
}

struct TangentCheck {
  double largest_entry = 0.0;   // max |K|
  double relative_error = 0.0;  // max |K - K_fd| / max |K|
};

// K = frozen_tangent at x against (R(x + eps e_j) - R(x - eps e_j)) / (2 eps), eps = 1e-6 h;
// perturbed(j, x) is called after each perturbed residual (for checks at those iterates).
template <class Perturbed>
TangentCheck check_frozen_tangent(const FrozenStep& step, Eigen::VectorXd x, double h,
                                  Perturbed perturbed) {
  std::vector<Eigen::Triplet<double>> triplets;
  frozen_tangent(step, x, triplets);
  const Eigen::Index size = x.size();
  Eigen::SparseMatrix<double> K(size, size);
  K.setFromTriplets(triplets.begin(), triplets.end());
  const Eigen::MatrixXd dense(K);
  TangentCheck check;
  check.largest_entry = dense.cwiseAbs().maxCoeff();
  double worst = 0.0;
  Eigen::VectorXd plus, minus;
  for (Eigen::Index j = 0; j < size; ++j) {
    const double eps = 1e-6 * h;
    const double keep = x[j];
    x[j] = keep + eps;
    frozen_residual(step, x, plus);
    perturbed(j, x);
    x[j] = keep - eps;
    frozen_residual(step, x, minus);
    perturbed(j, x);
    x[j] = keep;
    const Eigen::VectorXd column = (plus - minus) / (2.0 * eps);
    worst = std::max(worst, (column - dense.col(j)).cwiseAbs().maxCoeff());
  }
  check.relative_error = worst / check.largest_entry;
  return check;
}

inline TangentCheck check_frozen_tangent(const FrozenStep& step, const Eigen::VectorXd& x,
                                         double h) {
  return check_frozen_tangent(step, x, h, [](Eigen::Index, const Eigen::VectorXd&) {});
}

// The check at frozen_iterate(nodes, h, per_node): the tangent must not vanish and must match
// the differences to 1e-6 of its largest entry; prints the figure.
inline void expect_frozen_tangent_matches(const FrozenStep& step, const Nodes& nodes, double h,
                                          int per_node) {
  const TangentCheck check = check_frozen_tangent(step, frozen_iterate(nodes, h, per_node), h);
  ASSERT_GT(check.largest_entry, 0.0);
  EXPECT_LT(check.relative_error, 1e-6) << "largest entry " << check.largest_entry;
  std::printf("  tangent vs central differences: max |K - K_fd| / max |K| = %.2e\n",
              check.relative_error);
}

}  // namespace otm::test
