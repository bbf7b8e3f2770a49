// LME shape functions, neighbour search and the reconnect phase (compute_shape_table).
#include <benchmark/benchmark.h>
#include <omp.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/lme.hpp"

namespace {

using otm::LmeSettings;
using otm::NeighbourSearch;

LmeSettings typical_settings() {
  LmeSettings s;
  s.gamma = 1.8;
  s.tolerance = 1e-6;
  s.spacing = 1.0;
  return s;
}

// Unit-grid nodes within the support radius of an interior point (~24 for gamma = 1.8).
struct Neighbourhood {
  std::vector<double> x, y;
  double px = 4.3, py = 5.7;
  explicit Neighbourhood(double radius) {
    for (int j = 0; j <= 10; ++j) {
      for (int i = 0; i <= 10; ++i) {
        if (std::hypot(i - px, j - py) <= radius) {
          x.push_back(i);
          y.push_back(j);
        }
      }
    }
  }
  int count() const { return static_cast<int>(x.size()); }
};

void BM_LmeShapeFunctionsCold(benchmark::State& state) {
  const LmeSettings settings = typical_settings();
  const Neighbourhood nb(settings.support_radius());
  std::vector<double> N(nb.x.size()), dNdx(nb.x.size()), dNdy(nb.x.size());
  int iterations = 0;
  for (auto _ : state) {
    double lambda[2] = {0.0, 0.0};
    iterations = otm::lme_shape_functions(nb.px, nb.py, nb.x.data(), nb.y.data(), nb.count(),
                                          settings, lambda, N.data(), dNdx.data(), dNdy.data());
    benchmark::DoNotOptimize(N.data());
    benchmark::ClobberMemory();
  }
  state.counters["neighbours"] = nb.count();
  state.counters["newton_iterations"] = iterations;
}
BENCHMARK(BM_LmeShapeFunctionsCold);

// Warm start from the multiplier of a point 1e-3 h away, as between two explicit steps.
void BM_LmeShapeFunctionsWarm(benchmark::State& state) {
  const LmeSettings settings = typical_settings();
  const Neighbourhood nb(settings.support_radius());
  std::vector<double> N(nb.x.size()), dNdx(nb.x.size()), dNdy(nb.x.size());
  double previous[2] = {0.0, 0.0};
  otm::lme_shape_functions(nb.px - 1e-3, nb.py + 1e-3, nb.x.data(), nb.y.data(), nb.count(),
                           settings, previous, N.data(), dNdx.data(), dNdy.data());
  int iterations = 0;
  for (auto _ : state) {
    double lambda[2] = {previous[0], previous[1]};
    iterations = otm::lme_shape_functions(nb.px, nb.py, nb.x.data(), nb.y.data(), nb.count(),
                                          settings, lambda, N.data(), dNdx.data(), dNdy.data());
    benchmark::DoNotOptimize(N.data());
    benchmark::ClobberMemory();
  }
  state.counters["neighbours"] = nb.count();
  state.counters["newton_iterations"] = iterations;
}
BENCHMARK(BM_LmeShapeFunctionsWarm);

// Nodes on a unit grid, cells x cells, and the material points at the barycentres of two
// triangles per cell.
struct Block {
  otm::Nodes nodes;
  otm::Points points;
  explicit Block(int cells) {
    const int n = cells + 1;
    nodes.resize(static_cast<std::size_t>(n * n));
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        nodes.x[static_cast<std::size_t>(j * n + i)] = i;
        nodes.y[static_cast<std::size_t>(j * n + i)] = j;
      }
    }
    points.resize(static_cast<std::size_t>(2 * cells * cells));
    std::size_t p = 0;
    for (int j = 0; j < cells; ++j) {
      for (int i = 0; i < cells; ++i) {
        points.x[p] = i + 2.0 / 3.0;
        points.y[p++] = j + 1.0 / 3.0;
        points.x[p] = i + 1.0 / 3.0;
        points.y[p++] = j + 2.0 / 3.0;
      }
    }
  }
};

