// `sortie check-model` and the <daveml> element of aircraft files, run through the real
// executable: bad DAVE-ML input is refused with file, line and reason (exit 2), failing check
// cases give exit 1, and an aircraft taking its aerodynamics from a DAVE-ML file flies them.
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "libfdm/sim/simulation.h"
#include "tests/support/csv.h"
#include "tests/support/reference.h"

namespace {

namespace fs = std::filesystem;
using sortie::test::make_temp_dir;
using sortie::test::run_command;
using sortie::test::sortie_exe;
using sortie::test::write_file;

// y = 3 x with one check case expecting y = `want` at x = 2; `extra` goes before </DAVEfunc>.
std::string model(double want, const std::string& extra = "") {
  return "<?xml version=\"1.0\"?>\n"
         "<DAVEfunc xmlns=\"http://daveml.org/2010/DAVEML\">\n"
         "<fileHeader name=\"tiny\"/>\n"
         "<variableDef name=\"input\" varID=\"x\" units=\"deg\"><isInput/></variableDef>\n"
         "<variableDef name=\"output\" varID=\"y\" units=\"nd\"><calculation>\n"
         "<math><apply><times/><ci>x</ci><cn>3</cn></apply></math></calculation>"
         "<isOutput/></variableDef>\n" +
         extra +
         "<checkData><staticShot name=\"two\"><checkInputs><signal><signalName>input</signalName>"
         "<signalUnits>deg</signalUnits><signalValue>2</signalValue></signal></checkInputs>"
         "<checkOutputs><signal><signalName>output</signalName><signalUnits>nd</signalUnits>"
         "<signalValue>" +
         std::to_string(want) +
         "</signalValue><tol>1e-9</tol></signal></checkOutputs></staticShot></checkData>\n"
         "</DAVEfunc>\n";
}

sortie::test::CommandResult check(const fs::path& dir, const std::string& text) {
  write_file(dir / "m.dml", text);
  return run_command(sortie_exe().string() + " check-model m.dml", dir);
}

TEST(DavemlCli, CheckModelPassesAndFails) {
  const fs::path dir = make_temp_dir("dml-cli");
  auto ok = check(dir, model(6.0));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(ok.output.find("1 of 1 check cases pass"), std::string::npos) << ok.output;
  auto bad = check(dir, model(6.5));
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find("output = 6, expected 6.5"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}

TEST(DavemlCli, BadModelsNameFileLineAndReason) {
  const fs::path dir = make_temp_dir("dml-cli-bad");
  struct Bad {
    std::string extra, needle;
  };
  const std::vector<Bad> cases = {
      {"<variableDef varID=\"z\"><calculation><math><apply><cosh/><ci>x</ci></apply></math>"
       "</calculation></variableDef>\n",
       "m.dml:7: unknown MathML element <cosh>"},
      {"<variableDef "
       "varID=\"z\"><calculation><math><ci>w</ci></math></calculation></variableDef>\n",
       "m.dml:7: reference to undefined variable \"w\""},
      {"<breakpointDef bpID=\"B\"><bpVals>1 2 3</bpVals></breakpointDef>\n"
       "<variableDef varID=\"z\"/>\n<function><independentVarRef varID=\"x\"/>"
       "<dependentVarRef varID=\"z\"/><functionDefn><griddedTableDef><breakpointRefs>"
       "<bpRef bpID=\"B\"/></breakpointRefs>\n<dataTable>1 2</dataTable></griddedTableDef>"
       "</functionDefn></function>\n",
       "m.dml:10: <dataTable> holds 2 values but its breakpoints need 3 = 3"},
  };
  for (const auto& c : cases) {
    auto r = check(dir, model(6.0, c.extra));
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(c.needle), std::string::npos) << c.needle << "\n" << r.output;
  }
  fs::remove_all(dir);
}

// An aircraft whose X force coefficient comes from a DAVE-ML file: CX = -0.573 alpha [rad]. The
// input is fed from a property in degrees (converted to the variable's radians); a bad mapping
// fails the load with the aircraft file's line.
std::string aircraft(const std::string& mapping) {
  return "<?xml version=\"1.0\"?>\n<fdm_config name=\"dm\">\n"
         "  <metrics><wingarea unit=\"FT2\">1</wingarea></metrics>\n"
         "  <mass_balance><ixx>1</ixx><iyy>1</iyy><izz>1</izz>\n"
         "    <emptywt unit=\"LBS\">10</emptywt></mass_balance>\n"
         "  <aerodynamics>\n    <daveml file=\"cx.dml\">\n" +
         mapping +
         "    </daveml>\n"
         "    <axis "
         "name=\"X\"><function><property>aero/coefficient/CX</property></function></axis>\n"
         "  </aerodynamics>\n</fdm_config>\n";
}

const char* kCx =
    "<?xml version=\"1.0\"?>\n<DAVEfunc><fileHeader name=\"cx\"/>\n"
    "<variableDef name=\"angleOfAttack\" varID=\"alpha\" units=\"rad\"><isInput/></variableDef>\n"
    "<variableDef name=\"aeroBodyForceCoefficient_X\" varID=\"cx\" units=\"nd\"><calculation>"
    "<math><apply><times/><cn>-0.573</cn><ci>alpha</ci></apply></math></calculation>"
    "</variableDef>\n</DAVEfunc>\n";

TEST(DavemlCli, AircraftTakesAerodynamicsFromDaveml) {
  const fs::path root = make_temp_dir("dml-aircraft");
  write_file(root / "aircraft/dm/cx.dml", kCx);
  write_file(
      root / "aircraft/dm/dm.xml",
      aircraft("      <input var=\"angleOfAttack\" property=\"aero/alpha-deg\" unit=\"DEG\"/>\n"
               "      <output var=\"cx\" property=\"aero/coefficient/CX\"/>\n"));
  auto r = run_command(
      sortie_exe().string() + " run --root=" + root.string() + " --aircraft=dm --end-time=0.1",
      root);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  write_file(root / "aircraft/dm/dm.xml",
             aircraft("      <input var=\"angleOfAttac\" property=\"aero/alpha-deg\"/>\n"));
  r = run_command(sortie_exe().string() + " run --root=" + root.string() + " --aircraft=dm", root);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("dm.xml:8: \"angleOfAttac\" is not a variable of"), std::string::npos)
      << r.output;
  write_file(root / "aircraft/dm/dm.xml",
             aircraft("      <input var=\"alpha\" property=\"aero/alpha-deg\" unit=\"FT\"/>\n"));
  r = run_command(sortie_exe().string() + " run --root=" + root.string() + " --aircraft=dm", root);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(
                "dm.xml:8: cannot convert between unit=\"FT\" and the variable's units \"rad\""),
            std::string::npos)
      << r.output;
  fs::remove_all(root);
}

}  // namespace
