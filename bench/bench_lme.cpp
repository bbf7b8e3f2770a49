// LME shape functions, neighbour search and the reconnect phase (compute_shape_table).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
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
