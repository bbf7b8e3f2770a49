#include "app/guards.hpp"

#include <cmath>

#include "core/format.hpp"
#include "step/pore_closure.hpp"
#include "step/unstable.hpp"

namespace otm {

namespace {

constexpr double kTinyEnergy = 1e-30;

[[noreturn]] void unstable(const Scheme& scheme, const State& state, const std::string& why) {
  throw Unstable(scheme.unstable_message(state, why));
}

}  // namespace

void Guards::check_step(const Model& m, const Scheme& scheme, const StepReport& step) {
  const State& s = m.state;
  if (!step.finite) unstable(scheme, s, "non-finite accelerations");
  const auto least = m.settings.dry ? std::nullopt : most_compacted(s.points);
  if (least) {
    const double n = s.points.porosity[*least];
    if (smallest_porosity_.point < 0 || !(n >= smallest_porosity_.porosity))
      smallest_porosity_ = {n, static_cast<long>(*least), s.time, s.step};
  }
  if (least && !(s.points.porosity[*least] > 0.0)) {
    const std::size_t p = *least;
    unstable(scheme, s,
             format("%s has compacted to the solid's compaction point: porosity n = 1 - (1 - "
                    "n0) / J = %.3g at J = %.6g (n0 = %.3g), and a saturated mixture has no "
                    "state beyond n = 0 (docs/method.md \"Guards that report\")",
                    point_label(s.points, p).c_str(), s.points.porosity[p], s.points.J[p],
                    s.points.porosity0[p]));
  }
  if (const auto alarm = detector_.check(m.scratch.delta_ln_J)) {
    const std::size_t p = alarm->point;
    unstable(scheme, s,
             format("local instability at %s, J = %.4g, porosity %.3g: its volume changed by "
                    "|d ln J| = %.3g in this step, for %d steps beyond %g times its rms %.3g of "
                    "the steps before plus %g (docs/method.md \"Guards that report\")",
                    point_label(s.points, p).c_str(), s.points.J[p], s.points.porosity[p],
                    alarm->value, InstabilityDetector::kPersistence, InstabilityDetector::kFactor,
                    alarm->scale, InstabilityDetector::kFloor));
  }
}

void Guards::check_energy(const EnergyBalance& e, const Scheme& scheme, const State& state) const {
  if (!std::isfinite(e.kinetic) || !std::isfinite(e.stored))
    unstable(scheme, state, "non-finite energy");
  if (e.kinetic > energy_growth_limit_ * e.input + kTinyEnergy) {
    unstable(scheme, state,
             format("kinetic energy %.6g J/m exceeds %g times the energy put in (%.6g J/m)",
                    e.kinetic, energy_growth_limit_, e.input));
  }
}

}  // namespace otm
