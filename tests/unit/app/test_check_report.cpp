// The text of `otmsoil check` (app/check_report.cpp): the dynamic regime block with its groups,
// zone and definitions; the derived quantities of a saturated and of a dry scene.
//
// The "Pore pressure" block of `otmsoil check` (app/check_report.hpp; docs/method.md "Check
// report"): the embankments are near the undrained limit (Pi1 at h = 0.016 < 1, a plastic
// soil), Terzaghi's column is not (Pi1 at h = 215: neighbouring points drain within its load
// ramp), and the block names the pressure setting the scene uses. Also through the command
// line on Terzaghi.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "app/check_report.hpp"
#include "app/run.hpp"
#include "physics/dynamic_regime.hpp"
#include "scene/derived.hpp"
#include "support/column_scene.hpp"
#include "support/command_line.hpp"
#include "support/prestressed_block.hpp"
#include "support/zcb_scenes.hpp"

using otm::test::zcb;

using namespace otm;

TEST(DynamicRegime, CheckPrintsGroupsZoneAndDefinitions) {
  const std::string report = check_report(zcb("zcb_p4.json"));
  for (const char* part : {"Pi1 = k rho V_c^2 / (rho_w g omega H^2)", "Pi2 = omega^2 H^2 / V_c^2",
                           "zone III (full dynamics needed)", "longest drainage path",
                           "thresholds: III if Pi2 >= 0.1 and Pi1 >= 1", "2 pi f"})
    EXPECT_NE(report.find(part), std::string::npos) << part << "\n" << report;
}

namespace {

// The number on the report's line "  <label>   <value> <unit>"; NaN (and a failure) if none.
double value_of(const std::string& report, const std::string& label) {
  const std::string start = "\n  " + label + " ";
  const auto at = report.find(start);
  if (at == std::string::npos) {
    ADD_FAILURE() << "no line " << label << " in\n" << report;
    return std::nan("");
  }
  return std::strtod(report.c_str() + at + start.size(), nullptr);
}

void expect_printed(const std::string& report, const std::string& label, double value) {
  EXPECT_NEAR(value_of(report, label), value, 1e-5 * std::abs(value)) << label;
}

}  // namespace

// The figures printed are those of derive() (6 significant digits) and of the model prepared
// from the scene; the time step's lines agree with each other.
TEST(CheckReport, PrintsTheDerivedQuantitiesOfTheScene) {
  const Scene scene = parse_scene(test::column_scene().dump(), "column.json");
  const std::string report = check_report(scene);
  EXPECT_EQ(report.rfind("column.json: scene is valid\n", 0), 0u) << report;
  const Derived d = derive(scene);
  expect_printed(report, "Lame lambda", d.lame_lambda);
  expect_printed(report, "shear modulus G", d.shear_modulus);
  expect_printed(report, "Poisson ratio", 0.3);
  expect_printed(report, "drained constrained modulus D = lambda + 2G", d.constrained_modulus);
  expect_printed(report, "storage modulus Q", d.storage_modulus);
  expect_printed(report, "undrained P-wave speed V_c", d.undrained_wave_speed);
  expect_printed(report, "Biot fast wave speed (drag-free)", d.biot_fast_speed);
  expect_printed(report, "Biot slow wave speed (drag-free)", d.biot_slow_speed);
  expect_printed(report, "consolidation coefficient c_v", d.consolidation_coefficient);
  expect_printed(report, "drag rate alpha", d.drag_rate);
  expect_printed(report, "fully explicit drag limit 2/alpha", 2.0 / d.drag_rate);
  const Model m = prepare_model(scene);
  expect_printed(report, "nodes", static_cast<double>(m.state.nodes.count));
  expect_printed(report, "material points", static_cast<double>(m.state.points.count));
  expect_printed(report, "node spacing h", 0.1);
  expect_printed(report, "LME support radius", m.settings.lme.support_radius());
  const double dt_crit = value_of(report, "critical dt (power iteration)");
  const double dt = value_of(report, "dt used");
  EXPECT_NEAR(dt, 0.5 * dt_crit, 1e-5 * dt);  // time.cfl 0.5
  expect_printed(report, "alpha dt", d.drag_rate * dt);
  EXPECT_NEAR(value_of(report, "steps to time.end"), 1.0 / dt, 1.0 + 1e-5 / dt);
  // The critical dt is of the order of h / V_fast.
  EXPECT_GT(dt_crit, 0.1 * 0.1 / d.biot_fast_speed);
  EXPECT_LT(dt_crit, 2.0 * 0.1 / d.biot_fast_speed);
}

