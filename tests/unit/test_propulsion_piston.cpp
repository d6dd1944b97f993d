// Piston engine (eng_io320) with the fixed-pitch prop_75in2f: propeller thrust and power from
// the C_THRUST/C_POWER tables at a chosen advance ratio, and engine power at known conditions
// against a hand calculation of FGPiston's formulas. Bad propulsion input fails the load.
#include <cmath>
#include <numbers>

#include "tests/unit/propulsion_fixture.h"

namespace sortie::test {
namespace {

std::string aircraft(const std::string& feeds = "<feed>0</feed>") {
  return R"(
<metrics><wingarea unit="FT2">1</wingarea></metrics>
<mass_balance><emptywt unit="LBS">1500</emptywt>
  <location name="CG" unit="IN"><x>0</x><y>0</y><z>0</z></location></mass_balance>
<propulsion>
  <engine file="eng_io320">)" +
         feeds + R"(
    <thruster file="prop_75in2f">
      <location unit="IN"><x>-37.7</x><y>0</y><z>26.6</z></location>
      <orient unit="DEG"><roll>0</roll><pitch>0</pitch><yaw>0</yaw></orient>
      <sense>1</sense>
    </thruster>
  </engine>
  <tank type="FUEL"><location unit="IN"><x>48</x><y>0</y><z>59</z></location>
    <capacity unit="LBS">130</capacity><contents unit="LBS">130</contents></tank>
</propulsion>)";
}

TEST(PropulsionPropeller, ThrustAndPowerFromTablesAtKnownJ) {
  Model m = compile_inline(aircraft());
  Air air;
  const double D = 75.0 / 12.0, n = 2000.0 / 60.0;
  air.u_fps = 0.55 * n * D;  // J = 0.55: halfway between the 0.5 and 0.6 table rows
  State s = make_state(m, air, 0.01);
  const EngineModel& e = m.propulsion.engines[0];
  ThrusterState& ts = s.propulsion.engines[0].thruster;
  ts.rpm = 2000.0;
  EngineInputs in = s.propulsion.inputs[0];
  gather_propulsion_inputs(m, s, 0.01, false, false);
  in = s.propulsion.inputs[0];
  const double power = 100.0 * 550.0;
  const double thrust = propeller_calculate(e.thruster, ts, in, power);
  EXPECT_NEAR(ts.J, 0.55, 1e-12);
  const double ct = (0.066 + 0.062) / 2, cp = (0.0530 + 0.0501) / 2;
  const double rho = air.rho;
  EXPECT_NEAR(thrust, ct * n * n * std::pow(D, 4) * rho, 1e-9);
  const double p_req = cp * n * n * n * std::pow(D, 5) * rho;
  EXPECT_NEAR(ts.power_required, p_req, 1e-7);
  // RPM from the torque left over: dn = (P - Preq) / omega / Ixx / (2 pi) * dt.
  const double omega = 2 * std::numbers::pi * n;
  const double rpm = (n + ((power - p_req) / omega / 1.67) / (2 * std::numbers::pi) * 0.01) * 60;
  EXPECT_NEAR(ts.rpm, rpm, 1e-9);
  // Engine torque reacts on the airframe about the thrust axis: -sense * P / omega.
  EXPECT_NEAR(ts.torque, -power / omega, 1e-9);
}

