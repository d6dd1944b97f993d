#include "cli/trim_hooks.h"

#include <sstream>
#include <stdexcept>

#include "libfdm/sim/propagate.h"
#include "linearize/linearize.h"
#include "trim/trim.h"

namespace sortie::cli {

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

std::string do_trim(Simulation& sim, int mode, double nlf) {
  const char* name = mode_name(mode);
  if (!name) return "unknown trim mode " + std::to_string(mode);
  const Model& m = sim.model();
  try {
    const trim::TrimSpec spec = trim::preset(m, sim.state(), name, nlf);
    const trim::TrimResult r = trim::solve(m, sim.state(), spec);
    std::ostringstream os;
    os << "\n  Trim (" << name << ") " << (r.converged ? "successful" : "FAILED") << ": "
       << r.iterations << " evaluations, " << r.seconds << " s\n";
    for (const auto& [n, v] : r.variables) os << "    " << n << " = " << v << "\n";
    if (sim.console) sim.console(os.str());
    if (!r.converged) return r.reason;
    sim.state() = r.state;
    sim.state().v[m.s.sim_trim_completed] = 1.0;
    initialize_history(sim.state());
    return {};
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
}

}  // namespace

void install_trim_hooks(Simulation& sim, const std::filesystem::path& out_dir) {
  sim.on_trim = [](Simulation& s, int mode, double nlf) { return do_trim(s, mode, nlf); };
  sim.on_linearize = [out_dir](Simulation& s, int) {
    try {
      const lin::StateSpace ss = lin::linearize(s.model(), s.state(), lin::Selection{});
      const auto file = out_dir / (s.model().name + "_lin.sce");
      lin::write_sce(ss, file);
      if (s.console) s.console("\n  Linearization written to " + file.string() + "\n");
    } catch (const std::exception& e) {
      if (s.console) s.console(std::string("\n  Linearization failed: ") + e.what() + "\n");
    }
  };
}

}  // namespace sortie::cli
