// Bad input gets a message naming file, line and the problem, and a non-zero exit (issue 2).
// Each case writes a tiny deck into a temp root and runs the real executable on it.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/reference.h"

namespace {

namespace fs = std::filesystem;
using sortie::test::make_temp_dir;
using sortie::test::run_command;
using sortie::test::sortie_exe;
using sortie::test::write_file;

std::string aircraft(const std::string& extra) {
  return "<?xml version=\"1.0\"?>\n<fdm_config name=\"bad\">\n"
         "  <metrics><wingarea unit=\"FT2\">1</wingarea></metrics>\n"
         "  <mass_balance><ixx>1</ixx><iyy>1</iyy><izz>1</izz>\n"
         "    <emptywt unit=\"LBS\">10</emptywt></mass_balance>\n" +
         extra + "</fdm_config>\n";
}

// Runs `sortie run --aircraft=bad` on the given aircraft text; expects failure with all
// `needles` (file name, line, reason) in the output.
void expect_refused(const std::string& aircraft_xml, const std::vector<std::string>& needles,
                    const std::string& extra_args = "--end-time=1") {
  const fs::path root = make_temp_dir("badinput");
  write_file(root / "aircraft/bad/bad.xml", aircraft_xml);
  const auto r = run_command(
      sortie_exe().string() + " run --root=" + root.string() + " --aircraft=bad " + extra_args,
      root);
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_LT(r.exit_code, 128) << "crashed: " << r.output;
  for (const auto& n : needles)
    EXPECT_NE(r.output.find(n), std::string::npos) << n << "\n" << r.output;
  fs::remove_all(root);
}

TEST(BadInput, MalformedXml) {
  expect_refused("<fdm_config>\n<metrics>\n</fdm_config>\n", {"bad.xml:3", "malformed XML"});
}

TEST(BadInput, MissingInclude) {
  expect_refused(aircraft("  <system file=\"no_such_system\"/>\n"),
                 {"bad.xml:6", "no_such_system", "not found"});
}

TEST(BadInput, UnknownPropertyInFunction) {
  expect_refused(aircraft("  <aerodynamics><axis name=\"DRAG\"><function name=\"aero/d\">\n"
                          "    <property>aero/no-such-thing</property>\n"
                          "  </function></axis></aerodynamics>\n"),
                 {"bad.xml:7", "unknown property", "aero/no-such-thing"});
}

TEST(BadInput, UnknownUnit) {
  expect_refused(aircraft("  <external_reactions><force name=\"f\"><location unit=\"FURLONG\">\n"
                          "    <x>1</x></location></force></external_reactions>\n"),
                 {"bad.xml:7", "unknown unit", "FURLONG"});
}

TEST(BadInput, UnknownFunctionOperation) {
  expect_refused(aircraft("  <aerodynamics><axis name=\"DRAG\"><function name=\"aero/d\">\n"
                          "    <frobnicate><v>1</v></frobnicate>\n"
                          "  </function></axis></aerodynamics>\n"),
                 {"bad.xml:7", "frobnicate"});
}

TEST(BadInput, WrongArgumentCount) {
  expect_refused(aircraft("  <aerodynamics><axis name=\"DRAG\"><function name=\"aero/d\">\n"
                          "    <atan2><v>1</v></atan2>\n"
                          "  </function></axis></aerodynamics>\n"),
                 {"bad.xml:7", "atan2"});
}

TEST(BadInput, UnsortedTableBreakpoints) {
  expect_refused(aircraft("  <aerodynamics><axis name=\"DRAG\"><function name=\"aero/d\">\n"
                          "    <table><independentVar>aero/alpha-rad</independentVar>\n"
                          "      <tableData>\n 0.2 1\n 0.1 2\n </tableData></table>\n"
                          "  </function></axis></aerodynamics>\n"),
                 {"bad.xml:", "breakpoint"});
}

TEST(BadInput, InitFileForMissingAircraft) {
  const fs::path root = make_temp_dir("badinput");
  write_file(root / "scripts/s.xml",
             "<runscript><use aircraft=\"ghost\" initialize=\"reset00\"/>\n"
             "<run start=\"0\" end=\"1\" dt=\"0.01\"/></runscript>\n");
  const auto r = run_command(
      sortie_exe().string() + " run --root=" + root.string() + " --script=scripts/s.xml", root);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_LT(r.exit_code, 128) << r.output;
  EXPECT_NE(r.output.find("ghost"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not found"), std::string::npos) << r.output;
  fs::remove_all(root);
}

}  // namespace
