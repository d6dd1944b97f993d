// Wheel behaviour: steering commands, slip angle, the side friction coefficient from Pacejka's
// formula or a CORNERING_COEFF table, castering, hold-down.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "libfdm/sim/dynamics.h"
#include "tests/unit/test_ground_support.h"

namespace sortie::test {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

const char* kCornering =
    "<table name=\"CORNERING_COEFF\" type=\"internal\"><tableData>"
    "-10 -0.6\n -5 -0.4\n 0 0\n 5 0.4\n 10 0.6</tableData></table>";

std::string wheels() {
  return bogey("nose", 20, 0, -30, 5000, 600, "<max_steer unit=\"DEG\">10</max_steer>") +
         bogey("left", 100, -40, -30, 7500, 900, kCornering) +
         bogey("right", 100, 40, -30, 7500, 900, "<castered>1</castered>");
}

// Rolling at u = 20 ft/s, sliding sideways at v = 2 ft/s, on the gear.
std::string rolling_ic() {
  std::string ic = ic_at(2.4);
  ic.replace(ic.find(">0</ubody>"), 10, ">20</ubody>");
  ic.replace(ic.find(">0</vbody>"), 10, ">2</vbody>");
  return ic;
}

TEST(GroundWheels, SlipAngleAndSideFrictionCoefficients) {
  auto sim = load_ground_aircraft(write_ground_aircraft(wheels(), rolling_ic()));
  sim.run_ic();
  // JSBSim's ground frame has its side axis along normal x roll, to the left of the wheel, so
  // a drift to the right gives a positive slip: -atan2(v_side, |v_roll|) = atan2(2, 20).
  const double slip = std::atan2(2.0, 20.0) * kRadToDeg;  // 5.71 deg
  EXPECT_NEAR(prop(sim, "gear/unit/slip-angle-deg"), slip, 1e-6);
  EXPECT_NEAR(prop(sim, "gear/unit[1]/slip-angle-deg"), slip, 1e-6);
  // Pacejka (B 0.06, C 2.8, D = static friction 0.8, E 1.03), FGLGear's constants.
  const double x = 0.06 * slip;
  EXPECT_NEAR(prop(sim, "gear/unit/side_friction_coeff"),
              0.8 * std::sin(2.8 * std::atan(x - 1.03 * (x - std::atan(x)))), 1e-9);
  // The table, interpolated between 5 and 10 deg.
  EXPECT_NEAR(prop(sim, "gear/unit[1]/side_friction_coeff"), 0.4 + (slip - 5.0) / 5.0 * 0.2, 1e-9);
  EXPECT_NEAR(prop(sim, "gear/unit/wheel-speed-fps"), 20.0, 1e-6);
  // The castered wheel turns into the velocity: no slip, steering angle = atan(v/u).
  EXPECT_NEAR(prop(sim, "gear/unit[2]/steering-angle-deg"), slip, 1e-6);
  EXPECT_NEAR(prop(sim, "gear/unit[2]/slip-angle-deg"), 0.0, 1e-6);
  EXPECT_NEAR(prop(sim, "gear/unit[2]/wheel-speed-fps"), std::hypot(20.0, 2.0), 1e-6);
}

TEST(GroundWheels, SteeringFollowsTheCommandOrAnFcsOverride) {
  auto sim = load_ground_aircraft(write_ground_aircraft(wheels(), ic_at(2.4)),
                                  {{"fcs/steer-cmd-norm", 0.5}});
  sim.run_ic();
  EXPECT_NEAR(prop(sim, "fcs/steer-pos-deg"), 5.0, 1e-12);  // 0.5 * max_steer 10 deg
  // An FCS writing fcs/steer-pos-deg overrides the command (JSBSim's property setter).
  State& s = sim.state();
  s.v[*sim.model().props.find("fcs/steer-pos-deg")] = 3.0;
  evaluate(sim.model(), s);
  EXPECT_NEAR(prop(sim, "fcs/steer-pos-deg"), 3.0, 1e-12);
  // A new command wins again.
  s.v[*sim.model().props.find("fcs/steer-cmd-norm")] = -1.0;
  evaluate(sim.model(), s);
  EXPECT_NEAR(prop(sim, "fcs/steer-pos-deg"), -10.0, 1e-12);
  // Fixed wheels have no steering property at all.
  EXPECT_FALSE(sim.model().props.find("fcs/steer-pos-deg[1]").has_value());
}

TEST(GroundWheels, HoldDownKeepsTheVehicleFixedToTheEarth) {
  // Dropped from 1 ft above its gear: with forces/hold-down it does not fall.
  auto sim = load_ground_aircraft(write_ground_aircraft(wheels(), ic_at(3.5)),
                                  {{"forces/hold-down", 1.0}});
  sim.run_ic();
  for (int i = 0; i < 120; ++i) ASSERT_TRUE(sim.step());
  EXPECT_NEAR(prop(sim, "position/h-agl-ft"), 3.5, 1e-6);
  EXPECT_EQ(prop(sim, "gear/wow"), 0.0);
}

}  // namespace
}  // namespace sortie::test
