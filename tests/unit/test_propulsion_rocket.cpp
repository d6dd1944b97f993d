// Rockets: a liquid engine's thrust is Isp times the propellant flow of the previous frame and
// it draws fuel and oxidizer in its mixture ratio; a solid motor follows its thrust table
// against the propellant burnt, with fuel flow = vacuum thrust / Isp (FGRocket). The nozzle
// subtracts ambient pressure times its exit area (FGNozzle).
#include "tests/unit/propulsion_fixture.h"

namespace sortie::test {
namespace {

const char* kLiquid = R"(
<metrics><wingarea unit="FT2">1</wingarea></metrics>
<mass_balance><emptywt unit="LBS">1000</emptywt>
  <location name="CG" unit="IN"><x>0</x><y>0</y><z>0</z></location></mass_balance>
<propulsion>
  <engine>
    <rocket_engine name="liquid">
      <isp>300</isp>
      <propflowmax unit="LBS/SEC">10</propflowmax>
      <mixtureratio>2</mixtureratio>
    </rocket_engine>
    <feed>0</feed><feed>1</feed>
    <thruster>
      <nozzle name="bell"><area unit="FT2">0.5</area></nozzle>
      <location unit="IN"><x>100</x><y>0</y><z>0</z></location>
      <orient unit="DEG"><roll>0</roll><pitch>0</pitch><yaw>0</yaw></orient>
    </thruster>
  </engine>
  <tank type="FUEL"><location unit="IN"><x>0</x><y>0</y><z>0</z></location>
    <capacity unit="LBS">500</capacity><contents unit="LBS">500</contents></tank>
  <tank type="OXIDIZER"><location unit="IN"><x>0</x><y>0</y><z>0</z></location>
    <capacity unit="LBS">1000</capacity><contents unit="LBS">1000</contents></tank>
</propulsion>)";

const char* kSolid = R"(
<metrics><wingarea unit="FT2">1</wingarea></metrics>
<mass_balance><emptywt unit="LBS">1000</emptywt>
  <location name="CG" unit="IN"><x>0</x><y>0</y><z>0</z></location></mass_balance>
<propulsion>
  <engine>
    <rocket_engine name="solid">
      <isp>250</isp>
      <thrust_table name="propulsion/thrust_prop_remain" type="internal">
        <tableData>
          0   1000
          10  2000
          20  0
        </tableData>
      </thrust_table>
    </rocket_engine>
    <feed>0</feed>
    <thruster file="direct">
      <location unit="IN"><x>0</x><y>0</y><z>0</z></location>
    </thruster>
  </engine>
  <tank type="FUEL"><location unit="IN"><x>0</x><y>0</y><z>0</z></location>
    <capacity unit="LBS">15</capacity><contents unit="LBS">15</contents></tank>
</propulsion>)";

TEST(PropulsionRocket, LiquidThrustIsIspTimesFlowAndUsesBothPropellants) {
  Model m = compile_inline(kLiquid);
  const double dt = 0.01;
  State s = make_state(m, Air{}, dt);
  s.v[prop(m, "fcs/throttle-pos-norm")] = 1.0;
  Eigen::Vector3d F = step(m, s, Discrete::kAdvance);
  EXPECT_EQ(F[0], 0.0);  // nothing has flowed before the first frame
  F = step(m, s, Discrete::kAdvance);
  EXPECT_NEAR(s.v[prop(m, "propulsion/engine/vacuum-thrust_lbs")], 300.0 * 10.0, 1e-9);
  EXPECT_NEAR(F[0], 3000.0 - 2116.22 * 0.5, 1e-9);  // nozzle: minus P_amb * area
  for (int i = 0; i < 98; ++i) step(m, s, Discrete::kAdvance);
  // 100 frames at 10 lbs/s, oxidizer:fuel = 2:1.
  EXPECT_NEAR(s.v[prop(m, "propulsion/tank/contents-lbs")], 500.0 - 100 * dt * 10.0 / 3.0, 1e-9);
  EXPECT_NEAR(s.v[prop(m, "propulsion/tank[1]/contents-lbs")], 1000.0 - 100 * dt * 20.0 / 3.0,
              1e-9);
  EXPECT_NEAR(s.v[prop(m, "propulsion/total-oxidizer-lbs")], 1000.0 - 100 * dt * 20.0 / 3.0, 1e-9);
  EXPECT_NEAR(s.v[prop(m, "propulsion/engine/oxi-flow-rate-pps")], 20.0 / 3.0, 1e-12);
}

TEST(PropulsionRocket, SolidMotorFollowsItsThrustTable) {
  Model m = compile_inline(kSolid);
  const double dt = 0.01;
  State s = make_state(m, Air{}, dt);
  s.v[prop(m, "fcs/throttle-pos-norm")] = 1.0;  // ignition
  Eigen::Vector3d F = step(m, s, Discrete::kAdvance);
  EXPECT_NEAR(F[0], 1000.0, 1e-9);              // table at 0 lbs burnt
  s.v[prop(m, "fcs/throttle-pos-norm")] = 0.0;  // a lit motor ignores the throttle
  F = step(m, s, Discrete::kAdvance);
  const double burnt = 1000.0 / 250.0 * dt;  // fuel flow = vacuum thrust / Isp
  EXPECT_NEAR(F[0], 1000.0 + 100.0 * burnt, 1e-9);
  EXPECT_NEAR(s.v[prop(m, "propulsion/engine/fuel-flow-rate-pps")], F[0] / 250.0, 1e-12);
  double used = 0.0;
  for (int i = 0; i < 2000; ++i) {
    step(m, s, Discrete::kAdvance);
    used = 15.0 - s.v[prop(m, "propulsion/tank/contents-lbs")];
  }
  EXPECT_NEAR(used, 15.0, 1e-9);  // burnt out: the tank is empty and thrust is gone
  EXPECT_EQ(step(m, s, Discrete::kAdvance)[0], 0.0);
  EXPECT_GT(s.v[prop(m, "propulsion/engine/total-impulse")], 15.0 * 250.0 * 0.99);
}

}  // namespace
}  // namespace sortie::test
