// <documentation> and <description> text in the aircraft file's top level, <aerodynamics> and
// <external_reactions> is skipped as JSBSim skips it; another unknown element there is still
// refused at its line. Inline decks only.
#include <gtest/gtest.h>

#include <string>

#include "libfdm/parse/error.h"
#include "libfdm/sim/simulation.h"
#include "tests/support/reference.h"

namespace sortie {
namespace {

std::filesystem::path deck(const std::string& tag, const std::string& extra_aero) {
  const auto root = test::make_temp_dir("doc_" + tag);
  test::write_file(
      root / "aircraft" / "d" / "d.xml",
      "<fdm_config name=\"d\">\n"
      "<documentation> A test deck. </documentation>\n"
      "<metrics><wingarea unit=\"FT2\">10</wingarea><wingspan unit=\"FT\">1</wingspan>"
      "<chord unit=\"FT\">1</chord></metrics>\n"
      "<mass_balance><ixx unit=\"SLUG*FT2\">1</ixx><iyy unit=\"SLUG*FT2\">1</iyy>"
      "<izz unit=\"SLUG*FT2\">1</izz><emptywt unit=\"LBS\">100</emptywt>"
      "<location name=\"CG\" unit=\"IN\"><x>0</x><y>0</y><z>0</z></location></mass_balance>\n"
      "<external_reactions><description> none yet </description></external_reactions>\n"
      "<aerodynamics>\n<documentation> drag only </documentation>\n" +
          extra_aero +
          "<axis name=\"DRAG\"><function name=\"aero/coefficient/CD\"><product>"
          "<property>aero/qbar-psf</property><property>metrics/Sw-sqft</property>"
          "<value>0.5</value></product></function></axis>\n"
          "</aerodynamics>\n</fdm_config>\n");
  test::write_file(root / "aircraft" / "d" / "ic.xml",
                   "<initialize name=\"ic\"><altitude unit=\"FT\">5000</altitude>"
                   "<ubody unit=\"FT/SEC\">100</ubody></initialize>\n");
  return root;
}

Simulation load(const std::filesystem::path& root) {
  RunOptions o;
  o.root = root;
  o.aircraft = "d";
  o.initfile = "ic";
  o.outputs = false;
  return Simulation::load(o);
}

TEST(LoadDocumentation, SkippedWhereJsbsimSkipsIt) {
  Simulation sim = load(deck("ok", ""));
  sim.run_ic();
  const auto& p = sim.model().props;
  const auto& v = sim.state().v;
  // The deck still flies its one drag term: D = qbar * S * 0.5.
  EXPECT_NEAR(v[*p.find("aero/coefficient/CD")], v[*p.find("aero/qbar-psf")] * 10.0 * 0.5, 1e-9);
}

TEST(LoadDocumentation, OtherUnknownElementsStillFail) {
  try {
    load(deck("bad", "<mystery/>\n"));
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().line, 8);
    EXPECT_NE(std::string(e.what()).find("mystery"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sortie
