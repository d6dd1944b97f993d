#include "trim/simple_trim.h"

#include <stdexcept>

#include "libfdm/sim/propagate.h"

namespace sortie::trim {

const char* jsbsim_mode_name(int mode) {
  switch (mode) {
    case 0:
      return "longitudinal";
    case 1:
      return "full";
    case 2:
      return "ground";
    case 3:
      return "pullup";
    case 4:
      return "full";  // custom: JSBSim's user-built trim; the full set here
    case 5:
      return "turn";
    default:
      return nullptr;
  }
}

SimpleTrim simple_trim(Simulation& sim, int mode, double target_nlf) {
  SimpleTrim out;
  const char* name = jsbsim_mode_name(mode);
  if (!name) {
    out.reason = "unknown trim mode " + std::to_string(mode);
    return out;
  }
  out.mode = name;
  const Model& m = sim.model();
  try {
    // c172_cruise_8K trims at t = 1 s back at its initial 4000 ft and level flight path.
    const State base = sim.initial_condition_state();
    out.result = solve(m, base, preset(m, base, name, target_nlf));
  } catch (const std::invalid_argument& e) {
    out.reason = e.what();
    return out;
  }
  if (!out.result.converged) {
    out.reason = out.result.reason;
    return out;
  }
  sim.state() = out.result.state;
  sim.state().v[m.s.sim_trim_completed] = 1.0;
  initialize_history(sim.state());
  return out;
}

}  // namespace sortie::trim
