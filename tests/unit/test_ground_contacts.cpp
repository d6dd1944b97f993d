// Gear and structure contacts against closed-form answers: a tricycle settled on flat ground,
// the strut force for a known compression and rate, friction holding a braked aircraft, a
// structure impact, retracted gear.
#include <gtest/gtest.h>

#include <cmath>

#include "libfdm/sim/dynamics.h"
#include "tests/unit/test_ground_support.h"

namespace sortie::test {
namespace {

// Nose 0.25 W at x=20 in, mains 0.375 W each at x=100 in, CG x=80 in: 0.1 ft compression each
// (W = 2000 lbf), 2.5 ft below the CG; damping near critical.
std::string tricycle(const std::string& main_extra = "") {
  return bogey("nose", 20, 0, -30, 5000, 600, "<max_steer unit=\"DEG\">10</max_steer>") +
         bogey("left", 100, -40, -30, 7500, 900, "<brake_group>LEFT</brake_group>" + main_extra) +
         bogey("right", 100, 40, -30, 7500, 900, "<brake_group>RIGHT</brake_group>" + main_extra);
}

void run_for(Simulation& sim, double seconds) {
  const int n = static_cast<int>(std::lround(seconds / sim.state().dt));
  for (int i = 0; i < n; ++i) ASSERT_TRUE(sim.step()) << sim.status_message();
}

// At rest on the Earth the net force is the centripetal one: m * omega x (omega x r).
double centripetal_z_lbf(const Simulation& sim) {
  const Model& m = sim.model();
  const State& s = sim.state();
  const Eigen::Vector3d w(0.0, 0.0, m.planet.rotation_rad_s);
  const Eigen::Vector3d r(prop(sim, "position/ecef-x-ft"), prop(sim, "position/ecef-y-ft"),
                          prop(sim, "position/ecef-z-ft"));
  (void)s;
  // Level at the equator on longitude 0: body z is -ECEF x.
  return -prop(sim, "inertia/mass-slugs") * w.cross(w.cross(r))[0];
}

TEST(GroundContacts, TricycleSettlesWithGearCarryingTheWeight) {
  auto sim = load_ground_aircraft(write_ground_aircraft(tricycle(), ic_at(2.45)));
  sim.run_ic();
  run_for(sim, 8.0);
  const double W = prop(sim, "inertia/weight-lbs");
  const double fz = prop(sim, "forces/fbz-gear-lbs");
  const double expected = -(prop(sim, "forces/fbz-weight-lbs") - centripetal_z_lbf(sim));
  // Tolerance: 0.1% of the weight (the task's acceptance figure).
  EXPECT_NEAR(fz, expected, 1e-3 * W);
  EXPECT_NEAR(fz, -W, 0.006 * W);  // gravity at the equator is ~0.3% below 32.174 ft/s^2
  EXPECT_NEAR(prop(sim, "forces/fbx-gear-lbs"), 0.0, 1e-3 * W);
  EXPECT_NEAR(prop(sim, "forces/fby-gear-lbs"), 0.0, 1e-3 * W);
  // Net moment ~0: 0.1% of W times a 1 ft arm.
  for (const char* n : {"moments/l-gear-lbsft", "moments/m-gear-lbsft", "moments/n-gear-lbsft"})
    EXPECT_NEAR(prop(sim, n), 0.0, 2.0) << n;
  // Load split by the lever rule: nose 25%, mains 37.5% each (compression = load / spring).
  EXPECT_NEAR(prop(sim, "gear/unit/compression-ft") * 5000, 0.25 * -fz, 2e-3 * W);
  EXPECT_NEAR(prop(sim, "gear/unit[1]/compression-ft") * 7500, 0.375 * -fz, 2e-3 * W);
  EXPECT_EQ(prop(sim, "gear/wow"), 1.0);
  EXPECT_EQ(prop(sim, "gear/unit[2]/WOW"), 1.0);
  EXPECT_EQ(prop(sim, "gear/num-units"), 3.0);
  EXPECT_LT(std::abs(prop(sim, "velocities/u-fps")), 1e-3);
  EXPECT_LT(std::abs(prop(sim, "velocities/w-fps")), 1e-3);
}

TEST(GroundContacts, BrakesHoldAgainstASlopeSizedPushRollingDoesNot) {
  const std::string push =
      "<external_reactions><force name=\"push\" frame=\"BODY\"><location unit=\"IN\"><x>80</x>"
      "<y>0</y><z>0</z></location><direction><x>1</x><y>0</y><z>0</z></direction></force>"
      "</external_reactions>";
  const auto root = write_ground_aircraft(tricycle(), ic_at(2.4), push);
  // 100 lbf = a 2.9 deg slope for 2000 lbf; braked mains can give 0.8 * 1500 lbf.
  auto held = load_ground_aircraft(root, {{"external_reactions/push/magnitude", 100.0},
                                          {"fcs/left-brake-cmd-norm", 1.0},
                                          {"fcs/right-brake-cmd-norm", 1.0}});
  held.run_ic();
  run_for(held, 5.0);
  EXPECT_LT(std::abs(prop(held, "velocities/u-fps")), 1e-3);
  // Along body x, friction balances the push and the weight component of the small pitch the
  // push causes (the push acts 2.5 ft above the ground).
  EXPECT_NEAR(prop(held, "forces/fbx-gear-lbs") + 100.0 + prop(held, "forces/fbx-weight-lbs"), 0.0,
              0.05);
  EXPECT_LT(prop(held, "forces/fbx-gear-lbs"), -95.0);
  // Without brakes only rolling friction (0.02 * 2000 = 40 lbf) resists: it rolls away at
  // (100 - 40) / m ~ 0.97 ft/s^2.
  auto rolls = load_ground_aircraft(root, {{"external_reactions/push/magnitude", 100.0}});
  rolls.run_ic();
  run_for(rolls, 2.0);
  const double m = prop(rolls, "inertia/mass-slugs");
  EXPECT_NEAR(prop(rolls, "velocities/u-fps"), 2.0 * (100.0 - 0.02 * 1988.0) / m, 0.05);
}

// One wheel under the CG: the strut force for a known compression and rate, one evaluation.
double strut_force_for(const std::string& damping, double w_fps, double& compression,
                       double& speed) {
  const std::string c =
      "<contact type=\"BOGEY\" name=\"w\"><location unit=\"IN\"><x>80</x><y>0</y><z>-30</z>"
      "</location><spring_coeff unit=\"LBS/FT\">10000</spring_coeff>" +
      damping + "</contact>";
  auto sim = load_ground_aircraft(write_ground_aircraft(c, ic_at(2.3, w_fps)));
  sim.run_ic();
  State& s = sim.state();
  s.integration_suspended = false;  // the same position, now with a time step
  evaluate(sim.model(), s, Discrete::kHold);
  compression = prop(sim, "gear/unit/compression-ft");
  speed = prop(sim, "gear/unit/compression-velocity-fps");
  return prop(sim, "forces/fbz-gear-lbs");
}

TEST(GroundContacts, StrutForceMatchesSpringAndDamperByHand) {
  const std::string linear =
      "<damping_coeff unit=\"LBS/FT/SEC\">500</damping_coeff>"
      "<damping_coeff_rebound unit=\"LBS/FT/SEC\">1000</damping_coeff_rebound>";
  double c = 0.0, v = 0.0;
  // Compressing at 2 ft/s: F = -(k c + b v).
  double fz = strut_force_for(linear, 2.0, c, v);
  EXPECT_NEAR(c, 0.2, 1e-6);  // 2.5 ft leg, CG 2.3 ft above the terrain
  EXPECT_NEAR(v, 2.0, 1e-9);
  EXPECT_NEAR(fz, -(10000 * c + 500 * 2.0), 1e-6);
  // Extending at 1 ft/s uses the rebound coefficient.
  fz = strut_force_for(linear, -1.0, c, v);
  EXPECT_NEAR(v, -1.0, 1e-9);
  EXPECT_NEAR(fz, -(10000 * c - 1000 * 1.0), 1e-6);
  // SQUARE law: b v^2, rebound -b_r v^2 (as FGLGear::ComputeVerticalStrutForce).
  const std::string square =
      "<damping_coeff type=\"SQUARE\" unit=\"LBS/FT2/SEC2\">300</damping_coeff>"
      "<damping_coeff_rebound type=\"SQUARE\" unit=\"LBS/FT2/SEC2\">600</damping_coeff_rebound>";
  fz = strut_force_for(square, 2.0, c, v);
  EXPECT_NEAR(fz, -(10000 * c + 300 * 4.0), 1e-6);
  fz = strut_force_for(square, -1.0, c, v);
  EXPECT_NEAR(fz, -(10000 * c - 600 * 1.0), 1e-6);
  // A strut that would pull the aircraft down gives no force.
  fz = strut_force_for(linear, -20.0, c, v);  // 1000 * 20 > k c = 2000
  EXPECT_EQ(fz, 0.0);
}

TEST(GroundContacts, StructureImpactIsDetectedWhenTheNoseReachesTheGround) {
  // mk82-like: two STRUCTURE points on the body axis, dropped from 10 ft at 20 ft/s down.
  const std::string c =
      "<contact type=\"STRUCTURE\" name=\"nose\"><location unit=\"IN\"><x>0</x><y>0</y>"
      "<z>0</z></location><spring_coeff unit=\"LBS/FT\">10000</spring_coeff>"
      "<damping_coeff unit=\"LBS/FT/SEC\">200000</damping_coeff></contact>"
      "<contact type=\"STRUCTURE\" name=\"tail\"><location unit=\"IN\"><x>160</x><y>0</y>"
      "<z>0</z></location><spring_coeff unit=\"LBS/FT\">10000</spring_coeff>"
      "<damping_coeff unit=\"LBS/FT/SEC\">200000</damping_coeff></contact>";
  auto sim = load_ground_aircraft(write_ground_aircraft(c, ic_at(10.0, 20.0)));
  sim.run_ic();
  EXPECT_EQ(prop(sim, "contact/unit/WOW"), 0.0);
  double t_contact = -1.0;
  while (sim.state().t < 2.0 && t_contact < 0.0) {
    ASSERT_TRUE(sim.step());
    if (prop(sim, "contact/unit/WOW") == 1.0) t_contact = sim.state().t;
  }
  // 10 = 20 t + g t^2 / 2 -> t = 0.4417 s (g = 32.09 at the equator); one frame of slack.
  const double g = 32.09;
  const double t_expected = (-20.0 + std::sqrt(400.0 + 2.0 * g * 10.0)) / g;
  EXPECT_NEAR(t_contact, t_expected, 1.5 * sim.state().dt);
  EXPECT_EQ(prop(sim, "contact/unit[1]/WOW"), 1.0);
  EXPECT_EQ(prop(sim, "gear/wow"), 0.0);  // structure contacts are not wheels
  EXPECT_GT(prop(sim, "forces/fbz-gear-lbs"), -1e9);
  EXPECT_LT(prop(sim, "forces/fbz-gear-lbs"), 0.0);  // pushing up
}

TEST(GroundContacts, RetractedGearGivesNoForce) {
  const std::string retractable = "<retractable>1</retractable>";
  const auto root =
      write_ground_aircraft(bogey("w", 80, 0, -30, 10000, 500, retractable), ic_at(2.3));
  auto down = load_ground_aircraft(root);
  down.run_ic();
  EXPECT_NEAR(prop(down, "forces/fbz-gear-lbs"), -10000.0 * prop(down, "gear/unit/compression-ft"),
              1e-6);
  EXPECT_NEAR(prop(down, "gear/unit/compression-ft"), 0.2, 1e-6);
  EXPECT_EQ(prop(down, "gear/unit/pos-norm"), 1.0);
  auto up = load_ground_aircraft(root, {{"gear/gear-pos-norm", 0.0}});
  up.run_ic();
  EXPECT_EQ(prop(up, "forces/fbz-gear-lbs"), 0.0);
  EXPECT_EQ(prop(up, "moments/m-gear-lbsft"), 0.0);
  // The unit's own position when gear/gear-pos-norm stays at 1.
  auto unit_up = load_ground_aircraft(root, {{"gear/unit/pos-norm", 0.5}});
  unit_up.run_ic();
  EXPECT_EQ(prop(unit_up, "forces/fbz-gear-lbs"), 0.0);
}

}  // namespace
}  // namespace sortie::test
