#include "implicit/newton.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace otm {

namespace {

double free_norm(const Eigen::VectorXd& R, const std::vector<Eigen::Index>& free) {
  double sum = 0.0;
  for (const Eigen::Index i : free) sum += R[i] * R[i];
  return std::sqrt(sum);
}

// The round-off of the node coordinates: a few units in the last place of the largest one.
double coordinate_resolution(const Nodes& n) {
  double largest = 0.0;
  for (std::size_t a = 0; a < n.count; ++a)
    largest = std::max({largest, std::abs(n.x[a]), std::abs(n.y[a])});
  return kCoordinateUlps * std::numeric_limits<double>::epsilon() * largest;
}

}  // namespace

NewtonReport solve_frozen_step(const FrozenStep& step, const std::vector<char>& prescribed,
                               Eigen::VectorXd& x, LinearSolver& solver,
                               const NewtonSettings& settings, NewtonWorkspace& workspace) {
  NewtonReport report;
  std::vector<Eigen::Index> free;
  std::vector<Eigen::Index> free_index(static_cast<std::size_t>(x.size()), -1);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (prescribed[static_cast<std::size_t>(i)]) continue;
    free_index[static_cast<std::size_t>(i)] = static_cast<Eigen::Index>(free.size());
    free.push_back(i);
  }
  const auto nf = static_cast<Eigen::Index>(free.size());
  Eigen::VectorXd R, trial_R, size, trial_size;
  frozen_residual(step, x, R, &size);
  double norm = free_norm(R, free);
  report.residual_norms.push_back(norm);
  report.force_scale = free_norm(size, free);
  const double resolution = coordinate_resolution(step.start.nodes);
  const auto small = [&](double residual, double scale) {
    return residual <= settings.residual_tolerance * scale || residual <= settings.residual_floor;
  };
  std::vector<Eigen::Triplet<double>>& all = workspace.all;
  std::vector<Eigen::Triplet<double>>& kept = workspace.kept;
  Eigen::SparseMatrix<double> K(nf, nf);
  for (int it = 0; it < settings.max_iterations; ++it) {
    if (!std::isfinite(norm)) {
      report.failure = "non-finite residual";
      return report;
    }
    if (small(norm, report.force_scale)) {
      report.converged = true;
      return report;
    }
    frozen_tangent(step, x, all);
    kept.clear();
    for (const auto& t : all) {
      const Eigen::Index r = free_index[static_cast<std::size_t>(t.row())];
      const Eigen::Index c = free_index[static_cast<std::size_t>(t.col())];
      if (r >= 0 && c >= 0) kept.emplace_back(r, c, t.value());
    }
    K.setFromTriplets(kept.begin(), kept.end());
    if (it == 0) solver.analyze(K);  // the pattern is the step's: N and the neighbours are frozen
    if (!solver.factorize(K)) {
      report.failure = "singular tangent";
      return report;
    }
    Eigen::VectorXd rhs(nf);
    for (Eigen::Index k = 0; k < nf; ++k) rhs[k] = -R[free[static_cast<std::size_t>(k)]];
    const Eigen::VectorXd dx = solver.solve(rhs);
    double alpha = 1.0;
    Eigen::VectorXd trial = x;
    for (int cut = 0;; ++cut) {
      for (Eigen::Index k = 0; k < nf; ++k)
        trial[free[static_cast<std::size_t>(k)]] =
            x[free[static_cast<std::size_t>(k)]] + alpha * dx[k];
      frozen_residual(step, trial, trial_R, &trial_size);
      const double trial_norm = free_norm(trial_R, free);
      if ((std::isfinite(trial_norm) && trial_norm <= (1.0 - 1e-4 * alpha) * norm) || cut == 10) {
        x = trial;
        R.swap(trial_R);
        size.swap(trial_size);
        norm = trial_norm;
        report.force_scale = free_norm(size, free);
        break;
      }
      alpha *= 0.5;
    }
    ++report.iterations;
    report.residual_norms.push_back(norm);
    double x_norm = 0.0;
    for (const Eigen::Index i : free) x_norm += x[i] * x[i];
    const double correction = alpha * dx.norm();
    if (std::isfinite(norm) && (correction <= settings.increment_tolerance * std::sqrt(x_norm) ||
                                alpha * dx.lpNorm<Eigen::Infinity>() <= resolution)) {
      report.converged = true;
      return report;
    }
  }
  report.converged = small(norm, report.force_scale);
  if (!report.converged) report.failure = "no convergence within the iteration limit";
  return report;
}

}  // namespace otm
