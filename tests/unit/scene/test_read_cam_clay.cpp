// soil.model "modified_cam_clay" in the scene reader (scene/read_soil.cpp,
// read_initial_state.cpp, scene.cpp): its keys and their ranges, exactly one of p'_c0 and OCR,
// the initial stress it needs (a uniform initial.effective_stress, compressive, inside the yield
// surface, or the geostatic stage), the static settling it refuses for now, the implicit scheme
// it takes, and the initial tangent bulk modulus p'_0 / kappa* that derive() reports.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "scene/derived.hpp"
#include "scene/scene.hpp"
#include "support/cam_clay_block.hpp"
#include "support/scene_errors.hpp"

using nlohmann::json;
using otm::Scene;
using otm::SoilSpec;
using otm::test::drucker_prager_scene;
using otm::test::expect_error_at;
using otm::test::parse;

namespace {

json clay() {
  return otm::test::cam_clay_block(1.5, 0.1, 0.5);
}

}  // namespace

TEST(CamClayScene, ReadsItsConstants) {
  const Scene s = parse(clay());
  EXPECT_EQ(s.soil.model, SoilSpec::Model::modified_cam_clay);
  EXPECT_EQ(s.soil.lambda_star, 0.1);
  EXPECT_EQ(s.soil.kappa_star, 0.02);
  EXPECT_EQ(s.soil.critical_state_ratio, 1.0);
  EXPECT_EQ(s.soil.shear_modulus, 3e6);
  EXPECT_EQ(s.soil.preconsolidation_pressure, 1.5e5);
}

// K = p'_0 / kappa* = 5 MPa with G = 3 MPa: lambda = K - 2G/3 = 3 MPa, D = K + 4G/3 = 9 MPa.
TEST(CamClayScene, DerivedModuliAreTheInitialTangentsOfTheInitialStress) {
  const otm::Derived d = otm::derive(parse(clay()));
  EXPECT_NEAR(d.bulk_modulus, 5e6, 1e-6);
  EXPECT_NEAR(d.shear_modulus, 3e6, 1e-6);
  EXPECT_NEAR(d.constrained_modulus, 9e6, 1e-6);
  json j = clay();
  j["initial"]["effective_stress"] = {-1.2e5, -0.6e5, -0.9e5};  // p'_0 = 90 kPa, q = 52 kPa
  EXPECT_NEAR(otm::derive(parse(j)).bulk_modulus, 4.5e6, 1e-6);
}

TEST(CamClayScene, RangeChecks) {
  const auto expect_range = [](const char* key, double value, const std::string& allowed) {
    json j = clay();
    j["soil"][key] = value;
    expect_error_at(j, std::string("soil.") + key, "is out of range; allowed " + allowed);
  };
  expect_range("lambda_star", 0.0, "0 < lambda_star < 1");
  expect_range("lambda_star", 1.0, "0 < lambda_star < 1");
  expect_range("kappa_star", 0.0, "0 < kappa_star < lambda_star = 0.1");
  expect_range("kappa_star", 0.1, "0 < kappa_star < lambda_star = 0.1");
  expect_range("kappa_star", 0.2, "0 < kappa_star < lambda_star = 0.1");
  expect_range("critical_state_ratio", -1.0, "0 < critical_state_ratio < 3");
  expect_range("critical_state_ratio", 0.0, "0 < critical_state_ratio < 3");
  expect_range("critical_state_ratio", 3.0, "0 < critical_state_ratio < 3");
  expect_range("shear_modulus", 0.0, "shear_modulus > 0");
  expect_range("preconsolidation_pressure", -5.0, "preconsolidation_pressure > 0");
  for (const char* key : {"lambda_star", "kappa_star", "critical_state_ratio", "shear_modulus"}) {
    json j = clay();
    j["soil"].erase(key);
    expect_error_at(j, std::string("soil.") + key, "missing");
  }
}

TEST(CamClayScene, ElasticPairAndStrengthKeysAreNotItsKeys) {
  for (const char* key : {"young_modulus", "poisson_ratio", "bulk_modulus", "friction_angle"}) {
    json j = clay();
    j["soil"][key] = 0.3;
    expect_error_at(j, std::string("soil.") + key,
                    "unknown key; allowed keys for model \"modified_cam_clay\"");
  }
  // And its keys are unknown to the other models.
  json j = drucker_prager_scene();
  j["soil"]["lambda_star"] = 0.1;
  expect_error_at(j, "soil.lambda_star", "unknown key; allowed keys for model \"drucker_prager\"");
}

