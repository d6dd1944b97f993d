// The linear model against the nonlinear model it came from: the trimmed Stevens & Lewis F-16
// (502 ft/s, sea level, xcg 0.30), a 1 deg, 1 s elevator doublet (+1 deg for 0.5 s, -1 deg for
// 0.5 s), 10 s. The criterion: the linear response matches the nonlinear run within 2%
// of its peak for alpha, pitch rate and pitch attitude. Speed barely moves in a doublet: its
// first-order response is small and the difference is second order (it quarters when the
// doublet is halved, which the test checks), so speed is held to that instead. Both models
// integrate with RK4 at 1/120 s.
#include <gtest/gtest.h>

#include <cmath>

#include "libfdm/parse/element.h"
#include "libfdm/sim/propagate.h"
#include "libfdm/sim/simulation.h"
#include "linearize/linearize.h"
#include "tests/support/reference.h"
#include "trim/spec_xml.h"
#include "trim/trim.h"

namespace {

using namespace sortie;

double doublet(double t, double deg) {  // elevator command [normalised]: 25 deg full scale
  const double d = deg / 25.0;
  return t < 0.5 ? d : (t < 1.0 ? -d : 0.0);
}

struct Compare {
  double peak[5] = {}, err[5] = {};
};

Compare run(double deg) {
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
  const lin::StateSpace ss = lin::linearize(m, r.state, sel);
  // Nonlinear run: RK4 (simulation/integrator/rate/* = 10 and position/* = 10).
  State& s = sim.state();
  s = r.state;
  for (const char* p :
       {"simulation/integrator/rate/rotational", "simulation/integrator/rate/translational",
        "simulation/integrator/position/rotational",
        "simulation/integrator/position/translational"})
    s.v[*m.props.find(p)] = 10.0;
  initialize_history(s);
  const double de0 = s.v[m.s.elevator_cmd], dt = s.dt;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
  auto f = [&](const Eigen::VectorXd& xx, double t) {
    Eigen::VectorXd u(1);
    u[0] = doublet(t, deg);
    return Eigen::VectorXd(ss.A * xx + ss.B * u);
  };
  std::vector<Eigen::VectorXd> lin_hist, nl_hist;
  double t = 0.0;
  const PropId ids[4] = {m.s.vt, m.s.alpha, m.s.theta, m.s.q};
  const int steps = static_cast<int>(std::round(10.0 / dt));
  for (int k = 0; k < steps; ++k) {
    // The command is held over each step (sample at the start), in both models.
    s.v[m.s.elevator_cmd] = de0 + doublet(t, deg);
    sim.step();
    const Eigen::VectorXd k1 = f(x, t), k2 = f(x + 0.5 * dt * k1, t), k3 = f(x + 0.5 * dt * k2, t),
                          k4 = f(x + dt * k3, t);
    x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    t += dt;
    Eigen::VectorXd nl(4);
    for (int i = 0; i < 4; ++i) nl[i] = s.v[ids[i]] - ss.x0[i];
    nl_hist.push_back(nl);
    lin_hist.push_back(x);
  }
  Compare c;
  for (int i = 0; i < 4; ++i)
    for (std::size_t k = 0; k < nl_hist.size(); ++k) {
      c.peak[i] = std::max(c.peak[i], std::abs(nl_hist[k][i]));
      c.err[i] = std::max(c.err[i], std::abs(nl_hist[k][i] - lin_hist[k][i]));
    }
  return c;
}

TEST(LinearizeConsistency, ElevatorDoubletF16) {
  const Compare one = run(1.0), half = run(0.5);
  const char* names[4] = {"Vt", "Alpha", "Theta", "Q"};
  for (int i = 1; i < 4; ++i) {
    EXPECT_GT(one.peak[i], 0.0) << names[i];
    EXPECT_LT(one.err[i], 0.02 * one.peak[i])
        << names[i] << ": peak " << one.peak[i] << ", worst " << one.err[i];
  }
  // Speed: the difference is second order in the input.
  EXPECT_NEAR(one.err[0] / half.err[0], 4.0, 0.5);
}

}  // namespace
