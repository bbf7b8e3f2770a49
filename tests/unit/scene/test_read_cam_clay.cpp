// soil.model "modified_cam_clay" in the scene reader (scene/read_soil.cpp,
// read_initial_state.cpp, scene.cpp): its keys and their ranges, the initial.effective_stress it
// needs (compressive, inside the yield surface), the geostatic stage it refuses for now, the
// implicit scheme it takes, and the initial tangent bulk modulus p'_0 / kappa* that derive()
// reports.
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
  expect_range("lambda_star", 0.0, "lambda_star > 0");
  expect_range("kappa_star", 0.0, "0 < kappa_star < lambda_star = 0.1");
  expect_range("kappa_star", 0.1, "0 < kappa_star < lambda_star = 0.1");
  expect_range("kappa_star", 0.2, "0 < kappa_star < lambda_star = 0.1");
  expect_range("critical_state_ratio", -1.0, "critical_state_ratio > 0");
  expect_range("shear_modulus", 0.0, "shear_modulus > 0");
  expect_range("preconsolidation_pressure", -5.0, "preconsolidation_pressure > 0");
  for (const char* key : {"lambda_star", "kappa_star", "critical_state_ratio", "shear_modulus",
                          "preconsolidation_pressure"}) {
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

TEST(CamClayScene, GeostaticStageIsNotYetSupported) {
  json j = clay();
  j.erase("initial");
  j["gravity"] = {0, -9.81};
  j["initial_state"] = {{"type", "geostatic"},
                        {"water_table", 1},
                        {"settling", {{"mass_damping", 20}, {"max_time", 5}}}};
  expect_error_at(j, "initial_state.type", "is not yet supported");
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
