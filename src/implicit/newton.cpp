#include "implicit/newton.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "implicit/dof_map.hpp"

namespace otm {

namespace {

// The Euclidean norm, summed in order (one result for any vectorisation).
double ordered_norm(const Eigen::VectorXd& v) {
  double sum = 0.0;
  for (Eigen::Index k = 0; k < v.size(); ++k) sum += v[k] * v[k];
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
  const DofMap map =
      make_dof_map(prescribed, step.boundaries.tied_pairs, dofs_per_node(step.settings));
  tie(map, x);
  const Eigen::Index nf = map.size();
  Eigen::VectorXd R, trial_R, size, trial_size, Rr, size_r;
  const auto evaluate = [&](const Eigen::VectorXd& at, Eigen::VectorXd& r, Eigen::VectorXd& sz,
                            double& norm, double& scale) {
    frozen_residual(step, at, r, &sz);
    reduce(map, r, Rr);
    reduce(map, sz, size_r);
    norm = ordered_norm(Rr);
    scale = ordered_norm(size_r);
  };
  double norm = 0.0;
  evaluate(x, R, size, norm, report.force_scale);
  report.residual_norms.push_back(norm);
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
    for (const auto& t : all) {  // T^T K T: a tied pair's entries sum in setFromTriplets
      const Eigen::Index r = map.unknown[static_cast<std::size_t>(t.row())];
      const Eigen::Index c = map.unknown[static_cast<std::size_t>(t.col())];
      if (r >= 0 && c >= 0) kept.emplace_back(r, c, t.value());
    }
    K.setFromTriplets(kept.begin(), kept.end());
    if (it == 0) solver.analyze(K);  // the pattern is the step's: N and the neighbours are frozen
    if (!solver.factorize(K)) {
      report.failure = "singular tangent";
      return report;
    }
    const Eigen::VectorXd rhs = -Rr;
    const Eigen::VectorXd dx = solver.solve(rhs);
    double alpha = 1.0;
    Eigen::VectorXd trial = x;
    for (int cut = 0;; ++cut) {
      // Tied dofs start equal and get the same correction: they stay equal.
      for (std::size_t i = 0; i < map.unknown.size(); ++i) {
        const Eigen::Index k = map.unknown[i];
        const Eigen::Index dof = static_cast<Eigen::Index>(i);
        if (k >= 0) trial[dof] = x[dof] + alpha * dx[k];
      }
      double trial_norm = 0.0, trial_scale = 0.0;
      evaluate(trial, trial_R, trial_size, trial_norm, trial_scale);
      if ((std::isfinite(trial_norm) && trial_norm <= (1.0 - 1e-4 * alpha) * norm) || cut == 10) {
        x = trial;
        R.swap(trial_R);
        size.swap(trial_size);
        norm = trial_norm;
        report.force_scale = trial_scale;
        break;
      }
      alpha *= 0.5;
    }
    ++report.iterations;
    report.residual_norms.push_back(norm);
    double x_norm = 0.0;
    for (const Eigen::Index i : map.representative) x_norm += x[i] * x[i];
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
