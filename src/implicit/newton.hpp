// Newton-Raphson on the frozen step's residual (implicit/frozen_step.hpp) for the increments of
// the free dofs, with a backtracking line search. Prescribed dofs keep the values they have in x
// and are eliminated from the system.
//
// Convergence: the free residual's norm falls below residual_tolerance times the first
// iteration's (or below the absolute floor residual_floor [N]), or the Newton correction's norm
// below increment_tolerance times the norm of x (which ends the iterations at the round-off
// floor of the residual, when the step's first residual was already small). The line search halves
// the step while the residual norm does not fall by 1e-4 of the step fraction, at most 10 times.
#pragma once

#include <vector>

#include "implicit/frozen_step.hpp"
#include "implicit/linear_solver.hpp"

namespace otm {

struct NewtonSettings {
  double residual_tolerance = 1e-8;
  double residual_floor = 1e-12;  // [N]
  double increment_tolerance = 1e-10;
  int max_iterations = 25;
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  std::vector<double> residual_norms;  // of the free rows, before each iteration and at the end
  std::string failure;                 // why it stopped, if it did not converge
};

// Buffers kept from step to step (the tangent's triplets run to millions: allocating them anew
// every step cost more than the solve).
struct NewtonWorkspace {
  std::vector<Eigen::Triplet<double>> all, kept;
};

// Solves R(x) = 0 for the free dofs (prescribed[i] != 0 marks a prescribed dof); x holds the
// initial guess and the prescribed values, and receives the solution.
NewtonReport solve_frozen_step(const FrozenStep& step, const std::vector<char>& prescribed,
                               Eigen::VectorXd& x, LinearSolver& solver,
                               const NewtonSettings& settings, NewtonWorkspace& workspace);

}  // namespace otm
