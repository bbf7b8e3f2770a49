// summary.json of a run: status, steps, the scheme's time steps and their guards, sizes,
// timings per phase, the energy balance, the geostatic stage and where the probes read
// (README "Outputs").
#pragma once

#include <optional>
#include <string>

#include "app/energy.hpp"
#include "app/geostatic.hpp"
#include "app/guards.hpp"
#include "app/probes.hpp"
#include "app/run.hpp"
#include "schemes/scheme.hpp"
#include "step/phase_timer.hpp"

namespace otm {

// What the loop counts besides the model's state (checkpoints carry it on).
struct RunCounters {
  long point_steps = 0;
  double loop_seconds = 0.0;  // wall time of the dynamic stage's loop [s]
  PhaseSeconds phase_seconds{};
};

struct RunRecord {
  const RunResult& result;
  const Scene& scene;
  const Model& model;
  const Scheme& scheme;
  const EnergyBalance& energy;
  const std::optional<GeostaticSummary>& geostatic;
  const Probes& probes;
  const RunCounters& counters;
  double wall_seconds;
  const SmallestPorosity& smallest_porosity;
};

// Writes <dir>/summary.json atomically (a killed run leaves the previous one or none).
void write_summary(const std::string& dir, const RunRecord& r);

}  // namespace otm
