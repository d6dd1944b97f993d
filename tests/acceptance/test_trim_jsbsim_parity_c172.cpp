// Issue 4, JSBSim parity: our trim, on the path JSBSim's simulation/do_simple_trim takes
// (trim::simple_trim: from the initial conditions, JSBSim's mode presets), reaches the state
// JSBSim trimmed to, as its reference.csv records it: alpha and theta within 0.05 deg, throttle
// and elevator position within 0.5% of their range (the tolerances).
//  - c172_cruise_8K: the full trim at t = 1 s (4000 ft, 100 kt); JSBSim's first record after it
//    is t = 1.1 s (11 frames later; theta moves 5e-5 deg over them).
//  - c1721: the c172r on the runway at rest; a ground trim (JSBSim's mode 2) on its initial
//    condition settles on the gear where JSBSim's run comes to rest (first rows, and t = 5 s).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "libfdm/sim/simulation.h"
#include "tests/support/csv.h"
#include "tests/support/reference.h"
#include "trim/simple_trim.h"

namespace {

using namespace sortie;
namespace fs = std::filesystem;

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kAngleTolDeg = 0.05;     // issue 4
constexpr double kRangeFraction = 0.005;  // issue 4: 0.5% of the control's range

Simulation load_script(const std::string& script) {
  RunOptions o;
  o.root = test::reference_dir() / "jsbsim";
  o.script = "scripts/" + script + ".xml";
  o.outputs = false;
  return Simulation::load(o);
}

double value(const Simulation& sim, const char* name) {
  const auto id = sim.model().props.find(name);
  EXPECT_TRUE(id.has_value()) << name;
  return id ? sim.state().v[*id] : std::nan("");
}

// The record of JSBSim's reference.csv at (or just after) time t.
struct Reference {
  test::Table table;
  std::size_t row = 0;
  double at(const std::string& name) const { return table.column("/fdm/jsbsim/" + name)[row]; }
};

Reference reference(const std::string& script, double t) {
  Reference r{
      test::read_csv(test::reference_dir() / "jsbsim" / "outputs" / script / "reference.csv")};
  const auto& time = r.table.column("Time");
  while (r.row + 1 < time.size() && time[r.row] < t - 1e-6) ++r.row;
  return r;
}

// Throttle over [0, 1]; the elevator position over its actuator's travel [rad].
void expect_trimmed_like(const Simulation& sim, const Reference& ref, double elevator_range_rad,
                         const std::string& label) {
  EXPECT_NEAR(value(sim, "aero/alpha-deg"), ref.at("aero/alpha-deg"), kAngleTolDeg) << label;
  EXPECT_NEAR(value(sim, "attitude/theta-deg"), ref.at("attitude/theta-deg"), kAngleTolDeg)
      << label;
  EXPECT_NEAR(value(sim, "fcs/throttle-pos-norm[0]"), ref.at("fcs/throttle-pos-norm"),
              kRangeFraction * 1.0)
      << label;
  EXPECT_NEAR(value(sim, "fcs/elevator-pos-rad"), ref.at("fcs/elevator-pos-rad"),
              kRangeFraction * elevator_range_rad)
      << label;
}

TEST(TrimJsbsimParity, C172xCruise8KFullTrim) {
  Simulation sim = load_script("c172_cruise_8K");
  trim::SimpleTrim trimmed;
  sim.on_trim = [&](Simulation& s, int mode, double nlf) {
    trimmed = trim::simple_trim(s, mode, nlf);
    return trimmed.reason;
  };
  sim.run_ic();
  while (trimmed.mode.empty() && sim.state().t < 2.0) ASSERT_TRUE(sim.step());
  ASSERT_EQ(trimmed.mode, "full");
  ASSERT_TRUE(trimmed.result.converged) << trimmed.reason;
  EXPECT_NEAR(sim.state().t, 1.00833, 1e-4);  // the script's trim event, as JSBSim's log
  // The c172x elevator actuator travels -0.34..0.34 rad (its <clipto>).
  expect_trimmed_like(sim, reference("c172_cruise_8K", 1.1), 0.68, "c172_cruise_8K");
}

TEST(TrimJsbsimParity, C1721GroundTrim) {
  Simulation sim = load_script("c1721");
  sim.run_ic();
  const trim::SimpleTrim t = trim::simple_trim(sim, 2, 1.0);
  ASSERT_EQ(t.mode, "ground");
  ASSERT_TRUE(t.result.converged) << t.reason;
  // The c172r elevator travels -28..23 deg.
  const double elevator_range = 51.0 / kRadToDeg;
  expect_trimmed_like(sim, reference("c1721", 0.0), elevator_range, "c1721 first row");
  // Where JSBSim's run has come to rest on the gear (before the script's controls matter).
  const Reference rest = reference("c1721", 5.0);
  EXPECT_NEAR(value(sim, "attitude/theta-deg"), rest.at("attitude/theta-deg"), kAngleTolDeg);
  EXPECT_NEAR(value(sim, "attitude/phi-deg"), rest.at("attitude/phi-deg"), kAngleTolDeg);
  EXPECT_NEAR(value(sim, "position/h-sl-ft"), rest.at("position/h-sl-ft"), 0.01);  // [ft]
}

}  // namespace
