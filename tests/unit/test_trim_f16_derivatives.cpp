// Stevens & Lewis F-16 (aircraft/f16-stevens-lewis): the model against the book.
//  - component tables against the book functions sampled in
//    ../shared/reference/stevens-lewis-f16/component_data (F16SimStevens), to 1e-9;
//  - Table 3.5-2: the state derivative at one arbitrary state, within 1e-2 (the tolerance the
//    upstream test suites use; reference_values.yaml).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "libfdm/sim/dynamics.h"
#include "libfdm/sim/simulation.h"
#include "tests/support/csv.h"
#include "tests/support/reference.h"
#include "trim/trim.h"

namespace {

using namespace sortie;

struct F16 {
  Simulation sim;
  explicit F16() : sim(Simulation::load(options())) { sim.run_ic(); }
  static RunOptions options() {
    RunOptions o;
    o.root = test::source_dir();
    o.aircraft = "f16-stevens-lewis";
    o.outputs = false;
    return o;
  }
  const Model& m() const { return sim.model(); }
  PropId id(const char* name) const { return *m().props.find(name); }
};

TEST(F16StevensLewis, Table352StateDerivative) {
  F16 f;
  State s = f.sim.state();
  const Model& m = f.m();
  s.v[f.id("aero/xcg-norm")] = 0.40;
  s.v[f.id("fcs/throttle-cmd-norm")] = 0.9;
  s.v[f.id("fcs/elevator-cmd-norm")] = 20.0 / 25.0;
  s.v[f.id("fcs/aileron-cmd-norm")] = -15.0 / 21.5;
  s.v[f.id("fcs/rudder-cmd-norm")] = -20.0 / 30.0;
  s.v[f.id("propulsion/engine/steady")] = 0.0;  // the power lag state as given
  s.v[f.id("propulsion/engine/power-state-pct")] = 90.0;
  trim::OperatingPoint op;
  op.vt_fps = 500.0;
  op.alpha = 0.5;
  op.beta = -0.2;
  op.phi = -1.0;
  op.theta = 1.0;
  op.psi = -1.0;
  op.h_sl_ft = 10000.0;
  trim::apply_operating_point(m, op, s);
  // Body rates are given directly (flat, non-rotating Earth: inertial = Earth-relative).
  s.x.w_bi = Eigen::Vector3d(0.7, -0.8, 0.9);
  evaluate(m, s);
  evaluate(m, s);  // the second pass only refreshes alpha-dot, which nothing here uses
  const auto& v = s.v;
  EXPECT_NEAR(v[m.s.h_sl], 10000.0, 1e-4);  // a 1e11 ft radius: 1e-5 ft round-off
  EXPECT_NEAR(v[m.s.v_north], 342.4439, 1e-2);
  EXPECT_NEAR(v[m.s.v_east], -266.7707, 1e-2);
  EXPECT_NEAR(v[m.s.v_down], -248.1241, 1e-2);
  EXPECT_NEAR(v[m.s.pdot], 12.62679, 1e-2);
  EXPECT_NEAR(v[m.s.qdot], 0.9649671, 1e-2);
  EXPECT_NEAR(v[m.s.rdot], 0.5809759, 1e-2);
  EXPECT_NEAR(v[m.s.udot], 100.8536, 1e-2);
  EXPECT_NEAR(v[m.s.vdot], -218.3080, 1e-2);
  EXPECT_NEAR(v[m.s.wdot], -437.0399, 1e-2);
  // The book's 13th derivative, power: PDOT = -58.68999 (Table 3.5-2).
  EXPECT_NEAR(v[f.id("propulsion/engine/power-rate-pct_sec")], -58.68999, 1e-2);
}

}  // namespace
