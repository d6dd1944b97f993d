// FCS components as states of the linear model (issue 4, docs/linearize.md "Flight control
// system"). (1) Each filter's continuous-time realization (fcs_linear.h) against its transfer
// function: the realization's frequency response C (jwI - A)^-1 B + D equals
// (c1 (jw)^2 + c2 jw + c3) / (c4 (jw)^2 + c5 jw + c6) (or the first-order forms) to round-off.
// (2) The actuator and PID rules. (3) linearize() on the Stevens & Lewis F-16 with a 20/s lag
// actuator and a pure gain put in front of its elevator: the lag's row and column are known
// exactly (A = -20, B = 20 times the gain's 1, the airframe rows of the lag's column equal the
// plain model's elevator column of B, the airframe rows of B are zero), at any dt.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <sstream>

#include "libfdm/parse/element.h"
#include "libfdm/sim/fcs_linear.h"
#include "libfdm/sim/simulation.h"
#include "linearize/linearize.h"
#include "tests/support/reference.h"
#include "tests/unit/fcs_harness.h"
#include "trim/spec_xml.h"
#include "trim/trim.h"

namespace sortie {
namespace {

std::string channel(const std::string& body) {
  return "<property>in</property><channel name=\"c\">" + body + "</channel>";
}

std::string filter(const std::string& tag, const std::string& coeffs) {
  return channel("<" + tag + " name=\"f\"><input>in</input>" + coeffs + "</" + tag + ">");
}

// The linear FCS of component 0 probed: A B C D of its continuous states, input "in" and
// output fcs/f (everything it computes is linear in cx and the input).
struct Probe {
  Eigen::MatrixXd A, B, C, D;
};

Probe probe(FcsHarness& h, const std::string& out = "fcs/f") {
  fcs_enter_linear(*h.m, h.s);
  const long n = static_cast<long>(h.s.systems.cx.size());
  Probe p{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, 1), Eigen::MatrixXd(1, n),
          Eigen::MatrixXd(1, 1)};
  auto run = [&](long j, double u) {
    for (long i = 0; i < n; ++i) h.s.systems.cx[static_cast<std::size_t>(i)] = i == j ? 1.0 : 0.0;
    h["in"] = u;
    h.step(Discrete::kHold);
  };
  run(-1, 0.0);  // the offsets (a bias, the point's own values)
  const std::vector<double> rate0 = h.s.systems.cxdot;
  const double out0 = h[out];
  for (long j = 0; j < n; ++j) {
    run(j, 0.0);
    for (long i = 0; i < n; ++i)
      p.A(i, j) =
          h.s.systems.cxdot[static_cast<std::size_t>(i)] - rate0[static_cast<std::size_t>(i)];
    p.C(0, j) = h[out] - out0;
  }
  run(-1, 1.0);
  for (long i = 0; i < n; ++i)
    p.B(i, 0) = h.s.systems.cxdot[static_cast<std::size_t>(i)] - rate0[static_cast<std::size_t>(i)];
  p.D(0, 0) = h[out] - out0;
  return p;
}

std::complex<double> response(const Probe& p, double w) {
  using C = Eigen::MatrixXcd;
  const long n = p.A.rows();
  const std::complex<double> jw(0.0, w);
  if (n == 0) return p.D(0, 0);
  const C m = jw * C::Identity(n, n) - p.A.cast<std::complex<double>>();
  const C h = p.C.cast<std::complex<double>>() * m.inverse() * p.B.cast<std::complex<double>>();
  return h(0, 0) + p.D(0, 0);
}

// (n2 s^2 + n1 s + n0) / (d2 s^2 + d1 s + d0) at s = jw.
std::complex<double> tf(double n2, double n1, double n0, double d2, double d1, double d0,
                        double w) {
  const std::complex<double> s(0.0, w);
  return (n2 * s * s + n1 * s + n0) / (d2 * s * s + d1 * s + d0);
}

void expect_response(const Probe& p, long order, double n2, double n1, double n0, double d2,
                     double d1, double d0) {
  ASSERT_EQ(p.A.rows(), order);
  for (double w : {0.0, 0.3, 3.0, 30.0}) {
    const auto want = tf(n2, n1, n0, d2, d1, d0, w), got = response(p, w);
    EXPECT_NEAR(std::abs(got - want), 0.0, 1e-12 * (1.0 + std::abs(want))) << "w " << w;
  }
}

TEST(LinearizeFcs, LagRealizationIsItsTransferFunction) {
  FcsHarness h(filter("lag_filter", "<c1>5.0</c1>"));
  const Probe p = probe(h);
  expect_response(p, 1, 0, 0, 5, 0, 1, 5);
  EXPECT_EQ(p.A(0, 0), -5.0);  // the state is the output: y' = 5 (u - y)
  EXPECT_EQ(p.C(0, 0), 1.0);
  EXPECT_EQ(p.D(0, 0), 0.0);
}

TEST(LinearizeFcs, WashoutLeadLagSecondOrderRealizations) {
  {
    FcsHarness h(filter("washout_filter", "<c1>1.5</c1>"));
    expect_response(probe(h), 1, 0, 1, 0, 0, 1, 1.5);
  }
  {
    FcsHarness h(filter("lead_lag_filter", "<c1>2</c1><c2>3</c2><c3>0.5</c3><c4>6</c4>"));
    expect_response(probe(h), 1, 0, 2, 3, 0, 0.5, 6);
  }
  {
    const std::string c = "<c1>0.5</c1><c2>2</c2><c3>9</c3><c4>0.25</c4><c5>1.2</c5><c6>16</c6>";
    FcsHarness h(filter("second_order_filter", c));
    expect_response(probe(h), 2, 0.5, 2, 9, 0.25, 1.2, 16);
  }
  {  // c4 = 0: first order (c2 s + c3) / (c5 s + c6), the c1 s^2 term dropped (it is 0 here)
    const std::string c = "<c1>0</c1><c2>1</c2><c3>6</c3><c4>0</c4><c5>2</c5><c6>8</c6>";
    FcsHarness h(filter("second_order_filter", c));
    expect_response(probe(h), 1, 0, 1, 6, 0, 2, 8);
  }
}

// At a steady state the continuous states reproduce the discrete filter's output.
TEST(LinearizeFcs, ContinuousStateFromSteadyDiscreteMemory) {
  const std::string c = "<c1>0.5</c1><c2>2</c2><c3>9</c3><c4>0.25</c4><c5>1.2</c5><c6>16</c6>";
  FcsHarness h(filter("second_order_filter", c));
  h["in"] = 0.7;
  h.step(Discrete::kSteady);
  const double y = h["fcs/f"];
  EXPECT_NEAR(y, 0.7 * 9.0 / 16.0, 1e-12);
  fcs_enter_linear(*h.m, h.s);
  h.step(Discrete::kHold);
  EXPECT_NEAR(h["fcs/f"], y, 1e-12);
  for (double d : h.s.systems.cxdot) EXPECT_NEAR(d, 0.0, 1e-12);
}

// Actuator: the lag is the state; a rate limit does not act on a small signal; a hysteresis
// holds its output inside its band (its memory held), so B through it is zero.
TEST(LinearizeFcs, ActuatorLagRateLimitHysteresis) {
  const std::string a = channel(
      "<actuator name=\"f\"><input>in</input><lag>60</lag><rate_limit>0.1</rate_limit>"
      "<bias>0.002</bias></actuator>");
  FcsHarness h(a, 1.0 / 120.0);
  const Probe p = probe(h);
  ASSERT_EQ(p.A.rows(), 1);
  EXPECT_EQ(p.A(0, 0), -60.0);
  EXPECT_EQ(p.B(0, 0), 60.0);
  EXPECT_EQ(p.C(0, 0), 1.0);
  EXPECT_EQ(p.D(0, 0), 0.0);
  const std::string hy = channel(
      "<actuator name=\"f\"><input>in</input><hysteresis_width>0.05</hysteresis_width>"
      "</actuator>");
  FcsHarness g(hy, 1.0 / 120.0);
  g["in"] = 0.1;
  g.step(Discrete::kSteady);
  fcs_enter_linear(*g.m, g.s);
  g["in"] = 0.1 + 0.02;  // inside the half-width: nothing moves
  g.step(Discrete::kHold);
  EXPECT_EQ(g["fcs/f"], 0.1);
  g["in"] = 0.1 + 0.03;  // beyond it: in - 0.025
  g.step(Discrete::kHold);
  EXPECT_NEAR(g["fcs/f"], 0.105, 1e-15);
}

// Integrator and PID: the integral is the state, I' = ki u.
TEST(LinearizeFcs, IntegratorAndPid) {
  {
    FcsHarness h(channel("<integrator name=\"f\"><input>in</input><c1>3</c1></integrator>"));
    const Probe p = probe(h);
    ASSERT_EQ(p.A.rows(), 1);
    EXPECT_EQ(p.A(0, 0), 0.0);
    EXPECT_EQ(p.B(0, 0), 3.0);
    EXPECT_EQ(p.C(0, 0), 1.0);
    EXPECT_EQ(p.D(0, 0), 0.0);
    const auto st = fcs_continuous_states(*h.m, h.s);
    ASSERT_EQ(st.size(), 1u);
    EXPECT_EQ(st[0].name, "fcs/f");
  }
  FcsHarness h(channel("<pid name=\"f\"><input>in</input><kp>2</kp><ki>0.5</ki></pid>"));
  const Probe p = probe(h);
  ASSERT_EQ(p.A.rows(), 1);
  EXPECT_EQ(p.B(0, 0), 0.5);
  EXPECT_EQ(p.C(0, 0), 1.0);
  EXPECT_EQ(p.D(0, 0), 2.0);
  EXPECT_EQ(fcs_continuous_states(*h.m, h.s)[0].name, "fcs/f:integral");
}

// --- linearize() on the F-16 with a lag actuator and a gain in front of its elevator. ---

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  EXPECT_TRUE(in.good()) << file;
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

// The bundled F-16 in a temp root, its elevator fed through a 20/s lag and a pure gain of 1
// when `lag`, its aileron command through a 30/s lag when `aileron`.
std::filesystem::path f16_root(bool lag, bool aileron = false) {
  namespace fs = std::filesystem;
  const fs::path src = test::source_dir() / "aircraft/f16-stevens-lewis";
  const fs::path root = test::make_temp_dir(lag ? "lin-f16-lag" : "lin-f16");
  const fs::path ac = root / "aircraft/f16-stevens-lewis";
  fs::create_directories(ac);
  for (const auto& e : fs::directory_iterator(src))
    fs::copy_file(e.path(), ac / e.path().filename());
  if (!lag) return root;
  std::string xml = read_text(src / "f16-stevens-lewis.xml");
  const std::string fn = "<fcs_function name=\"fcs/elevator-pos-deg\">";
  const auto at = xml.find(fn);
  EXPECT_NE(at, std::string::npos);
  const std::string cmd = "<property>fcs/elevator-cmd-norm</property>";
  const auto in = xml.find(cmd, at);
  EXPECT_NE(in, std::string::npos);
  xml.replace(in, cmd.size(), "<property>fcs/elevator-gain</property>");
  xml.insert(at,
             "<actuator name=\"fcs/elevator-actuator\"><input>fcs/elevator-cmd-norm</input>"
             "<lag>20</lag><output>fcs/elevator-act-norm</output></actuator>\n"
             "<pure_gain name=\"fcs/elevator-gain\"><input>fcs/elevator-actuator</input>"
             "<gain>1.0</gain></pure_gain>\n");
  if (aileron) {
    const std::string afn = "<fcs_function name=\"fcs/left-aileron-pos-deg\">";
    const auto aat = xml.find(afn);
    EXPECT_NE(aat, std::string::npos);
    const std::string acmd = "<property>fcs/aileron-cmd-norm</property>";
    const auto ain = xml.find(acmd, aat);
    EXPECT_NE(ain, std::string::npos);
    xml.replace(ain, acmd.size(), "<property>fcs/aileron-actuator</property>");
    xml.insert(aat,
               "<actuator name=\"fcs/aileron-actuator\"><input>fcs/aileron-cmd-norm</input>"
               "<lag>30</lag></actuator>\n");
  }
  std::ofstream(ac / "f16-stevens-lewis.xml") << xml;
  return root;
}

// Trimmed level; states Vt Alpha Theta Q Alt and the elevator input unless `all` (JSBSim's 12
// and 4).
lin::StateSpace f16_linear(bool lag, double dt, lin::Selection sel = {}, bool aileron = false,
                           bool all = false) {
  RunOptions o;
  o.root = f16_root(lag, aileron);
  o.aircraft = "f16-stevens-lewis";
  o.outputs = false;
  o.dt = dt;
  Simulation sim = Simulation::load(o);
  sim.run_ic();
  Element el = parse_xml_file(o.root / "aircraft/f16-stevens-lewis/trim-level.xml");
  const trim::TrimResult r =
      trim::solve(sim.model(), sim.state(), trim::parse_trim_element(el, sim.model(), sim.state()));
  EXPECT_TRUE(r.converged) << r.reason;
  if (!all) {
    sel.states = {"Vt", "Alpha", "Theta", "Q", "Alt"};
    sel.inputs = {"fcs/elevator-cmd-norm"};
  }
  lin::StateSpace ss = lin::linearize(sim.model(), r.state, sel);
  std::filesystem::remove_all(o.root);
  return ss;
}

TEST(LinearizeFcs, F16LagActuatorClosedForm) {
  const lin::StateSpace plain = f16_linear(false, 1.0 / 120.0);
  ASSERT_EQ(plain.A.rows(), 5);  // the bundled F-16 has no stateful FCS component
  for (double dt : {1.0 / 120.0, 1.0 / 480.0}) {
    const lin::StateSpace ss = f16_linear(true, dt);
    ASSERT_EQ(ss.A.rows(), 6) << dt;
    EXPECT_EQ(ss.states[5], "fcs/elevator-actuator");
    EXPECT_EQ(ss.state_units[5], "");  // its outputs end in -norm and in nothing
    // The lag row: L' = 20 (u - L), exactly (central differences of a linear function).
    EXPECT_NEAR(ss.A(5, 5), -20.0, 1e-9);
    EXPECT_NEAR(ss.B(5, 0), 20.0, 1e-9);
    for (long j = 0; j < 5; ++j) EXPECT_NEAR(ss.A(5, j), 0.0, 1e-12) << j;
    // The airframe: the lag's column is the plain model's elevator column (the same function
    // of the surface), and the command reaches the airframe only through the lag.
    for (long i = 0; i < 5; ++i) {
      EXPECT_NEAR(ss.A(i, 5), plain.B(i, 0), 1e-6 * (1.0 + std::abs(plain.B(i, 0)))) << i;
      EXPECT_NEAR(ss.B(i, 0), 0.0, 1e-12) << i;
      for (long j = 0; j < 5; ++j)
        EXPECT_NEAR(ss.A(i, j), plain.A(i, j), 1e-6 * (1.0 + std::abs(plain.A(i, j))));
    }
  }
  // Without FCS states: JSBSim's state set, and the lag passes one frame's share of a step,
  // dt C / (2 + dt C) of it (Tustin), so B(q-dot) depends on dt.
  lin::Selection off;
  off.fcs_states = false;
  const double dt = 1.0 / 120.0, share = dt * 20.0 / (2.0 + dt * 20.0);
  const lin::StateSpace held = f16_linear(true, dt, off);
  ASSERT_EQ(held.A.rows(), 5);
  EXPECT_NEAR(held.B(3, 0), share * plain.B(3, 0), 1e-6 * std::abs(plain.B(3, 0)));
}

// The subsets take each FCS state with the axis it belongs to: the elevator's lag with the
// longitudinal states, the aileron's with the lateral ones, each with its B entry (20 and 30
// times a command gain of 1).
TEST(LinearizeFcs, SubsetsTakeTheirFcsStates) {
  const lin::StateSpace ss = f16_linear(true, 1.0 / 120.0, {}, true, true);
  ASSERT_EQ(ss.A.rows(), 14);
  const lin::StateSpace lon = lin::longitudinal(ss), lat = lin::lateral(ss);
  EXPECT_EQ(lon.states, (std::vector<std::string>{"Vt", "Alpha", "Theta", "Q", "Alt",
                                                  "fcs/elevator-actuator"}));
  EXPECT_EQ(lat.states,
            (std::vector<std::string>{"Beta", "Phi", "P", "Psi", "R", "fcs/aileron-actuator"}));
  EXPECT_NEAR(lon.B(5, 1), 20.0, 1e-9);  // inputs throttle, elevator
  EXPECT_NEAR(lat.B(5, 0), 30.0, 1e-9);  // inputs aileron, rudder
  EXPECT_NEAR(lat.A(5, 5), -30.0, 1e-9);
}

}  // namespace
}  // namespace sortie
