// Turbine (CFM56) with a direct thruster, two fuel tanks: thrust in the trim phase against
// FGTurbine::Trim's formula, force and moment of the direct thruster, N2 spool-up rate
// against FGSpoolUp, and fuel burn against the engine's own fuel flow (mass and CG).
#include <cmath>

#include "tests/unit/propulsion_fixture.h"

namespace sortie::test {
namespace {

const char* kAircraft = R"(
<metrics><wingarea unit="FT2">1</wingarea></metrics>
<mass_balance><emptywt unit="LBS">50000</emptywt>
  <location name="CG" unit="IN"><x>0</x><y>0</y><z>0</z></location></mass_balance>
<propulsion>
  <engine file="CFM56">
    <feed>0</feed><feed>1</feed>
    <thruster file="direct">
      <location unit="IN"><x>540</x><y>-193</y><z>-40</z></location>
      <orient unit="DEG"><roll>0</roll><pitch>0</pitch><yaw>0</yaw></orient>
    </thruster>
  </engine>
  <tank type="FUEL"><location unit="IN"><x>520</x><y>-80</y><z>-18</z></location>
    <capacity unit="LBS">10200</capacity><contents unit="LBS">10000</contents></tank>
  <tank type="FUEL"><location unit="IN"><x>480</x><y>80</y><z>-18</z></location>
    <radius unit="IN">30</radius>
    <capacity unit="LBS">10200</capacity><contents unit="LBS">6000</contents></tank>
</propulsion>)";

TEST(PropulsionTurbine, TrimThrustOfDirectThruster) {
  Model m = compile_inline(kAircraft);
  State s = make_state(m, Air{}, 0.01);
  s.integration_suspended = true;  // JSBSim's dT == 0: the turbine takes its trim phase
  Eigen::Vector3d M;
  const Eigen::Vector3d F = step(m, s, Discrete::kAdvance, &M);
  // FGTurbine::Trim at throttle 0: IdleThrust * MilThrust * (1 - bleed), bleed 0.04.
  const double idle = s.v[prop(m, "propulsion/engine/IdleThrust")];
  EXPECT_GT(idle, 0.0);
  const double expected = 20000.0 * idle * (1.0 - 0.04);
  EXPECT_NEAR(F[0], expected, 1e-9 * expected);
  EXPECT_NEAR(s.v[prop(m, "propulsion/engine/thrust-lbs")], expected, 1e-9 * expected);
  EXPECT_EQ(F[1], 0.0);
  EXPECT_EQ(F[2], 0.0);
  // Moment about the CG: r (body, ft) x F, r = (-540, -193, +40)/12 ft.
  EXPECT_NEAR(M[0], 0.0, 1e-9);
  EXPECT_NEAR(M[1], 40.0 / 12.0 * expected, 1e-9 * expected);
  EXPECT_NEAR(M[2], 193.0 / 12.0 * expected, 1e-9 * expected);
  // The reverser turns the thrust vector: cos(angle) of it remains.
  s.v[prop(m, "propulsion/engine/reverser-angle-rad")] = 2.0;
  const Eigen::Vector3d Fr = step(m, s, Discrete::kAdvance);
  EXPECT_NEAR(Fr[0], std::cos(2.0) * expected, 1e-9 * expected);
}

TEST(PropulsionTurbine, SpoolUpFollowsFGSpoolUp) {
  Model m = compile_inline(kAircraft);
  State s = make_state(m, Air{}, 0.01);
  s.integration_suspended = true;
  step(m, s, Discrete::kAdvance);  // RunIC: trim phase
  s.integration_suspended = false;
  s.v[prop(m, "propulsion/engine/set-running")] = 1.0;
  step(m, s, Discrete::kAdvance);  // leaves trim: running at idle, N2 = idlen2
  const PropId n2 = prop(m, "propulsion/engine/n2");
  EXPECT_DOUBLE_EQ(s.v[n2], 60.0);
  s.v[prop(m, "fcs/throttle-pos-norm")] = 1.0;
  step(m, s, Discrete::kAdvance);
  // N2 seeks 100 at delay / (1 + 3 (1 - n)^3 + (1 - sigma)), n = min(1, N2norm + 0.1),
  // delay = 90 / (bypass + 3) [%/s] (FGSpoolUp, factor 1 for N2 up).
  const double delay = 90.0 / (5.9 + 3.0);
  const double n = 0.1;
  const double rate = delay / (1 + 3 * (1 - n) * (1 - n) * (1 - n));
  EXPECT_NEAR(s.v[n2], 60.0 + 0.01 * rate, 1e-12);
  // The lag: after one second N2 is still far below its target.
  for (int i = 0; i < 100; ++i) step(m, s, Discrete::kAdvance);
  EXPECT_LT(s.v[n2], 70.0);
  EXPECT_GT(s.v[n2], 60.0 + 1.0 * rate * 0.99);
}

TEST(PropulsionTurbine, FuelBurnMatchesFuelFlowAndMovesMass) {
  Model m = compile_inline(kAircraft);
  State s = make_state(m, Air{}, 0.01);
  s.integration_suspended = true;
  step(m, s, Discrete::kAdvance);
  s.integration_suspended = false;
  s.v[prop(m, "propulsion/engine/set-running")] = 1.0;
  s.v[prop(m, "fcs/throttle-pos-norm")] = 0.8;
  const PropId c0 = prop(m, "propulsion/tank/contents-lbs");
  const PropId c1 = prop(m, "propulsion/tank[1]/contents-lbs");
  const PropId ff = prop(m, "propulsion/engine/fuel-flow-rate-pps");
  double burnt = 0.0;
  for (int i = 0; i < 500; ++i) {
    step(m, s, Discrete::kAdvance);
    burnt += s.v[ff] * 0.01;  // fuel-flow-rate-pps is the rate this frame burnt at
  }
  EXPECT_GT(burnt, 1.0);
  // Both tanks have priority 1: each gives half.
  EXPECT_NEAR(10000.0 - s.v[c0], burnt / 2, 1e-9);
  EXPECT_NEAR(6000.0 - s.v[c1], burnt / 2, 1e-9);
  EXPECT_NEAR(s.v[prop(m, "propulsion/engine/fuel-used-lbs")], burnt, 1e-9);
  EXPECT_NEAR(s.v[prop(m, "propulsion/total-fuel-lbs")], 16000.0 - burnt, 1e-9);
  // Mass of the tanks: weight, moment and inertia about a CG at the origin.
  double w = 0;
  Eigen::Vector3d mom;
  Eigen::Matrix3d J;
  propulsion_tank_mass(m, s, Eigen::Vector3d::Zero(), w, mom, J);
  const double a = s.v[c0], b = s.v[c1];
  EXPECT_NEAR(w, a + b, 1e-9);
  EXPECT_NEAR(mom[0], 520 * a + 480 * b, 1e-6);
  EXPECT_NEAR(mom[1], -80 * a + 80 * b, 1e-6);
  // Ixx = sum m (y^2 + z^2) + the second tank's own 0.4 m r^2 [slug ft^2].
  const double slug = 1.0 / 32.174049;
  const double ixx = slug * (a * (80 * 80 + 18 * 18) + b * (80 * 80 + 18 * 18)) / 144.0 +
                     slug * b * 0.4 * 30 * 30 / 144.0;
  EXPECT_NEAR(J(0, 0), ixx, 1e-9 * ixx);
  // A script writing contents is clamped to the capacity, as FGTank::SetContents.
  s.v[c0] = 20000.0;
  propulsion_tank_mass(m, s, Eigen::Vector3d::Zero(), w, mom, J);
  EXPECT_EQ(s.v[c0], 10200.0);
}

TEST(PropulsionTurbine, HoldLeavesStateAndSteadySettles) {
  Model m = compile_inline(kAircraft);
  State s = make_state(m, Air{}, 0.01);
  s.integration_suspended = true;
  step(m, s, Discrete::kAdvance);
  s.integration_suspended = false;
  s.v[prop(m, "propulsion/engine/set-running")] = 1.0;
  step(m, s, Discrete::kAdvance);
  s.v[prop(m, "fcs/throttle-pos-norm")] = 1.0;
  const PropId n2 = prop(m, "propulsion/engine/n2");
  const double before = s.v[n2];
  const double contents = s.v[prop(m, "propulsion/tank/contents-lbs")];
  step(m, s, Discrete::kHold);
  EXPECT_EQ(s.propulsion.engines[0].n2, before);
  EXPECT_EQ(s.v[prop(m, "propulsion/tank/contents-lbs")], contents);
  const Eigen::Vector3d F = step(m, s, Discrete::kSteady);
  EXPECT_NEAR(s.v[n2], 100.0, 1e-6);                                  // settled at full throttle
  EXPECT_EQ(s.v[prop(m, "propulsion/tank/contents-lbs")], contents);  // trim burns no fuel
  EXPECT_GT(F[0], 0.0);
}

}  // namespace
}  // namespace sortie::test