TEST(PropulsionPiston, PowerMatchesHandCalculation) {
  Model m = compile_inline(aircraft());
  State s = make_state(m, Air{}, 1.0);  // dt = man-press-lag: MAP reaches its target at once
  EngineState& es = s.propulsion.engines[0];
  es.running = true;
  es.magnetos = 3;
  es.thruster.rpm = 2000.0;
  es.fuel_flow_rate = 0.01;  // the previous frame had fuel flow (FGPiston checks it first)
  s.v[prop(m, "propulsion/engine/set-running")] = 1.0;
  s.v[prop(m, "fcs/throttle-pos-norm")] = 1.0;
  const double mixture = 0.87;
  s.v[prop(m, "fcs/mixture-pos-norm")] = mixture;
  // The starter is off; keep the propeller from changing RPM before power is read.
  gather_propulsion_inputs(m, s, 1.0, false, false);
  EngineInputs in = s.propulsion.inputs[0];
  piston_calculate(m.propulsion.engines[0], es, in, s.v.data());
  // Hand calculation (FGPiston: doMAP, doAirFlow, doFuelFlow, doEnginePower).
  const double p_amb = 2116.22 * 47.88, T = 518.67 / 1.8, rpm = 2000.0;
  const double stroke = 4.375, max_rpm = 2700.0, idle_rpm = 550.0;
  const double disp = 320.0 * 0.0254 * 0.0254 * 0.0254, ve0 = 0.85, cr = 8.5;  // [m^3]
  const double max_map = 28.5 * 3386.38, min_map = 10.0 * 3386.38, std_p = 101320.73;
  const double ze_rated = 100.0 / (max_rpm * stroke / 360);
  const double z_airbox = std_p * ze_rated / max_map - ze_rated;
  (void)min_map;
  (void)idle_rpm;
  const double speed = rpm * stroke / 360, ze = 100.0 / speed;
  const double map = p_amb * ze / (ze + z_airbox);  // throttle 1: no throttle impedance
  const double pmep = (map - p_amb) * ve0;
  const double ve = 0.3 / 1.3 + (cr - p_amb / map) / (1.3 * (cr - 1));
  const double m_dot_air = disp * rpm / 60 / 2 * ve0 * ve * map / (287.3 * T);
  const double phi = 1.3 * mixture * 101325.0 / p_amb;
  const double m_dot_fuel = m_dot_air * phi / 14.7;
  const double ff_pph = m_dot_fuel * 2.2046 * 3600;
  const double far = m_dot_fuel / m_dot_air;  // between the 0.06942 and 0.07786 rows
  const double me = 0.93103 + (far - 0.06942) / (0.07786 - 0.06942) * (1.0 - 0.93103);
  const double fmep = -(18400.0 * speed * 0.3048 + 46500.0);
  const double ihp = ff_pph / 0.32 * me - 1.5;
  const double hp = ihp + (pmep + fmep) * disp * rpm / (4.0 * 22371);
  EXPECT_NEAR(es.map, map, 1e-6);
  EXPECT_NEAR(es.fuel_flow_pph, ff_pph, 1e-9);
  EXPECT_NEAR(es.hp, hp, 1e-9);
  EXPECT_GT(hp, 80.0);  // a plausible 160 hp engine at 2000 rpm
  EXPECT_LT(hp, 160.0);
}

TEST(PropulsionPiston, StarterAndMagnetosStartTheEngine) {
  Model m = compile_inline(aircraft());
  State s = make_state(m, Air{}, 1.0 / 120);
  s.v[prop(m, "fcs/throttle-pos-norm")] = 0.2;
  s.v[prop(m, "fcs/mixture-pos-norm")] = 1.0;
  s.v[prop(m, "propulsion/magneto_cmd")] = 3;
  s.v[prop(m, "propulsion/starter_cmd")] = 1;
  const PropId running = prop(m, "propulsion/engine/set-running");
  const PropId rpm = prop(m, "propulsion/engine/engine-rpm");
  for (int i = 0; i < 600 && s.v[running] == 0.0; ++i) step(m, s, Discrete::kAdvance);
  EXPECT_EQ(s.v[running], 1.0);  // cranked past 0.8 idle rpm with spark and fuel
  EXPECT_GT(s.v[rpm], 0.8 * 550.0);
  const double fuel = s.v[prop(m, "propulsion/tank/contents-lbs")];
  for (int i = 0; i < 240; ++i) step(m, s, Discrete::kAdvance);
  EXPECT_LT(s.v[prop(m, "propulsion/tank/contents-lbs")], fuel);  // it burns fuel
  s.v[prop(m, "propulsion/magneto_cmd")] = 0;  // magnetos off: no spark, engine stops
  step(m, s, Discrete::kAdvance);
  EXPECT_EQ(s.v[running], 0.0);
}

