// initial.effective_stress (scene/read_initial_state.cpp, step/model.cpp): a uniform initial
// effective stress held by every point's elastic state b^e. The weightless impervious block of
// support/prestressed_block.hpp: balanced by its tractions and integrated consistently it stays
// at rest with its stress; under point integration its corner residuals move it a little; with
// its right side free it moves at once; a start outside the Drucker-Prager cone is bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/run.hpp"
#include "step/phases.hpp"
#include "support/physics_util.hpp"
#include "support/prestressed_block.hpp"

using namespace otm;

namespace {

struct Rest {
  double largest_displacement = 0.0;     // over the nodes at the end [m]
  double largest_stress_change = 0.0;    // max |sigma' - sigma'_0| over points and components [Pa]
  double largest_pressure_change = 0.0;  // max |p - p0| [Pa]
};

Rest run_block(bool balanced, const std::string& integration) {
  const Scene scene = test::scene_from(test::prestressed_block(balanced, integration), "block");
  Rest rest;
  const RunResult r =
      test::run_quiet(scene, test::temp_dir("prestressed_block"), [&](const Model& m) {
        if (m.state.time < scene.time.end * (1.0 - 1e-9)) return;
        const Nodes& n = m.state.nodes;
        for (std::size_t a = 0; a < n.count; ++a)
          rest.largest_displacement =
              std::max(rest.largest_displacement, std::hypot(n.ux[a], n.uy[a]));
        const Points& p = m.state.points;
        for (std::size_t i = 0; i < p.count; ++i) {
          rest.largest_stress_change =
              std::max({rest.largest_stress_change, std::abs(p.sxx[i] + 1e5),
                        std::abs(p.syy[i] + 2e5), std::abs(p.szz[i] + 1e5), std::abs(p.sxy[i])});
          rest.largest_pressure_change =
              std::max(rest.largest_pressure_change, std::abs(p.pore_pressure[i] - 5e4));
        }
      });
  EXPECT_EQ(r.status, "completed") << r.message;
  return rest;
}

}  // namespace

TEST(InitialEffectiveStress, BalancedBlockStaysAtRest) {
  const Rest balanced = run_block(true, "consistent");
  const Rest point = run_block(true, "point");
  const Rest unbalanced = run_block(false, "consistent");
  std::printf(
      "after 0.02 s: largest |u| [m], |sigma' - sigma'_0| [Pa], |p - p0| [Pa]: balanced, "
      "consistent %.3g, %.3g, %.3g; balanced, point integration %.3g, %.3g, %.3g; right "
      "side free %.3g, %.3g, %.3g\n",
      balanced.largest_displacement, balanced.largest_stress_change,
      balanced.largest_pressure_change, point.largest_displacement, point.largest_stress_change,
      point.largest_pressure_change, unbalanced.largest_displacement,
      unbalanced.largest_stress_change, unbalanced.largest_pressure_change);
  // Measured: 7.6e-9 m, 0.13 Pa and 1.1 Pa.
  EXPECT_LT(balanced.largest_displacement, 1e-7);
  EXPECT_LT(balanced.largest_stress_change, 2.0);
  EXPECT_LT(balanced.largest_pressure_change, 20.0);
  // Point integration leaves nodal residuals at the corners (check reports them), which move
  // the block (measured: 0.14 mm, and 52 kPa of pore pressure through the stiff fluid).
  EXPECT_GT(point.largest_displacement, 1e3 * balanced.largest_displacement);
  EXPECT_GT(unbalanced.largest_displacement, 1e6 * balanced.largest_displacement);
  EXPECT_GT(unbalanced.largest_stress_change, 0.1 * 1e5);
}

TEST(InitialEffectiveStress, StartOutsideTheConeIsBadInput) {
  nlohmann::json j = test::prestressed_block(true);
  j["initial"]["effective_stress"] = {-1e5, -6e5, -1e5};
  try {
    prepare_model(test::scene_from(j, "block"));
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("block.json: initial.effective_stress: [-100000, -600000, -100000] "
                            "lies outside the yield surface",
                            0),
              0u)
        << message;
    EXPECT_NE(message.find("allowed a stress on or inside the Drucker-Prager cone"),
              std::string::npos)
        << message;
  }
}

// The points start with the stress (before any step), and the elastic metric's reference is
// their elastic state, so the metric starts isotropic, as after the geostatic reset.
TEST(InitialEffectiveStress, PointsStartWithItAndTheElasticMetricFollows) {
  Model m = prepare_model(test::scene_from(test::prestressed_block(true), "block"));
  initialise(m);
  const Points& p = m.state.points;
  for (std::size_t i = 0; i < p.count; ++i) {
    EXPECT_NEAR(p.sxx[i], -1e5, 1e-6);
    EXPECT_NEAR(p.syy[i], -2e5, 1e-6);
    EXPECT_NEAR(p.szz[i], -1e5, 1e-6);
    EXPECT_NEAR(p.reference_stretch_xx[i], std::sqrt(p.be_xx[i]), 1e-14);
    EXPECT_NEAR(p.reference_stretch_yy[i], std::sqrt(p.be_yy[i]), 1e-14);
    EXPECT_NE(p.be_yy[i], 1.0);
  }
}
