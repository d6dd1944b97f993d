// A turbine with <injected>1</injected> and no Injection function loads (JSBSim reads the
// function only while water injection runs); commanding injection then leaves its thrust as
// it is (factor 1) instead of reading a missing slot. The engine file is written here.
#include <cmath>

#include "tests/unit/propulsion_fixture.h"

namespace sortie::test {
namespace {

const char* kEngine = R"(<turbine_engine name="jet">
  <milthrust> 10000 </milthrust> <bypassratio> 1.0 </bypassratio> <tsfc> 0.8 </tsfc>
  <idlen1> 30 </idlen1> <idlen2> 60 </idlen2> <maxn1> 100 </maxn1> <maxn2> 100 </maxn2>
  <augmented> 0 </augmented> <injected> 1 </injected> <injection-time> 30 </injection-time>
  <function name="IdleThrust"> <value> 0.05 </value> </function>
  <function name="MilThrust"> <value> 1.0 </value> </function>
</turbine_engine>)";

const char* kAircraft = R"(<fdm_config name="inj">
<metrics><wingarea unit="FT2">1</wingarea></metrics>
<mass_balance><emptywt unit="LBS">20000</emptywt>
  <location name="CG" unit="IN"><x>0</x><y>0</y><z>0</z></location></mass_balance>
<propulsion>
  <engine file="jet"> <feed>0</feed>
    <thruster file="direct"> <location unit="IN"><x>0</x><y>0</y><z>0</z></location> </thruster>
  </engine>
  <tank type="FUEL"><location unit="IN"><x>0</x><y>0</y><z>0</z></location>
    <capacity unit="LBS">5000</capacity><contents unit="LBS">5000</contents></tank>
</propulsion></fdm_config>)";

Model compile_with_engine() {
  const auto root = make_temp_dir("inj");
  write_file(root / "engine" / "jet.xml", kEngine);
  write_file(root / "engine" / "direct.xml", "<direct name=\"d\"/>");
  AircraftSource src{root / "aircraft" / "inj" / "inj.xml", root / "aircraft" / "inj",
                     parse_xml_string(kAircraft, "inj.xml")};
  std::vector<Element> directives;
  Model m = compile_model(src, default_paths(root), directives);
  m.props.finalize();
  return m;
}

TEST(PropulsionTurbineInjection, MissingInjectionFunctionMeansFactorOne) {
  const Model m = compile_with_engine();
  State s = make_state(m, Air{}, 0.01);
  s.integration_suspended = true;  // trim phase: thrust = IdleThrust * milthrust at throttle 0
  const double plain = step(m, s, Discrete::kAdvance)[0];
  // FGTurbine::Trim at throttle 0: milthrust * IdleThrust * (1 - bleed), no <bleed>: 500 lbs.
  EXPECT_NEAR(plain, 10000.0 * 0.05, 1e-9);
  s.v[prop(m, "propulsion/engine/injection_cmd")] = 1.0;
  const double injected = step(m, s, Discrete::kAdvance)[0];
  EXPECT_TRUE(std::isfinite(injected));
  EXPECT_DOUBLE_EQ(injected, plain);
}

}  // namespace
}  // namespace sortie::test
