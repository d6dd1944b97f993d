// The bundled Big Stik and P2006T (issue 6): each loads, trims at its cruise point and flies its
// study script for the whole duration. They need piston engines, propellers, ground reactions
// and the full FCS components (issue 3) and trim (issue 4).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "tests/support/csv.h"
#include "tests/support/reference.h"

namespace {

namespace fs = std::filesystem;
using namespace sortie::test;

constexpr double kDeg = 57.29577951308232;

std::string sortie() { return sortie_exe().string() + " "; }
std::string root() { return "--root=" + source_dir().string() + " "; }

const char* kDirective = R"(<?xml version="1.0"?>
<output name="flight.csv" type="CSV" rate="20">
  <property> aero/alpha-rad </property>
  <property> fcs/elevator-pos-rad </property>
  <property> fcs/throttle-cmd-norm </property>
  <property> velocities/vt-fps </property>
  <property> position/h-sl-ft </property>
  <property> attitude/phi-rad </property>
  <property> velocities/p-rad_sec </property>
  <property> aero/qbar-psf </property>
  <property> inertia/weight-lbs </property>
</output>
)";

// Runs a study script (optionally cut short) with the directive above; returns its CSV.
Table fly(const std::string& script, const std::string& extra, CommandResult& r) {
  const fs::path out = make_temp_dir("bundled");
  std::ofstream(out / "directive.xml") << kDirective;
  r = run_command(sortie() + "run " + root() + "--script=campaigns/scripts/" + script +
                      " --logdirectivefile=" + (out / "directive.xml").string() +
                      " --output-dir=" + out.string() + " " + extra,
                  out);
  return r.exit_code == 0 ? read_csv(out / "flight.csv") : Table{};
}

double last(const Table& t, const std::string& p) { return t.column("/fdm/jsbsim/" + p).back(); }

void expect_loads(const std::string& aircraft, const std::vector<std::string>& props) {
  auto r = run_command(sortie() + "catalog " + root() + "--aircraft=" + aircraft, source_dir());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const auto& p : props) EXPECT_NE(r.output.find(p), std::string::npos) << p;
}

}  // namespace

TEST(BundledBigStik, Loads) {
  expect_loads("bigstik", {"aero/dispersion/Cl-da", "propulsion/engine/thrust-lbs",
                           "gear/unit[2]/WOW", "systems/roll-angle-integrated-rad"});
}

// Trim at 98 ft/s, 500 ft, before the aileron input at 5 s. With AERORP at the CG and the
// thrust line through it, trim is the coefficients' balance: Cm = 0.15 - 7.8 alpha - 0.458 de
// = 0 and CL = 5.32 alpha + 0.223 de = W / (q S) (thrust tilted by alpha carries 1% of the
// weight: 1.5% tolerance). Expected about alpha 1.55 deg, elevator -7.5 deg (W 13.75 lb with
// fuel, q 11.25 psf): the elevator angle moves 11 rad per unit CL here, so it is checked
// through the balance rather than on its own. Checked with main's trim on the model with a
// stand-in thrust: alpha 1.542 deg, elevator -7.50 deg.
TEST(BundledBigStik, TrimsAtCruiseAsTheCoefficientsPredict) {
  CommandResult r;
  Table t = fly("bigstik_aileron_roll.xml", "--end-time=4.9", r);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const double alpha = last(t, "aero/alpha-rad"), de = last(t, "fcs/elevator-pos-rad");
  EXPECT_NEAR(0.15 - 7.8 * alpha - 0.458 * de, 0.0, 2e-3);
  const double lift = (5.32 * alpha + 0.223 * de) * last(t, "aero/qbar-psf") * 10.538;
  EXPECT_NEAR(lift, last(t, "inertia/weight-lbs"), 0.015 * 13.75);
  EXPECT_NEAR(alpha * kDeg, 1.55, 0.15);
  EXPECT_NEAR(de * kDeg, -7.5, 1.0);
  EXPECT_NEAR(last(t, "velocities/vt-fps"), 98.0, 0.5);
  EXPECT_NEAR(last(t, "position/h-sl-ft"), 500.0, 3.0);  // level for 4.9 s
  EXPECT_GT(last(t, "fcs/throttle-cmd-norm"), 0.0);
  EXPECT_LT(last(t, "fcs/throttle-cmd-norm"), 1.0);
}

// The whole 15 s manoeuvre: full aileron for 1.5 s rolls at several hundred deg/s (steady
// p = -Cl_da da / Cl_p x 2V/b = 0.2 x 0.436 / 0.41 x 2 x 98 / 6.709 = 6.2 rad/s), then the
// wings leveller brings the wings back level.
TEST(BundledBigStik, FliesItsStudy) {
  CommandResult r;
  Table t = fly("bigstik_aileron_roll.xml", "", r);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("finished at t = 15"), std::string::npos) << r.output;
  double pmax = 0.0;
  for (double p : t.column("/fdm/jsbsim/velocities/p-rad_sec")) pmax = std::max(pmax, std::abs(p));
  EXPECT_GT(pmax, 3.0);
  EXPECT_LT(pmax, 6.5);
  EXPECT_LT(std::abs(last(t, "attitude/phi-rad")), 5.0 / kDeg);
}

TEST(BundledP2006T, Loads) {
  expect_loads("p2006t", {"aero/p2006t/CD0", "propulsion/engine[1]/thrust-lbs", "gear/unit[2]/WOW",
                          "propulsion/engine[1]/blade-angle"});
}

// Trim at the certified cruise point (145 KTAS, 7000 ft, gear up): level flight at a throttle
// below full, alpha within a degree of the aerodynamic estimate (0.3 deg from CL 0.28 with
// CL0 0.25) and a small nose-up elevator (the thrust line 0.64 m above the CG pitches nose
// down, about -0.6 deg more than the glide trim of -0.7 deg).
TEST(BundledP2006T, TrimsAtCruise) {
  CommandResult r;
  Table t = fly("p2006t_elevator_step.xml", "--end-time=0.04", r);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NEAR(last(t, "aero/alpha-rad") * kDeg, 0.3, 1.0);
  EXPECT_NEAR(last(t, "fcs/elevator-pos-rad") * kDeg, -1.3, 1.5);
  EXPECT_NEAR(last(t, "velocities/vt-fps"), 145.0 * 1.6878099, 0.5);
  EXPECT_GT(last(t, "fcs/throttle-cmd-norm"), 0.3);
  EXPECT_LT(last(t, "fcs/throttle-cmd-norm"), 1.0);
}

TEST(BundledP2006T, FliesItsStudy) {
  CommandResult r;
  Table t = fly("p2006t_elevator_step.xml", "", r);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("finished at t = 30"), std::string::npos) << r.output;
  // -0.2 of elevator command is -5 deg: a pull-up that slows the aircraft, not a departure.
  EXPECT_GT(last(t, "velocities/vt-fps"), 150.0);
  EXPECT_LT(std::abs(last(t, "attitude/phi-rad")), 10.0 / kDeg);
}
