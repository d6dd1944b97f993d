// A trim past full thrust is a result (issue 4): the JSBSim 737 of cruise_init at 36000 ft and
// 800 ft/s (Mach 0.826) needs more thrust than its two CFM56 give at full throttle with the
// spools at MaxN1 / MaxN2, so no trim exists within the throttle's 0..1. The NLopt solver must
// say so (udot unmet, the throttle's upper bound holding it back: limiting_bounds), and JSBSim's
// classic trim must fail there too (FGTrim: the last axis' control cannot change the sign of its
// acceleration), with its udot beyond its own 1e-3 ft/s^2. Below the limit (775 ft/s, about
// 13 ft/s under it) both converge. bench_trim's 737 sweep showed this point as an NLopt failure
// next to "classic failed 0" because it ran the classic trim only where NLopt had converged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "libfdm/sim/dynamics.h"
#include "libfdm/sim/simulation.h"
#include "tests/support/reference.h"
#include "trim/jsbsim_classic.h"
#include "trim/trim.h"

namespace sortie::test {
namespace {

struct B737 {
  Simulation sim;
  B737() : sim(load()) {
    sim.run_ic();
    for (const char* e : {"propulsion/engine[0]/set-running", "propulsion/engine[1]/set-running"})
      sim.set_property(prop(e), 1.0);
    sim.step();
  }
  static Simulation load() {
    RunOptions o;
    o.root = reference_dir() / "jsbsim";
    o.aircraft = "737";
    o.initfile = "cruise_init";
    o.outputs = false;
    return Simulation::load(o);
  }
  PropId prop(const char* name) const {
    auto id = sim.model().props.find(name);
    EXPECT_TRUE(id.has_value()) << name;
    return id.value_or(kNoProp);
  }
  double get(const State& s, const char* name) const { return s.v[prop(name)]; }
  InitialConditions ic_at(double h_ft, double vt_fps) const {
    InitialConditions ic = sim.initial_conditions();
    ic.set_h_sl_ft(sim.ic_environment(), h_ft);
    ic.set_vt_fps(vt_fps);
    ic.pqr_rad_s.setZero();
    return ic;
  }
  State base_at(const InitialConditions& ic) const {
    State base = sim.state();
    apply_initial_conditions(sim.model(), ic, base);
    evaluate(sim.model(), base, Discrete::kSteady);
    return base;
  }
};

double value_of(const std::vector<std::pair<std::string, double>>& v, const std::string& name) {
  for (const auto& [n, x] : v)
    if (n == name) return x;
  ADD_FAILURE() << "no " << name;
  return NAN;
}

TEST(TrimThrustLimit, B737At36000ft800fpsIsPastFullThrust) {
  B737 a;
  const Model& m = a.sim.model();
  const InitialConditions ic = a.ic_at(36000.0, 800.0);
  const State base = a.base_at(ic);
  const trim::TrimResult r = trim::solve(m, base, trim::jsbsim_preset(m, base, 1, 1.0));
  std::printf("NLopt: %s\n", r.reason.c_str());
  ASSERT_FALSE(r.converged);
  EXPECT_EQ(r.limiting_bounds, std::vector<std::string>{"fcs/throttle-cmd-norm=upper"});
  EXPECT_NE(r.reason.find("could not meet target udot"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("out of reach within the bounds"), std::string::npos) << r.reason;
  // Measured: udot -0.088..-0.091 ft/s^2 (the least-squares trade with wdot and qdot); a
  // deficit that large is no tolerance effect (udot's is 1e-5).
  EXPECT_LT(value_of(r.residuals, "udot"), -0.05);
  // The spools are settled at their maximum: the throttle has nothing left.
  for (const char* e : {"propulsion/engine[0]/", "propulsion/engine[1]/"}) {
    const std::string p(e);
    EXPECT_NEAR(a.get(r.state, (p + "n1").c_str()), a.get(r.state, (p + "MaxN1").c_str()), 1e-9);
    EXPECT_NEAR(a.get(r.state, (p + "n2").c_str()), a.get(r.state, (p + "MaxN2").c_str()), 1e-9);
  }

  const trim::ClassicResult c = trim::classic_trim(m, a.sim.state(), ic, 1);
  std::printf("classic: %s\n", c.reason.c_str());
  EXPECT_FALSE(c.converged);
  EXPECT_EQ(c.reason, "accelerations/udot-ft_sec2 cannot be trimmed with fcs/throttle-cmd-norm");
  EXPECT_DOUBLE_EQ(value_of(c.controls, "fcs/throttle-cmd-norm"), 1.0);
  // Its status agrees with its residuals: udot beyond JSBSim's 1e-3 ft/s^2, the other axes
  // within their tolerances (1e-3 ft/s^2, 1e-4 rad/s^2).
  const double udot = value_of(c.residuals, "accelerations/udot-ft_sec2");
  EXPECT_LT(udot, -1e-3 * 50);
  for (const auto& [name, v] : c.residuals) {
    if (name == "accelerations/udot-ft_sec2") continue;
    const bool rotational = name.find("rad_sec2") != std::string::npos;
    EXPECT_LE(std::abs(v), rotational ? 1e-4 : 1e-3) << name;
  }
  // Level flight (gamma 0, beta 0, the thrust along the body x axis of the 737's direct
  // thrusters): mass * dV/dt = T cos(alpha) - D, with dV/dt = udot cos(alpha) + wdot sin(alpha).
  // The thrust at full throttle falls short of the drag.
  const State& s = c.state;
  const double alpha = a.get(s, "aero/alpha-rad");
  const double thrust =
      a.get(s, "propulsion/engine[0]/thrust-lbs") + a.get(s, "propulsion/engine[1]/thrust-lbs");
  const double drag = a.get(s, "forces/fwx-aero-lbs");
  const double mass = a.get(s, "inertia/mass-slugs");
  const double vdot = udot * std::cos(alpha) +
                      value_of(c.residuals, "accelerations/wdot-ft_sec2") * std::sin(alpha);
  const double predicted = (thrust * std::cos(alpha) - drag) / mass;
  std::printf("full-throttle thrust %.1f lbf, drag %.1f lbf, dV/dt %.4f ft/s^2 (balance %.4f)\n",
              thrust, drag, vdot, predicted);
  EXPECT_LT(thrust * std::cos(alpha), drag);
  // 5% of the deficit: what the force balance leaves out (the gravity direction off the
  // geodetic vertical, the small bank the trim found); measured 0.3%.
  EXPECT_NEAR(vdot, predicted, 0.05 * std::abs(predicted));
}

TEST(TrimThrustLimit, B737At36000ft775fpsTrimsBelowFullThrottle) {
  B737 a;
  const Model& m = a.sim.model();
  const InitialConditions ic = a.ic_at(36000.0, 775.0);
  const State base = a.base_at(ic);
  const trim::TrimResult r = trim::solve(m, base, trim::jsbsim_preset(m, base, 1, 1.0));
  ASSERT_TRUE(r.converged) << r.reason;
  EXPECT_TRUE(r.limiting_bounds.empty());
  const double throttle = value_of(r.variables, "fcs/throttle-cmd-norm");
  EXPECT_LT(throttle, 1.0);  // measured 0.986
  const trim::ClassicResult c = trim::classic_trim(m, a.sim.state(), ic, 1);
  EXPECT_TRUE(c.converged) << c.reason;
  // Both trims reach the same throttle: within the 0.5% of issue 4's parity tests.
  EXPECT_NEAR(value_of(c.controls, "fcs/throttle-cmd-norm"), throttle, 0.005);
}

// A search cut short at a bound that the residuals do not push against is no proof of a
// target out of reach: 750 ft/s needs throttle 0.968; from throttle 1 with one evaluation the
// cost falls as the throttle comes back, so no bound is limiting.
TEST(TrimThrustLimit, StoppedAtABoundThatIsNotLimiting) {
  B737 a;
  const Model& m = a.sim.model();
  const State base = a.base_at(a.ic_at(36000.0, 750.0));
  trim::TrimSpec spec = trim::jsbsim_preset(m, base, 1, 1.0);
  for (auto& v : spec.variables)
    if (v.name == "fcs/throttle-cmd-norm") v.initial = 1.0;
  spec.starts = 1;
  spec.max_evaluations = 1;
  spec.polish = false;
  const trim::TrimResult r = trim::solve(m, base, spec);
  ASSERT_FALSE(r.converged);
  EXPECT_NE(
      std::find(r.active_bounds.begin(), r.active_bounds.end(), "fcs/throttle-cmd-norm=upper"),
      r.active_bounds.end());
  EXPECT_TRUE(r.limiting_bounds.empty()) << r.reason;
  EXPECT_EQ(r.reason.find("out of reach"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace sortie::test
