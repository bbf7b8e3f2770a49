// Whole explicit step on a 2D block of 20,000 material points (gamma = 1.8, tol = 1e-6, LME
// recomputed every step): nanoseconds per point-step for the step and for each phase, on 1
// and 2 threads. Run with `make bench`.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "../tests/support/block_scene.hpp"
#include "scene/geometry.hpp"
#include "solver/critical_dt.hpp"
#include "solver/explicit_step.hpp"

using namespace otm;

namespace {

Model block_model() {
  Scene s = test::saturated_block(10.0, 10.0, 0.1);  // 100 x 100 cells, 2 points per cell
  s.soil.lame_lambda = 29e6;
  s.soil.shear_modulus = 7e6;
  s.soil.porosity = 0.42;
  s.gravity = {0.0, -9.81};
  s.lme.gamma = 1.8;
  s.lme.tolerance = 1e-6;
  BoundarySpec base;
  base.dof[kUx].kind = base.dof[kUy].kind = base.dof[kWy].kind = ComponentBC::Kind::fixed;
  s.boundaries["bottom"] = base;
  LoadSpec load;
  load.boundary = "top";
  load.traction = {1e4, -5e4};
  s.loads.push_back(load);
  Model m = build_model(s, discretise(s.geometry, s.file));
  initialise(m);
  return m;
}

void BM_ExplicitStep(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Model m = block_model();
  CriticalTimeStep critical;
  const double dt = 0.8 * critical.estimate(m, 30);
  accelerations(m, 0.0, dt);
  PhaseSeconds seconds{};
  for (int i = 0; i < 3; ++i) explicit_step(m, dt, seconds);  // warm up
  seconds = PhaseSeconds{};
  long steps = 0;
  for (auto _ : state) {
    explicit_step(m, dt, seconds);
    ++steps;
  }
  const double point_steps = static_cast<double>(steps) * static_cast<double>(m.points.count);
  double total = 0.0;
  for (int k = 0; k < kPhaseCount; ++k) {
    state.counters[std::string("ns_") + kPhaseNames[k]] = 1e9 * seconds[k] / point_steps;
    total += seconds[k];
  }
  state.counters["ns_per_point_step"] = 1e9 * total / point_steps;
  state.counters["points"] = static_cast<double>(m.points.count);
  state.counters["neighbours"] =
      static_cast<double>(m.shape.entries()) / static_cast<double>(m.points.count);
}

}  // namespace

BENCHMARK(BM_ExplicitStep)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