TEST(PropulsionPiston, RunningInitialConditionSettlesTheEngine) {
  Model m = compile_inline(aircraft());
  State s = make_state(m, Air{}, 1.0 / 120);
  ASSERT_TRUE(propulsion_init_running(m, s, 0));
  EXPECT_EQ(s.v[prop(m, "propulsion/engine/set-running")], 1.0);
  EXPECT_EQ(s.v[prop(m, "fcs/mixture-pos-norm")], 1.0);
  // Settled at full throttle: power matches the propeller's absorbed power.
  const EngineState& es = s.propulsion.engines[0];
  EXPECT_NEAR(es.hp * 550.0, es.thruster.power_required, 1e-3 * es.thruster.power_required);
  EXPECT_GT(s.v[prop(m, "propulsion/engine/engine-rpm")], 2000.0);
  EXPECT_FALSE(propulsion_init_running(m, s, 3));
}

// Engine settings are properties: one written before the engine's first evaluation (as
// `--property` does) or before a reset is the one it runs with (JSBSim ties them to the engine).
// At full throttle the settled power falls with the volumetric efficiency.
TEST(PropulsionPiston, SettingsWrittenBeforeTheFirstEvaluationOrAResetHold) {
  Model m = compile_inline(aircraft());
  const PropId ve = prop(m, "propulsion/engine/volumetric-efficiency");
  const PropId hp = prop(m, "propulsion/engine/power-hp");
  State nominal = make_state(m, Air{}, 1.0 / 120);
  ASSERT_TRUE(propulsion_init_running(m, nominal, 0));
  const double ve0 = nominal.v[ve];
  EXPECT_GT(ve0, 0.5);
  // Before the first evaluation: the state is created with the written value.
  State fresh = make_state(m, Air{}, 1.0 / 120);  // the same set-up with the write kept
  fresh.v[ve] = 0.5 * ve0;
  fresh.propulsion = PropulsionState{};
  ensure_propulsion_state(m, fresh);
  EXPECT_EQ(fresh.v[ve], 0.5 * ve0);
  ASSERT_TRUE(propulsion_init_running(m, fresh, 0));
  EXPECT_EQ(fresh.propulsion.engines[0].vol_eff, 0.5 * ve0);
  EXPECT_LT(fresh.v[hp], 0.9 * nominal.v[hp]);
  // Before a reset: kept through it.
  nominal.v[ve] = 0.5 * ve0;
  reset_propulsion(m, nominal);
  EXPECT_EQ(nominal.propulsion.engines[0].vol_eff, 0.5 * ve0);
  EXPECT_EQ(nominal.v[ve], 0.5 * ve0);
}

void expect_load_error(const std::string& body, const std::string& what) {
  try {
    compile_inline(body);
    ADD_FAILURE() << "no LoadError for " << what;
  } catch (const LoadError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_NE(msg.find(".xml:"), std::string::npos) << msg;  // file:line
  }
}

TEST(PropulsionLoad, BadInputFailsWithFileAndLine) {
  expect_load_error(aircraft("<feed>3</feed>"), "feed tank 3 does not exist");
  expect_load_error("<propulsion><thruster file=\"direct\"/></propulsion>",
                    "must sit inside an <engine>");
  expect_load_error(
      "<propulsion><engine file=\"no_such_engine\"><thruster file=\"direct\"/>"
      "</engine></propulsion>",
      "not found");
  expect_load_error(
      "<propulsion><engine><warp_drive/><thruster file=\"direct\"/></engine>"
      "</propulsion>",
      "unknown engine type");
  expect_load_error("<propulsion><engine file=\"CFM56\"></engine></propulsion>", "no thruster");
  expect_load_error("<propulsion><tank type=\"WATER\"/></propulsion>", "unknown tank type");
}

}  // namespace
}  // namespace sortie::test
