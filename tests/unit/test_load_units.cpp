// Numbers read without a target unit keep their value whatever their unit= says, as JSBSim's
// FindElementValueAsNumber does; numbers read in a unit still convert, and an unknown unit there
// still fails at its line. Inline decks only.
#include <gtest/gtest.h>

#include <string>

#include "libfdm/parse/element.h"
#include "libfdm/parse/error.h"

namespace sortie {
namespace {

TEST(LoadUnits, NoTargetUnitIgnoresTheAttribute) {
  const Element el = parse_xml_string(
      "<piston_engine>\n<starter-torque unit=\"LB*FT\">368</starter-torque>\n"
      "<starter-rpm unit=\"RPM\">800</starter-rpm>\n<idlerpm unit=\"FT*LBS\">600</idlerpm>\n"
      "</piston_engine>",
      "e.xml");
  EXPECT_EQ(el.child_number_in_or("starter-torque", "", 0.0), 368.0);
  EXPECT_EQ(el.child_number_in_or("starter-rpm", "", 0.0), 800.0);
  EXPECT_EQ(el.child_number_in_or("idlerpm", "", 0.0), 600.0);  // a known unit is not applied
}

TEST(LoadUnits, TargetUnitStillConvertsAndRefusesUnknownUnits) {
  const Element el = parse_xml_string(
      "<e>\n<maxhp unit=\"WATTS\">1000</maxhp>\n<bore unit=\"LB*FT\">3</bore>\n</e>", "e.xml");
  EXPECT_NEAR(el.child_number_in_or("maxhp", "HP", 0.0), 1.341022, 1e-12);  // JSBSim's factor
  try {
    el.child_number_in_or("bore", "IN", 0.0);
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_NE(std::string(e.what()).find("LB*FT"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sortie
