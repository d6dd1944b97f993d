#include "trim/script_hook.h"

#include <sstream>
#include <stdexcept>

#include "libfdm/sim/dynamics.h"
#include "libfdm/sim/propagate.h"
#include "trim/jsbsim_classic.h"
#include "trim/simple_trim.h"
#include "trim/trim.h"

namespace sortie::trim {

namespace {

// JSBSim trims a copy of its initial conditions (FGTrim's fgic): the position, airspeed,
// flight-path angle, heading and bank come from the IC with the body rates zeroed, while
// engines, tanks, FCS and time keep their current state.
State trim_base(const Simulation& sim) {
  const Model& m = sim.model();
  State base = sim.state();
  InitialConditions ic = sim.initial_conditions();
  ic.pqr_rad_s.setZero();
  apply_initial_conditions(m, ic, base);
  evaluate(m, base, Discrete::kSteady);
  return base;
}

std::string finish_trim(Simulation& sim, const State& trimmed) {
  sim.state() = trimmed;
  sim.state().v[sim.model().s.sim_trim_completed] = 1.0;
  initialize_history(sim.state());
  return {};
}

// JSBSim's own one-axis-at-a-time trim where it is reproduced, so that a script continues from
// the state JSBSim reaches (its residuals included).
std::string run_classic(Simulation& sim, int mode) {
  InitialConditions ic = sim.initial_conditions();
  const ClassicResult r = classic_trim(sim.model(), sim.state(), ic, mode);
  std::ostringstream os;
  os << "\n  Trim (" << jsbsim_mode_name(mode) << ", JSBSim classic) "
     << (r.converged ? "successful" : "FAILED") << ": " << r.iterations << " iterations, "
     << r.evaluations << " evaluations, " << r.seconds << " s\n";
  for (std::size_t i = 0; i < r.controls.size(); ++i)
    os << "    " << r.controls[i].first << " = " << r.controls[i].second << "  ("
       << r.residuals[i].first << " = " << r.residuals[i].second << ")\n";
  os << "    theta = " << r.ic.theta_rad() << ", gamma = " << r.ic.gamma_rad()
     << ", psi = " << r.ic.psi_rad() << ", beta = " << r.ic.beta_rad << " rad\n";
  if (sim.console) sim.console(os.str());
  if (!r.converged) {
    if (sim.console) sim.console("    " + r.reason + "; trying the NLopt trim\n");
    return r.reason;
  }
  return finish_trim(sim, r.state);
}

}  // namespace

std::string trim_simulation(Simulation& sim, int mode, double nlf) {
  const char* name = jsbsim_mode_name(mode);
  if (!name) return "unknown trim mode " + std::to_string(mode);
  const Model& m = sim.model();
  try {
    // Where JSBSim's own trim fails (a model whose FCS ignores the pitch trim, a bracket it
    // cannot find), the NLopt trim of the same mode on the elevator command takes over.
    if (classic_supports(mode)) {
      try {
        if (run_classic(sim, mode).empty()) return {};
      } catch (const std::invalid_argument& e) {  // a model without JSBSim's FCS commands
        if (sim.console) sim.console(std::string("\n  JSBSim's trim not possible: ") + e.what());
      }
    }
    const State base = trim_base(sim);
    const TrimSpec spec = jsbsim_preset(m, base, mode, nlf);
    const TrimResult r = solve(m, base, spec);
    std::ostringstream os;
    os << "\n  Trim (" << name << ") " << (r.converged ? "successful" : "FAILED") << ": "
       << r.iterations << " evaluations, " << r.seconds << " s\n";
    for (const auto& [n, v] : r.variables) os << "    " << n << " = " << v << "\n";
    if (sim.console) sim.console(os.str());
    if (!r.converged) return r.reason;
    return finish_trim(sim, r.state);
  } catch (const std::exception& e) {  // never throws: a campaign run records the reason
    return e.what();
  }
}

}  // namespace sortie::trim
