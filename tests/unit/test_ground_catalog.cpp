// Gear properties against the catalogs JSBSim printed (outputs/catalog/*_catalog.txt): the
// <ground_reactions> of each reference aircraft, compiled alone, must define every gear/unit,
// contact/unit, gear/*, *-gear-* and fcs/steer-pos-deg property with the same read/write flags.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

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

bool is_ground_property(const std::string& name) {
  for (const char* prefix :
       {"gear/unit", "contact/unit", "gear/num-units", "gear/wow", "fcs/steer-pos-deg",
        "forces/fbx-gear", "forces/fby-gear", "forces/fbz-gear", "moments/l-gear", "moments/m-gear",
        "moments/n-gear", "forces/hold-down"})
    if (name.rfind(prefix, 0) == 0) return true;
  return false;
}

void check_aircraft(const std::string& aircraft) {
  const auto ref = reference_dir() / "jsbsim";
  const std::string xml = read_text(ref / "aircraft" / aircraft / (aircraft + ".xml"));
  const auto a = xml.find("<ground_reactions>"), b = xml.find("</ground_reactions>");
  ASSERT_NE(a, std::string::npos);
  const std::string body = xml.substr(a + 18, b - a - 18);
  auto sim = load_ground_aircraft(write_ground_aircraft(body, ic_at(1000.0)));
  const PropertyRegistry& props = sim.model().props;
  std::istringstream catalog(read_text(ref / "outputs/catalog" / (aircraft + "_catalog.txt")));
  int checked = 0;
  std::set<std::string> listed;
  for (std::string line; std::getline(catalog, line);) {
    std::istringstream ls(line);
    std::string name, flags;
    ls >> name >> flags;
    if (name.empty() || !is_ground_property(name)) continue;
    listed.insert(name);
    const auto id = props.find(name);
    ASSERT_TRUE(id.has_value()) << aircraft << ": " << name << " missing";
    const auto f = props.info(*id).flags;
    const std::string ours = std::string(f & kRead ? "R" : "") + (f & kWrite ? "W" : "");
    EXPECT_EQ("(" + ours + ")", flags) << aircraft << ": " << name;
    ++checked;
  }
  EXPECT_GT(checked, 10) << aircraft;
  // And nothing more: every per-unit property we define is one JSBSim ties.
  for (std::size_t i = 0; i < props.size(); ++i) {
    const std::string& name = props.info(static_cast<PropId>(i)).name;
    if (name.rfind("gear/unit", 0) == 0 || name.rfind("contact/unit", 0) == 0 ||
        name.rfind("fcs/steer-pos-deg", 0) == 0) {
      EXPECT_TRUE(listed.count(name)) << aircraft << ": " << name << " is not in the catalog";
    }
  }
}

TEST(GroundCatalog, C172x) { check_aircraft("c172x"); }
TEST(GroundCatalog, B737) { check_aircraft("737"); }
TEST(GroundCatalog, F16) { check_aircraft("f16"); }
TEST(GroundCatalog, Mk82) { check_aircraft("mk82"); }

// Bad input fails the load with the file and line of the offending element.
void expect_load_error(const std::string& contacts, const std::string& what, int line) {
  const auto root = write_ground_aircraft(contacts, ic_at(10.0));
  try {
    load_ground_aircraft(root);
    ADD_FAILURE() << "no LoadError for " << what;
  } catch (const LoadError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("gt.xml:" + std::to_string(line)), std::string::npos) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

TEST(GroundCatalog, BadContactsFailWithFileAndLine) {
  // The contacts start on line 15 of the written file.
  expect_load_error(
      "\n<contact type=\"BOGEY\" name=\"a\"><location unit=\"IN\"><x>0</x></location>"
      "</contact>",
      "spring_coeff", 15);
  expect_load_error("\n<contact type=\"WHEEL\" name=\"a\"/>", "unknown contact type", 15);
  expect_load_error("\n" + bogey("a", 0, 0, 0, 1000, 10, "\n<brake_group>LFET</brake_group>"),
                    "unknown brake group", 16);
}

}  // namespace
}  // namespace sortie::test
