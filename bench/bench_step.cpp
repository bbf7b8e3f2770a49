// Whole explicit step on a 2D block of 20,000 material points (gamma = 1.8, tol = 1e-6, LME
// recomputed every step): nanoseconds per point-step for the step and for each phase, on 1
// and 2 threads; and the same block dry (no "water" block: single-phase, no w work) on 1
// thread, beside the saturated one, also stepped alternately with it in one loop (robust to
// the load of a shared machine). Run with `make bench`.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <vector>

#include "../tests/support/block_scene.hpp"
#include "scene/geometry.hpp"
#include "solver/critical_dt.hpp"
#include "solver/explicit_step.hpp"

using namespace otm;

namespace {

Model block_model(bool dry = false) {
  Scene s = test::saturated_block(10.0, 10.0, 0.1);  // 100 x 100 cells, 2 points per cell
  s.has_water = !dry;
  s.soil.lame_lambda = 29e6;
  s.soil.shear_modulus = 7e6;
  s.soil.porosity = 0.42;
  s.gravity = {0.0, -9.81};
  s.lme.gamma = 1.8;
  s.lme.tolerance = 1e-6;
  BoundarySpec base;
  base.dof[kUx].kind = base.dof[kUy].kind = ComponentBC::Kind::fixed;
  if (!dry) base.dof[kWy].kind = ComponentBC::Kind::fixed;
  s.boundaries["bottom"] = base;
  LoadSpec load;
  load.boundary = "top";
  load.traction = {1e4, -5e4};
  s.loads.push_back(load);
  Model m = build_model(s, discretise(s.geometry, s.file));
  initialise(m);
  return m;
}

void run_steps(benchmark::State& state, bool dry) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Model m = block_model(dry);
  // The dry block steps with the saturated block's dt (stable: the dry critical dt is larger), so
  // that both move alike per step and the LME and neighbour work per step is comparable.
  CriticalTimeStep critical;
  const double dt =
      0.8 * (dry ? critical.estimate(block_model(false), 30) : critical.estimate(m, 30));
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

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The saturated and the dry block stepped alternately in one loop (1 thread), so that the
// load of the machine falls on both alike: the median over the steps of each one's ns per
// point-step, and their ratio.
void BM_DryVersusSaturatedStep(benchmark::State& state) {
  omp_set_num_threads(1);
  Model wet = block_model(false), dry = block_model(true);
  CriticalTimeStep critical;
  const double wet_dt = 0.8 * critical.estimate(wet, 30), dry_dt = wet_dt;  // as in run_steps
  accelerations(wet, 0.0, wet_dt);
  accelerations(dry, 0.0, dry_dt);
  PhaseSeconds seconds{};
  for (int i = 0; i < 3; ++i) {  // warm up
    explicit_step(wet, wet_dt, seconds);
    explicit_step(dry, dry_dt, seconds);
  }
  std::vector<double> wet_seconds, dry_seconds;
  for (auto _ : state) {
    const double t0 = omp_get_wtime();
    explicit_step(wet, wet_dt, seconds);
    const double t1 = omp_get_wtime();
    explicit_step(dry, dry_dt, seconds);
    const double t2 = omp_get_wtime();
    wet_seconds.push_back(t1 - t0);
    dry_seconds.push_back(t2 - t1);
  }
  const double points = static_cast<double>(wet.points.count);
  const double wet_ns = 1e9 * median(wet_seconds) / points;
  const double dry_ns = 1e9 * median(dry_seconds) / points;
  state.counters["ns_saturated"] = wet_ns;
  state.counters["ns_dry"] = dry_ns;
  state.counters["dry_over_saturated"] = dry_ns / wet_ns;
}

void BM_ExplicitStep(benchmark::State& state) {
  run_steps(state, false);
}
void BM_ExplicitStepDry(benchmark::State& state) {
  run_steps(state, true);
}

}  // namespace

BENCHMARK(BM_ExplicitStep)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK(BM_ExplicitStepDry)
    ->Arg(1)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK(BM_DryVersusSaturatedStep)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(6.0);
