// Newton-Raphson on the frozen step's residual (schemes/implicit/frozen_step.hpp) for the
// increments of the free dofs, with a backtracking line search. Prescribed dofs keep the values
// they have in x and are eliminated from the system; the dofs of a tied pair are one unknown, the
// sum of their rows (schemes/implicit/dof_map.hpp), and stay equal. The norms below are those of
// the reduced rows.
//
// Convergence, tested after each iteration:
// - equilibrium: the free residual's norm is below residual_tolerance times the norm of the
//   free rows' force scale (frozen_residual's size: the magnitudes of the terms the residual
//   sums), or below the absolute floor residual_floor [N]. A test relative to the first
//   iteration's residual is not one of equilibrium: a step that starts near equilibrium would
//   have to reach round-off, and one that starts far from it could stop early;
// - a vanishing correction: the Newton correction's norm is below increment_tolerance times the
//   norm of x, or its largest component below the round-off of the node coordinates
//   (kCoordinateUlps units in the last place of the largest one), which no iteration can
//   improve on. This ends the iterations where round-off holds the residual above the
//   equilibrium test: on a stiff undrained column (K_w = 1e10 Pa) under the first, tiny load
//   steps the skeleton's and the pore pressure's absolute precision (the modulus times machine
//   epsilon) is more than 1e-8 of the forces.
// The line search halves the step while the residual norm does not fall by 1e-4 of the step
// fraction, at most 10 times.
//
// A point whose return map does not converge at an iterate (Modified Cam-Clay, StateReturn
// converged = false), the start or a line-search trial, ends the solve unconverged at once,
// naming the point in the failure: its stress is a last iterate's, not a solution of the
// material's equations, and no iterate built on it is committed. The implicit scheme then
// retries the step with dt halved, as for any Newton failure.
//
// The tangent's factorisation is kept from iteration to iteration and from step to step
// (NewtonWorkspace): an iteration solves with the kept factors, and the next one assembles and
// factorises the tangent afresh at its iterate when the last iteration's residual norm fell to
// more than reuse_ratio of the one before it, when its line search gave up, or when no
// factorisation is kept (reuse_ratio 0: a fresh tangent every iteration, Newton's own
// quadratic rate). The factors follow from the matrix they were made of, which the workspace
// keeps for a checkpoint (docs/decisions/0015-newton-keeps-its-factorisation.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "schemes/implicit/dof_map.hpp"
#include "schemes/implicit/frozen_step.hpp"
#include "schemes/implicit/linear_solver.hpp"
#include "schemes/implicit/tangent_sink.hpp"
#include "step/phase_timer.hpp"

namespace otm {

inline constexpr double kCoordinateUlps = 4.0;

struct NewtonSettings {
  double residual_tolerance = 1e-8;
  double residual_floor = 1e-12;  // [N]
  double increment_tolerance = 1e-10;
  int max_iterations = 25;
  double reuse_ratio = 0.0;
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  int factorisations = 0;              // of them, with a fresh tangent
  std::vector<double> residual_norms;  // of the free rows, before each iteration and at the end
  // Per iteration, the points whose return-map branch (ReturnMode) it changed (state-based
  // models; empty otherwise): Newton's rate is quadratic only once none does.
  std::vector<long> branch_changes;
  double force_scale = 0.0;  // of the free rows at the last iterate [N]
  std::string failure;       // why it stopped, if it did not converge
  // Converged: R at the returned x, every dof (the prescribed rows are the reactions), and a
  // state-based model's return map of every point there (frozen_residual's).
  Eigen::VectorXd residual;
  std::vector<StateReturn> returns;
};

// The residual norms, " %.3e" each: the history a log line or a message quotes.
std::string residual_history(const NewtonReport& report);

// A cache kept from step to step (rebuilt on resume, where the first fresh tangent finds the
// pattern again and the values it assembles are the same): the unreduced tangent's node-block
// pattern (tangent_sink.hpp BlockPattern: the node pairs of each point and of each boundary
// segment) with its values, the reduced tangent K = T^T K_full T and for each unreduced value
// its place in K's values (-1: a prescribed dof), and the connectivity and unknowns they were
// found for. While those stay the same (a reconnect kept every point's neighbours) the tangent
// is summed into the blocks and mapped onto K; otherwise both patterns are found again from the
// connectivity (docs/decisions/0016-implicit-assembly-by-node-blocks.md).
//
struct NewtonWorkspace {
  BlockPattern blocks;
  std::vector<double> block_values;
  Eigen::SparseMatrix<double> K;
  std::vector<int> target;            // per block value: its place in K's values, or -1
  std::vector<int> offset, node;      // the shape table's connectivity of the pattern
  std::vector<Eigen::Index> unknown;  // the dof map's
  long patterns = 0;                  // how many times the patterns were found (for the tests)
  // The matrix whose factors the solver holds, and the solver they are in.
  Eigen::SparseMatrix<double> factored;
  const LinearSolver* factored_by = nullptr;

