#include "cli/trim_hooks.h"

#include <sstream>

#include "linearize/linearize.h"
#include "trim/simple_trim.h"

namespace sortie::cli {

namespace {

std::string do_trim(Simulation& sim, int mode, double nlf) {
  const trim::SimpleTrim t = trim::simple_trim(sim, mode, nlf);
  if (t.mode.empty()) return t.reason;
  const trim::TrimResult& r = t.result;
  std::ostringstream os;
  os << "\n  Trim (" << t.mode << ") " << (r.converged ? "successful" : "FAILED") << ": "
     << r.iterations << " evaluations, " << r.seconds << " s\n";
  for (const auto& [n, v] : r.variables) os << "    " << n << " = " << v << "\n";
  if (sim.console) sim.console(os.str());
  return t.reason;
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
