// Modified Cam-Clay in a run (issue 26, stage 2a; reference §7.3 item 2): the undrained
// plane-strain block of support/cam_clay_block.hpp, impervious with K_w = 1e10 Pa, compressed
// from its top until every point is at the critical state, p'_f = p'_0 (R0/2)^Lambda and
// q_f = M p'_f. With a softer fluid J drifts from 1 and p'_f with it, by about -ln J / lambda*.
// A point whose return map does not converge stops the effective-stress phase, naming it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/energy.hpp"
#include "app/run.hpp"
#include "step/phases.hpp"
#include "step/return_map_failure.hpp"
#include "support/cam_clay_block.hpp"
#include "support/physics_util.hpp"

using namespace otm;

namespace {

constexpr double kInitialPressure = 1e5, kLambda = 0.1, kKappa = 0.02, kM = 1.0;

using test::point_stress;
using test::PointStress;

struct BlockEnd {
  double smallest_pressure = 1e300, largest_pressure = 0.0;
  double smallest_q = 1e300, largest_q = 0.0;
  double mean_log_J = 0.0, largest_log_J = 0.0;     // over the points: ln J and max |ln J|
  double kinetic = 0.0, plastic_dissipation = 0.0;  // [J/m]
  double settlement = 0.0;                          // of the top [m]
  long steps = 0;
};

// The block compressed at 0.25 m/s to t = 0.475 s: a settlement of 0.1125 m, axial log strain
// 0.119, where the isochoric element reaches p'_f within 2e-4 (R0 = 1).
BlockEnd compress(double ratio, double water_bulk) {
  nlohmann::json j = test::cam_clay_block(ratio, 0.25, 0.475);
  j["water"]["bulk_modulus"] = water_bulk;
  const Scene scene = test::scene_from(j, "cam_clay_block");
  BlockEnd end;
  const RunResult r = test::run_quiet(scene, test::temp_dir("cam_clay_block"), [&](const Model& m) {
    if (m.state.time < scene.time.end * (1.0 - 1e-9)) return;
    const Points& p = m.state.points;
    for (std::size_t i = 0; i < p.count; ++i) {
      const PointStress s = point_stress(p, i);
      end.smallest_pressure = std::min(end.smallest_pressure, s.pressure);
      end.largest_pressure = std::max(end.largest_pressure, s.pressure);
      end.smallest_q = std::min(end.smallest_q, s.q);
      end.largest_q = std::max(end.largest_q, s.q);
      end.mean_log_J += std::log(p.J[i]) / static_cast<double>(p.count);
      end.largest_log_J = std::max(end.largest_log_J, std::abs(std::log(p.J[i])));
    }
    end.kinetic = kinetic_energy(m);
    double top = 0.0;
    for (std::size_t a = 0; a < m.state.nodes.count; ++a) top = std::min(top, m.state.nodes.uy[a]);
    end.settlement = -top;
    end.steps = m.state.step;
  });
  EXPECT_EQ(r.status, "completed") << r.message;
  const nlohmann::json summary = test::read_json(r.output_dir + "/summary.json");
  end.plastic_dissipation = summary["energy"]["plastic_dissipation"].get<double>();
  return end;
}

double relative(double value, double expected) {
  return value / expected - 1.0;
}

}  // namespace

