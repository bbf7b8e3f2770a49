// Modified Cam-Clay through the implicit scheme (issue 26, item 4; docs/implicit.md "Modified
// Cam-Clay"): the undrained plane-strain block of support/cam_clay_block.hpp (impervious,
// K_w = 1e10 Pa, every w fixed), compressed from its top at 0.25 m/s to t = 0.475 s with
// solver.scheme = "implicit" and time.dt = 5 ms.
// - Every point ends at the critical state p'_f = p'_0 (R0/2)^Lambda, q_f = M p'_f within 0.5%
//   (R0 = 1 and 1.5), with |ln J| below 1e-4, no step retried, and the same stresses as the
//   explicit scheme on the same scene.
// - Newton with the consistent tangent (a fresh one every iteration) converges quadratically
//   to round-off on a plastic step.
// - A return map that does not converge at an iterate fails the Newton step: the scheme halves
//   dt. With max_iterations = 1 (a model setting that scenes do not expose) no dt converges and
//   the run stops at the dt floor with the existing message naming the point, having committed
//   nothing of a return that did not converge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/run.hpp"
#include "schemes/implicit/implicit_scheme.hpp"
#include "schemes/implicit/newton.hpp"
#include "step/phases.hpp"
#include "step/unstable.hpp"
#include "support/cam_clay_block.hpp"
#include "support/physics_util.hpp"

