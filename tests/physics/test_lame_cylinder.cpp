// Lame's thick-walled cylinder, saturated and undrained (reference §6.6), coarse:
// input/lame_cylinder.json at h = 0.2 m (its arcs by chords about h long) and Q / G = 10^3. With
// the pressure projection the inner radial displacement is Lame's with lambda_u = lambda + Q
// within 3% (measured 1.1%), and so is the pore pressure's mean (the closed form's uniform
// suction), with a checkerboard indicator of at most 0.2 (0.18; 0.07 at the scene's h = 0.1 m);
// the point update locks (u_r(a) 5.7% short) and checkerboards (indicator 1.06, more than five
// times the projection's). make validate runs the scene's h = 0.1 m
// (validation/cases/22_lame_cylinder.sh).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "support/physics_util.hpp"
#include "support/undrained_strip.hpp"

using namespace otm;

namespace {

constexpr double kInner = 1.0, kOuter = 2.0, kShear = 1e7, kLambda = 1.5e7, kPressure = 1e4;

// Undrained u_r(a) and p - p0 of the ring (reference §6.6).
double lame_inner_displacement(double Q) {
  const double lambda_u = kLambda + Q,
               c = kPressure * kInner * kInner / (kOuter * kOuter - kInner * kInner);
  return c * (kInner / (2.0 * (lambda_u + kShear)) + kOuter * kOuter / (2.0 * kShear * kInner));
}
double lame_pressure(double Q) {
  const double lambda_u = kLambda + Q,
               c = kPressure * kInner * kInner / (kOuter * kOuter - kInner * kInner);
  return -Q * c / (lambda_u + kShear);
}

struct Ring {
  double inner_over_lame = 0.0, checkerboard = 0.0, mean_pressure_over_lame = 0.0;
};

// input/lame_cylinder.json (validation/lame_cylinder.py) at the spacing h: the arcs by chords
// about h long (a polygon whose edges are much shorter than h crowds the boundary with nodes, and
// there the explicit run grows unstable at the inner arc, with or without the projection).
nlohmann::json ring_scene(double h, double Q, const std::string& option) {
  std::ifstream in(test::source_path("input/lame_cylinder.json"));
  nlohmann::json j = nlohmann::json::parse(in, nullptr, true, true);  // with its comments
  const int inner = static_cast<int>(std::ceil(0.5 * M_PI * kInner / h));
  const int outer = static_cast<int>(std::ceil(0.5 * M_PI * kOuter / h));
  nlohmann::json vertices = nlohmann::json::array(), names = nlohmann::json::array();
  nlohmann::json boundaries = {{"bottom", {{"u_y", "fixed"}, {"w_y", "fixed"}}},
                               {"left", {{"u_x", "fixed"}, {"w_x", "fixed"}}}};
  nlohmann::json loads = nlohmann::json::array();
  vertices.push_back({kInner, 0.0});
  names.push_back("bottom");
  for (int k = 0; k <= outer; ++k) {
    const double t = 0.5 * M_PI * k / outer;
    vertices.push_back(k == outer ? nlohmann::json{0.0, kOuter}
                                  : nlohmann::json{kOuter * std::cos(t), kOuter * std::sin(t)});
    const std::string name = k < outer ? "outer_" + std::to_string(k) : "left";
    names.push_back(name);
    if (k < outer) boundaries[name] = {{"w_x", "fixed"}, {"w_y", "fixed"}};
  }
  for (int k = inner; k > 0; --k) {
    const double t = 0.5 * M_PI * k / inner, t_next = 0.5 * M_PI * (k - 1) / inner;
    vertices.push_back(k == inner ? nlohmann::json{0.0, kInner}
                                  : nlohmann::json{kInner * std::cos(t), kInner * std::sin(t)});
    const std::string name = "inner_" + std::to_string(inner - k);
    names.push_back(name);
    boundaries[name] = {{"w_x", "fixed"}, {"w_y", "fixed"}};
    // The chord from angle t to t_next; the body's outward normal points at the axis.
    const double dx = std::cos(t_next) - std::cos(t), dy = std::sin(t_next) - std::sin(t);
    const double length = std::hypot(dx, dy), nx = dy / length, ny = -dx / length;
    loads.push_back({{"boundary", name},
                     {"traction", {-kPressure * nx, -kPressure * ny}},
                     {"time_function", j["loads"][0]["time_function"]}});
  }
  j["geometry"] = {
      {"type", "polygon"}, {"spacing", h}, {"vertices", vertices}, {"edge_names", names}};
  j["boundaries"] = boundaries;
  j["loads"] = loads;
  j["water"]["bulk_modulus"] = 0.4 * Q;
  j["solver"]["pressure_smoothing"] = option;
  j["output"] = {{"vtu", false}, {"probe_every", 1000}};
  return j;
}

Ring run_ring(const std::string& option, const std::string& name) {
  const double Q = 1e3 * kShear, h = 0.2;
  const Scene scene = test::scene_from(ring_scene(h, Q, option), name);
  Ring ring;
  auto observer = [&](const Model& m) {
    if (m.state.time < scene.time.end * (1 - 1e-12)) return;
    const Nodes& n = m.state.nodes;
    double sum = 0.0;
    int count = 0;
    for (std::size_t a = 0; a < n.count; ++a) {
      const double r0 = std::hypot(n.x0[a], n.y0[a]);
      if (std::abs(r0 - kInner) > 1e-6) continue;
      sum += (n.ux[a] * n.x0[a] + n.uy[a] * n.y0[a]) / r0;
      ++count;
    }
    ring.inner_over_lame = sum / count / lame_inner_displacement(Q);
    const Points& p = m.state.points;
    double mean = 0.0;
    for (std::size_t i = 0; i < p.count; ++i)
      mean += p.pore_pressure[i] / static_cast<double>(p.count);
    ring.checkerboard = test::checkerboard_indicator(p, h);
    ring.mean_pressure_over_lame = mean / lame_pressure(Q);
  };
  const RunResult r = test::run_quiet(scene, test::temp_dir(name), observer);
  EXPECT_EQ(r.exit_code, 0) << r.message;
  return ring;
}

}  // namespace

TEST(LameCylinder, ProjectionFollowsTheUndrainedClosedForm) {
  const Ring projection = run_ring("projection", "projection");
  const Ring none = run_ring("none", "none");
  std::printf(
      "Q/G = 1e3, h = 0.2 m: u_r(a) / Lame: projection %.4f, point update %.4f; checkerboard "
      "%.4f, %.4f; mean p / closed form %.4f, %.4f\n",
      projection.inner_over_lame, none.inner_over_lame, projection.checkerboard, none.checkerboard,
      projection.mean_pressure_over_lame, none.mean_pressure_over_lame);
  EXPECT_NEAR(projection.inner_over_lame, 1.0, 0.03);
  EXPECT_NEAR(projection.mean_pressure_over_lame, 1.0, 0.03);
  EXPECT_LE(projection.checkerboard, 0.2);
  EXPECT_LT(none.inner_over_lame, 0.97);  // locked
  EXPECT_GT(none.checkerboard, 5.0 * projection.checkerboard);
}
