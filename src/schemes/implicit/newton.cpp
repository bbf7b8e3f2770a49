#include "schemes/implicit/newton.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "core/fields.hpp"
#include "core/format.hpp"
#include "schemes/implicit/dof_map.hpp"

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

// The node-block pattern of the unreduced tangent: the node pairs of each point (both ways,
// each node with itself), with the pressure projection the node pairs of the points around each
// node, and the two ends of each boundary segment frozen_tangent visits.
void find_block_pattern(const FrozenStep& step, int per, BlockPattern& out) {
  const ShapeTable& t = step.start.shape;
  const std::size_t nodes = step.start.nodes.count;
  std::vector<std::vector<int>> rows(nodes);
  for (std::size_t p = 0; p + 1 < t.offset.size(); ++p) {
    for (int j = t.offset[p]; j < t.offset[p + 1]; ++j) {
      std::vector<int>& column = rows[static_cast<std::size_t>(t.node[j])];
      for (int i = t.offset[p]; i < t.offset[p + 1]; ++i) column.push_back(t.node[i]);
    }
  }
  if (pressure_projected(step)) {
    // The projection's nodal part couples every two nodes of the patch of a node b (the nodes
    // of the points that share b). c lies in b's patch exactly when b lies in c's, so column c
    // holds the patches of the nodes of its own patch; each column is made unique at once, so
    // that no more than one column's duplicates are held.
    std::vector<std::vector<int>> patch(nodes);
    for (std::size_t b = 0; b < nodes; ++b) {
      for (int k = t.node_offset[b]; k < t.node_offset[b + 1]; ++k) {
        const int p = t.node_entry_point[k];
        for (int i = t.offset[p]; i < t.offset[p + 1]; ++i) patch[b].push_back(t.node[i]);
      }
      std::sort(patch[b].begin(), patch[b].end());
      patch[b].erase(std::unique(patch[b].begin(), patch[b].end()), patch[b].end());
    }
    for (std::size_t c = 0; c < nodes; ++c) {
      std::vector<int>& column = rows[c];
      for (const int b : patch[c])
        column.insert(column.end(), patch[static_cast<std::size_t>(b)].begin(),
                      patch[static_cast<std::size_t>(b)].end());
      std::sort(column.begin(), column.end());
      column.erase(std::unique(column.begin(), column.end()), column.end());
    }
  }
  const auto segment = [&](const std::array<int, 2>& s) {
    for (const int b : s) {
      rows[static_cast<std::size_t>(b)].push_back(s[0]);
      rows[static_cast<std::size_t>(b)].push_back(s[1]);
    }
  };
  const Boundaries& bc = step.boundaries;
  for (const TractionLoad& load : bc.loads)
    for (const auto& s : load.segments) segment(s);
  for (const AbsorbingBoundary& a : bc.absorbing_boundaries)
    for (const auto& s : a.segments) segment(s);
  for (const PorePressureBoundary& b : bc.pore_pressure_boundaries)
    for (const auto& s : b.segments) segment(s);
  out.per = per;
  out.column_start.assign(nodes + 1, 0);
  out.rows.clear();
  for (std::size_t b = 0; b < nodes; ++b) {
    std::vector<int>& column = rows[b];
    std::sort(column.begin(), column.end());
    column.erase(std::unique(column.begin(), column.end()), column.end());
    out.rows.insert(out.rows.end(), column.begin(), column.end());
    out.column_start[b + 1] = static_cast<int>(out.rows.size());
    std::vector<int>().swap(column);
  }
}