  // The kept factorisation as state (io/archive.hpp): the matrix, and on load its factors again.
  template <class Archive>
  void save(Archive& ar) const;
  template <class Archive>
  void load(Archive& ar, LinearSolver& solver);
};

// Factorises m into solver and keeps m as the workspace's factored matrix; false if singular.
bool factorise_kept(NewtonWorkspace& w, const Eigen::SparseMatrix<double>& m, LinearSolver& solver);

template <class Archive>
void NewtonWorkspace::save(Archive& ar) const {
  const Eigen::SparseMatrix<double>& m = factored;
  const std::vector<int> outer(m.outerIndexPtr(),
                               m.outerIndexPtr() + (m.rows() ? m.cols() + 1 : 0));
  const std::vector<int> inner(m.innerIndexPtr(), m.innerIndexPtr() + m.nonZeros());
  const std::vector<double> values(m.valuePtr(), m.valuePtr() + m.nonZeros());
  ar(static_cast<std::int64_t>(m.rows()), outer, inner, values);
}

template <class Archive>
void NewtonWorkspace::load(Archive& ar, LinearSolver& solver) {
  std::int64_t rows = 0;
  std::vector<int> outer, inner;
  std::vector<double> values;
  ar(rows, outer, inner, values);
  factored = Eigen::SparseMatrix<double>();
  factored_by = nullptr;
  if (rows == 0) return;
  const Eigen::Map<const Eigen::SparseMatrix<double>> m(rows, rows,
                                                        static_cast<Eigen::Index>(values.size()),
                                                        outer.data(), inner.data(), values.data());
  factorise_kept(*this, Eigen::SparseMatrix<double>(m), solver);
}

// The reduced tangent T^T K T (schemes/implicit/dof_map.hpp) at x into w.K, in the kept patterns
// if they are those of this step's connectivity and unknowns (false), else in new ones found
// from them (true).
bool assemble_tangent(const FrozenStep& step, const Eigen::VectorXd& x, const DofMap& map,
                      NewtonWorkspace& w);

// Solves R(x) = 0 for the free dofs (prescribed[i] != 0 marks a prescribed dof), the tied pairs
// of step.boundaries tied; x holds the initial guess (the second node of a pair takes the
// first's) and the prescribed values, and receives the solution. With `seconds`, the wall
// time of the residuals, the tangents, the factorisations and the solves is booked under
// kNewtonResidual, kNewtonAssembly, kNewtonFactorisation and kNewtonSolve.
NewtonReport solve_frozen_step(const FrozenStep& step, const std::vector<char>& prescribed,
                               Eigen::VectorXd& x, LinearSolver& solver,
                               const NewtonSettings& settings, NewtonWorkspace& workspace,
                               PhaseSeconds* seconds = nullptr);

}  // namespace otm
