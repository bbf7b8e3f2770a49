// Terzaghi consolidation (reference validation.md §1), input/terzaghi.json at its 40 nodes over
// H but two cells wide (make validate runs the four-cell-wide scene):
// isochrones at T_v = 0.1, 0.2, 0.5, 1 within 0.03 p0 and the degree of consolidation within
// 0.02, against the series solution with the time origin shifted by t_r / 2.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/mixture.hpp"
#include "physics_util.hpp"

using namespace otm;

namespace {

constexpr double kPi = 3.14159265358979323846;

double terzaghi_pressure(double zeta, double Tv) {  // p / p0, zeta = z / H from the drained top
  double sum = 0.0;
  for (int m = 0; m < 2000; ++m) {
    const double M = (2 * m + 1) * kPi / 2;
    const double term = 2.0 / M * std::sin(M * zeta) * std::exp(-M * M * Tv);
    sum += term;
    if (M * M * Tv > 40) break;
  }
  return sum;
}

double terzaghi_degree(double Tv) {
  double sum = 0.0;
  for (int m = 0; m < 2000; ++m) {
    const double M = (2 * m + 1) * kPi / 2;
    sum += 2.0 / (M * M) * std::exp(-M * M * Tv);
    if (M * M * Tv > 40) break;
  }
  return 1.0 - sum;
}

}  // namespace

TEST(Terzaghi, SeriesMatchesReferenceTable) {
  EXPECT_NEAR(terzaghi_pressure(0.5, 0.1), 0.735651, 1e-6);
  EXPECT_NEAR(terzaghi_pressure(1.0, 0.5), 0.370777, 1e-6);
  EXPECT_NEAR(terzaghi_degree(0.2), 0.504088, 1e-6);
}

TEST(Terzaghi, CoarseColumnMatchesSeries) {
  const Scene scene = load_scene(test::source_path("input/terzaghi.json"),
                                 {"geometry.width=0.05", "output.vtu=false", "time.end=8.1"});
  const Derived d = derive(scene);
  const double H = scene.geometry.height, q = 1e4;
  const double p0 = q * d.storage_modulus / d.undrained_modulus;
  const double s0 = q * H / d.undrained_modulus, s_inf = q * H / d.constrained_modulus;
  const double ramp = scene.loads.at(0).time_function.duration;
  const std::vector<double> Tv = {0.1, 0.2, 0.5, 1.0};
  std::vector<double> pressure_error(Tv.size(), -1.0), degree_error(Tv.size(), -1.0);
  std::size_t next = 0;
  auto observer = [&](const Model& m) {
    if (next >= Tv.size()) return;
    const double t_target = ramp / 2 + Tv[next] * H * H / d.consolidation_coefficient;
    if (m.time < t_target) return;
    const double T = (m.time - ramp / 2) * d.consolidation_coefficient / (H * H);
    double worst = 0.0;
    for (std::size_t p = 0; p < m.points.count; ++p) {
      const double zeta = (H - m.points.y0[p]) / H;
      worst =
          std::max(worst, std::abs(m.points.pore_pressure[p] / p0 - terzaghi_pressure(zeta, T)));
    }
    double settlement = 0.0;  // mean top displacement
    int top = 0;
    for (std::size_t a = 0; a < m.nodes.count; ++a) {
      if (m.nodes.y0[a] > H - 1e-9) settlement -= m.nodes.uy[a], ++top;
    }
    settlement /= top;
    pressure_error[next] = worst;
    degree_error[next] = std::abs((settlement - s0) / (s_inf - s0) - terzaghi_degree(T));
    ++next;
  };
  double base_reaction = 0.0;
  auto sample = [&](const Model& m) {
    observer(m);
    base_reaction = 0.0;
    for (std::size_t a = 0; a < m.nodes.count; ++a) {
      if (m.nodes.y0[a] < 1e-9) base_reaction += m.nodes.reaction[kUy][a];
    }
  };
  const RunResult r = test::run_quiet(scene, test::temp_dir("terzaghi"), sample);
  ASSERT_EQ(r.exit_code, 0) << r.message;
  // Consolidated: the fixed base carries the whole load q times the column width.
  EXPECT_NEAR(base_reaction, q * scene.geometry.width, 0.01 * q * scene.geometry.width);
  ASSERT_EQ(next, Tv.size());
  for (std::size_t i = 0; i < Tv.size(); ++i) {
    EXPECT_LE(pressure_error[i], 0.03) << "T_v = " << Tv[i];
    EXPECT_LE(degree_error[i], 0.02) << "T_v = " << Tv[i];
    std::printf("Terzaghi T_v = %.1f: max |p - p_ref| / p0 = %.4f, |U - U_ref| = %.4f\n", Tv[i],
                pressure_error[i], degree_error[i]);
  }
}
