// Parity with the JSBSim executable on JSBSim's own aircraft and scripts (issue 3): each script
// in ../shared/reference/jsbsim/scripts runs with data_output/reference.xml and writes the same
// files, columns and rows as JSBSim did (outputs/<script>/), every column within 1% of the larger
// of its range and 0.1% of its largest magnitude in JSBSim's output (angles modulo 360 deg).
// c1723 is compared up to t = 90 s and f16_test up to its ground impact at 127.9 s (the issue
// allows 120 s): past those times JSBSim's own output moves by more than 0.5% when the empty
// weight changes by one part in a million.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/deck.h"

namespace sortie::test {
namespace {

namespace fs = std::filesystem;

struct ScriptCase {
  const char* script;
  std::vector<const char*> files;  // what JSBSim wrote, relative to --root and outputs/<script>/
  double t_max;
  bool drop_repeated_times = false;  // JSBSim's linearization records left out
};

Deck script_deck(const ScriptCase& c) {
  const fs::path out = reference_dir() / "jsbsim" / "outputs" / c.script;
  Deck d{c.script,
         jsbsim_root_links(),
         std::string("--script=scripts/") + c.script +
             ".xml --logdirectivefile=data_output/reference.xml",
         {}};
  for (const char* f : c.files) d.outputs.emplace_back(f, out / f);
  return d;
}

void check_script(const ScriptCase& c) {
  Tolerance tol;
  tol.range_fraction = 0.01;       // 1% of the column's range (issue 3)
  tol.magnitude_fraction = 0.001;  // or 0.1% of its largest magnitude, whichever is larger
  tol.t_max = c.t_max;
  tol.drop_repeated_times = c.drop_repeated_times;
  // Physically zero columns (the lateral states of a wings-level c172x: JSBSim's own values
  // are round-off, 1e-8 deg and 1e-9 rad/s) get an absolute floor well below any real motion.
  tol.abs_floor_deg = 1e-6;
  tol.abs_floor_rad_s = 1e-7;
  check_parity(script_deck(c), tol);
}

constexpr double kAll = 1e300;

TEST(JsbsimScripts, C1721) { check_script({"c1721", {"reference.csv"}, kAll}); }
// Worst column at 0.20 of its tolerance (p-rad_sec at 3.4 s, the stick-slip when the brakes
// release); the whole 200 s run is within 0.43 (p-rad_sec at 155.6 s).
TEST(JsbsimScripts, C1723) { check_script({"c1723", {"reference.csv"}, 90.0}); }
// The heading hold's lag filter is still settling when the script trims at 1 s; JSBSim runs its
// FCS twice per trim pass (FGFDMExec::Initialize, then Run), and that history decides the
// roll-rate peak after the hold engages at 5 s.
TEST(JsbsimScripts, C172Cruise8KWithResets) {
  check_script({"c172_cruise_8K", {"reference.csv", "reference_0.csv", "reference_1.csv"}, kAll});
}
TEST(JsbsimScripts, B737Cruise) {
  check_script({"737_cruise", {"reference.csv", "737_cruise_output.csv"}, kAll});
}
// Issue 3 asks for this script up to its linearization; with do_linearization run as JSBSim's
// FGStateSpace (which leaves the attitude it re-set through FGInitialCondition, theta 1.551 deg
// instead of the trimmed 1.823 deg) the whole run matches, once the 288 records JSBSim writes
// during the linearization, all at t = 0.108 s, are left out.
TEST(JsbsimScripts, B737SteadyTurnWithLinearization) {
  check_script({"737_cruise_steady_turn_linearize", {"reference.csv"}, kAll, true});
}
// f16_test flies into the ground inverted at 1,300 ft/s: the 127.9 s record is the first with
// gear (structure) force, in JSBSim's output and ours. Compared up to the record before it
// (127.8 s), where every column is within 3.4% of its tolerance (altitude 4.2 ft of 126 ft). The
// bounce after it is chaotic: changing our empty weight by 1 ppm moves v-fps and r-rad_sec past
// tolerance at 128.0 s and every column past it at 173.1 s, the second impact.
TEST(JsbsimScripts, F16Test) { check_script({"f16_test", {"reference.csv"}, 127.85}); }
TEST(JsbsimScripts, Mk82) { check_script({"mk82_script", {"reference.csv"}, kAll}); }

}  // namespace
}  // namespace sortie::test
