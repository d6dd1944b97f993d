// The one `sortie` executable: parses the subcommand and hands over to its module.
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "sortie_version.h"

namespace {

void print_usage() {
  std::cout
      << "usage: sortie <command> [options]\n"
         "commands:\n"
         "  run        run a JSBSim-format script or aircraft (JSBSim batch options)\n"
         "  catalog    list the properties of an aircraft\n"
         "  trim       trim an aircraft to a steady condition (NLopt)\n"
         "  linearize  linear model (A, B, C, D) and modes at a trimmed point\n"
         "  check-model  run the checkData self-checks of a DAVE-ML model\n"
         "  report     write the HTML report of a campaign archive\n"
         "  campaign   run a dispersion campaign into one HDF5 archive (--jobs N, or mpirun)\n"
         "  replay     rerun one run of an archive and check it bit for bit\n"
         "  export     write one run of an archive as a standalone deck\n"
         "  --version  print version and the commit it was built from\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    print_usage();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version" || args[0] == "version") {
    std::cout << "sortie " << SORTIE_VERSION << " (commit " << SORTIE_GIT_COMMIT
              << (SORTIE_GIT_DIRTY ? ", dirty" : "") << "; " << SORTIE_COMPILER << ", "
              << SORTIE_BUILD_TYPE << ")\n";
    return 0;
  }
  std::string cmd = args[0];
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (cmd == "run") return sortie::cli::run_command(rest);
  if (cmd == "catalog") return sortie::cli::catalog_command(rest);
  if (cmd == "trim") return sortie::cli::trim_command(rest);
  if (cmd == "linearize") return sortie::cli::linearize_command(rest);
  if (cmd == "check-model") return sortie::cli::check_model_command(rest);
  if (cmd == "report") return sortie::cli::report_command(rest);
  if (cmd == "campaign") return sortie::cli::campaign_command(rest);
  if (cmd == "replay") return sortie::cli::replay_command(rest);
  if (cmd == "export")
    return sortie::cli::export_command(rest,
                                       std::filesystem::read_symlink("/proc/self/exe").string());
  // JSBSim users type `sortie --script=...`: treat leading options as `run`.
  if (cmd.rfind("--", 0) == 0) return sortie::cli::run_command(args);
  std::cerr << "sortie: unknown command '" << cmd << "' (see sortie --help)\n";
  return 2;
}
