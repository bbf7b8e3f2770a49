// The guards of the time loop (app/guards.cpp; docs/method.md "Guards that report"): each
// throws Unstable with the scheme's message and what it saw: a non-finite acceleration, closed
// pores (saturated runs only), a local instability (naming the point), a non-finite energy and
// a kinetic energy beyond solver.energy_growth_limit times the energy put in.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "app/guards.hpp"
#include "step/unstable.hpp"

using namespace otm;

namespace {

// A scheme that only words messages.
class MessageScheme final : public Scheme {
 public:
  const char* name() const override { return "stub"; }
  const std::vector<Phase>& phases() const override { return phases_; }
  bool has_numerical_dissipation() const override { return false; }
  double start(const Model&) override { return 0.0; }
  StepReport advance(Model&, PhaseSeconds&) override { return {}; }
  std::string unstable_message(const State& state, const std::string& why) const override {
    return "stub at step " + std::to_string(state.step) + ": " + why;
  }
  void summarise(nlohmann::ordered_json&) const override {}
  void save(ArchiveWriter&) const override {}
  void load(ArchiveReader&) override {}

 private:
  std::vector<Phase> phases_;
};

// Four points at porosity 0.3, quiet volume changes.
Model four_points(bool dry) {
  Model m;
  m.settings.dry = dry;
  m.state.points.resize(4);
  for (std::size_t p = 0; p < 4; ++p) {
    m.state.points.porosity[p] = m.state.points.porosity0[p] = 0.3;
    m.state.points.x[p] = static_cast<double>(p);
  }
  m.scratch.delta_ln_J.assign(4, 1e-4);
  m.state.step = 12;
  return m;
}

// The message of the Unstable that `check` throws, "" (and a failure) if none.
template <class Check>
std::string unstable_of(Check check) {
  try {
    check();
  } catch (const Unstable& e) {
    return e.what();
  }
  ADD_FAILURE() << "no Unstable";
  return "";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(Guards, NonFiniteAccelerationsStopTheRun) {
  Guards guards(10.0);
  const MessageScheme scheme;
  Model m = four_points(false);
  StepReport step;
  EXPECT_NO_THROW(guards.check_step(m, scheme, step));
  step.finite = false;
  EXPECT_EQ(unstable_of([&] { guards.check_step(m, scheme, step); }),
            "stub at step 12: non-finite accelerations");
}

TEST(Guards, ClosedPoresStopASaturatedRunOnly) {
  Guards guards(10.0);
  const MessageScheme scheme;
  Model m = four_points(false);
  m.state.points.porosity[2] = -0.01;
  m.state.points.J[2] = 0.69;
  const std::string message = unstable_of([&] { guards.check_step(m, scheme, StepReport{}); });
  EXPECT_TRUE(has(message, "stub at step 12: material point 2 at (2, 0) has compacted")) << message;
  EXPECT_TRUE(has(message, "porosity n = 1 - (1 - n0) / J = -0.01 at J = 0.69")) << message;
  Model dry = four_points(true);
  dry.state.points.porosity[2] = -0.01;
  EXPECT_NO_THROW(guards.check_step(dry, scheme, StepReport{}));
}

TEST(Guards, LocalInstabilityNamesThePoint) {
  Guards guards(10.0);
  const MessageScheme scheme;
  Model m = four_points(false);
  for (int k = 0; k < 5; ++k) guards.check_step(m, scheme, StepReport{});
  m.scratch.delta_ln_J[1] = 0.05;  // beyond 10 rms + 0.01, step after step
  guards.check_step(m, scheme, StepReport{});
  guards.check_step(m, scheme, StepReport{});
  const std::string message = unstable_of([&] { guards.check_step(m, scheme, StepReport{}); });
  EXPECT_TRUE(has(message, "stub at step 12: local instability at material point 1 at (1, 0)"))
      << message;
  EXPECT_TRUE(has(message, "|d ln J| = 0.05 in this step, for 3 steps")) << message;
}

TEST(Guards, KineticEnergyBeyondTheGrowthLimitOfTheEnergyPutIn) {
  const Guards guards(10.0);
  const MessageScheme scheme;
  const Model m = four_points(false);
  EnergyBalance e;
  e.input = 2.0;
  e.kinetic = 20.0;  // exactly 10 times: allowed
  EXPECT_NO_THROW(guards.check_energy(e, scheme, m.state));
  e.kinetic = 20.5;
  EXPECT_TRUE(has(unstable_of([&] { guards.check_energy(e, scheme, m.state); }),
                  "kinetic energy 20.5 J/m exceeds 10 times the energy put in (2 J/m)"));
  e.kinetic = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(unstable_of([&] { guards.check_energy(e, scheme, m.state); }),
            "stub at step 12: non-finite energy");
  e.kinetic = 1.0;
  e.stored = std::numeric_limits<double>::infinity();
  EXPECT_EQ(unstable_of([&] { guards.check_energy(e, scheme, m.state); }),
            "stub at step 12: non-finite energy");
}

// The smallest porosity after any step, where and when (summary.json smallest_porosity); a dry
// run has none.
TEST(Guards, RecordTheSmallestPorosityOfTheRun) {
  Guards guards(10.0);
  const MessageScheme scheme;
  Model m = four_points(false);
  EXPECT_EQ(guards.smallest_porosity().point, -1);
  m.state.points.porosity[1] = 0.25;
  m.state.time = 0.5;
  guards.check_step(m, scheme, StepReport{});
  m.state.points.porosity[1] = 0.28;  // opens again
  m.state.points.porosity[3] = 0.27;
  m.state.time = 0.6;
  m.state.step = 13;
  guards.check_step(m, scheme, StepReport{});
  const SmallestPorosity& n = guards.smallest_porosity();
  EXPECT_EQ(n.porosity, 0.25);
  EXPECT_EQ(n.point, 1);
  EXPECT_EQ(n.time, 0.5);
  EXPECT_EQ(n.step, 12);
  Guards dry_guards(10.0);
  Model dry = four_points(true);
  dry_guards.check_step(dry, scheme, StepReport{});
  EXPECT_EQ(dry_guards.smallest_porosity().point, -1);
}
