// The initial_state block (scene/read_initial_state.cpp, reference §5): the geostatic stage's
// range checks and conflicts, the state-based soil it needs, and settling.method "static"; and
// initial.effective_stress, read in the same file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "support/scene_errors.hpp"

using nlohmann::json;
using otm::Scene;
using otm::test::drucker_prager_scene;
using otm::test::expect_error_at;
using otm::test::has;
using otm::test::parse;

TEST(GeostaticScene, RangeChecksAndConflicts) {
  json j = drucker_prager_scene();
  j["initial_state"]["K0"] = 0.6;
  j["initial_state"]["settling"]["velocity_tolerance"] = 1e-4;
  j["initial_state"]["settling"]["min_time"] = 0.5;
  Scene s = parse(j);
  EXPECT_EQ(*s.geostatic->K0, 0.6);
  EXPECT_EQ(s.geostatic->velocity_tolerance, 1e-4);
  EXPECT_EQ(*s.geostatic->min_time, 0.5);

  j["initial_state"]["K0"] = 0;
  expect_error_at(j, "initial_state.K0", "0 is out of range; allowed K0 > 0");
  j = drucker_prager_scene();
  j["initial_state"]["settling"]["mass_damping"] = 0;
  expect_error_at(j, "initial_state.settling.mass_damping", "allowed mass_damping > 0");
  j = drucker_prager_scene();
  j["initial_state"]["settling"]["velocity_tolerance"] = 0;
  expect_error_at(j, "initial_state.settling.velocity_tolerance", "allowed velocity_tolerance > 0");
  j = drucker_prager_scene();
  j["initial_state"]["settling"]["min_time"] = 6;
  expect_error_at(j, "initial_state.settling.min_time", "allowed min_time <= max_time = 5");
  j = drucker_prager_scene();
  j["initial_state"]["settling"].erase("max_time");
  expect_error_at(j, "initial_state.settling.max_time", "missing required key");
  j = drucker_prager_scene();
  j["initial_state"].erase("water_table");
  expect_error_at(j, "initial_state.water_table", "missing required key");
  j = drucker_prager_scene();
  j["initial_state"]["type"] = "hydrostatic";
  expect_error_at(j, "initial_state.type", "allowed \"geostatic\"");
  j = drucker_prager_scene();
  j["initial"] = {{"pore_pressure", 1e4}};
  expect_error_at(j, "initial_state.type", "conflicts with the key \"initial\"");
  j = drucker_prager_scene();
  j["gravity"] = {0, 0};
  expect_error_at(j, "initial_state.type", "needs vertical gravity");
  j["gravity"] = {1, -9.81};
  expect_error_at(j, "initial_state.type", "needs vertical gravity");
}

TEST(GeostaticScene, RejectsTheTotalNeoHookeanModel) {
  json j = drucker_prager_scene();
  j["soil"] = {{"model", "neo_hookean_compaction"},
               {"young_modulus", 5e7},
               {"poisson_ratio", 0.3},
               {"solid_density", 2647},
               {"porosity", 0.322}};
  expect_error_at(j, "initial_state.type", "\"geostatic\" needs a state-based soil model");
  j["soil"]["model"] = "hencky";
  EXPECT_NO_THROW(parse(j));
}

