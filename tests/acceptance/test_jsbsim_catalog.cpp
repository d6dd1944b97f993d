// Every aircraft in ../shared/reference/jsbsim/aircraft loads, and `sortie catalog` lists every
// property JSBSim's catalog (outputs/catalog/<aircraft>_catalog.txt) lists, with the same
// read/write flags (issue 3).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "libfdm/model/properties.h"
#include "tests/support/deck.h"

namespace sortie::test {
namespace {

namespace fs = std::filesystem;

// "    name (RW)" lines -> canonical name -> flags.
std::map<std::string, std::string> parse_catalog(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto open = line.rfind(" (");
    if (line.rfind("    ", 0) != 0 || open == std::string::npos || line.back() != ')') continue;
    const std::string name = line.substr(4, open - 4);
    if (name.find(' ') != std::string::npos) continue;
    out[PropertyRegistry::canonical(name)] = line.substr(open + 2, line.size() - open - 3);
  }
  return out;
}

void check_catalog(const std::string& aircraft) {
  const fs::path j = reference_dir() / "jsbsim";
  const fs::path ref_file = j / "outputs" / "catalog" / (aircraft + "_catalog.txt");
  std::ifstream f(ref_file);
  ASSERT_TRUE(f) << "missing " << ref_file;
  std::stringstream ss;
  ss << f.rdbuf();
  const auto expected = parse_catalog(ss.str());
  ASSERT_GT(expected.size(), 100u) << ref_file;
  const std::string cmd =
      quoted(sortie_exe()) + " catalog --root=" + quoted(j) + " --aircraft=" + aircraft;
  const CommandResult r = run_command(cmd, fs::temp_directory_path());
  ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << tail(r.output);
  const auto actual = parse_catalog(r.output);
  std::ostringstream missing, flags;
  int n_missing = 0, n_flags = 0;
  for (const auto& [name, fl] : expected) {
    auto it = actual.find(name);
    if (it == actual.end()) {
      if (++n_missing <= 60) missing << "  " << name << " (" << fl << ")\n";
    } else if (it->second != fl) {
      if (++n_flags <= 60)
        flags << "  " << name << ": JSBSim " << fl << ", sortie " << it->second << "\n";
    }
  }
  EXPECT_EQ(n_missing, 0) << aircraft << ": " << n_missing << " of " << expected.size()
                          << " JSBSim properties missing:\n"
                          << missing.str();
  EXPECT_EQ(n_flags, 0) << aircraft << ": " << n_flags << " properties with other flags:\n"
                        << flags.str();
}

TEST(JsbsimCatalog, Ball) { check_catalog("ball"); }
TEST(JsbsimCatalog, Mk82) { check_catalog("mk82"); }
TEST(JsbsimCatalog, C172x) { check_catalog("c172x"); }
TEST(JsbsimCatalog, C172r) { check_catalog("c172r"); }
TEST(JsbsimCatalog, B737) { check_catalog("737"); }
// f16.xml names a table inside a function ("CDdHT"): JSBSim binds it as a read-only property.
TEST(JsbsimCatalog, F16) { check_catalog("f16"); }

}  // namespace
}  // namespace sortie::test
