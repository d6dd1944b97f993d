// Linearization of the trimmed Stevens & Lewis F-16 (level, 502 ft/s, xcg 0.35): kinematic
// rows against their closed forms, Richardson against plain central differences, and the
// longitudinal/lateral subsets decoupling in straight and level flight.
#include <gtest/gtest.h>

#include <cmath>

#include "libfdm/parse/element.h"
#include "libfdm/sim/simulation.h"
#include "linearize/linearize.h"
#include "tests/support/reference.h"
#include "trim/spec_xml.h"
#include "trim/trim.h"

namespace {

using namespace sortie;

struct Trimmed {
  Simulation sim;
  trim::TrimResult r;
};

Trimmed trimmed_f16() {
  RunOptions o;
  o.root = test::source_dir();
  o.aircraft = "f16-stevens-lewis";
  o.outputs = false;
  Simulation sim = Simulation::load(o);
  sim.run_ic();
  Element el = parse_xml_file(test::source_dir() / "aircraft/f16-stevens-lewis/trim-level.xml");
  trim::TrimSpec spec = trim::parse_trim_element(el, sim.model(), sim.state());
  trim::TrimResult r = trim::solve(sim.model(), sim.state(), spec);
  return {std::move(sim), std::move(r)};
}

long index_of(const std::vector<std::string>& v, const std::string& n) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] == n) return static_cast<long>(i);
  ADD_FAILURE() << n;
  return 0;
}

TEST(LinearizeF16, KinematicRowsAndRichardson) {
  Trimmed t = trimmed_f16();
  ASSERT_TRUE(t.r.converged) << t.r.reason;
  // The power lag as a state: the engine off its steady-state shortcut, at the trimmed power.
  const Model& m = t.sim.model();
  State point = t.r.state;
  point.v[*m.props.find("propulsion/engine/steady")] = 0.0;
  point.v[*m.props.find("propulsion/engine/power-state-pct")] =
      point.v[*m.props.find("propulsion/engine/power-cmd-pct")];
  lin::Selection sel;
  sel.property_states = {
      {"propulsion/engine/power-state-pct", "propulsion/engine/power-rate-pct_sec"}};
  const lin::StateSpace ss = lin::linearize(m, point, sel);
  ASSERT_EQ(ss.A.rows(), 13);
  const long th = index_of(ss.states, "Theta"), q = index_of(ss.states, "Q"),
             alt = index_of(ss.states, "Alt");
  const long vt = index_of(ss.states, "Vt"), al = index_of(ss.states, "Alpha");
  // theta-dot = q cos(phi) - r sin(phi): 1 at phi = 0.
  EXPECT_NEAR(ss.A(th, q), 1.0, 1e-7);
  // h-dot = vt (cos a cos b sin th - ...) at wings level, beta 0: vt sin(theta - alpha).
  EXPECT_NEAR(ss.A(alt, th), 502.0 * std::cos(t.r.point.theta - t.r.point.alpha), 1e-4);
  EXPECT_NEAR(ss.A(alt, vt), std::sin(t.r.point.theta - t.r.point.alpha), 1e-8);
  // Power lag: dP/dt = RTAU(dP) (cmd - P) below 50 %; RTAU = 1 for small errors.
  EXPECT_NEAR(ss.A(12, 12), -1.0, 1e-6);
  sel.richardson = true;
  const lin::StateSpace sr = lin::linearize(m, point, sel);
  for (long r = 0; r < 4; ++r)
    for (long c = 0; c < 4; ++c)
      EXPECT_NEAR(sr.A(r, c), ss.A(r, c), 1e-5 * (1.0 + std::abs(ss.A(r, c)))) << r << "," << c;
  // Straight and level: the longitudinal rows do not depend on the lateral states.
  const long be = index_of(ss.states, "Beta");
  EXPECT_NEAR(ss.A(al, be), 0.0, 1e-6);
  const auto lat = lin::lateral(ss);
  EXPECT_EQ(lat.A.rows(), 5);
  const auto ms = lin::modes(lat);
  bool dutch = false;
  for (const auto& m : ms) dutch = dutch || m.name == "dutch roll";
  EXPECT_TRUE(dutch);
}

}  // namespace
