// summary.json (app/summary.cpp): its keys, the reconnect-fallback counters under their new and
// their old (alias) names, the energy balance as the monitor has it, and the peak memory of the
// run.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "app/probes.hpp"
#include "app/run.hpp"
#include "app/summary.hpp"
#include "core/peak_memory.hpp"
#include "schemes/explicit/explicit_scheme.hpp"
#include "support/block_scene.hpp"
#include "support/scratch_directory.hpp"

using nlohmann::json;

TEST(PeakMemory, SummaryHoldsThePeakOfTheRun) {
  otm::Scene s = otm::test::saturated_block(1.0, 1.0, 0.1);
  s.time.end = 1.0;
  s.time.max_steps = 5;
  s.output.vtu = false;
  s.output.every = 1000;  // no frame cadence to follow (the frames are off anyway)
  const std::string dir = otm::test::scratch_directory().string();
  const std::int64_t before = otm::peak_resident_bytes();
  otm::RunOptions options;
  options.output_dir = dir;
  options.progress = false;
  ASSERT_EQ(otm::run_scene(s, options).exit_code, otm::kExitOk);
  const std::int64_t after = otm::peak_resident_bytes();
  std::ifstream in(dir + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto peak = summary.at("peak_memory_bytes").get<std::int64_t>();
  EXPECT_GE(peak, before);
  EXPECT_LE(peak, after);
}

namespace {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

}  // namespace

// write_summary from a record built here: the keys of README "Outputs", the state's counters
// under their new names and the old alias names (the same values), the energy balance with its
// residual and errors, the geostatic stage, and the probes.
TEST(Summary, KeysAndTheAliasesOfTheReconnectFallbackCounters) {
  otm::Scene scene = otm::test::saturated_block(1.0, 0.5, 0.1);
  otm::ProbeSpec probe;
  probe.name = "p";
  probe.field = "pore_pressure";
  probe.point = {0.5, 0.25};
  probe.sample = otm::ProbeSpec::Sample::nearest;
  scene.output.probes.push_back(probe);
  otm::Discretisation mesh;
  otm::Model m = otm::prepare_model(scene, &mesh);
  m.state.step = 42;
  m.state.time = 0.125;
  m.state.reconnect_fallback_point_steps = 17;
  m.state.first_reconnect_fallback_step = 9;
  const otm::ExplicitScheme scheme(scene.time, false);
  otm::EnergyBalance energy;
  energy.kinetic = 2.0, energy.stored = 3.0, energy.external_work = 6.0, energy.initial = 0.5;
  energy.drag_dissipation = 1.0, energy.input = 8.0;
  otm::GeostaticSummary geostatic;
  geostatic.K0 = 0.6;
  geostatic.settling_steps = 300;
  const std::optional<otm::GeostaticSummary> stage = geostatic;
  const otm::Probes probes(scene, m, mesh);
  otm::RunCounters counters;
  counters.point_steps = 1000;
  counters.loop_seconds = 2.0;
  otm::RunResult result;
  result.status = "completed";
  const std::string dir = otm::test::scratch_directory().string();
  const otm::SmallestPorosity smallest{0.21, 7, 0.1, 40};
  otm::write_summary(dir,
                     {result, scene, m, scheme, energy, stage, probes, counters, 3.5, smallest});
  const json s = read_json(dir + "/summary.json");
  for (const char* key : {"status",
                          "message",
                          "scene",
                          "steps",
                          "time",
                          "dt",
                          "dt_first",
                          "dt_critical",
                          "scheme",
                          "low_dt",
                          "points",
                          "nodes",
                          "threads",
                          "wall_seconds",
                          "peak_memory_bytes",
                          "loop_seconds",
                          "point_steps_per_second",
                          "ns_per_point_step",
                          "phase_seconds",
                          "neighbour_rebuilds",
                          "reconnect_fallback_point_steps",
                          "first_reconnect_fallback_step",
                          "lme_extended_point_steps",
                          "lme_first_extended_step",
                          "energy",
                          "smallest_porosity",
                          "initial_state",
                          "probes"})
    EXPECT_TRUE(s.contains(key)) << key;
  EXPECT_EQ(s["status"], "completed");
  EXPECT_EQ(s["scheme"], "explicit");
  EXPECT_EQ(s["steps"], 42);
  EXPECT_EQ(s["time"], 0.125);
  EXPECT_EQ(s["points"], m.state.points.count);
  EXPECT_EQ(s["nodes"], m.state.nodes.count);
  EXPECT_EQ(s["wall_seconds"], 3.5);
  EXPECT_EQ(s["point_steps_per_second"], 500.0);
  EXPECT_EQ(s["ns_per_point_step"], 2e6);
  EXPECT_EQ(s["reconnect_fallback_point_steps"], 17);
  EXPECT_EQ(s["first_reconnect_fallback_step"], 9);
  EXPECT_EQ(s["lme_extended_point_steps"], s["reconnect_fallback_point_steps"]);
  EXPECT_EQ(s["lme_first_extended_step"], s["first_reconnect_fallback_step"]);
  // Every phase of the scheme and of the loop; the explicit scheme books move with deform.
  for (const char* phase : {"predict", "deform", "pore_pressure", "reconnect", "lump_masses",
                            "effective_stress", "accelerations", "correct", "time_step", "energy",
                            "guards", "probes", "frames", "progress", "checkpoint"})
    EXPECT_TRUE(s["phase_seconds"].contains(phase)) << phase;
  for (const char* phase : {"move", "newton_solve"})
    EXPECT_FALSE(s["phase_seconds"].contains(phase)) << phase;
  const json& e = s["energy"];
  EXPECT_EQ(e["residual"], 2.0 + 3.0 + 1.0 - 6.0 - 0.5);
  EXPECT_EQ(e["budget"], 8.0);
  EXPECT_EQ(e["level"], 6.0);
  EXPECT_EQ(e["balance_error"], 0.5 / 8.0);
  EXPECT_EQ(e["balance_error_level"], 0.5 / 6.0);
  EXPECT_FALSE(e.contains("numerical_dissipation"));  // the explicit scheme has none
  EXPECT_EQ(s["smallest_porosity"],
            json({{"porosity", 0.21}, {"point", 7}, {"time", 0.1}, {"step", 40}}));
  EXPECT_EQ(s["initial_state"]["method"], "damped");
  EXPECT_EQ(s["initial_state"]["K0"], 0.6);
  EXPECT_EQ(s["initial_state"]["settling_steps"], 300);
  ASSERT_EQ(s["probes"].size(), 1u);
  EXPECT_FALSE(std::filesystem::exists(dir + "/summary.json.tmp"));
}
