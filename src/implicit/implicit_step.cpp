#include "implicit/implicit_step.hpp"

#include <omp.h>

namespace otm {

NewtonReport implicit_step(Model& m, double dt, const ImplicitSettings& settings,
                           LinearSolver& solver, NewtonWorkspace& workspace,
                           PhaseSeconds& seconds) {
  State& s = m.state;
  Nodes& n = s.nodes;
  const Boundaries& bc = m.boundaries;
  const int per = dofs_per_node(m.settings);
  const double t = s.time, beta = settings.newmark.beta, gamma = settings.newmark.gamma;
  const DofArrays v = dof_arrays(n);
  // Initial guess: the prescribed increments, and Newmark's predictor (a_{n+1} = 0) elsewhere.
  Eigen::VectorXd x(per * static_cast<Eigen::Index>(n.count));
  std::vector<char> prescribed(static_cast<std::size_t>(x.size()), 0);
  for (std::size_t a = 0; a < n.count; ++a) {
    for (int d = 0; d < per; ++d) {
      const Eigen::Index i = per * static_cast<Eigen::Index>(a) + d;
      const double vel = (*v.vel[d])[a], acc = (*v.acc[d])[a];
      if (bc.prescribed(d, a)) {
        const int k = bc.prescribed_index[d][a];
        const double v0 = k < 0 ? 0.0 : bc.prescribed_velocities[k].at(t);
        const double v1 = k < 0 ? 0.0 : bc.prescribed_velocities[k].at(t + dt);
        x[i] = 0.5 * dt * (v0 + v1);
        prescribed[static_cast<std::size_t>(i)] = 1;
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
  Eigen::VectorXd R;
  frozen_residual(step, x, R);
  // Newmark at t + dt; prescribed components follow their velocity (as the explicit predictor).
  for (std::size_t a = 0; a < n.count; ++a) {
    for (int d = 0; d < per; ++d) {
      const Eigen::Index i = per * static_cast<Eigen::Index>(a) + d;
      double &vel = (*v.vel[d])[a], &acc = (*v.acc[d])[a];
      (*v.inc[d])[a] = x[i];
      (*v.disp[d])[a] += x[i];
      if (bc.prescribed(d, a)) {
        const int k = bc.prescribed_index[d][a];
        const double v0 = k < 0 ? 0.0 : bc.prescribed_velocities[k].at(t);
        const double v1 = k < 0 ? 0.0 : bc.prescribed_velocities[k].at(t + dt);
        acc = (v1 - v0) / dt;
        vel = v1;
        n.reaction[d][a] = R[i];
      } else {
        const double a_next = (x[i] - dt * vel - dt * dt * (0.5 - beta) * acc) / (beta * dt * dt);
        vel += dt * ((1.0 - gamma) * acc + gamma * a_next);
        acc = a_next;
        n.reaction[d][a] = 0.0;
      }
    }
  }
  auto timed = [&seconds](Phase phase, auto&& run) {
    const double begin = omp_get_wtime();
    run();
    seconds[phase] += omp_get_wtime() - begin;
  };
  Scratch& scratch = m.scratch;
  const Settings& set = m.settings;
  timed(kMove, [&] { move(n, s.points, s.shape); });
  timed(kDeform, [&] {
    deform(s.points, n, s.shape, scratch.delta_ln_J, scratch.delta_div_w, !set.dry, set.lme.metric);
  });
  if (!set.dry) {
    timed(kPorePressure, [&] {
      update_pore_pressure(s.points, scratch.delta_ln_J, scratch.delta_div_w,
                           set.water_bulk_modulus, set.grain_bulk_modulus);
      update_permeability(s.points, set.permeability_law, set.permeability0);
    });
  }
  timed(kReconnect, [&] { reconnect(s, set, bc); });
  timed(kLumpMasses, [&] { lump_masses(s, set, scratch); });
  timed(kEffectiveStress, [&] { effective_stress(s.points, set, scratch); });
  s.time = t + dt;
  ++s.step;
  return report;
}

}  // namespace otm
