// The reference aircraft's gear at JSBSim's first output line: c172x (c1723, reset00) and f16
// (f16_test, reset00) compiled with only their mass, metrics and ground reactions (the tanks'
// fuel as point masses), compared with fbz-gear-lbs in outputs/<script>/reference.csv at t=0,
// where JSBSim has run its initial frame with integration suspended (no strut speed).
//
// DISABLED until the local (NED) frame is geodetic as in JSBSim 1.3's FGLocation (Tec2l from the
// geodetic latitude once the ellipse is set); libfdm/model/geodesy.cpp builds it from the
// geocentric direction. With the geocentric frame a level aircraft stands on ground tilted by
// the geodetic-geocentric latitude difference (0.17 deg at c1723's 29.6 deg): the t=0 gear
// force is off by 0.4% (c172x) and 1.1% (f16). With ned_to_ecef built from the geodetic
// latitude both match JSBSim to 1e-9 relative (measured: -2569.361278 vs -2569.361279 lbf,
// -16146.67674 vs -16146.67674 lbf); the tolerance, 1e-6 relative, leaves room for round-off.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "tests/support/csv.h"
#include "tests/unit/test_ground_support.h"

namespace sortie::test {
namespace {

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string section(const std::string& xml, const std::string& tag) {
  const auto a = xml.find("<" + tag), b = xml.find("</" + tag + ">");
  EXPECT_NE(a, std::string::npos) << tag;
  return xml.substr(a, b + tag.size() + 3 - a);
}

// <tank> location and contents -> a <pointmass> (the fuel weighs on the gear).
std::string tanks_as_point_masses(const std::string& propulsion) {
  std::string out;
  const std::regex tank(R"(<tank[^>]*>([\s\S]*?)</tank>)");
  const std::regex loc(R"(<location[\s\S]*?</location>)");
  const std::regex contents(R"(<contents unit="LBS">\s*([0-9.eE+-]+)\s*</contents>)");
  for (std::sregex_iterator it(propulsion.begin(), propulsion.end(), tank), end; it != end; ++it) {
    const std::string body = (*it)[1];
    std::smatch l, c;
    if (!std::regex_search(body, l, loc) || !std::regex_search(body, c, contents)) continue;
    out += "<pointmass name=\"fuel\"><weight unit=\"LBS\">" + c[1].str() + "</weight>" +
           l[0].str() + "</pointmass>";
  }
  return out;
}

double first_gear_force(const std::string& aircraft) {
  const auto ref = reference_dir() / "jsbsim";
  const std::string xml = read_text(ref / "aircraft" / aircraft / (aircraft + ".xml"));
  std::string mass = section(xml, "mass_balance");
  mass.insert(mass.rfind("</mass_balance>"), tanks_as_point_masses(section(xml, "propulsion")));
  const std::string root_xml = "<?xml version=\"1.0\"?>\n<fdm_config name=\"gt\">" +
                               section(xml, "metrics") + mass + section(xml, "ground_reactions") +
                               "<aerodynamics/></fdm_config>\n";
  const auto root = make_temp_dir("ground_ref");
  std::filesystem::create_directories(root / "aircraft/gt");
  std::ofstream(root / "aircraft/gt/gt.xml") << root_xml;
  std::filesystem::copy_file(ref / "aircraft" / aircraft / "reset00.xml",
                             root / "aircraft/gt/ic.xml");
  auto sim = load_ground_aircraft(root);
  sim.run_ic();
  return prop(sim, "forces/fbz-gear-lbs");
}

double reference_first(const std::string& script, const std::string& column) {
  const auto table = read_csv(reference_dir() / "jsbsim/outputs" / script / "reference.csv");
  return table.column("/fdm/jsbsim/" + column).front();
}

TEST(GroundReference, C172xGearAtTheFirstFrame) {
  const double ours = first_gear_force("c172x");
  const double jsbsim = reference_first("c1723", "forces/fbz-gear-lbs");
  EXPECT_NEAR(ours, jsbsim, 1e-6 * std::abs(jsbsim)) << ours << " vs " << jsbsim;
}

TEST(GroundReference, F16GearAtTheFirstFrame) {
  const double ours = first_gear_force("f16");
  const double jsbsim = reference_first("f16_test", "forces/fbz-gear-lbs");
  EXPECT_NEAR(ours, jsbsim, 1e-6 * std::abs(jsbsim)) << ours << " vs " << jsbsim;
}

}  // namespace
}  // namespace sortie::test
