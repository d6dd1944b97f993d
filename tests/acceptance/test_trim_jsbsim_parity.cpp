// Trim parity with JSBSim (issue 4): the trims of 737_cruise (full) and
// 737_cruise_steady_turn_linearize (turn) reach JSBSim's trimmed state, the first record after
// the trim in outputs/<script>/reference.csv: alpha and theta within 0.05 deg, throttle and
// elevator within 0.5% of their range (throttle 0..1, elevator +-0.3 rad on the 737).
// Both our trims are checked: `sortie run` (do_simple_trim, JSBSim's classic algorithm) and the
// NLopt solver on the same mode from the same initial conditions.
//
// The turn: JSBSim linearizes in the frame it trims, and its FGStateSpace re-sets the attitude
// through FGInitialCondition before the first record is written (theta 1.551 deg there). The
// body rates of that record were set by the trim for the trimmed attitude of a steady turn
// about the vertical (p = -psidot sin(theta)), so JSBSim's trimmed theta = asin(-p / |pqr|).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "libfdm/sim/dynamics.h"
#include "libfdm/sim/simulation.h"
#include "tests/support/deck.h"
#include "tests/support/reference.h"
#include "trim/trim.h"

namespace sortie::test {
namespace {

namespace fs = std::filesystem;
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
constexpr double kAngleTolDeg = 0.05;            // issue 4
constexpr double kThrottleTol = 0.005 * 1.0;     // 0.5% of 0..1
constexpr double kElevatorTolRad = 0.005 * 0.6;  // 0.5% of the 737's -0.3..0.3 rad
const std::string kP = "/fdm/jsbsim/";

struct Trimmed {
  double t, alpha_deg, theta_deg, throttle, elevator_rad;
};

// The first record with the throttle moved (the 737 scripts start at 0 throttle).
Trimmed first_trimmed(const Table& tab, bool theta_from_rates) {
  const auto& thr = tab.column(kP + "fcs/throttle-pos-norm");
  for (std::size_t i = 0; i < tab.rows(); ++i) {
    if (thr[i] <= 0.0) continue;
    double theta = tab.column(kP + "attitude/theta-deg")[i];
    if (theta_from_rates) {
      const double p = tab.column(kP + "velocities/p-rad_sec")[i];
      const double q = tab.column(kP + "velocities/q-rad_sec")[i];
      const double r = tab.column(kP + "velocities/r-rad_sec")[i];
      theta = std::asin(-p / std::sqrt(p * p + q * q + r * r)) * kRadToDeg;
    }
    return {tab.columns[0][i], tab.column(kP + "aero/alpha-deg")[i], theta, thr[i],
            tab.column(kP + "fcs/elevator-pos-rad")[i]};
  }
  ADD_FAILURE() << tab.source << ": no trimmed record";
  return {};
}

void expect_near_jsbsim(const char* what, const Trimmed& ours, const Trimmed& jsb) {
  std::printf("%s: d_alpha %.2e deg, d_theta %.2e deg, d_throttle %.2e, d_elevator %.2e rad\n",
              what, ours.alpha_deg - jsb.alpha_deg, ours.theta_deg - jsb.theta_deg,
              ours.throttle - jsb.throttle, ours.elevator_rad - jsb.elevator_rad);
  EXPECT_NEAR(ours.alpha_deg, jsb.alpha_deg, kAngleTolDeg) << what << " alpha [deg]";
  EXPECT_NEAR(ours.theta_deg, jsb.theta_deg, kAngleTolDeg) << what << " theta [deg]";
  EXPECT_NEAR(ours.throttle, jsb.throttle, kThrottleTol) << what << " throttle";
  EXPECT_NEAR(ours.elevator_rad, jsb.elevator_rad, kElevatorTolRad) << what << " elevator [rad]";
}

struct Case {
  const char* script;
  int jsbsim_mode;
  bool turn;
};

Trimmed jsbsim_trim(const Case& c) {
  const fs::path ref = reference_dir() / "jsbsim/outputs" / c.script / "reference.csv";
  return first_trimmed(read_csv(ref), c.turn);
}

// do_simple_trim through `sortie run`, read back from our reference.csv.
void check_script_trim(const Case& c) {
  Deck d{c.script,
         jsbsim_root_links(),
         std::string("--script=scripts/") + c.script +
             ".xml --logdirectivefile=data_output/reference.xml",
         {}};
  const DeckRun run = run_deck(d);
  ASSERT_EQ(run.result.exit_code, 0) << run.command << "\n" << tail(run.result.output);
  // Our do_linearization re-sets the attitude as JSBSim's does: theta from the rates here too.
  const Trimmed ours = first_trimmed(read_csv(run.root / "reference.csv"), c.turn);
  expect_near_jsbsim("do_simple_trim", ours, jsbsim_trim(c));
  if (!::testing::Test::HasFailure()) fs::remove_all(run.root);
}

// The NLopt trim of the same JSBSim mode from the script's initial conditions, the engines
// started by the script's first event.
void check_nlopt_trim(const Case& c) {
  RunOptions o;
  o.root = reference_dir() / "jsbsim";
  o.script = fs::path("scripts") / (std::string(c.script) + ".xml");
  o.outputs = false;
  Simulation sim = Simulation::load(o);
  sim.run_ic();
  while (sim.state().t < 0.05) ASSERT_TRUE(sim.step());
  const Model& m = sim.model();
  State base = sim.state();
  InitialConditions ic = sim.initial_conditions();
  ic.pqr_rad_s.setZero();
  apply_initial_conditions(m, ic, base);
  evaluate(m, base, Discrete::kSteady);
  const trim::TrimResult r = trim::solve(m, base, trim::jsbsim_preset(m, base, c.jsbsim_mode, 1));
  ASSERT_TRUE(r.converged) << r.reason;
  const auto& v = r.state.v;
  const Trimmed ours{0.0, v[m.s.alpha] * kRadToDeg, v[m.s.theta] * kRadToDeg,
                     v[*m.props.find("fcs/throttle-pos-norm")],
                     v[*m.props.find("fcs/elevator-pos-rad")]};
  expect_near_jsbsim("NLopt", ours, jsbsim_trim(c));
}

// `sortie trim --script`: the script's frames run up to its trim request (the engines started
// by its first event), then the NLopt trim in the requested mode; read from --json.
void check_cli_trim(const Case& c) {
  const fs::path root = reference_dir() / "jsbsim";
  const auto r = run_command(sortie_exe().string() + " trim --root=" + root.string() +
                                 " --script=scripts/" + c.script + ".xml --json 2>/dev/null",
                             root);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto value = [&](const std::string& name) {
    const auto at = r.output.find("\"" + name + "\": ");
    EXPECT_NE(at, std::string::npos) << name << " in " << r.output;
    return at == std::string::npos ? NAN : std::stod(r.output.substr(at + name.size() + 4));
  };
  const Trimmed ours{0.0, value("alpha") * kRadToDeg, value("theta") * kRadToDeg,
                     value("fcs/throttle-cmd-norm"), NAN};
  const Trimmed jsb = jsbsim_trim(c);
  std::printf("sortie trim --script: d_alpha %.2e deg, d_theta %.2e deg, d_throttle %.2e\n",
              ours.alpha_deg - jsb.alpha_deg, ours.theta_deg - jsb.theta_deg,
              ours.throttle - jsb.throttle);
  EXPECT_NEAR(ours.alpha_deg, jsb.alpha_deg, kAngleTolDeg) << "alpha [deg]";
  EXPECT_NEAR(ours.theta_deg, jsb.theta_deg, kAngleTolDeg) << "theta [deg]";
  EXPECT_NEAR(ours.throttle, jsb.throttle, kThrottleTol) << "throttle";
}

const Case kCruise{"737_cruise", 1, false};
const Case kTurn{"737_cruise_steady_turn_linearize", 5, true};

TEST(TrimJsbsimParity, B737CruiseDoSimpleTrim) { check_script_trim(kCruise); }
TEST(TrimJsbsimParity, B737CruiseNlopt) { check_nlopt_trim(kCruise); }
TEST(TrimJsbsimParity, B737CruiseCliScript) { check_cli_trim(kCruise); }
TEST(TrimJsbsimParity, B737SteadyTurnCliScript) { check_cli_trim(kTurn); }
TEST(TrimJsbsimParity, B737SteadyTurnDoSimpleTrim) { check_script_trim(kTurn); }
TEST(TrimJsbsimParity, B737SteadyTurnNlopt) { check_nlopt_trim(kTurn); }

}  // namespace
}  // namespace sortie::test