TEST(CamClayScene, NeedsACompressiveInitialStressInsideTheYieldSurface) {
  json j = clay();
  j.erase("initial");
  expect_error_at(j, "initial.effective_stress",
                  "missing required key for soil.model \"modified_cam_clay\"");
  j["initial"] = {{"pore_pressure", 0.0}};
  expect_error_at(j, "initial.effective_stress", "has no stress-free state");
  j["initial"] = {{"effective_stress", {2e4, -1e4, -1e3}}};
  expect_error_at(j, "initial.effective_stress",
                  "has mean effective stress p' = -3000 Pa; allowed a compressive mean stress");
  j["initial"] = {{"effective_stress", {-1.6e5, -1.6e5, -1.6e5}}};  // p'_0 > p'_c0 = 150 kPa
  expect_error_at(j, "initial.effective_stress",
                  "lies outside the yield surface of soil.preconsolidation_pressure 150000 Pa");
  // q = 100 kPa at p'_0 = 100 kPa: f = 1e10 - 5e9 > 0.
  j["initial"] = {{"effective_stress", {-1e5 - 2e5 / 3, -1e5 + 1e5 / 3, -1e5 + 1e5 / 3}}};
  expect_error_at(j, "initial.effective_stress", "allowed a stress with q^2 / M^2");
  // On the surface is inside: p'_0 = p'_c0 (normally consolidated).
  j["initial"] = {{"effective_stress", {-1.5e5, -1.5e5, -1.5e5}}};
  EXPECT_NO_THROW(parse(j));
}

TEST(CamClayScene, ExactlyOneOfPreconsolidationPressureAndOverconsolidationRatio) {
  json j = clay();
  j["soil"]["overconsolidation_ratio"] = 1.2;
  expect_error_at(j, "soil.overconsolidation_ratio",
                  "conflicts with the key soil.preconsolidation_pressure; allowed exactly one of "
                  "preconsolidation_pressure (p'_c0 > 0, Pa) and overconsolidation_ratio (>= 1)");
  j["soil"].erase("preconsolidation_pressure");
  EXPECT_NO_THROW(parse(j));
  j["soil"].erase("overconsolidation_ratio");
  expect_error_at(j, "soil.preconsolidation_pressure",
                  "missing required key for model \"modified_cam_clay\"; allowed "
                  "preconsolidation_pressure (p'_c0 > 0, Pa) or overconsolidation_ratio (>= 1)");
  for (const double bad : {0.99, 0.0, -2.0}) {
    j["soil"]["overconsolidation_ratio"] = bad;
    expect_error_at(j, "soil.overconsolidation_ratio",
                    "is out of range; allowed 1 <= overconsolidation_ratio");
  }
  j["soil"]["overconsolidation_ratio"] = "two";
  expect_error_at(j, "soil.overconsolidation_ratio");
  j["soil"]["overconsolidation_ratio"] = 1.0;  // normally consolidated
  EXPECT_NO_THROW(parse(j));
}

// With a uniform initial.effective_stress the OCR gives the uniform p'_c0 = OCR (p' + q^2 /
// (M^2 p')) of that stress, which is also p'_ref.
TEST(CamClayScene, OverconsolidationRatioOfAUniformStart) {
  json j = clay();
  j["soil"].erase("preconsolidation_pressure");
  j["soil"]["overconsolidation_ratio"] = 1.5;
  j["initial"]["effective_stress"] = {-1.2e5, -0.6e5, -0.9e5};  // p'_0 = 90 kPa, q^2 = 2.7e9
  const Scene s = parse(j);
  const double expected = 1.5 * (9e4 + 2.7e9 / 9e4);  // M = 1
  otm::test::expect_near_rel(s.soil.preconsolidation_pressure, expected);
  otm::test::expect_near_rel(s.soil.reference_pressure, expected);
}

namespace {

// The clay on a 10 m x 4 m saturated layer (water table at its top) with the geostatic stage.
json geostatic_clay() {
  json j = clay();
  j.erase("initial");
  j.erase("loads");
  j["geometry"] = {{"type", "rectangle"}, {"width", 10}, {"height", 4}, {"spacing", 0.5}};
  j["boundaries"] = {{"bottom", {{"u_y", "fixed"}}}};
  j["gravity"] = {0, -9.81};
  j["initial_state"] = {{"type", "geostatic"},
                        {"water_table", 4},
                        {"settling", {{"mass_damping", 20}, {"max_time", 5}}}};
  j["soil"].erase("preconsolidation_pressure");
  j["soil"]["overconsolidation_ratio"] = 1.2;
  return j;
}

}  // namespace