// The reduced pattern T^T K T of the block pattern into w.K (values zero), and each block
// value's place in it.
void find_reduced_pattern(const DofMap& map, NewtonWorkspace& w) {
  const BlockPattern& bp = w.blocks;
  const int per = bp.per;
  const Eigen::Index n = map.size();
  const std::size_t nodes = bp.column_start.size() - 1;
  std::vector<std::vector<int>> columns(static_cast<std::size_t>(n));
  for (std::size_t b = 0; b < nodes; ++b) {
    for (int e = 0; e < per; ++e) {
      const Eigen::Index c = map.unknown[per * b + static_cast<std::size_t>(e)];
      if (c < 0) continue;
      std::vector<int>& column = columns[static_cast<std::size_t>(c)];
      for (int k = bp.column_start[b]; k < bp.column_start[b + 1]; ++k) {
        for (int d = 0; d < per; ++d) {
          const Eigen::Index r = map.unknown[static_cast<std::size_t>(per * bp.rows[k] + d)];
          if (r >= 0) column.push_back(static_cast<int>(r));
        }
      }
    }
  }
  std::vector<int> outer(static_cast<std::size_t>(n) + 1, 0), inner;
  for (Eigen::Index c = 0; c < n; ++c) {
    std::vector<int>& column = columns[static_cast<std::size_t>(c)];
    std::sort(column.begin(), column.end());
    column.erase(std::unique(column.begin(), column.end()), column.end());
    inner.insert(inner.end(), column.begin(), column.end());
    outer[static_cast<std::size_t>(c) + 1] = static_cast<int>(inner.size());
    std::vector<int>().swap(column);
  }
  const std::vector<double> zeros(inner.size(), 0.0);
  w.K = Eigen::Map<const Eigen::SparseMatrix<double>>(n, n, static_cast<Eigen::Index>(inner.size()),
                                                      outer.data(), inner.data(), zeros.data());
  w.target.assign(bp.blocks() * static_cast<std::size_t>(per * per), -1);
  for (std::size_t b = 0; b < nodes; ++b) {
    for (int e = 0; e < per; ++e) {
      const Eigen::Index c = map.unknown[per * b + static_cast<std::size_t>(e)];
      if (c < 0) continue;
      const int* first = inner.data() + outer[static_cast<std::size_t>(c)];
      const int* end = inner.data() + outer[static_cast<std::size_t>(c) + 1];
      for (int k = bp.column_start[b]; k < bp.column_start[b + 1]; ++k) {
        for (int d = 0; d < per; ++d) {
          const Eigen::Index r = map.unknown[static_cast<std::size_t>(per * bp.rows[k] + d)];
          if (r < 0) continue;
          const int* found = std::lower_bound(first, end, static_cast<int>(r));
          w.target[static_cast<std::size_t>(k * per * per + e * per + d)] =
              static_cast<int>(found - inner.data());
        }
      }
    }
  }
}

}  // namespace

bool factorise_kept(NewtonWorkspace& w, const Eigen::SparseMatrix<double>& m,
                    LinearSolver& solver) {
  // The analysis with the factorisation every time: the factors then follow from the matrix
  // alone (a resumed run has only the matrix), and a fresh tangent is rare.
  w.factored = m;
  w.factored.makeCompressed();
  solver.analyze(w.factored);
  if (!solver.factorize(w.factored)) {
    w.factored = Eigen::SparseMatrix<double>();
    w.factored_by = nullptr;
    return false;
  }
  w.factored_by = &solver;
  return true;
}

std::string residual_history(const NewtonReport& report) {
  std::string text;
  char number[32];
  for (const double norm : report.residual_norms) {
    std::snprintf(number, sizeof number, " %.3e", norm);
    text += number;
  }
  return text;
}

bool assemble_tangent(const FrozenStep& step, const Eigen::VectorXd& x, const DofMap& map,
                      NewtonWorkspace& w) {
  const ShapeTable& shape = step.start.shape;
  const int per = dofs_per_node(step);
  const bool found =
      !(w.K.rows() == map.size() && w.blocks.per == per && w.unknown == map.unknown &&
        w.offset == shape.offset && w.node == shape.node);
  if (found) {
    find_block_pattern(step, per, w.blocks);
    find_reduced_pattern(map, w);
    w.offset = shape.offset;
    w.node = shape.node;
    w.unknown = map.unknown;
    ++w.patterns;
  }
  w.block_values.assign(w.blocks.blocks() * static_cast<std::size_t>(per * per), 0.0);
  BlockSink sink{w.blocks, w.block_values.data()};
  frozen_tangent(step, x, sink);
  if (sink.overflow)
    throw std::logic_error("assemble_tangent: an entry outside the connectivity's block pattern");
  // Onto the reduced system in the block values' order: a tied pair's entries sum in it.
  double* values = w.K.valuePtr();
  std::fill(values, values + w.K.nonZeros(), 0.0);
  for (std::size_t k = 0; k < w.target.size(); ++k)
    if (w.target[k] >= 0) values[w.target[k]] += w.block_values[k];
  return found;
}

