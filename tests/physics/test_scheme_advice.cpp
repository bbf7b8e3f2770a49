// `otmsoil check`'s scheme advice on the scenes of input/ (app/scheme_advice.hpp): implicit for
// Terzaghi's column, where the consolidation time spans about 1e5 explicit steps; explicit for
// ZCB P4 (zone III: Newmark needs 400 steps per period there, under two explicit critical steps
// each) and for the shaken embankment (40 steps per period of the 5 Hz shaking are 2.3 explicit
// steps each, and a Drucker-Prager Newton step costs several); a Modified Cam-Clay scene is timed
// with both schemes.
#include <gtest/gtest.h>

#include <string>

#include "app/check_report.hpp"
#include "scene/scene.hpp"
#include "support/cam_clay_block.hpp"
#include "support/physics_util.hpp"

using namespace otm;

namespace {

std::string report_of(const char* file) {
  return check_report(load_scene(std::string(OTMSOIL_SOURCE_DIR) + "/input/" + file));
}

// The advice line, the report's last.
std::string advice_of(const std::string& report) {
  const std::size_t at = report.rfind("  advice: ");
  return at == std::string::npos ? "" : report.substr(at);
}

}  // namespace

TEST(SchemeAdvice, TerzaghiIsImplicitAtTwoHundredStepsPerConsolidationTime) {
  const std::string report = report_of("terzaghi.json");
  EXPECT_EQ(advice_of(report).rfind("  advice: implicit, about ", 0), 0u) << report;
  EXPECT_NE(report.find("200 steps per consolidation time H^2 / c_v), 202 steps"),
            std::string::npos)
      << report;
}

TEST(SchemeAdvice, ZcbP4IsExplicitInZoneThree) {
  const std::string report = report_of("zcb_p4.json");
  EXPECT_EQ(advice_of(report).rfind("  advice: explicit, ", 0), 0u) << report;
  EXPECT_NE(report.find("400 steps per period of loads.0 (harmonic, omega = 2 pi f), zone III"),
            std::string::npos)
      << report;
}

TEST(SchemeAdvice, EmbankmentIsExplicitUnderItsShaking) {
  const std::string report = report_of("embankment.json");
  EXPECT_EQ(advice_of(report).rfind("  advice: explicit, ", 0), 0u) << report;
  EXPECT_NE(report.find("40 steps per period of base_acceleration"), std::string::npos) << report;
}

// Modified Cam-Clay: the implicit scheme takes it, so check times both schemes on it (the
// undrained block of tests/support/cam_clay_block.hpp) instead of advising explicit unasked.
TEST(SchemeAdvice, CamClayBlockIsTimedWithBothSchemes) {
  const std::string report =
      check_report(test::scene_from(test::cam_clay_block(1.0, 0.25, 0.475), "cam_clay_block"));
  const std::string advice = advice_of(report);
  EXPECT_EQ(advice.find("refuses"), std::string::npos) << report;
  EXPECT_EQ(advice.find("timing the schemes failed"), std::string::npos) << report;
  EXPECT_TRUE(advice.rfind("  advice: implicit, about ", 0) == 0 ||
              advice.rfind("  advice: explicit, ", 0) == 0)
      << report;
}

TEST(SchemeAdvice, CheckWithoutAdviceLeavesTheBlockOut) {
  const Scene scene = load_scene(std::string(OTMSOIL_SOURCE_DIR) + "/input/terzaghi.json");
  EXPECT_EQ(check_report(scene, false).find("Scheme advice"), std::string::npos);
}
