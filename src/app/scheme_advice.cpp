#include "app/scheme_advice.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/format.hpp"
#include "core/pi.hpp"
#include "physics/dynamic_regime.hpp"
#include "schemes/explicit/explicit_step.hpp"
#include "schemes/implicit/dof_map.hpp"
#include "schemes/implicit/frozen_step.hpp"
#include "schemes/implicit/linear_solver.hpp"
#include "schemes/implicit/newton.hpp"
#include "step/phases.hpp"

namespace otm {

namespace {

constexpr double kStepsPerPeriod = 40.0;
// Zone III: the ZCB P4 sweep (validation/README.md) has Newmark's error 0.0128 at T/40 and
// 0.0071 at T/80, about 1.8 times less per halving of dt; the explicit run's 0.0018 is reached
// near T/400.
constexpr double kStepsPerPeriodFullDynamics = 400.0;
constexpr double kStepsPerConsolidationTime = 200.0;
constexpr double kStepsPerRun = 100.0;
constexpr double kStepsPerRamp = 2.0;
// Below this ratio of the two estimates the advice says it is a close call: the Newton rates
// per step are those of other runs, and the costs are timed on a machine that may be busy.
constexpr double kCloseCall = 1.5;

// The fastest of repeats of `work`, repeated until they have run for 0.05 s (at least 3 times
// if each is shorter than that, at most 20 times): on a shared machine the fastest run is the
// one least disturbed by other work.
template <class Work>
double fastest_seconds(Work&& work) {
  const double start = omp_get_wtime();
  double fastest = std::numeric_limits<double>::infinity();
  int runs = 0;
  do {
    const double t0 = omp_get_wtime();
    work();
    fastest = std::min(fastest, omp_get_wtime() - t0);
    ++runs;
  } while ((omp_get_wtime() - start < 0.05 || (runs < 3 && fastest < 0.05)) && runs < 20);
  return fastest;
}

std::string seconds_text(double s) {
  if (s >= 1.0) return format("%.3g s", s);
  if (s >= 1e-3) return format("%.3g ms", 1e3 * s);
  return format("%.3g us", 1e6 * s);
}

}  // namespace

NewtonPerStep newton_per_step(const Scene& scene) {
  // At the default newton_reuse_ratio = 0.5. Elastic: Terzaghi's column at k x 0.5 and
  // dt = T/400 (commit e8d7f33: 278 iterations, 2 fresh tangents in 202 steps).
  // Drucker-Prager, saturated: the footing psi = 20 deg, h = 0.2 m, 5 mm/s, dt = 0.5 s to
  // t = 20 s (e8d7f33: 323 iterations, 13 fresh tangents in 40 steps); dry: the drained footing
  // at h = 0.2 m, dt = 0.1 s to s/B = 0.53 (939 iterations, 162 fresh tangents in 107 steps).
  // Modified Cam-Clay: the undrained block of CamClayImplicit.*, dt = 5 ms to t = 0.475 s
  // (805 and 831 iterations, 18 and 17 fresh tangents in 95 steps at R0 = 1 and 1.5).
  if (scene.soil.model == SoilSpec::Model::drucker_prager)
    return scene.has_water ? NewtonPerStep{8.1, 0.33} : NewtonPerStep{8.8, 1.5};
  if (scene.soil.model == SoilSpec::Model::modified_cam_clay) return {8.6, 0.18};
  return {1.4, 0.01};
}

ImplicitStepChoice implicit_step_for(const Scene& scene, const LoadingRate& rate,
                                     double consolidation_time, bool full_dynamics) {
  const double end = scene.time.end;
  ImplicitStepChoice c{end / kStepsPerRun, format("%g steps over time.end", kStepsPerRun)};
  const auto take = [&c](double dt, const std::string& why) {
    if (dt < c.dt) c = {dt, why};
  };
  switch (rate.kind) {
    case LoadingRate::Kind::harmonic: {
      const double per = full_dynamics ? kStepsPerPeriodFullDynamics : kStepsPerPeriod;
      take(2.0 * kPi / rate.omega / per,
           format("%g steps per period of %s%s", per, rate.source.c_str(),
                  full_dynamics ? ", zone III" : ""));
      break;
    }
    case LoadingRate::Kind::record:
      take(kPi / rate.omega, "the smallest sample interval of " + rate.source);
      break;
    case LoadingRate::Kind::ramp:
    case LoadingRate::Kind::step:
    case LoadingRate::Kind::none: {
      const double rise = rate.kind == LoadingRate::Kind::ramp ? 1.0 / rate.omega : 0.0;
      if (rise > 0.0)
        take(rise / kStepsPerRamp,
             format("%g steps over the rise of %s", kStepsPerRamp, rate.source.c_str()));
      // The transient of the pore pressures lasts about the consolidation time after a fast
      // load, and follows the load when it rises more slowly than that.
      if (std::isfinite(consolidation_time) && consolidation_time > 0.0) {
        if (rise > consolidation_time)
          take(rise / kStepsPerConsolidationTime,
               format("%g steps over the rise of %s, slower than H^2 / c_v",
                      kStepsPerConsolidationTime, rate.source.c_str()));
        else
          take(consolidation_time / kStepsPerConsolidationTime,
               format("%g steps per consolidation time H^2 / c_v", kStepsPerConsolidationTime));
      }
      break;
    }
  }
  return c;
}

SchemeCosts measure_scheme_costs(Model& m, double dt_explicit, double dt_implicit,
                                 double implicit_steps, const Scene& scene) {
  // On one thread: the validation runs' setting, and free of the OpenMP barriers' waits for a
  // descheduled thread, which on a shared machine cost more than the work.
  struct OneThread {
    int threads = omp_get_max_threads();
    OneThread() { omp_set_num_threads(1); }
    ~OneThread() { omp_set_num_threads(threads); }
  } one_thread;  // restored also when a step throws
  SchemeCosts c;
  const int per = dofs_per_node(m.settings);
  const std::vector<char> prescribed = prescribed_dofs(m.boundaries, m.state.nodes.count, per);
  const DofMap map = make_dof_map(prescribed, m.boundaries.tied_pairs, per);
  const Eigen::VectorXd x =
      Eigen::VectorXd::Zero(per * static_cast<Eigen::Index>(m.state.nodes.count));
  const auto frozen = [&] {
    return FrozenStep{m.state,
                      m.settings,
                      m.boundaries,
                      dt_implicit,
                      {scene.solver.newmark_gamma, scene.solver.newmark_beta}};
  };
  Eigen::VectorXd R, size;
  std::vector<StateReturn> returns;
  // Explicit steps, each followed by an implicit residual on the state it left, for 0.2 s: the
  // means of both. A residual repeated on its own runs from a warm cache, and took half the
  // time of one inside a run (ZCB P4, 68 us against 144 us); after a step, as in a run, it
  // does not. The steps advance m (a copy of the state would double a large scene's memory).
  PhaseSeconds seconds{};
  explicit_step(m, dt_explicit, seconds);  // the first step allocates its workspaces: untimed
  frozen_residual(frozen(), x, R, &size, &returns);
  seconds = PhaseSeconds{};
  double stepping = 0.0, residuals = 0.0;
  int steps = 0;
  // At most 2% of the run's steps (3 to 200): the steps keep the first critical dt, which a
  // large deformation later shortens (the compressed block's explicit steps fail after 0.2 s).
  const double run_steps = std::ceil(scene.time.end / dt_explicit);
  const int most_steps = static_cast<int>(std::clamp(std::ceil(0.02 * run_steps), 3.0, 200.0));
  do {
    double t0 = omp_get_wtime();
    explicit_step(m, dt_explicit, seconds);
    stepping += omp_get_wtime() - t0;
    t0 = omp_get_wtime();
    frozen_residual(frozen(), x, R, &size, &returns);
    residuals += omp_get_wtime() - t0;
    ++steps;
  } while ((stepping + residuals < 0.2 || steps < 3) && steps < most_steps);
  c.explicit_step = stepping / steps;
  c.residual = residuals / steps;
  for (const Phase p : {kMove, kDeform, kPorePressure, kReconnect, kLumpMasses, kEffectiveStress})
    c.implicit_phases += seconds[p] / steps;
  const double explicit_run = std::ceil(scene.time.end / dt_explicit) * c.explicit_step;
  if (implicit_steps * implicit_step_seconds(scene, c) < kCloseCall * explicit_run) {
    const FrozenStep step = frozen();
    Eigen::VectorXd reduced;
    frozen_residual(step, x, R, &size, &returns);
    NewtonWorkspace w;
    assemble_tangent(step, x, map, w);  // the patterns, found once per connectivity
    c.assembly = fastest_seconds([&] { assemble_tangent(step, x, map, w); });
    const std::unique_ptr<LinearSolver> solver = make_umfpack_solver();
    c.factorisation = fastest_seconds([&] { factorise_kept(w, w.K, *solver); });
    reduce(map, R, reduced);
    if (w.factored_by) c.solve = fastest_seconds([&] { solver->solve(reduced); });
    c.tangent_measured = true;
  }
  return c;
}

double implicit_step_seconds(const Scene& scene, const SchemeCosts& costs) {
  const NewtonPerStep n = newton_per_step(scene);
  return (n.iterations + 1.0) * costs.residual + n.iterations * costs.solve +
         n.fresh_tangents * (costs.assembly + costs.factorisation) + costs.implicit_phases;
}

SchemeAdvice advise_scheme(const Scene& scene, double dt_explicit, const ImplicitStepChoice& dt,
                           const SchemeCosts& costs) {
  SchemeAdvice a;
  const double end = scene.time.end;
  a.explicit_steps = std::ceil(end / dt_explicit);
  a.explicit_seconds = a.explicit_steps * costs.explicit_step;
  a.implicit_dt = dt.dt;
  a.implicit_dt_why = dt.why;
  a.implicit_steps = std::ceil(end / dt.dt);
  a.implicit_seconds = a.implicit_steps * implicit_step_seconds(scene, costs);
  // Implicit only when clearly faster: the explicit scheme has no step to choose and no Newton
  // to converge, and a gain below kCloseCall is within the estimate's uncertainty.
  a.implicit = kCloseCall * a.implicit_seconds < a.explicit_seconds;
  return a;
}

std::string scheme_advice_report(const Scene& scene, const Derived& d, Model& m, double dt_critical,
                                 double drainage_length) {
  std::ostringstream out;
  char buffer[512];
  const LoadingRate rate = loading_rate(scene);
  const double consolidation = scene.has_water && std::isfinite(drainage_length)
                                   ? drainage_length * drainage_length / d.consolidation_coefficient
                                   : std::numeric_limits<double>::infinity();
  const double dt_explicit = scene.time.cfl * dt_critical;
  out << "Scheme advice (README \"check\"; docs/decisions/0017-scheme-advice.md)\n";
  if (scene.solver.pressure_smoothing == SolverSpec::PressureSmoothing::nodal) {
    out << "  advice: explicit: the implicit scheme refuses solver.pressure_smoothing = "
           "\"nodal\"\n";
    return out.str();
  }
  bool full_dynamics = false;
  if (scene.has_water && std::isfinite(drainage_length))
    full_dynamics =
        dynamic_regime(scene.water.permeability, scene.water.density, d.undrained_modulus,
                       d.undrained_wave_speed, rate.omega, drainage_length)
            .zone == ZienkiewiczZone::full_dynamics;
  const ImplicitStepChoice dt = implicit_step_for(scene, rate, consolidation, full_dynamics);
  auto scale = [&](const std::string& label, double seconds) {
    std::snprintf(buffer, sizeof buffer, "  %-44s %14.6g s  = %.3g critical dt\n", label.c_str(),
                  seconds, seconds / dt_critical);
    out << buffer;
  };
  switch (rate.kind) {
    case LoadingRate::Kind::harmonic:
      scale("loading: period of the fastest harmonic", 2.0 * kPi / rate.omega);
      break;
    case LoadingRate::Kind::record:
      scale("loading: smallest sample interval", kPi / rate.omega);
      break;
    case LoadingRate::Kind::ramp:
      scale("loading: rise time of the fastest ramp", 1.0 / rate.omega);
      break;
    case LoadingRate::Kind::step:
    case LoadingRate::Kind::none:
      break;
  }
  out << "    (" << rate.source << ")\n";
  if (std::isfinite(consolidation)) scale("consolidation time H^2 / c_v", consolidation);
  scale("run: time.end", scene.time.end);
  SchemeCosts costs;
  try {
    costs = measure_scheme_costs(m, dt_explicit, dt.dt, std::ceil(scene.time.end / dt.dt), scene);
  } catch (const std::exception& e) {
    // The rest of the report stands; a run would stop at the same step with its own message.
    out << "  advice: none: timing the schemes failed (" << e.what() << ")\n";
    return out.str();
  }
  const SchemeAdvice a = advise_scheme(scene, dt_explicit, dt, costs);
  const NewtonPerStep n = newton_per_step(scene);
  out << "  costs measured now on one thread; Newton's iterations and fresh tangents per step are\n"
         "  the rates of the validation runs\n";
  std::snprintf(buffer, sizeof buffer,
                "  explicit: dt = time.cfl x critical dt = %.4g s, %.4g steps of %s -> %s\n",
                dt_explicit, a.explicit_steps, seconds_text(costs.explicit_step).c_str(),
                seconds_text(a.explicit_seconds).c_str());
  out << buffer;
  std::snprintf(buffer, sizeof buffer,
                "  implicit: dt = %.4g s (%s), %.4g steps; per step %.3g iterations and %.3g "
                "fresh tangents, residual %s, phases %s",
                a.implicit_dt, a.implicit_dt_why.c_str(), a.implicit_steps, n.iterations,
                n.fresh_tangents, seconds_text(costs.residual).c_str(),
                seconds_text(costs.implicit_phases).c_str());
  out << buffer;
  if (costs.tangent_measured)
    std::snprintf(buffer, sizeof buffer, ", solve %s, assembly %s, factorisation %s -> %s\n",
                  seconds_text(costs.solve).c_str(), seconds_text(costs.assembly).c_str(),
                  seconds_text(costs.factorisation).c_str(),
                  seconds_text(a.implicit_seconds).c_str());
  else
    std::snprintf(buffer, sizeof buffer,
                  " -> more than %s (the residuals alone: tangent not timed)\n",
                  seconds_text(a.implicit_seconds).c_str());
  out << buffer;
  const double per_implicit_step = a.implicit_seconds / a.implicit_steps;
  const double faster = a.explicit_seconds / a.implicit_seconds;  // implicit's gain
  std::string verdict;
  if (a.implicit)
    verdict = format("implicit, about %.3g times faster", faster);
  else if (faster >= 1.0 / kCloseCall)
    verdict = format(
        "explicit, a close call (implicit / explicit wall time %.3g, within %g either way: "
        "explicit needs no step choice and no Newton)",
        1.0 / faster, kCloseCall);
  else
    verdict = format("explicit, %s %.3g times faster",
                     costs.tangent_measured ? "about" : "at least", 1.0 / faster);
  std::snprintf(buffer, sizeof buffer,
                "  advice: %s: the implicit dt = %.3g s spans %.3g explicit critical dt, and an "
                "implicit step costs %.3g explicit steps\n",
                verdict.c_str(), a.implicit_dt, a.implicit_dt / dt_critical,
                per_implicit_step / costs.explicit_step);
  out << buffer;
  return out.str();
}

}  // namespace otm