TEST(GeostaticScene, StaticSettlingMethodAndItsChecks) {
  json j = drucker_prager_scene();
  EXPECT_EQ(parse(j).geostatic->method, otm::GeostaticSpec::Settling::damped);
  j["initial_state"]["settling"]["method"] = "damped";
  EXPECT_EQ(parse(j).geostatic->method, otm::GeostaticSpec::Settling::damped);
  j["soil"] = {{"model", "hencky"},
               {"young_modulus", 5e7},
               {"poisson_ratio", 0.3},
               {"solid_density", 2647},
               {"porosity", 0.322}};
  j["initial_state"]["settling"] = {{"method", "static"}};
  Scene s = parse(j);
  EXPECT_EQ(s.geostatic->method, otm::GeostaticSpec::Settling::static_);
  EXPECT_EQ(s.geostatic->load_steps, 1);
  j["initial_state"]["settling"]["load_steps"] = 8;
  EXPECT_EQ(parse(j).geostatic->load_steps, 8);

  j["initial_state"]["settling"]["load_steps"] = 0;
  expect_error_at(j, "initial_state.settling.load_steps",
                  "0 is out of range; allowed an integer load_steps >= 1");
  j["initial_state"]["settling"]["load_steps"] = 2.5;
  expect_error_at(j, "initial_state.settling.load_steps", "2.5");
  j["initial_state"]["settling"]["load_steps"] = 20000;
  expect_error_at(j, "initial_state.settling.load_steps", "allowed 1 <= load_steps <= 10000");
  j["initial_state"]["settling"] = {{"method", "static"}, {"mass_damping", 20}};
  expect_error_at(j, "initial_state.settling.mass_damping",
                  "unknown key; allowed keys for method \"static\": method, load_steps");
  j["initial_state"]["settling"] = {{"method", "quasi"}};
  expect_error_at(j, "initial_state.settling.method", "allowed \"damped\", \"static\"");
  // Consistent integration is in the static solve's residual and tangent.
  j["initial_state"]["settling"] = {{"method", "static"}};
  j["solver"] = {{"integration", "consistent"}};
  EXPECT_EQ(otm::parse_scene(j.dump(), "scene.json").solver.integration,
            otm::SolverSpec::Integration::consistent);
  // Drucker-Prager's static settling runs its return map in the quasi-static step.
  j = drucker_prager_scene();
  j["initial_state"]["settling"] = {{"method", "static"}, {"load_steps", 4}};
  const otm::Scene plastic = otm::parse_scene(j.dump(), "scene.json");
  ASSERT_TRUE(plastic.geostatic.has_value());
  EXPECT_EQ(plastic.geostatic->method, otm::GeostaticSpec::Settling::static_);
  EXPECT_EQ(plastic.geostatic->load_steps, 4);
}

// "initial": {"effective_stress": [sxx, syy, szz]}: read as given, for the state-based models
// only, three finite numbers, and not beside a geostatic stage.
TEST(InitialEffectiveStress, ReadForStateBasedModelsOnly) {
  json j = drucker_prager_scene();
  j.erase("initial_state");
  j["initial"] = {{"effective_stress", {-1e5, -2e5, -1.2e5}}};
  const Scene s = parse(j);
  ASSERT_TRUE(s.initial_effective_stress.has_value());
  EXPECT_EQ(*s.initial_effective_stress, (std::array<double, 3>{-1e5, -2e5, -1.2e5}));
  EXPECT_FALSE(parse(drucker_prager_scene()).initial_effective_stress.has_value());
  j["soil"] = {{"model", "hencky"},
               {"young_modulus", 5e7},
               {"poisson_ratio", 0.3},
               {"solid_density", 2647},
               {"porosity", 0.322}};
  EXPECT_TRUE(parse(j).initial_effective_stress.has_value());

  j["soil"]["model"] = "neo_hookean_compaction";
  expect_error_at(j, "initial.effective_stress",
                  "needs a state-based soil model (the stress is held by the elastic state b^e)");
  j["soil"]["model"] = "hencky_cauchy";
  expect_error_at(j, "initial.effective_stress",
                  "allowed soil.model \"hencky\", \"drucker_prager\" or \"modified_cam_clay\"");
  j = drucker_prager_scene();
  j.erase("initial_state");
  j["initial"] = {{"effective_stress", {-1e5, -2e5}}};
  expect_error_at(j, "initial.effective_stress", "has 2 entries; expected [sxx, syy, szz]");
  j["initial"] = {{"effective_stress", -1e5}};
  expect_error_at(j, "initial.effective_stress", "expected an array [sxx, syy, szz] (Pa)");
  j["initial"] = {{"effective_stress", {-1e5, "a", -1e5}}};
  expect_error_at(j, "initial.effective_stress.1", "expected a number");
  j = drucker_prager_scene();
  j["initial"] = {{"effective_stress", {-1e5, -2e5, -1e5}}};
  expect_error_at(j, "initial_state.type", "conflicts with the key \"initial\"");
}