TEST(CamClayBlock, UndrainedCompressionEndsAtTheCriticalState) {
  const double Lambda = 1.0 - kKappa / kLambda;
  for (const double ratio : {1.0, 1.5}) {
    SCOPED_TRACE("R0 = " + std::to_string(ratio));
    const BlockEnd e = compress(ratio, 1e10);
    const double pf = kInitialPressure * std::pow(ratio / 2.0, Lambda), qf = kM * pf;
    const double p_error = std::max(std::abs(relative(e.smallest_pressure, pf)),
                                    std::abs(relative(e.largest_pressure, pf)));
    const double q_error =
        std::max(std::abs(relative(e.smallest_q, qf)), std::abs(relative(e.largest_q, qf)));
    std::printf(
        "R0 = %g, K_w = 1e10 Pa: settlement %.4f m in %ld steps; p' in [%.2f, %.2f] Pa, q in "
        "[%.2f, %.2f] Pa against p'_f = q_f = %.2f Pa: largest |error| %.2e (p'), %.2e (q); max "
        "|ln J| %.2e; kinetic energy %.3g J/m against a plastic dissipation %.4g J/m\n",
        ratio, e.settlement, e.steps, e.smallest_pressure, e.largest_pressure, e.smallest_q,
        e.largest_q, pf, p_error, q_error, e.largest_log_J, e.kinetic, e.plastic_dissipation);
    EXPECT_LT(p_error, 5e-3);
    EXPECT_LT(q_error, 5e-3);
    EXPECT_LT(e.largest_log_J, 1e-4);
    // Quasi-static: the kinetic energy at the end is that of the imposed motion itself
    // (measured 44.7 J/m, 0.5% of the plastic dissipation of 8209 J/m for R0 = 1).
    EXPECT_LT(e.kinetic, 1e-2 * e.plastic_dissipation);
  }
}

// With K_w = 1e7 Pa (Q = 2.5e7 Pa) the excess pore pressure compresses the block: on the
// critical state line p' = p'_c / 2 and p'_c hardens with the plastic volume change, so
// ln(p'/p'_f) = -ln J / (lambda* - kappa*) with ln J = d eps^e_v + d eps^p_v and
// d eps^e_v = -kappa* ln(p'/p'_f): ln(p'/p'_f) = -ln J / lambda*.
TEST(CamClayBlock, SofterFluidShiftsTheCriticalStateByLnJOverLambda) {
  const BlockEnd e = compress(1.0, 1e7);
  const double pf = kInitialPressure * std::pow(0.5, 1.0 - kKappa / kLambda);
  const double pressure = 0.5 * (e.smallest_pressure + e.largest_pressure);
  const double predicted = -e.mean_log_J / kLambda;
  std::printf(
      "K_w = 1e7 Pa: mean ln J %.3e, p' in [%.2f, %.2f] Pa: ln(p'/p'_f) = %.3e against -ln J / "
      "lambda* = %.3e\n",
      e.mean_log_J, e.smallest_pressure, e.largest_pressure, std::log(pressure / pf), predicted);
  EXPECT_LT(e.mean_log_J, -1e-3);
  EXPECT_NEAR(std::log(pressure / pf), predicted, 0.05 * std::abs(predicted));
}

// The effective-stress phase on a Points state whose return map cannot converge (the iteration
// limit lowered to 1, which scenes do not expose, and a plastic trial at one point): it throws
// ReturnMapFailure, an Unstable (exit 3), naming that point, and leaves its state unchanged.
TEST(CamClayBlock, ReturnMapThatDoesNotConvergeStopsThePhaseNamingThePoint) {
  static_assert(std::is_base_of_v<Unstable, ReturnMapFailure>);
  Model m = prepare_model(test::scene_from(test::cam_clay_block(1.0, 0.25, 0.475), "block"));
  initialise(m);
  std::get<ModifiedCamClay>(m.settings.material).max_iterations = 1;
  Points& p = m.state.points;
  const std::size_t k = p.count / 2;
  const double before_b = p.be_xx[k], before_pc = p.preconsolidation[k];
  p.dFxx[k] = std::exp(-0.3);
  p.dFyy[k] = std::exp(0.3);
  try {
    effective_stress(p, m.settings, m.caches, m.scratch);
    FAIL() << "expected a ReturnMapFailure";
  } catch (const ReturnMapFailure& e) {
    EXPECT_EQ(e.point, k);
    const std::string message = e.what();
    EXPECT_NE(message.find("the return map of " + point_label(p, k) + " did not converge"),
              std::string::npos)
        << message;
  }
  EXPECT_EQ(p.be_xx[k], before_b);
  EXPECT_EQ(p.preconsolidation[k], before_pc);
  // With the default limit the same step converges.
  std::get<ModifiedCamClay>(m.settings.material).max_iterations = ModifiedCamClay{}.max_iterations;
  EXPECT_NO_THROW(effective_stress(p, m.settings, m.caches, m.scratch));
  EXPECT_GT(p.preconsolidation[k], before_pc);
}