namespace otm {
namespace {

constexpr double kInitialPressure = 1e5, kLambda = 0.1, kKappa = 0.02, kM = 1.0;
constexpr double kDt = 5e-3;

nlohmann::json implicit_block(double ratio) {
  nlohmann::json j = test::cam_clay_block(ratio, 0.25, 0.475);
  j["solver"]["scheme"] = "implicit";
  j["time"]["dt"] = kDt;
  return j;
}

using test::point_stress;
using test::PointStress;

struct BlockEnd {
  std::vector<PointStress> at_middle, at_end;  // per point, at t = 0.2 s and at the end
  double largest_log_J = 0.0;
  long steps = 0;
  nlohmann::json summary;
};

BlockEnd compress(const nlohmann::json& j) {
  const Scene scene = test::scene_from(j, "cam_clay_block");
  BlockEnd end;
  const RunResult r = test::run_quiet(scene, test::temp_dir("cam_clay_block"), [&](const Model& m) {
    const Points& p = m.state.points;
    // The first state at t >= 0.2 s (the explicit step does not land on it: the two times
    // differ by less than one explicit step, a settlement of a few um).
    const bool middle = end.at_middle.empty() && m.state.time >= 0.2 - 1e-9;
    const bool last = m.state.time >= scene.time.end * (1.0 - 1e-9);
    if (!middle && !last) return;
    std::vector<PointStress>& into = middle ? end.at_middle : end.at_end;
    for (std::size_t i = 0; i < p.count; ++i) {
      into.push_back(point_stress(p, i));
      if (last) end.largest_log_J = std::max(end.largest_log_J, std::abs(std::log(p.J[i])));
    }
  });
  EXPECT_EQ(r.status, "completed") << r.message;
  end.steps = r.steps;
  end.summary = test::read_json(r.output_dir + "/summary.json");
  return end;
}

double relative(double value, double expected) {
  return value / expected - 1.0;
}

// The largest |p' / p'_f - 1| and |q / q_f - 1| over the points.
std::pair<double, double> critical_state_errors(const std::vector<PointStress>& s, double pf) {
  double p_error = 0.0, q_error = 0.0;
  for (const PointStress& e : s) {
    p_error = std::max(p_error, std::abs(relative(e.pressure, pf)));
    q_error = std::max(q_error, std::abs(relative(e.q, kM * pf)));
  }
  return {p_error, q_error};
}

// The largest difference of p' and q between two runs, relative to p'_0.
double largest_difference(const std::vector<PointStress>& a, const std::vector<PointStress>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    d = std::max({d, std::abs(a[i].pressure - b[i].pressure), std::abs(a[i].q - b[i].q)});
  return d / kInitialPressure;
}

}  // namespace

TEST(CamClayImplicit, UndrainedBlockEndsAtTheCriticalStateAsTheExplicitScheme) {
  const double Lambda = 1.0 - kKappa / kLambda;
  for (const double ratio : {1.0, 1.5}) {
    SCOPED_TRACE("R0 = " + std::to_string(ratio));
    const BlockEnd e = compress(implicit_block(ratio));
    const double pf = kInitialPressure * std::pow(ratio / 2.0, Lambda);
    const auto [p_error, q_error] = critical_state_errors(e.at_end, pf);
    const nlohmann::json& newton = e.summary["newton"];
    const long steps = e.steps;
    std::printf(
        "R0 = %g, implicit, dt = %g s: %ld steps, %ld Newton iterations (%.2f per step), %ld "
        "fresh tangents, %ld retried steps, steps by iterations %s; p'_f = q_f = %.2f Pa: "
        "largest |error| %.2e (p'), %.2e (q); max |ln J| %.2e\n",
        ratio, kDt, steps, newton["iterations"].get<long>(),
        newton["iterations"].get<double>() / static_cast<double>(steps),
        newton["fresh_tangents"].get<long>(), newton["retried_steps"].get<long>(),
        newton["steps_by_iterations"].dump().c_str(), pf, p_error, q_error, e.largest_log_J);
    EXPECT_LT(p_error, 5e-3);
    EXPECT_LT(q_error, 5e-3);
    EXPECT_LT(e.largest_log_J, 1e-4);
    EXPECT_EQ(newton["retried_steps"].get<long>(), 0);
    // The explicit scheme on the same scene: the same stresses mid-path and at the end.
    nlohmann::json explicit_scene = implicit_block(ratio);
    explicit_scene["solver"].erase("scheme");
    explicit_scene["time"].erase("dt");
    const BlockEnd x = compress(explicit_scene);
    const double middle = largest_difference(e.at_middle, x.at_middle);
    const double last = largest_difference(e.at_end, x.at_end);
    std::printf(
        "  explicit (%ld steps): largest |implicit - explicit| of p' and q / p'_0 = %.2e at t = "
        "0.2 s, %.2e at the end\n",
        x.steps, middle, last);
    EXPECT_LT(middle, 5e-3);
    EXPECT_LT(last, 5e-3);
  }
}

// A plastic step mid-path (t = 0.2 s, R0 = 1: every point yielding), solved with a fresh
// tangent every iteration (reuse_ratio 0): quadratic to round-off. With Q = 2.5e10 Pa the
// pore pressure's round-off, Q times that of ln J_d, holds the residual at about 1e-7 N
// (2.5e-13 of the force scale), which the second iteration reaches.
TEST(CamClayImplicit, NewtonConvergesQuadraticallyOnAPlasticStep) {
  const Scene scene = test::scene_from(implicit_block(1.0), "cam_clay_block");
  Model m = prepare_model(scene);
  initialise(m);
  ImplicitScheme scheme(scene, false);
  scheme.start(m);
  PhaseSeconds seconds{};
  while (m.state.time < 0.2 - 1e-9) scheme.advance(m, seconds);
  const int per = dofs_per_node(m.settings);
  const std::vector<char> prescribed = prescribed_dofs(m.boundaries, m.state.nodes.count, per);
  const Nodes& n = m.state.nodes;
  const std::array<const Array*, 4> v = {&n.vx, &n.vy, &n.wvx, &n.wvy};
  const std::array<const Array*, 4> acc = {&n.ax, &n.ay, &n.wax, &n.way};
  const double t = m.state.time, beta = scene.solver.newmark_beta;
  Eigen::VectorXd x(per * static_cast<Eigen::Index>(n.count));
  for (std::size_t a = 0; a < n.count; ++a)
    for (int d = 0; d < per; ++d) {
      const Eigen::Index i = per * static_cast<Eigen::Index>(a) + d;
      x[i] = prescribed[static_cast<std::size_t>(i)]
                 ? 0.5 * kDt *
                       (m.boundaries.prescribed_velocity(d, a, t) +
                        m.boundaries.prescribed_velocity(d, a, t + kDt))
                 : kDt * (*v[d])[a] + kDt * kDt * (0.5 - beta) * (*acc[d])[a];
    }
  const FrozenStep step{m.state, m.settings, m.boundaries, kDt, {scene.solver.newmark_gamma, beta}};
  NewtonSettings settings;  // reuse_ratio 0: a fresh tangent every iteration
  settings.residual_tolerance = 1e-13;
  settings.increment_tolerance = 1e-16;
  NewtonWorkspace workspace;
  const auto solver = make_umfpack_solver();
  const NewtonReport r = solve_frozen_step(step, prescribed, x, *solver, settings, workspace);
  ASSERT_TRUE(r.converged) << r.failure;
  const auto& norms = r.residual_norms;
  long plastic = 0;
  for (const StateReturn& e : r.returns) plastic += e.mode != ReturnMode::elastic;
  std::printf("  t = %.3f s, %ld of %zu points plastic, force scale %.3e N\n", t, plastic,
              r.returns.size(), r.force_scale);
  std::size_t settled = 0;
  for (std::size_t k = 0; k < norms.size(); ++k) {
    std::printf(
        "  iteration %zu: |R| = %.3e N%s\n", k, norms[k],
        k == 0
            ? ""
            : (", " + std::to_string(r.branch_changes[k - 1]) + " points change branch").c_str());
    if (k > 0 && r.branch_changes[k - 1] > 0) settled = k;
  }
  EXPECT_EQ(plastic, static_cast<long>(r.returns.size()));
  EXPECT_EQ(settled, 0u);  // no point changes branch
  // Two iterations reach round-off (below 1e-12 of the force scale; a third gains less than a
  // decade), and the second reduction is far better than the first: a linear rate (a
  // tangent that is not the residual's) would repeat it.
  ASSERT_GE(norms.size(), 3u);
  EXPECT_LE(r.iterations, 3);
  EXPECT_LT(norms[1], 1e-4 * norms[0]);
  EXPECT_LT(norms[2], 1e-12 * r.force_scale);
  EXPECT_LT(norms[2] / norms[1], 1e-2 * norms[1] / norms[0]);
  std::printf(
      "  reductions %.2e, %.2e; |R_2| / |R_1|^2 = %.2e against |R_1| / |R_0|^2 = %.2e 1/N\n",
      norms[1] / norms[0], norms[2] / norms[1], norms[2] / (norms[1] * norms[1]),
      norms[1] / (norms[0] * norms[0]));
}

// max_iterations = 1: no return from beyond the yield surface converges in one update, at any
// dt (the return's iterations do not fall with the strain increment). R0 = 1.5: the block is
// elastic for its first 10 steps; the first plastic step is tried at dt, dt/2 and dt/4 (the
// floor 0.25 of time.dt), and so is the next, which stops the run with the existing message,
// whose Newton failure names the point.
TEST(CamClayImplicit, ReturnMapThatDoesNotConvergeHalvesDtDownToTheFloor) {
  nlohmann::json j = implicit_block(1.5);
  j["solver"]["dt_floor_fraction"] = 0.25;
  const Scene scene = test::scene_from(j, "cam_clay_block");
  Model m = prepare_model(scene);
  initialise(m);
  std::get<ModifiedCamClay>(m.settings.material).max_iterations = 1;
  ImplicitScheme scheme(scene, false);
  scheme.start(m);
  PhaseSeconds seconds{};
  long steps = 0;
  try {
    for (; steps < 100; ++steps) scheme.advance(m, seconds);
    FAIL() << "no Unstable";
  } catch (const Unstable& e) {
    const std::string message = e.what();
    std::printf("  after %ld steps: %s\n", steps, message.c_str());
    EXPECT_NE(message.find("Newton did not converge (the return map of material point "),
              std::string::npos)
        << message;
    EXPECT_NE(message.find(" did not converge at iteration "), std::string::npos) << message;
    EXPECT_NE(message.find(", dt = 0.00125 s, "), std::string::npos) << message;
    EXPECT_NE(message.find("and dt is at its floor, solver.dt_floor_fraction = 0.25"),
              std::string::npos)
        << message;
  }
  EXPECT_GT(steps, 0);  // the elastic start converged
  EXPECT_EQ(m.state.step, steps);
  // Nothing from a return that did not converge was committed: every point is elastic.
  for (const std::int8_t mode : m.state.points.return_mode)
    EXPECT_EQ(mode, static_cast<std::int8_t>(ReturnMode::elastic));
  nlohmann::ordered_json summary;
  scheme.summarise(summary);
  EXPECT_GE(summary["newton"]["retried_steps"].get<long>(), 2);
}

}  // namespace otm