// The K0 stress at the base: sigma'_v = (rho - rho_w) g 4 m, K0 = 1 - 3 M / (6 + M) = 4 / 7
// (M = 1); p' = (1 + 2 K0) sigma'_v / 3, q = (1 - K0) sigma'_v. p'_ref = OCR (p' + q^2 / (M^2
// p')) there, and the moduli of check are the tangent's there, K = p' / kappa*.
TEST(CamClayScene, GeostaticStageTakesP0FromTheBase) {
  const Scene s = parse(geostatic_clay());
  const double rho = 0.4 * 1000 + 0.6 * 2000, vertical = (rho - 1000) * 9.81 * 4;
  const double K0 = 4.0 / 7.0, pressure = (1 + 2 * K0) * vertical / 3, q = (1 - K0) * vertical;
  otm::test::expect_near_rel(s.soil.reference_pressure, 1.2 * (pressure + q * q / pressure));
  EXPECT_EQ(s.soil.preconsolidation_pressure, 0.0);
  EXPECT_NEAR(otm::derive(s).bulk_modulus, pressure / 0.02, 1e-6);
  // A uniform p'_c0 must hold the base's stress inside the yield surface.
  json j = geostatic_clay();
  j["soil"].erase("overconsolidation_ratio");
  j["soil"]["preconsolidation_pressure"] = 0.99 * (pressure + q * q / pressure);
  expect_error_at(j, "soil.preconsolidation_pressure",
                  "Pa is below the p'_c of the ellipse through the geostatic K0 stress at the "
                  "body's base");
  j["soil"]["preconsolidation_pressure"] = 1.01 * (pressure + q * q / pressure);
  EXPECT_NO_THROW(parse(j));
  EXPECT_EQ(parse(j).soil.reference_pressure, j["soil"]["preconsolidation_pressure"]);
}

TEST(CamClayScene, StaticSettlingIsNotYetSupported) {
  json j = geostatic_clay();
  j["initial_state"]["settling"] = {{"method", "static"}};
  expect_error_at(j, "initial_state.settling.method",
                  "\"static\" with soil.model \"modified_cam_clay\" is not yet supported");
}

// The implicit scheme takes Modified Cam-Clay (its consistent tangent through
// physics/materials/state_return.hpp); it still needs time.dt.
TEST(CamClayScene, ImplicitSchemeIsAccepted) {
  json j = clay();
  j["solver"]["scheme"] = "implicit";
  expect_error_at(j, "time.dt", "missing required key with solver.scheme = \"implicit\"");
  j["time"]["dt"] = 0.01;
  const Scene s = parse(j);
  EXPECT_EQ(s.solver.scheme, otm::SolverSpec::Scheme::implicit);
  EXPECT_EQ(s.soil.model, SoilSpec::Model::modified_cam_clay);
}

// input/embankment_mcc.json: the clay with OCR = 1.3 and the geostatic stage; p'_ref is the p'_c
// of the K0 stress at the base under the crest: sigma'_v = rho g 20 m - rho_w g 10 m, K0 = 0.5.
TEST(CamClayScene, TheEmbankmentScene) {
  const Scene s = otm::load_scene(std::string(OTMSOIL_SOURCE_DIR) + "/input/embankment_mcc.json");
  EXPECT_EQ(s.soil.model, SoilSpec::Model::modified_cam_clay);
  ASSERT_TRUE(s.soil.overconsolidation_ratio);
  EXPECT_EQ(*s.soil.overconsolidation_ratio, 1.3);
  ASSERT_TRUE(s.geostatic);
  EXPECT_FALSE(s.geostatic->K0);
  const double rho = 0.322 * 1000 + 0.678 * 2647, vertical = (rho * 20 - 1000 * 10) * 9.81;
  const double pressure = 2 * vertical / 3, q = vertical / 2;
  otm::test::expect_near_rel(s.soil.reference_pressure,
                             1.3 * (pressure + q * q / (1.44 * pressure)));
  EXPECT_EQ(s.solver.pressure_smoothing, otm::SolverSpec::PressureSmoothing::projection);
}
