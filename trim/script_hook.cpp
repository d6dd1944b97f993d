#include "trim/script_hook.h"

#include <sstream>
#include <stdexcept>

#include "libfdm/sim/propagate.h"
#include "trim/trim.h"

namespace sortie::trim {

namespace {

const char* mode_name(int mode) {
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

}  // namespace

std::string trim_simulation(Simulation& sim, int mode, double target_nlf) {
  const char* name = mode_name(mode);
  if (!name) return "unknown trim mode " + std::to_string(mode);
  const Model& m = sim.model();
  try {
    const TrimSpec spec = preset(m, sim.state(), name, target_nlf);
    const TrimResult r = solve(m, sim.state(), spec);
    if (sim.console) {
      std::ostringstream os;
      os << "\n  Trim (" << name << ") " << (r.converged ? "successful" : "FAILED") << ": "
         << r.iterations << " evaluations, " << r.seconds << " s\n";
      for (const auto& [n, v] : r.variables) os << "    " << n << " = " << v << "\n";
      sim.console(os.str());
    }
    if (!r.converged) return r.reason;
    sim.state() = r.state;
    sim.state().v[m.s.sim_trim_completed] = 1.0;
    initialize_history(sim.state());
    return {};
  } catch (const std::exception& e) {
    return e.what();
  }
}

}  // namespace sortie::trim
