#include "cli/trim_hooks.h"

#include <exception>

#include "libfdm/sim/propagate.h"
#include "linearize/linearize.h"
#include "trim/script_hook.h"

namespace sortie::cli {

void install_trim_hooks(Simulation& sim, const std::filesystem::path& out_dir) {
  sim.on_trim = trim::trim_simulation;
  sim.on_linearize = [out_dir](Simulation& s, int) {
    try {
      // JSBSim's own scheme, so that the model and the state the run continues from are
      // JSBSim's; `sortie linearize` offers the central-difference linearization.
      State after;
      const lin::StateSpace ss = lin::jsbsim_linearize(s.model(), s.state(), s.initial_conditions(),
                                                       s.ic_environment(), &after);
      s.state() = after;
      initialize_history(s.state());
      const auto file = out_dir / (s.model().name + "_lin.sce");
      lin::write_sce(ss, file);
      if (s.console) s.console("\n  Linearization written to " + file.string() + "\n");
    } catch (const std::exception& e) {
      if (s.console) s.console(std::string("\n  Linearization failed: ") + e.what() + "\n");
    }
  };
}

}  // namespace sortie::cli