NewtonReport solve_frozen_step(const FrozenStep& step, const std::vector<char>& prescribed,
                               Eigen::VectorXd& x, LinearSolver& solver,
                               const NewtonSettings& settings, NewtonWorkspace& workspace,
                               PhaseSeconds* seconds) {
  PhaseSeconds unbooked{};
  PhaseSeconds& booked = seconds ? *seconds : unbooked;
  NewtonReport report;
  const DofMap map = make_dof_map(prescribed, step.boundaries.tied_pairs, dofs_per_node(step));
  tie(map, x);
  Eigen::VectorXd R, trial_R, size, Rr, size_r;
  // The return maps the residual evaluated at x and at the trial iterate: the converged x's are
  // what the state advances to.
  std::vector<StateReturn> returns, trial_returns;
  // R and the norms of its reduced rows and of their force scale; Rr holds the last one evaluated.
  const auto evaluate = [&](const Eigen::VectorXd& at, Eigen::VectorXd& r,
                            std::vector<StateReturn>& at_returns, double& norm, double& scale) {
    timed(booked, kNewtonResidual, [&] {
      frozen_residual(step, at, r, &size, &at_returns);
      reduce(map, r, Rr);
      reduce(map, size, size_r);
      norm = ordered_norm(Rr);
      scale = ordered_norm(size_r);
    });
  };
  // A return map that did not converge at an iterate (Modified Cam-Clay) fails the step: its
  // stress is a last iterate's, and the caller retries with a smaller dt.
  const auto return_map_failed = [&](const std::vector<StateReturn>& at) {
    for (std::size_t p = 0; p < at.size(); ++p) {
      if (at[p].converged) continue;
      report.failure = format("the return map of %s did not converge at iteration %d",
                              point_label(step.start.points, p).c_str(), report.iterations);
      return true;
    }
    return false;
  };
  const auto converged = [&]() {
    report.converged = true;
    report.residual = std::move(R);
    report.returns = std::move(returns);
    return report;
  };
  double norm = 0.0;
  evaluate(x, R, returns, norm, report.force_scale);
  report.residual_norms.push_back(norm);
  if (return_map_failed(returns)) return report;
  const double resolution = coordinate_resolution(step.start.nodes);
  const auto small = [&](double residual, double scale) {
    return residual <= settings.residual_tolerance * scale || residual <= settings.residual_floor;
  };
  // A fresh tangent at the first iteration unless the kept factors are of this system's size
  // (and in this solver), and whenever reuse is off.
  bool fresh = settings.reuse_ratio <= 0.0 || workspace.factored_by != &solver ||
               workspace.factored.rows() != map.size();
  for (int it = 0; it < settings.max_iterations; ++it) {
    if (!std::isfinite(norm)) {
      report.failure = "non-finite residual";
      return report;
    }
    if (small(norm, report.force_scale)) return converged();
    if (fresh) {
      timed(booked, kNewtonAssembly, [&] { assemble_tangent(step, x, map, workspace); });
      bool factorised = false;
      timed(booked, kNewtonFactorisation,
            [&] { factorised = factorise_kept(workspace, workspace.K, solver); });
      if (!factorised) {
        report.failure = "singular tangent";
        return report;
      }
      ++report.factorisations;
    }
    Eigen::VectorXd dx;
    timed(booked, kNewtonSolve, [&] { dx = solver.solve(-Rr); });
    double alpha = 1.0;
    const double before = norm;
    bool gave_up = false;
    Eigen::VectorXd trial = x;
    for (int cut = 0;; ++cut) {
      // Tied dofs start equal and get the same correction: they stay equal.
      for (std::size_t i = 0; i < map.unknown.size(); ++i) {
        const Eigen::Index k = map.unknown[i];
        const Eigen::Index dof = static_cast<Eigen::Index>(i);
        if (k >= 0) trial[dof] = x[dof] + alpha * dx[k];
      }
      double trial_norm = 0.0, trial_scale = 0.0;
      evaluate(trial, trial_R, trial_returns, trial_norm, trial_scale);
      if (return_map_failed(trial_returns)) return report;
      if ((std::isfinite(trial_norm) && trial_norm <= (1.0 - 1e-4 * alpha) * norm) || cut == 10) {
        gave_up = cut == 10;
        x = trial;
        R.swap(trial_R);
        if (!returns.empty()) {
          long changed = 0;
          for (std::size_t p = 0; p < returns.size(); ++p)
            changed += returns[p].mode != trial_returns[p].mode;
          report.branch_changes.push_back(changed);
        }
        returns.swap(trial_returns);
        norm = trial_norm;
        report.force_scale = trial_scale;
        break;
      }
      alpha *= 0.5;
    }
    ++report.iterations;
    report.residual_norms.push_back(norm);
    fresh = settings.reuse_ratio <= 0.0 || gave_up || !(norm <= settings.reuse_ratio * before);
    double x_norm = 0.0;
    for (const Eigen::Index i : map.representative) x_norm += x[i] * x[i];
    const double correction = alpha * dx.norm();
    if (std::isfinite(norm) && (correction <= settings.increment_tolerance * std::sqrt(x_norm) ||
                                alpha * dx.lpNorm<Eigen::Infinity>() <= resolution))
      return converged();
  }
  if (small(norm, report.force_scale)) return converged();
  report.failure = "no convergence within the iteration limit";
  return report;
}

}  // namespace otm
