// The linear model against the nonlinear model it came from, for a 1 deg, 1 s elevator doublet
// (+1 deg for 0.5 s, -1 deg for 0.5 s) over 10 s from a trim. The issue's criterion: the linear
// response matches the nonlinear run within 2% of its peak for alpha, pitch rate and pitch
// attitude. Speed barely moves in a doublet: its first-order response is small and the
// difference is second order (it quarters when the doublet is halved, which the tests check),
// so speed is held to that instead. Both models integrate with RK4 at 1/120 s, and the linear
// run samples the command as the simulator does: the simulator's first RK4 stage is the
// derivative of the previous frame's evaluation, made before the new command was written, so
// a command change reaches stages 2-4 of its first step only (integrate_rk4, propagate.cpp).
//  - the Stevens & Lewis F-16 (502 ft/s, sea level, xcg 0.30);
//  - the JSBSim c172x in cruise (100 kt, 4000 ft, full trim, engine running), from
//    ../shared/reference with two changes made in a temp copy: its elevator actuator's
//    0.05 rad hysteresis (which swallows a 1 deg doublet whole and has no linearization: its
//    small-signal gain is zero) is taken out, its 60/s lag kept (a state of the linear model,
//    fcs/elevator-actuator); and its drag due to sideslip, 0.17 |beta|, is set to zero: |beta|
//    has no derivative at the trimmed beta = 0 (one-sided dVt-dot/dBeta -11.6 and +11.4
//    ft/s^2/rad for beta > 0 and < 0), the doublet excites beta through the propeller's couplings,
//    and the drag that follows is of one sign for either sign of the input, so it is first order in
//    the input and no linear model can carry it (ElevatorDoubletC172xCruiseBetaKink shows it); the
//    1 deg is 1/23 of the command (its elevator scale: +1 -> 23 deg).
// Also: the c172x's elevator columns do not depend on the time step (C172xElevatorColumnsDt).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "libfdm/parse/element.h"
#include "libfdm/sim/propagate.h"
#include "libfdm/sim/simulation.h"
#include "linearize/linearize.h"
#include "tests/support/reference.h"
#include "trim/simple_trim.h"
#include "trim/spec_xml.h"
#include "trim/trim.h"

namespace {

using namespace sortie;

double doublet(double t, double cmd) {  // command amplitude cmd [normalised]
  return t < 0.5 ? cmd : (t < 1.0 ? -cmd : 0.0);
}

struct Compare {
  double peak[4] = {}, err[4] = {};
};

// The nonlinear run of `sim` from `trimmed` with the elevator doublet of amplitude `cmd`:
// Vt Alpha Theta Q at the end of each step (RK4: simulation/integrator/*/* = 10).
std::vector<Eigen::Vector4d> nonlinear(Simulation& sim, const State& trimmed, double cmd) {
  const Model& m = sim.model();
  State& s = sim.state();
  s = trimmed;
  for (const char* p :
       {"simulation/integrator/rate/rotational", "simulation/integrator/rate/translational",
        "simulation/integrator/position/rotational",
        "simulation/integrator/position/translational"})
    s.v[*m.props.find(p)] = 10.0;
  initialize_history(s);
  const double de0 = s.v[m.s.elevator_cmd];
  std::vector<Eigen::Vector4d> out;
  const int steps = static_cast<int>(std::round(10.0 / s.dt));
  double t = 0.0;  // summed as the linear run sums it, so both switch in the same step
  for (int k = 0; k < steps; ++k) {
    // The command is held over each step (sample at the start), in both models.
    s.v[m.s.elevator_cmd] = de0 + doublet(t, cmd);
    EXPECT_TRUE(sim.step());
    t += s.dt;
    out.emplace_back(s.v[m.s.vt], s.v[m.s.alpha], s.v[m.s.theta], s.v[m.s.q]);
  }
  return out;
}

// The trimmed state's linear model (states Vt Alpha Theta Q first) against the nonlinear run
// from that state, both driven by the same elevator doublet of amplitude `cmd`. The nonlinear
// response is taken from the unforced nonlinear run, so that the trim's own slow drift (a
// c172x's burns fuel, its tolerance is 1e-5 ft/s^2) is not counted against the linear model.
Compare doublet_response(Simulation& sim, const State& trimmed, const lin::StateSpace& ss,
                         double cmd) {
  const std::vector<Eigen::Vector4d> free = nonlinear(sim, trimmed, 0.0);
  const std::vector<Eigen::Vector4d> forced = nonlinear(sim, trimmed, cmd);
  const double dt = trimmed.dt;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(ss.A.rows());
  auto f = [&](const Eigen::VectorXd& xx, double u0) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(ss.B.cols());
    u[0] = u0;
    return Eigen::VectorXd(ss.A * xx + ss.B * u);
  };
  Compare c;
  double t = 0.0, previous = 0.0;  // the command of the frame before (0 before the doublet)
  for (std::size_t k = 0; k < forced.size(); ++k) {
    const double u = doublet(t, cmd);
    const Eigen::VectorXd k1 = f(x, previous), k2 = f(x + 0.5 * dt * k1, u),
                          k3 = f(x + 0.5 * dt * k2, u), k4 = f(x + dt * k3, u);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    previous = u;
    t += dt;
    for (int i = 0; i < 4; ++i) {
      const double nl = forced[k][i] - free[k][i];
      c.peak[i] = std::max(c.peak[i], std::abs(nl));
      c.err[i] = std::max(c.err[i], std::abs(nl - x[i]));
    }
  }
  return c;
}

