#include "implicit/implicit_step.hpp"

#include <omp.h>

#include "implicit/energy_terms.hpp"

namespace otm {

NewtonReport implicit_step(Model& m, double dt, const ImplicitSettings& settings,
                           LinearSolver& solver, NewtonWorkspace& workspace, PhaseSeconds& seconds,
                           double& numerical_dissipation) {
  State& s = m.state;
  Nodes& n = s.nodes;
  const Boundaries& bc = m.boundaries;
  const int per = dofs_per_node(m.settings);
  const double t = s.time, beta = settings.newmark.beta;
  const DofArrays v = dof_arrays(n);
  // Initial guess: the prescribed increments, and Newmark's predictor (a_{n+1} = 0) elsewhere.
  Eigen::VectorXd x(per * static_cast<Eigen::Index>(n.count));
  const std::vector<char> prescribed = prescribed_dofs(bc, n.count, per);
  for (std::size_t a = 0; a < n.count; ++a) {
    for (int d = 0; d < per; ++d) {
      const Eigen::Index i = per * static_cast<Eigen::Index>(a) + d;
      const double vel = (*v.vel[d])[a], acc = (*v.acc[d])[a];
      if (prescribed[static_cast<std::size_t>(i)]) {
        x[i] = 0.5 * dt * (bc.prescribed_velocity(d, a, t) + bc.prescribed_velocity(d, a, t + dt));
      } else {
        x[i] = dt * vel + dt * dt * (0.5 - beta) * acc;
      }
    }
  }
  const double start = omp_get_wtime();
  const FrozenStep step{s, m.settings, bc, dt, settings.newmark};
  NewtonReport report = solve_frozen_step(step, prescribed, x, solver, settings.newton, workspace);
  seconds[kAccelerations] += omp_get_wtime() - start;
  if (!report.converged) return report;
  const Eigen::VectorXd& R = report.residual;
  LumpedMasses masses;
  frozen_lumped_masses(step, x, masses);
  numerical_dissipation = newmark_dissipation(n, x, per, masses, settings.newmark, dt);
  // Newmark at t + dt; prescribed components follow their velocity (as the explicit predictor).
  for (std::size_t a = 0; a < n.count; ++a) {
    for (int d = 0; d < per; ++d) {
      const Eigen::Index i = per * static_cast<Eigen::Index>(a) + d;
      double &vel = (*v.vel[d])[a], &acc = (*v.acc[d])[a];
      (*v.inc[d])[a] = x[i];
      (*v.disp[d])[a] += x[i];
      if (prescribed[static_cast<std::size_t>(i)]) {
        const double v0 = bc.prescribed_velocity(d, a, t),
                     v1 = bc.prescribed_velocity(d, a, t + dt);
        acc = (v1 - v0) / dt;
        vel = v1;
        n.reaction[d][a] = R[i];
      } else {
        const double a_next = newmark_acceleration(settings.newmark, dt, x[i], vel, acc);
        vel = newmark_velocity(settings.newmark, dt, a_next, vel, acc);
        acc = a_next;
        n.reaction[d][a] = 0.0;
      }
    }
  }
  advance_configuration(s, m.settings, bc, m.scratch, seconds);
  record_step_forces(m, masses, t + dt);
  s.time = t + dt;
  ++s.step;
  return report;
}

}  // namespace otm
