#include "schemes/explicit/time_step_controller.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/format.hpp"
#include "physics/mixture.hpp"
#include "step/pore_closure.hpp"
#include "step/unstable.hpp"

namespace otm {

namespace {

constexpr int kUpdatePowerIterations = 10;
constexpr int kStiffenedPowerIterations = 30;
// Re-estimate dt_crit once the largest tr J^-1 of the points has grown this much since the
// last estimate (a distorting point, see next()).
constexpr double kMetricGrowthForNewDt = 1.25;
constexpr double kLowDtFraction = 0.1;
constexpr double kSmallestDtFraction = 1e-2;
// The volume test runs every this many steps.
constexpr int kVolumeCheckEvery = 10;
// Re-estimate dt_crit early once some point's volume, or in a saturated run its porosity, has
// changed this much since the last estimate (nodes crowd together under compression and
// Q = K_w / n grows as n falls).
constexpr double kVolumeChangeForNewDt = 0.05;
// Re-estimate dt_crit early once some point's mean effective pressure has changed this much
// since the last estimate, for a soil whose bulk modulus follows it (Modified Cam-Clay,
// K = p'/kappa*): K by 10% moves a skeleton-borne P wave's speed by about 5%.
constexpr double kPressureChangeForNewDt = 0.1;

// max_i |a_i / b_i - 1|; a max, so the result does not depend on the thread count.
double largest_relative_change(const Array& a, const Array& b) {
  double largest = 0.0;
  const long n = static_cast<long>(a.size());
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (long i = 0; i < n; ++i) largest = std::max(largest, std::abs(a[i] / b[i] - 1.0));
  return largest;
}

// max_i |n_i / n(J_i at the estimate) - 1|: Q = K_w / n grows with 1 / n, and near the solid's
// compaction point n changes by (1 - n) / n times the relative change of J, so that a point
// compacting from n = 0.05 to 0.01 multiplies Q by 5 while its J changes by 4%.
double largest_porosity_change(const Points& p, const Array& J_at_estimate) {
  double largest = 0.0;
  const long n = static_cast<long>(p.count);
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (long i = 0; i < n; ++i) {
    const double before = porosity_from_J(p.porosity0[i], J_at_estimate[i]);
    largest = std::max(largest, std::abs(p.porosity[i] / before - 1.0));
  }
  return largest;
}

// p' = -J tr(sigma')/3 of point i (the Kirchhoff mean pressure).
double mean_effective_pressure(const Points& p, std::size_t i) {
  return -p.J[i] * (p.sxx[i] + p.syy[i] + p.szz[i]) / 3.0;
}

// p' of every point for a model whose bulk modulus follows it, else nothing.
Array pressures_if_stiffness_follows(const Model& m) {
  if (!std::holds_alternative<ModifiedCamClay>(m.settings.material)) return {};
  const Points& p = m.state.points;
  Array out(p.count);
  for (std::size_t i = 0; i < p.count; ++i) out[i] = mean_effective_pressure(p, i);
  return out;
}

// max_i |p'_i / p'_i(at the estimate) - 1| (Cam-Clay keeps p' > 0).
double largest_pressure_change(const Points& p, const Array& at_estimate) {
  double largest = 0.0;
  const long n = static_cast<long>(at_estimate.size());
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (long i = 0; i < n; ++i) {
    largest = std::max(
        largest,
        std::abs(mean_effective_pressure(p, static_cast<std::size_t>(i)) / at_estimate[i] - 1.0));
  }
  return largest;
}

}  // namespace

double TimeStepController::chosen_dt() const {
  return time_.dt ? *time_.dt : time_.cfl * critical_.last();
}

void TimeStepController::start(const Model& m) {
  critical_.estimate(m, kFirstPowerIterations, true);
  J_at_estimate_ = m.state.points.J;
  pressure_at_estimate_ = pressures_if_stiffness_follows(m);
  metric_at_estimate_ = m.state.shape.stiffest.inverse_metric_trace;
  dt_ = chosen_dt();
  first_dt_ = dt_;
}

double TimeStepController::next(const Model& m) {
  const State& s = m.state;
  const bool volume_or_pressure_changed =
      s.step % kVolumeCheckEvery == 0 &&
      (largest_relative_change(s.points.J, J_at_estimate_) > kVolumeChangeForNewDt ||
       (!m.settings.dry &&
        largest_porosity_change(s.points, J_at_estimate_) > kVolumeChangeForNewDt) ||
       (!pressure_at_estimate_.empty() &&
        largest_pressure_change(s.points, pressure_at_estimate_) > kPressureChangeForNewDt));
  // Where the points distort (a point nearing the edge of its neighbours' hull, as beside
  // a footing edge) the LME gradients, and omega_max with them, can grow within a few
  // steps: a critical dt 10 steps old let the drained footing at h = 0.15 m blow up. The
  // largest tr J^-1 of the points (shape_table.hpp) tracks that growth every step: dt
  // shrinks with it, and a growth by kMetricGrowthForNewDt calls a new estimate.
  const double metric = s.shape.stiffest.inverse_metric_trace;
  const bool stiffened = metric > kMetricGrowthForNewDt * metric_at_estimate_;
  if (s.step > 0 &&
      (s.step % time_.critical_dt_every == 0 || volume_or_pressure_changed || stiffened)) {
    critical_.estimate(m, stiffened ? kStiffenedPowerIterations : kUpdatePowerIterations,
                       stiffened);
    J_at_estimate_ = s.points.J;
    pressure_at_estimate_ = pressures_if_stiffness_follows(m);
    metric_at_estimate_ = metric;
    dt_ = chosen_dt();
  }
  dt_scale_ = metric > metric_at_estimate_ ? std::sqrt(metric_at_estimate_ / metric) : 1.0;
  const double free_dt = time_.dt ? dt_ : dt_ * dt_scale_;
  step_dt_ = std::min(free_dt, time_.end - s.time);
  const int stiffest = s.shape.stiffest.point;
  // Formatted only for the messages below, not every step.
  const auto stiffest_point = [&] {
    return stiffest < 0 ? std::string("no point")
                        : point_label(s.points, static_cast<std::size_t>(stiffest));
  };
  if (!(free_dt >= kSmallestDtFraction * first_dt_)) {
    // In a saturated run the pores closing (Q = K_w / n without bound) stiffen it as well.
    const std::optional<std::size_t> compacted =
        m.settings.dry ? std::nullopt : most_compacted(s.points);
    const std::string porosity =
        compacted
            ? format("; the smallest porosity is n = %.3g (J = %.6g, n0 = %.3g), at %s",
                     s.points.porosity[*compacted], s.points.J[*compacted],
                     s.points.porosity0[*compacted], point_label(s.points, *compacted).c_str())
            : std::string();
    throw Unstable(unstable_message(
        s, format("the time step fell below %g of the first step's %.6g s; the largest LME "
                  "gradients (tr J^-1) are at %s%s",
                  kSmallestDtFraction, first_dt_, stiffest_point().c_str(), porosity.c_str())));
  }
  smallest_fraction_ = std::min(smallest_fraction_, free_dt / first_dt_);
  if (free_dt < kLowDtFraction * first_dt_ && !low_dt_) {
    low_dt_ = LowTimeStep{s.step,
                          s.time,
                          free_dt,
                          stiffest,
                          stiffest < 0 ? 0.0 : s.points.x[stiffest],
                          stiffest < 0 ? 0.0 : s.points.y[stiffest]};
    if (progress_) {
      std::fprintf(stderr,
                   "otmsoil: warning: at step %ld (t = %.6g s) the time step %.6g s is below "
                   "%g of the first; the largest LME gradients are at %s "
                   "(summary.json low_dt)\n",
                   s.step, s.time, free_dt, kLowDtFraction, stiffest_point().c_str());
    }
  }
  return step_dt_;
}

std::string TimeStepController::unstable_message(const State& state, const std::string& why) const {
  return "run unstable at step " + std::to_string(state.step) + ", " +
         format("t = %.6g s, dt = %.6g s, critical dt = %.6g s: ", state.time, step_dt_,
                critical_.last() * dt_scale_) +
         why;
}

}  // namespace otm