Compare run_f16(double deg) {
  RunOptions o;
  o.root = test::source_dir();
  o.aircraft = "f16-stevens-lewis";
  o.outputs = false;
  o.end_time = 1e9;
  o.dt = 1.0 / 120.0;
  Simulation sim = Simulation::load(o);
  sim.run_ic();
  const Model& m = sim.model();
  State base = sim.state();
  base.v[*m.props.find("aero/xcg-norm")] = 0.30;
  Element el = parse_xml_file(test::source_dir() / "aircraft/f16-stevens-lewis/trim-level.xml");
  const trim::TrimResult r = trim::solve(m, base, trim::parse_trim_element(el, m, base));
  EXPECT_TRUE(r.converged) << r.reason;
  lin::Selection sel;
  sel.states = {"Vt", "Alpha", "Theta", "Q", "Alt"};  // Alt: density changes along the climb
  sel.inputs = {"fcs/elevator-cmd-norm"};
  return doublet_response(sim, r.state, lin::linearize(m, r.state, sel), deg / 25.0);
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file;
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void erase_line_with(std::string& text, const std::string& what) {
  const auto at = text.find(what);
  ASSERT_NE(at, std::string::npos) << what;
  const auto begin = text.rfind('\n', at) + 1, end = text.find('\n', at);
  text.erase(begin, end - begin + 1);
}

// A JSBSim root in a temp dir: the reference engines and systems, and the c172x with the
// elevator actuator's hysteresis removed, the |beta| drag zeroed unless `beta_kink`, and a
// cruise initial condition.
std::filesystem::path c172x_root(bool beta_kink) {
  namespace fs = std::filesystem;
  const fs::path ref = test::reference_dir() / "jsbsim";
  const fs::path root = test::make_temp_dir("lin-c172x");
  for (const char* d : {"engine", "systems"}) fs::create_directory_symlink(ref / d, root / d);
  const fs::path ac = root / "aircraft" / "c172x";
  fs::create_directories(ac);
  fs::copy_file(ref / "aircraft/c172x/c172ap.xml", ac / "c172ap.xml");
  std::string xml = read_text(ref / "aircraft/c172x/c172x.xml");
  const auto actuator = xml.find("<actuator name=\"fcs/elevator-actuator\">");
  EXPECT_NE(actuator, std::string::npos);
  std::string tail = xml.substr(actuator);
  EXPECT_NE(tail.find("<lag> 60 </lag>"), std::string::npos);  // kept: a state
  erase_line_with(tail, "<hysteresis_width> 0.05 </hysteresis_width>");
  if (!beta_kink) {  // aero/coefficient/CDbeta = qbar S |beta| 0.17 -> qbar S 0 0.17
    const std::string mag = "<property>aero/mag-beta-rad</property>";
    const auto at = tail.find(mag);
    EXPECT_NE(at, std::string::npos);
    EXPECT_EQ(tail.find(mag, at + 1), std::string::npos);
    tail.replace(at, mag.size(), "<value>0</value>");
  }
  std::ofstream(ac / "c172x.xml") << xml.substr(0, actuator) << tail;
  std::ofstream(ac / "cruise.xml") << R"(<?xml version="1.0"?>
<initialize name="cruise">
  <vt unit="KTS"> 100.0 </vt>
  <latitude unit="DEG"> 28.0 </latitude>
  <longitude unit="DEG"> -90.0 </longitude>
  <psi unit="DEG"> 200.0 </psi>
  <altitude unit="FT"> 4000.0 </altitude>
</initialize>
)";
  return root;
}