void BM_NeighbourQuery(benchmark::State& state) {
  const auto method = static_cast<NeighbourSearch::Method>(state.range(0));
  const LmeSettings settings = typical_settings();
  const double radius = settings.support_radius();
  const Block block(150);
  NeighbourSearch search(method, radius, 0.1 * radius);
  search.update(block.nodes.x, block.nodes.y);
  std::vector<int> out;
  std::size_t p = 0, found = 0;
  for (auto _ : state) {
    search.query(block.points.x[p], block.points.y[p], out);
    found += out.size();
    benchmark::DoNotOptimize(out.data());
    p = (p + 7919) % block.points.count;  // hop around the block
  }
  state.SetLabel(method == NeighbourSearch::Method::cell_list ? "cell list" : "kd-tree");
  state.counters["neighbours"] =
      static_cast<double>(found) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_NeighbourQuery)
    ->Arg(static_cast<int>(NeighbourSearch::Method::cell_list))
    ->Arg(static_cast<int>(NeighbourSearch::Method::kd_tree));

// The reconnect phase on a 100 x 100 cell block (20,000 points). Arg 0: points move by
// +-1e-3 h every step (warm-started Newton, the normal case); arg 1: cold start every step.
// Threads from OMP_NUM_THREADS; the time is wall-clock; time_per_point is wall time / points.
void BM_ComputeShapeTable(benchmark::State& state) {
  const bool cold = state.range(0) == 1;
  const LmeSettings settings = typical_settings();
  const double radius = settings.support_radius();
  Block block(100);
  NeighbourSearch search(NeighbourSearch::Method::cell_list, radius, 0.1 * radius);
  otm::ShapeTable table;
  otm::compute_shape_table(block.points, block.nodes, search, settings, table);
  double shift = 1e-3;
  for (auto _ : state) {
    for (std::size_t p = 0; p < block.points.count; ++p) block.points.x[p] += shift;
    shift = -shift;
    if (cold) {
      std::fill(block.points.lambda_x.begin(), block.points.lambda_x.end(), 0.0);
      std::fill(block.points.lambda_y.begin(), block.points.lambda_y.end(), 0.0);
    }
    otm::compute_shape_table(block.points, block.nodes, search, settings, table);
    benchmark::DoNotOptimize(table.N.data());
  }
  const double points = static_cast<double>(block.points.count);
  state.SetLabel(cold ? "cold start" : "warm start");
  state.counters["points"] = points;
  state.counters["threads"] = omp_get_max_threads();
  state.counters["entries_per_point"] = static_cast<double>(table.entries()) / points;
  state.counters["time_per_point"] = benchmark::Counter(
      points, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ComputeShapeTable)->Arg(0)->Arg(1)->UseRealTime()->Unit(benchmark::kMillisecond);

// CPU time of the calling thread [s] (on 1 thread robust to the load of a shared machine).
double thread_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One case of BM_ComputeShapeTableByMetric, built once and kept (so that many short interleaved
// repetitions cost no set-up each): the block with nodes and points sheared to x = F X,
// F = [[1, gamma_xy], [0, 1]], and the points' metric B = beta (F F^T)^-1 (read only for the
// deformation and the elastic metric: they differ only in how phases 3 and 7 of the step update B;
// compute_shape_table reads B alone).
struct MetricCase {
  LmeSettings settings = typical_settings();
  Block block{100};
  NeighbourSearch search{NeighbourSearch::Method::cell_list, settings.support_radius(),
                         0.1 * settings.support_radius()};
  otm::ShapeTable table;
  double shift = 1e-3;

  // One reconnect after moving the points by +-1e-3 h (warm start): its thread CPU time [s].
  double reconnect() {
    otm::Points& points = block.points;
    for (std::size_t p = 0; p < points.count; ++p) points.x[p] += shift;
    shift = -shift;
    const double start = thread_seconds();
    otm::compute_shape_table(points, block.nodes, search, settings, table);
    const double seconds = thread_seconds() - start;
    benchmark::DoNotOptimize(table.N.data());
    return seconds;
  }
};

MetricCase& metric_case(long metric, long gamma_xy) {
  static std::map<std::pair<long, long>, std::unique_ptr<MetricCase>> cases;
  std::unique_ptr<MetricCase>& c = cases[{metric, gamma_xy}];
  if (!c) {
    c = std::make_unique<MetricCase>();
    c->settings.metric = static_cast<otm::LmeMetric>(metric);
    const double g = static_cast<double>(gamma_xy);
    otm::Nodes& nodes = c->block.nodes;
    otm::Points& points = c->block.points;
    for (std::size_t a = 0; a < nodes.count; ++a) nodes.x[a] += g * nodes.y[a];
    for (std::size_t p = 0; p < points.count; ++p) points.x[p] += g * points.y[p];
    const otm::Metric B =
        otm::metric_of_stretch(c->settings.beta(), 1.0 + g * g, g, 1.0, 1.0, 0.0, 1.0);
    points.metric_xx.assign(points.count, B.xx);
    points.metric_xy.assign(points.count, B.xy);
    points.metric_yy.assign(points.count, B.yy);
    otm::compute_shape_table(points, nodes, c->search, c->settings, c->table);
  }
  return *c;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The reconnect phase alone on the 100 x 100 cell block (1 thread, warm start as arg 0 above)
// with the LME metric arg 0 (otm::LmeMetric: 0 isotropic, 1 deformation, 2 elastic), undeformed
// or sheared to gamma_xy = arg 1: ns_cpu_per_point, the median over the calls of the thread CPU
// time of compute_shape_table per point. The deformation and elastic cases reconnect the
// isotropic case of the same gamma_xy alternately with their own (cpu_over_isotropic: the ratio
// within the repetition).
void BM_ComputeShapeTableByMetric(benchmark::State& state) {
  omp_set_num_threads(1);
  MetricCase& c = metric_case(state.range(0), state.range(1));
  MetricCase* reference = state.range(0) == 0 ? nullptr : &metric_case(0, state.range(1));
  std::vector<double> seconds, reference_seconds;
  for (auto _ : state) {
    seconds.push_back(c.reconnect());
    if (reference) reference_seconds.push_back(reference->reconnect());
  }
  if (seconds.empty()) return;
  const double points = static_cast<double>(c.block.points.count);
  const char* names[] = {"isotropic", "deformation", "elastic"};
  state.SetLabel(std::string(names[state.range(0)]) + ", gamma_xy " +
                 std::to_string(state.range(1)));
  state.counters["entries_per_point"] = static_cast<double>(c.table.entries()) / points;
  state.counters["ns_cpu_per_point"] = 1e9 * median(seconds) / points;
  if (reference) state.counters["cpu_over_isotropic"] = median(seconds) / median(reference_seconds);
}
BENCHMARK(BM_ComputeShapeTableByMetric)
    ->ArgsProduct({{0, 1, 2}, {0, 1, 2}})
    ->ArgNames({"metric", "gamma_xy"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.05)
    ->Repetitions(15);

// The serial transpose of the same table, for comparison with the whole phase.
void BM_ShapeTableTranspose(benchmark::State& state) {
  const LmeSettings settings = typical_settings();
  const double radius = settings.support_radius();
  Block block(100);
  NeighbourSearch search(NeighbourSearch::Method::cell_list, radius, 0.1 * radius);
  otm::ShapeTable table;
  otm::compute_shape_table(block.points, block.nodes, search, settings, table);
  for (auto _ : state) {
    table.build_transpose(block.nodes.count);
    benchmark::DoNotOptimize(table.node_entry.data());
  }
  const double points = static_cast<double>(block.points.count);
  state.counters["time_per_point"] = benchmark::Counter(
      points, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ShapeTableTranspose)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
