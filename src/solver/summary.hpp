// summary.json of a run: status, steps, time steps and their guards, sizes, timings, the
// energy balance, the geostatic stage and where the probes read (README "Running").
#pragma once

#include <optional>
#include <string>

#include "solver/energy.hpp"
#include "solver/explicit_step.hpp"
#include "solver/geostatic.hpp"
#include "solver/probes.hpp"
#include "solver/run.hpp"
#include "solver/time_step_controller.hpp"

namespace otm {

// What the loop counts besides the model's state (checkpoints carry it on).
struct RunCounters {
  long point_steps = 0;
  double loop_seconds = 0.0;  // wall time of the dynamic stage's loop [s]
  PhaseSeconds phase_seconds{};
  // The implicit scheme: the step to try next [s], Newton iterations and retried steps so far.
  double implicit_dt = 0.0;
  long newton_iterations = 0, newton_retries = 0;
};

struct RunRecord {
  const RunResult& result;
  const Scene& scene;
  const Model& model;
  const TimeStepController& time_step;
  const EnergyBalance& energy;
  const std::optional<GeostaticSummary>& geostatic;
  const Probes& probes;
  const RunCounters& counters;
  double wall_seconds;
};

// Writes <dir>/summary.json atomically (a killed run leaves the previous one or none).
void write_summary(const std::string& dir, const RunRecord& r);

}  // namespace otm
