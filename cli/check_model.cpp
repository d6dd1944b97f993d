// `sortie check-model FILE.dml`: load a DAVE-ML model and run its checkData static shots.
#include <iostream>

#include "cli/commands.h"
#include "libfdm/model/daveml.h"

namespace sortie::cli {

int check_model_command(const std::vector<std::string>& args) {
  if (args.size() != 1 || args[0] == "--help" || args[0] == "-h") {
    std::cerr << "usage: sortie check-model FILE.dml\n"
                 "  loads a DAVE-ML (AIAA S-119) model and runs its checkData static shots;\n"
                 "  exit 0 when every output is within its tolerance, 1 when one is not,\n"
                 "  2 when the file cannot be loaded (file:line: reason on stderr)\n";
    return 2;
  }
  try {
    PropertyRegistry props;
    const DmlModel m = load_daveml(args[0], props, "daveml");
    props.finalize();
    std::cout << args[0] << ": " << (m.title.empty() ? "(untitled)" : m.title) << ", "
              << m.vars.size() << " variables, " << m.program.size() << " definitions, "
              << m.shots.size() << " check cases\n";
    if (m.shots.empty()) {
      std::cout << "no checkData static shots: the model loads, nothing was compared\n";
      return 0;
    }
    const DmlCheckResult r = run_check_data(m, props);
    for (const auto& line : r.lines) std::cout << line << "\n";
    std::cout << (r.shots - r.failed_shots) << " of " << r.shots << " check cases pass ("
              << r.outputs_checked << " outputs compared)\n";
    return r.ok() ? 0 : 1;
  } catch (const LoadError& e) {
    std::cerr << "sortie check-model: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace sortie::cli