struct C172x {
  std::filesystem::path root;
  Simulation sim;
  State trimmed;
};

// The c172x of c172x_root at time step `dt`, engine started and trimmed as c172_cruise_8K does.
C172x trimmed_c172x(bool beta_kink, double dt) {
  RunOptions o;
  o.root = c172x_root(beta_kink);
  o.aircraft = "c172x";
  o.initfile = "cruise";
  o.outputs = false;
  o.end_time = 1e9;
  o.dt = dt;
  Simulation sim = Simulation::load(o);
  sim.run_ic();
  const Model& m = sim.model();
  // Start the engine as c172_cruise_8K does, run 1 s, then JSBSim's full trim from the IC.
  for (const auto& [name, value] : {std::pair{"propulsion/magneto_cmd", 3.0},
                                    {"propulsion/starter_cmd", 1.0},
                                    {"fcs/throttle-cmd-norm", 0.5},
                                    {"fcs/mixture-cmd-norm", 1.0}})
    sim.set_property(*m.props.find(name), value);
  while (sim.state().t < 1.0) EXPECT_TRUE(sim.step());
  const trim::SimpleTrim t = trim::simple_trim(sim, 1, 1.0);
  EXPECT_TRUE(t.result.converged) << t.reason;
  return {o.root, std::move(sim), t.result.state};
}

lin::StateSpace c172x_linear(const C172x& c) {
  lin::Selection sel;
  sel.states = {"Vt", "Alpha", "Theta", "Q", "Beta", "Phi", "P", "R", "Alt"};
  sel.inputs = {"fcs/elevator-cmd-norm"};
  return lin::linearize(c.sim.model(), c.trimmed, sel);
}

long index_of(const std::vector<std::string>& v, const std::string& n) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] == n) return static_cast<long>(i);
  ADD_FAILURE() << n;
  return 0;
}

Compare run_c172x(double deg, bool beta_kink = false) {
  C172x c = trimmed_c172x(beta_kink, 1.0 / 120.0);
  const lin::StateSpace ss = c172x_linear(c);
  // JSBSim's propulsion state follows Q: the propeller RPM, a stable lag (-1.55/s here).
  EXPECT_EQ(ss.states[4], "Rpm0");
  EXPECT_LT(ss.A(4, 4), 0.0);
  // The elevator actuator's 60/s lag, a state after the flight states.
  const long act = index_of(ss.states, "fcs/elevator-actuator");
  EXPECT_EQ(ss.state_units[static_cast<std::size_t>(act)], "rad");
  EXPECT_NEAR(ss.A(act, act), -60.0, 1e-6);
  const Compare r = doublet_response(c.sim, c.trimmed, ss, deg / 23.0);
  std::filesystem::remove_all(c.root);
  return r;
}

void expect_pitch_consistent(const Compare& one) {
  const char* names[4] = {"Vt", "Alpha", "Theta", "Q"};
  for (int i = 0; i < 4; ++i)
    std::printf("  %-5s peak %.4e worst %.4e (%.2f%%)\n", names[i], one.peak[i], one.err[i],
                100.0 * one.err[i] / one.peak[i]);
  for (int i = 1; i < 4; ++i) {
    EXPECT_GT(one.peak[i], 0.0) << names[i];
    EXPECT_LT(one.err[i], 0.02 * one.peak[i])
        << names[i] << ": peak " << one.peak[i] << ", worst " << one.err[i];
  }
}

