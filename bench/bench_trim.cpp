// Median time per trim point and per linearization over an envelope sweep of the bundled
// Stevens & Lewis F-16 (level flight, speed x altitude, each point warm-started from the
// previous one), and the same points cold-started; then the JSBSim c172x in cruise (from
// ../shared/reference: c172_cruise_8K's engine start, JSBSim's full trim preset, speed x
// altitude, warm-started as `sortie trim --sweep` does); then the JSBSim 737 (two turbines) in
// cruise from ../shared/reference/jsbsim: NLopt full trims over speed x altitude, warm-started,
// JSBSim's classic trim (do_simple_trim) at the same points (failed ones included), and
// linearizations. A point out of reach within the bounds (past full throttle) is reported as such.
// Run: build/bench/bench_trim [points_per_axis]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "libfdm/parse/element.h"
#include "libfdm/sim/dynamics.h"
#include "libfdm/sim/simulation.h"
#include "linearize/linearize.h"
#include "trim/jsbsim_classic.h"
#include "trim/simple_trim.h"
#include "trim/spec_xml.h"
#include "trim/trim.h"

using namespace sortie;
using Clock = std::chrono::steady_clock;

static double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The c172x of c172_cruise_8K at its trim event (engine running), moved back to the initial
// conditions as do_simple_trim does; every sweep point starts from it.
static int c172x_sweep(int n) {
  RunOptions o;
  o.root = std::filesystem::path(SORTIE_REFERENCE_DIR) / "jsbsim";
  o.script = "scripts/c172_cruise_8K.xml";
  o.outputs = false;
  Simulation sim = Simulation::load(o);
  bool at_trim = false;
  sim.on_trim = [&](Simulation&, int, double) {
    at_trim = true;
    return std::string();
  };
  sim.run_ic();
  while (!at_trim && sim.step()) {
  }
  const State base = sim.initial_condition_state();
  const trim::TrimSpec spec = trim::preset(sim.model(), base, "full");
  std::vector<double> trim_t, lin_t, evals;
  std::size_t n_states = 0, n_inputs = 0;  // of the last linear model
  int failed = 0, beyond = 0;
  std::vector<std::pair<std::string, double>> warm;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      trim::TrimSpec s = spec;
      s.h_sl_ft = 1000.0 + 7000.0 * i / std::max(1, n - 1);
      s.vt_fps = 140.0 + 80.0 * j / std::max(1, n - 1);  // 83..130 kt
      for (auto& v : s.variables)
        for (const auto& [name, x] : warm)
          if (name == v.name) v.initial = x;
      const trim::TrimResult r = trim::solve(sim.model(), base, s);
      trim_t.push_back(r.seconds);
      evals.push_back(r.iterations);
      if (!r.converged) {
        // Out of reach within the bounds (e.g. past full throttle) is a result, not a failure.
        ++(r.limiting_bounds.empty() ? failed : beyond);
        std::printf("%s: h %.0f ft, vt %.1f ft/s: %s\n",
                    r.limiting_bounds.empty() ? "failed" : "out of reach", *s.h_sl_ft, *s.vt_fps,
                    r.reason.c_str());
        continue;
      }
      warm = r.variables;
      const auto t0 = Clock::now();
      const lin::StateSpace ss = lin::linearize(sim.model(), r.state, lin::Selection{});
      lin_t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
      n_states = ss.states.size();
      n_inputs = ss.inputs.size();
    }
  std::printf(
      "# build/bench/bench_trim %d   (c172x full trims, h 1000..8000 ft x vt 140..220 ft/s)\n", n);
  std::printf("points %d, failed %d, out of reach within the bounds %d\n", n * n, failed, beyond);
  std::printf("median trim time, warm-started: %.3f ms (median %.0f evaluations)\n",
              1e3 * median(trim_t), median(evals));
  std::printf(
      "median linearization time (%zu states with Rpm0 and the FCS's, %zu inputs): %.3f ms\n",
      n_states, n_inputs, 1e3 * median(lin_t));
  return failed;
}

