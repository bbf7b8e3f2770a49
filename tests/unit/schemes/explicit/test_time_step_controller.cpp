// The explicit time step (schemes/explicit/time_step_controller.cpp): time.cfl times the
// critical time step, or time.dt; the last step cut to time.end; a re-estimate every
// time.critical_dt_every steps; between estimates dt shrinks with the growth of the largest
// tr J^-1 (the stiffest point), and below 0.1 of the first dt the point is recorded, below 0.01
// the run stops as unstable with the step, time, dt and critical dt in the message.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "schemes/explicit/time_step_controller.hpp"
#include "step/critical_dt.hpp"
#include "step/unstable.hpp"
#include "support/block_model.hpp"
#include "support/cam_clay_block.hpp"
#include "support/physics_util.hpp"

using namespace otm;

namespace {

TimeSpec time_spec(double end, double cfl = 0.5) {
  TimeSpec t;
  t.end = end;
  t.cfl = cfl;
  return t;
}

}  // namespace

TEST(TimeStepController, CflTimesTheCriticalStepAndTheLastStepCutToTheEnd) {
  Model m = test::saturated_block_model(1.0, 0.6, 0.1);
  const double dt_crit = CriticalTimeStep().estimate(m, kFirstPowerIterations, true);
  const TimeSpec spec = time_spec(1.0, 0.7);
  TimeStepController controller(spec, false);
  controller.start(m);
  EXPECT_NEAR(controller.critical().last(), dt_crit, 1e-12 * dt_crit);
  EXPECT_NEAR(controller.dt(), 0.7 * dt_crit, 1e-12 * dt_crit);
  EXPECT_EQ(controller.first_dt(), controller.dt());
  EXPECT_EQ(controller.next(m), controller.dt());
  EXPECT_EQ(controller.smallest_fraction(), 1.0);
  EXPECT_FALSE(controller.low_dt());
  // Close to time.end the step reaches it exactly.
  m.state.time = 1.0 - 0.25 * controller.dt();
  m.state.step = 1;
  EXPECT_EQ(controller.next(m), 1.0 - m.state.time);  // min(dt, time.end - t)
  EXPECT_NEAR(1.0 - m.state.time, 0.25 * controller.dt(), 1e-15);
}

TEST(TimeStepController, FixedStepAndTheReestimateCadence) {
  Model m = test::saturated_block_model(1.0, 0.6, 0.1);
  TimeSpec spec = time_spec(1.0);
  spec.dt = 1e-6;
  spec.critical_dt_every = 5;
  TimeStepController controller(spec, false);
  controller.start(m);
  EXPECT_EQ(controller.dt(), 1e-6);
  EXPECT_EQ(controller.critical().estimates(), 1);
  for (long step = 1; step <= 12; ++step) {
    m.state.step = step;
    EXPECT_EQ(controller.next(m), 1e-6);
  }
  EXPECT_EQ(controller.critical().estimates(), 3);  // at the start, steps 5 and 10
}

TEST(TimeStepController, DtFollowsTheStiffestPointBetweenEstimates) {
  Model m = test::saturated_block_model(1.0, 0.6, 0.1);
  const TimeSpec spec = time_spec(1.0);  // the controller keeps a reference
  TimeStepController controller(spec, false);
  controller.start(m);
  const double first = controller.dt();
  // At step 0 (no re-estimate) a point whose tr J^-1 grew 4 times takes dt / 2 ...
  const double trace = m.state.shape.stiffest.inverse_metric_trace;
  ASSERT_GT(trace, 0.0);
  m.state.shape.stiffest.inverse_metric_trace = 4.0 * trace;
  EXPECT_NEAR(controller.next(m), 0.5 * first, 1e-12 * first);
  EXPECT_FALSE(controller.low_dt());
  EXPECT_NEAR(controller.smallest_fraction(), 0.5, 1e-12);
  // ... and below 0.1 of the first dt (200 times: 1/14) the point is recorded.
  m.state.shape.stiffest.inverse_metric_trace = 200.0 * trace;
  controller.next(m);
  ASSERT_TRUE(controller.low_dt());
  EXPECT_EQ(controller.low_dt()->step, 0);
  EXPECT_EQ(controller.low_dt()->point, m.state.shape.stiffest.point);
  EXPECT_NEAR(controller.low_dt()->dt, first / std::sqrt(200.0), 1e-12 * first);
  EXPECT_NEAR(controller.low_dt()->x, m.state.points.x[m.state.shape.stiffest.point], 0.0);
}