// Speed: the difference is second order in the input.
void expect_speed_second_order(const Compare& one, const Compare& half) {
  std::printf("  Vt worst %.4e of peak %.4e; half input: %.4e (ratio %.2f)\n", one.err[0],
              one.peak[0], half.err[0], one.err[0] / half.err[0]);
  EXPECT_NEAR(one.err[0] / half.err[0], 4.0, 0.5)
      << "Vt: peak " << one.peak[0] << ", worst " << one.err[0];
}

TEST(LinearizeConsistency, ElevatorDoubletF16) {
  const Compare one = run_f16(1.0);
  expect_pitch_consistent(one);
  expect_speed_second_order(one, run_f16(0.5));
}

TEST(LinearizeConsistency, ElevatorDoubletC172xCruise) { expect_pitch_consistent(run_c172x(1.0)); }

// With the actuator's lag a state, the elevator's columns do not depend on dt: B (the command
// into the lag, 60/s times the command's scale to the surface) and the lag's column of A (the
// airframe's response to the surface) at 1/120 s and 1/480 s. Held to 1e-4 of each column's
// largest element: the two trims differ by their tolerance. Before (the lag held to one frame),
// B(q-dot) was -1.688 at 1/120 s and -0.938 at 1/240 s, against -8.438 without the lag.
TEST(LinearizeConsistency, C172xElevatorColumnsDt) {
  C172x a = trimmed_c172x(false, 1.0 / 120.0), b = trimmed_c172x(false, 1.0 / 480.0);
  const lin::StateSpace sa = c172x_linear(a), sb = c172x_linear(b);
  std::filesystem::remove_all(a.root);
  std::filesystem::remove_all(b.root);
  ASSERT_EQ(sa.states, sb.states);
  for (std::size_t i = 0; i < sa.states.size(); ++i) std::printf(" %s", sa.states[i].c_str());
  std::printf("\n");
  const long act = index_of(sa.states, "fcs/elevator-actuator"), q = index_of(sa.states, "Q");
  const Eigen::VectorXd ba = sa.B.col(0), bb = sb.B.col(0);
  const Eigen::VectorXd aa = sa.A.col(act), ab = sb.A.col(act);
  std::printf("B(lag) %.6f %.6f, A(q-dot, lag) %.6f %.6f\n", ba[act], bb[act], aa[q], ab[q]);
  for (long i = 0; i < ba.size(); ++i) {
    EXPECT_NEAR(ba[i], bb[i], 1e-4 * ba.cwiseAbs().maxCoeff())
        << sa.states[static_cast<std::size_t>(i)];
    EXPECT_NEAR(aa[i], ab[i], 1e-4 * aa.cwiseAbs().maxCoeff())
        << sa.states[static_cast<std::size_t>(i)];
  }
  // The command enters through the lag alone: B(lag) = 60/s times the elevator scale's slope
  // (its range -28..23 deg for a command -1..1, times its gain 0.01745 rad/deg), nothing into
  // the airframe rows.
  const double sum = a.trimmed.v[*a.sim.model().props.find("fcs/pitch-trim-sum")];
  const double slope = (sum >= 0.0 ? 23.0 : 28.0) * 0.01745;
  EXPECT_NEAR(ba[act], 60.0 * slope, 1e-6 * 60.0 * slope) << "pitch-trim-sum " << sum;
  EXPECT_EQ(ba[q], 0.0);
}

// Measured: 0.0378 ft/s of a 0.306 ft/s peak at 1 deg, 0.0087 ft/s at 0.5 deg (ratio 4.36)
// (0.0381 with the lag removed).
TEST(LinearizeConsistency, ElevatorDoubletC172xCruiseSpeed) {
  expect_speed_second_order(run_c172x(1.0), run_c172x(0.5));
}

// The c172x as JSBSim ships it, with its |beta| drag: the speed error is first order (measured
// 0.0205 ft/s at 1 deg, 0.0152 at 0.5 deg, ratio 1.35): the kink, not the linear model.
TEST(LinearizeConsistency, ElevatorDoubletC172xCruiseBetaKink) {
  const Compare one = run_c172x(1.0, true), half = run_c172x(0.5, true);
  EXPECT_LT(one.err[0] / half.err[0], 2.0) << one.err[0] << " " << half.err[0];
}

}  // namespace