TEST(CheckReport, DryScenePrintsTheSkeletonAlone) {
  nlohmann::json j = test::column_scene();
  j.erase("water");
  const Scene scene = parse_scene(j.dump(), "dry.json");
  const std::string report = check_report(scene);
  EXPECT_NE(report.find("Dry skeleton (no \"water\" block): no fluid is modelled"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("no fluid is modelled: Pi1, Pi2 and the zone do not apply"),
            std::string::npos);
  for (const char* absent : {"storage modulus Q", "drag rate alpha", "alpha dt", "Pi1 ="})
    EXPECT_EQ(report.find(absent), std::string::npos) << absent << "\n" << report;
  const double rho = 0.6 * 2700.0, D = derive(scene).constrained_modulus;
  expect_printed(report, "dry density (1 - n) rho_s", rho);
  expect_printed(report, "P-wave speed sqrt(D / rho)", std::sqrt(D / rho));
}

TEST(CheckReport, ImperviousBodyHasNoZone) {
  nlohmann::json j = test::column_scene();
  j["boundaries"] = {{"left", {{"w_x", "fixed"}}},
                     {"right", {{"w_x", "fixed"}}},
                     {"bottom", {{"u_y", "fixed"}, {"w_y", "fixed"}}},
                     {"top", {{"w_y", "fixed"}}}};
  const std::string report = check_report(parse_scene(j.dump(), "sealed.json"));
  EXPECT_NE(report.find("H: no drained boundary (all boundaries impervious): undrained, no zone"),
            std::string::npos)
      << report;
  EXPECT_EQ(report.find("zone I"), std::string::npos) << report;
}

namespace otm {
namespace {

std::string source(const std::string& relative) {
  return std::string(OTMSOIL_SOURCE_DIR) + "/" + relative;
}

std::string report_of(const std::string& scene_file, const std::vector<std::string>& overrides,
                      double dt) {
  const Scene scene = load_scene(source(scene_file), overrides);
  return pore_pressure_report(scene, derive(scene), scene.geometry.spacing, dt);
}

TEST(CheckReport, EmbankmentsAreNearTheUndrainedLimit) {
  for (const char* file : {"input/embankment.json", "input/embankment_contractant.json"}) {
    const std::string text = report_of(file, {}, 1.736e-3);
    std::printf("%s:\n%s", file, text.c_str());
    EXPECT_NE(text.find("near the undrained limit: yes"), std::string::npos) << text;
    EXPECT_NE(text.find("a plastic soil"), std::string::npos) << text;
    // The scenes use the full projection (docs/decisions/0014), named with its parameter and
    // without the advice.
    EXPECT_NE(text.find("pressure setting: solver.pressure_smoothing = \"projection\""),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("the full projection"), std::string::npos) << text;
    EXPECT_EQ(text.find("stabilises it"), std::string::npos) << text;
  }
  // With the point update the report advises the projection.
  const std::string point_update =
      report_of("input/embankment_contractant.json", {"solver.pressure_smoothing=none"}, 1.736e-3);
  EXPECT_NE(point_update.find("pressure setting: solver.pressure_smoothing = \"none\""),
            std::string::npos)
      << point_update;
  EXPECT_NE(point_update.find("\"projection\" stabilises it"), std::string::npos) << point_update;
}

// The undrained Cam-Clay footing is near the limit; without its volume smoothing the report
// advises it, instead of the projection, which lets single points drain (decision 0021).
TEST(CheckReport, UndrainedCamClayIsAdvisedVolumeSmoothing) {
  const std::string text = report_of("input/footing_undrained_mcc.json", {}, 1e-4);
  EXPECT_NE(text.find("near the undrained limit: yes"), std::string::npos) << text;
  EXPECT_NE(text.find("volume setting: solver.volume_smoothing = \"nodal\""), std::string::npos)
      << text;
  EXPECT_EQ(text.find("keeps every point undrained"), std::string::npos) << text;
  for (const char* smoothing : {"none", "projection"}) {
    const std::string advised = report_of(
        "input/footing_undrained_mcc.json",
        {"solver.volume_smoothing=none", std::string("solver.pressure_smoothing=") + smoothing},
        1e-4);
    EXPECT_NE(advised.find("volume_smoothing = \"nodal\"\n    keeps every point undrained"),
              std::string::npos)
        << advised;
    EXPECT_EQ(advised.find("stabilises it"), std::string::npos) << advised;
  }
}

// The thresholds: Pi1 at h below 1, and Q / D of at least 1 or a plastic soil.
TEST(CheckReport, UndrainedLimitThresholds) {
  const Scene embankment = load_scene(source("input/embankment_contractant.json"));
  const Derived d = derive(embankment);
  const double pi1 = zcb_pi1(1e-5, 1000.0, d.undrained_modulus, 2.0 * 3.14159265358979 * 5.0, 0.45);
  EXPECT_NEAR(pi1, 0.01576, 1e-5);
  EXPECT_TRUE(undrained_limit(d.storage_modulus, d.constrained_modulus, true, pi1).near);
  EXPECT_FALSE(undrained_limit(d.storage_modulus, d.constrained_modulus, false, pi1).near);
  EXPECT_TRUE(undrained_limit(2.0, 1.0, false, 0.99).near);
  EXPECT_FALSE(undrained_limit(2.0, 1.0, true, 1.0).near);
}

TEST(CheckReport, TerzaghiIsNotNearTheUndrainedLimit) {
  const std::string text = report_of("input/terzaghi.json", {}, 8.4458e-5);
  std::printf("%s", text.c_str());
  EXPECT_NE(text.find("near the undrained limit: no\n    Pi1 at h >= 1: neighbouring points drain "
                      "within the loading"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("pressure setting: solver.pressure_smoothing = \"none\""), std::string::npos)
      << text;
}

TEST(CheckReport, CommandLineSaysIt) {
  const test::Outcome out = test::run_otmsoil("check " + source("input/terzaghi.json"));
  EXPECT_EQ(out.exit_code, 0) << out.output;
  EXPECT_NE(out.output.find("near the undrained limit: no"), std::string::npos) << out.output;
  EXPECT_NE(out.output.find("drag number alpha dt"), std::string::npos) << out.output;
}

}  // namespace
}  // namespace otm

namespace {

// The ratio of the "largest out-of-balance nodal force" line of the "Initial stress" block.
double out_of_balance_ratio(const std::string& text) {
  const std::size_t end = text.find(" of the largest internal nodal force");
  const std::size_t start = text.rfind(", ", end);
  return std::stod(text.substr(start + 2, end - start - 2));
}

std::string initial_stress_block(const nlohmann::json& scene) {
  const std::string text = otm::check_report(otm::parse_scene(scene.dump(), "block.json"), false);
  const std::size_t start = text.find("Initial stress (initial.effective_stress)");
  return start == std::string::npos ? "" : text.substr(start, text.find("Pore pressure") - start);
}

}  // namespace

// The prestressed block (support/prestressed_block.hpp): with its right side free, check names
// that side and the traction sigma n it needs; balanced, it says so, and the nodal residual
// that point integration leaves (at the corners) falls by orders with consistent integration.
TEST(CheckReport, InitialStressNamesTheBoundaryThatDoesNotBalanceIt) {
  const std::string free_side = initial_stress_block(otm::test::prestressed_block(false));
  std::printf("%s", free_side.c_str());
  EXPECT_NE(free_side.find("total stress sigma' - p0 I (xx, yy, zz)      [-150000, -250000, "
                           "-150000] Pa"),
            std::string::npos)
      << free_side;
  EXPECT_NE(free_side.find("boundary \"right\" does not balance it: free u_x and u_y, its loads "
                           "apply [0, 0] Pa at t = 0; it needs the traction sigma n = [-150000, "
                           "0] Pa (n = [1, 0])"),
            std::string::npos)
      << free_side;
  EXPECT_EQ(free_side.find("boundary \"top\""), std::string::npos) << free_side;
  EXPECT_GT(out_of_balance_ratio(free_side), 0.3);

  const std::string point = initial_stress_block(otm::test::prestressed_block(true));
  const std::string consistent =
      initial_stress_block(otm::test::prestressed_block(true, "consistent"));
  std::printf("%s%s", point.c_str(), consistent.c_str());
  for (const std::string& text : {point, consistent})
    EXPECT_NE(text.find("every free boundary's loads balance the initial stress at t = 0"),
              std::string::npos)
        << text;
  EXPECT_GT(out_of_balance_ratio(point), 1e-2);
  EXPECT_LT(out_of_balance_ratio(consistent), 1e-4);
  // Without the key the block is absent.
  EXPECT_EQ(initial_stress_block(otm::test::column_scene()), "");
}
