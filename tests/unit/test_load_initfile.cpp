// File names of the initialization file, the script and --logdirectivefile: ".xml" is appended
// only when the name has no extension (JSBSim's FGXMLFileRead::LoadXMLDocument), so
// initialize="ic.xml" names ic.xml, not ic.xml.xml, and "scripts/s" names scripts/s.xml. The
// deck is written inline here.
#include <gtest/gtest.h>

#include <string>

#include "libfdm/parse/error.h"
#include "libfdm/sim/simulation.h"
#include "tests/support/reference.h"

namespace sortie {
namespace {

std::filesystem::path deck() {
  const auto root = test::make_temp_dir("initfile");
  test::write_file(root / "aircraft" / "a" / "a.xml",
                   "<fdm_config name=\"a\">\n"
                   "<metrics><wingarea unit=\"FT2\">1</wingarea><wingspan unit=\"FT\">1</wingspan>"
                   "<chord unit=\"FT\">1</chord></metrics>\n"
                   "<mass_balance><ixx unit=\"SLUG*FT2\">1</ixx><iyy unit=\"SLUG*FT2\">1</iyy>"
                   "<izz unit=\"SLUG*FT2\">1</izz><emptywt unit=\"LBS\">100</emptywt>"
                   "<location name=\"CG\" unit=\"IN\"><x>0</x><y>0</y><z>0</z></location>"
                   "</mass_balance>\n"
                   "</fdm_config>\n");
  test::write_file(root / "aircraft" / "a" / "ic.xml",
                   "<initialize name=\"ic\"><altitude unit=\"FT\">1234</altitude>"
                   "<ubody unit=\"FT/SEC\">50</ubody></initialize>\n");
  test::write_file(root / "scripts" / "s.xml",
                   "<runscript name=\"s\"><use aircraft=\"a\" initialize=\"ic.xml\"/>"
                   "<run start=\"0\" end=\"1\" dt=\"0.01\"/></runscript>\n");
  return root;
}

double altitude_after_ic(RunOptions o) {
  o.outputs = false;
  Simulation sim = Simulation::load(o);
  sim.run_ic();
  return sim.state().v[*sim.model().props.find("position/h-sl-ft")];
}

TEST(LoadInitfile, NameWithExtensionIsTakenAsIs) {
  const auto root = deck();
  RunOptions a;
  a.root = root;
  a.aircraft = "a";
  a.initfile = "ic.xml";
  EXPECT_NEAR(altitude_after_ic(a), 1234.0, 1e-6);  // IC altitude, read back after RunIC
  a.initfile = "ic";
  EXPECT_NEAR(altitude_after_ic(a), 1234.0, 1e-6);
  RunOptions s;
  s.root = root;
  s.script = "scripts/s.xml";
  EXPECT_NEAR(altitude_after_ic(s), 1234.0, 1e-6);
}

// The same rule for the script and a --logdirectivefile: "scripts/s" names scripts/s.xml.
TEST(LoadInitfile, ScriptAndDirectiveWithoutExtensionGetXml) {
  const auto root = deck();
  test::write_file(root / "out.xml",
                   "<output name=\"o.csv\" type=\"CSV\" rate=\"1\">"
                   "<property>position/h-sl-ft</property></output>\n");
  RunOptions s;
  s.root = root;
  s.script = "scripts/s";
  s.logdirectives = {"out"};
  EXPECT_NEAR(altitude_after_ic(s), 1234.0, 1e-6);
}

TEST(LoadInitfile, MissingFileNamesThePathTried) {
  RunOptions a;
  a.root = deck();
  a.aircraft = "a";
  a.initfile = "nothere";
  try {
    altitude_after_ic(a);
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("nothere.xml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sortie