TEST(TimeStepController, BelowAHundredthOfTheFirstStepTheRunStops) {
  Model m = test::saturated_block_model(1.0, 0.6, 0.1);
  const TimeSpec spec = time_spec(1.0);  // the controller keeps a reference
  TimeStepController controller(spec, false);
  controller.start(m);
  m.state.shape.stiffest.inverse_metric_trace *= 1e5;  // dt / 316
  m.state.time = 0.25;
  try {
    controller.next(m);
    FAIL() << "no Unstable";
  } catch (const Unstable& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("run unstable at step 0, t = 0.25 s, dt = ", 0), 0u) << message;
    EXPECT_NE(message.find("the time step fell below 0.01 of the first step's"), std::string::npos)
        << message;
    EXPECT_NE(message.find("the largest LME gradients (tr J^-1) are at material point"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("the smallest porosity is n = 0.3"), std::string::npos) << message;
  }
  // The message of a stop at the step about to be taken.
  const std::string text = controller.unstable_message(m.state, "why");
  EXPECT_EQ(text.rfind("run unstable at step 0, t = 0.25 s, dt = ", 0), 0u) << text;
  EXPECT_EQ(text.substr(text.size() - 5), ": why");
}

// Modified Cam-Clay's bulk modulus p'/kappa* follows the stress: some point's p' changed by 10%
// since the last estimate calls a new one (checked every 10 steps, like the volume), and with a
// fluid softer than the skeleton (Q = 2.5 MPa, K = 5 MPa) a fourfold p' shortens the critical
// step by about (11.5 / 26.5)^(1/2) = 0.66.
TEST(TimeStepController, CamClayReestimatesWhenThePressureMoves) {
  nlohmann::json j = test::cam_clay_block(1.0, 0.0, 1.0);
  j["water"]["bulk_modulus"] = 1e6;
  Model m = prepare_model(test::scene_from(j, "block"));
  initialise(m);
  const TimeSpec spec = time_spec(1.0);
  TimeStepController controller(spec, false);
  controller.start(m);
  const double first = controller.critical().last();
  Points& p = m.state.points;
  const auto set_pressure = [&](double factor) {
    for (std::size_t i = 0; i < p.count; ++i) {
      const SymTensor tau{-factor * 1e5, -factor * 1e5, -factor * 1e5, 0.0};
      p.sxx[i] = p.syy[i] = p.szz[i] = tau.xx / p.J[i];
      const SymTensor b = elastic_b_for_stress(m.settings.material, tau);
      p.be_xx[i] = b.xx;
      p.be_yy[i] = b.yy;
      p.be_zz[i] = b.zz;
      p.be_xy[i] = b.xy;
    }
  };
  set_pressure(1.05);
  m.state.step = 10;
  controller.next(m);
  EXPECT_EQ(controller.critical().estimates(), 1);  // 5%: no new estimate
  set_pressure(4.0);
  m.state.step = 11;
  controller.next(m);
  EXPECT_EQ(controller.critical().estimates(), 1);  // not a step of the check
  m.state.step = 20;
  controller.next(m);
  EXPECT_EQ(controller.critical().estimates(), 2);
  const double ratio = controller.critical().last() / first;
  RecordProperty("critical_dt_ratio", std::to_string(ratio));
  EXPECT_NEAR(ratio, std::sqrt(11.5 / 26.5), 0.05);
}
