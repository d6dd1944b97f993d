// Bad flight-control input through the real executable: the load fails with the file, the line
// and the reason (issue 3: unknown component type, missing required element, unknown property).
#include <gtest/gtest.h>

#include <fstream>

#include "tests/support/reference.h"

namespace {

namespace fs = std::filesystem;
using sortie::test::make_temp_dir;
using sortie::test::run_command;
using sortie::test::sortie_exe;
using sortie::test::write_file;

std::string aircraft(const std::string& fcs) {
  return "<?xml version=\"1.0\"?>\n<fdm_config name=\"bad\">\n"
         "  <metrics><wingarea unit=\"FT2\">1</wingarea></metrics>\n"
         "  <mass_balance><ixx>1</ixx><iyy>1</iyy><izz>1</izz>\n"
         "    <emptywt unit=\"LBS\">10</emptywt></mass_balance>\n"
         "  <flight_control name=\"fcs\">\n  <channel name=\"c\">\n" +
         fcs + "  </channel>\n  </flight_control>\n</fdm_config>\n";
}

struct Result {
  int exit_code;
  std::string output;
};

Result run(const std::string& aircraft_xml, const std::string& system_file = "") {
  const fs::path root = make_temp_dir("fcsbad");
  write_file(root / "aircraft/bad/bad.xml", aircraft_xml);
  if (!system_file.empty()) write_file(root / "aircraft/bad/Systems/extra.xml", system_file);
  const auto r = run_command(
      sortie_exe().string() + " run --root=" + root.string() + " --aircraft=bad --end-time=0.1",
      root);
  fs::remove_all(root);
  return {r.exit_code, r.output};
}

void expect_refused(const Result& r, const std::vector<std::string>& needles) {
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_LT(r.exit_code, 128) << "crashed: " << r.output;
  for (const auto& n : needles)
    EXPECT_NE(r.output.find(n), std::string::npos) << n << "\n" << r.output;
}

TEST(FcsBadInput, UnknownComponentType) {
  expect_refused(run(aircraft("    <lag_filtre name=\"x\"><input>fcs/elevator-cmd-norm</input>"
                              "</lag_filtre>\n")),
                 {"bad.xml:8", "unknown flight-control component <lag_filtre>"});
}

TEST(FcsBadInput, MissingRequiredElement) {
  expect_refused(run(aircraft("    <aerosurface_scale name=\"x\">\n"
                              "      <input>fcs/elevator-cmd-norm</input>\n"
                              "    </aerosurface_scale>\n")),
                 {"bad.xml:8", "needs a <range>"});
  expect_refused(run(aircraft("    <pid name=\"p\"><kp>1</kp></pid>\n")),
                 {"bad.xml:8", "needs an <input>"});
}

TEST(FcsBadInput, UnknownProperty) {
  expect_refused(run(aircraft("    <summer name=\"s\">\n"
                              "      <input>fcs/no-such-command</input>\n"
                              "    </summer>\n")),
                 {"bad.xml:9", "fcs/no-such-command"});
}

TEST(FcsBadInput, ErrorInAnIncludedSystemFile) {
  const std::string ac =
      "<?xml version=\"1.0\"?>\n<fdm_config name=\"bad\">\n"
      "  <metrics><wingarea unit=\"FT2\">1</wingarea></metrics>\n"
      "  <mass_balance><ixx>1</ixx><iyy>1</iyy><izz>1</izz>\n"
      "    <emptywt unit=\"LBS\">10</emptywt></mass_balance>\n"
      "  <system file=\"extra\"/>\n</fdm_config>\n";
  expect_refused(run(ac,
                     "<system name=\"e\">\n<channel name=\"c\">\n"
                     "<kinematic name=\"k\"><input>fcs/flap-cmd-norm</input></kinematic>\n"
                     "</channel>\n</system>\n"),
                 {"extra.xml:3", "needs a <traverse>"});
}

TEST(FcsBadInput, AGoodFlightControlLoadsAndRuns) {
  const Result r =
      run(aircraft("    <actuator name=\"a\"><input>fcs/elevator-cmd-norm</input>"
                   "<rate_limit>1</rate_limit>"
                   "<output>fcs/elevator-pos-rad</output></actuator>\n"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