static double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The 737 of 737_cruise.xml with its engines running, trimmed (full mode) over
// h 20000..36000 ft x vt 650..800 ft/s.
static int bench_737(int n) {
  RunOptions o;
  o.root = std::filesystem::path(SORTIE_REFERENCE_DIR) / "jsbsim";
  o.aircraft = "737";
  o.initfile = "cruise_init";
  o.outputs = false;
  Simulation sim = Simulation::load(o);
  sim.run_ic();
  const Model& m = sim.model();
  for (const char* e : {"propulsion/engine[0]/set-running", "propulsion/engine[1]/set-running"})
    sim.set_property(*m.props.find(e), 1.0);
  sim.step();
  std::vector<double> nlopt_t, classic_t, lin_t, jsb_lin_t;
  std::size_t n_states = 0, n_inputs = 0;  // of the last linear model
  std::vector<double> evals;
  int failed = 0, beyond = 0, classic_failed = 0;
  std::vector<std::pair<std::string, double>> warm;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      InitialConditions ic = sim.initial_conditions();
      ic.set_h_sl_ft(sim.ic_environment(), 20000.0 + 16000.0 * i / std::max(1, n - 1));
      ic.set_vt_fps(650.0 + 150.0 * j / std::max(1, n - 1));
      ic.pqr_rad_s.setZero();
      State base = sim.state();
      apply_initial_conditions(m, ic, base);
      evaluate(m, base, Discrete::kSteady);
      trim::TrimSpec s = trim::jsbsim_preset(m, base, 1, 1.0);
      for (auto& v : s.variables)
        for (const auto& [name, x] : warm)
          if (name == v.name) v.initial = x;
      const trim::TrimResult r = trim::solve(m, base, s);
      nlopt_t.push_back(r.seconds);
      evals.push_back(r.iterations);
      // The classic trim runs at every point, so the two verdicts can be compared.
      const trim::ClassicResult c = trim::classic_trim(m, sim.state(), ic, 1);
      classic_t.push_back(c.seconds);
      classic_failed += !c.converged;
      if (!r.converged) {
        ++(r.limiting_bounds.empty() ? failed : beyond);
        std::printf("737 point h %.0f ft, vt %.0f ft/s %s: %s\n", ic.h_sl_ft(), ic.vt_fps,
                    r.limiting_bounds.empty() ? "failed" : "out of reach", r.reason.c_str());
        std::printf("  classic trim there: %s", c.converged ? "converged" : c.reason.c_str());
        for (const auto& [name, v] : c.residuals) std::printf(", %s %.3g", name.c_str(), v);
        std::printf("\n");
        continue;
      }
      warm = r.variables;
      const auto t0 = Clock::now();
      const lin::StateSpace ss = lin::linearize(m, r.state, lin::Selection{});
      lin_t.push_back(seconds_since(t0));
      n_states = ss.states.size();
      n_inputs = ss.inputs.size();
      const auto t1 = Clock::now();
      const lin::StateSpace js =
          lin::jsbsim_linearize(m, c.state, sim.initial_conditions(), sim.ic_environment());
      jsb_lin_t.push_back(seconds_since(t1));
      (void)js;
    }
  std::printf(
      "# build/bench/bench_trim %d   (737 full trims, h 20000..36000 ft x vt 650..800 ft/s)\n", n);
  std::printf("points %d, NLopt failed %d, out of reach within the bounds %d, classic failed %d\n",
              n * n, failed, beyond, classic_failed);
  std::printf("median NLopt trim time, warm-started: %.3f ms (median %.0f evaluations)\n",
              1e3 * median(nlopt_t), median(evals));
  std::printf("median JSBSim-classic trim time (do_simple_trim): %.3f ms\n",
              1e3 * median(classic_t));
  std::printf("median linearization time (%zu states, %zu inputs): %.3f ms\n", n_states, n_inputs,
              1e3 * median(lin_t));
  std::printf("median JSBSim-scheme linearization time (do_linearization): %.3f ms\n",
              1e3 * median(jsb_lin_t));
  return failed;
}

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 20;
  RunOptions o;
  o.root = SORTIE_SOURCE_DIR;
  o.aircraft = "f16-stevens-lewis";
  o.outputs = false;
  Simulation sim = Simulation::load(o);
  sim.run_ic();
  Element el = parse_xml_file(std::filesystem::path(SORTIE_SOURCE_DIR) /
                              "aircraft/f16-stevens-lewis/trim-level.xml");
  const trim::TrimSpec base = trim::parse_trim_element(el, sim.model(), sim.state());
  std::vector<double> warm_t, cold_t, lin_t;
  std::size_t n_states = 0, n_inputs = 0;  // of the last linear model
  std::vector<int> warm_evals;
  int failed = 0;
  std::vector<std::pair<std::string, double>> warm;
  lin::Selection sel;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      trim::TrimSpec s = base;
      s.h_sl_ft = 30000.0 * i / std::max(1, n - 1);
      s.vt_fps = 400.0 + 500.0 * j / std::max(1, n - 1);
      trim::TrimSpec cold = s;
      for (auto& v : s.variables)
        for (const auto& [name, x] : warm)
          if (name == v.name) v.initial = x;
      trim::TrimResult r = trim::solve(sim.model(), sim.state(), s);
      warm_t.push_back(r.seconds);
      warm_evals.push_back(r.iterations);
      if (!r.converged) {
        ++failed;
        continue;
      }
      warm = r.variables;
      cold_t.push_back(trim::solve(sim.model(), sim.state(), cold).seconds);
      const auto t0 = Clock::now();
      const lin::StateSpace ss = lin::linearize(sim.model(), r.state, sel);
      lin_t.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
      n_states = ss.states.size();
      n_inputs = ss.inputs.size();
    }
  std::vector<double> ev(warm_evals.begin(), warm_evals.end());
  std::printf(
      "# build/bench/bench_trim %d   (F-16 level trims, h 0..30000 ft x vt 400..900 ft/s)\n", n);
  std::printf("points %d, failed %d\n", n * n, failed);
  std::printf("median trim time, warm-started: %.3f ms (median %.0f evaluations)\n",
              1e3 * median(warm_t), median(ev));
  std::printf("median trim time, cold-started: %.3f ms\n", 1e3 * median(cold_t));
  std::printf("median linearization time (%zu states, %zu inputs): %.3f ms\n", n_states, n_inputs,
              1e3 * median(lin_t));
  failed += c172x_sweep(std::min(n, 10));
  // Points past full thrust (the throttle at its bound, reported above) are results, not
  // failures: only trims that fail inside the bounds make the exit status non-zero.
  failed += bench_737(std::max(2, n / 2));
  return failed == 0 ? 0 : 1;
}
