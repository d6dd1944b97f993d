// `sortie run` (JSBSim's batch options) and `sortie catalog`.
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include "cli/commands.h"
#include "cli/trim_hooks.h"
#include "libfdm/parse/element.h"
#include "libfdm/sim/simulation.h"

namespace sortie::cli {

namespace {

struct ParsedRun {
  RunOptions options;
  bool catalog = false;
  bool help = false;
  std::string error;
};

std::optional<std::string> value_of(const std::string& arg, const std::string& key) {
  if (arg.rfind(key + "=", 0) == 0) return arg.substr(key.size() + 1);
  return std::nullopt;
}

bool parse_number(const std::string& text, double& out) { return parse_double(text, out); }

ParsedRun parse_run_args(const std::vector<std::string>& args) {
  ParsedRun p;
  for (const auto& a : args) {
    std::optional<std::string> v;
    double x;
    if ((v = value_of(a, "--script"))) {
      p.options.script = *v;
    } else if ((v = value_of(a, "--aircraft"))) {
      p.options.aircraft = *v;
    } else if ((v = value_of(a, "--initfile"))) {
      p.options.initfile = *v;
    } else if ((v = value_of(a, "--root"))) {
      p.options.root = *v;
    } else if ((v = value_of(a, "--logdirectivefile"))) {
      p.options.logdirectives.emplace_back(*v);
    } else if ((v = value_of(a, "--output-dir"))) {
      p.options.output_dir = *v;
    } else if ((v = value_of(a, "--end-time")) || (v = value_of(a, "--end"))) {
      if (!parse_number(*v, x) || x < 0) return p.error = "--end-time needs a time in seconds", p;
      p.options.end_time = x;
    } else if ((v = value_of(a, "--simulation-rate"))) {
      if (!parse_number(*v, x) || x <= 0)
        return p.error = "--simulation-rate needs a positive number", p;
      p.options.dt = x < 1.0 ? x : 1.0 / x;
    } else if ((v = value_of(a, "--property"))) {
      auto eq = v->rfind('=');
      if (eq == std::string::npos || !parse_number(v->substr(eq + 1), x))
        return p.error = "--property needs name=value, got \"" + *v + "\"", p;
      p.options.properties.emplace_back(v->substr(0, eq), x);
    } else if ((v = value_of(a, "--run-seed"))) {
      std::size_t used = 0;
      unsigned long long seed = 0;
      try {
        seed = std::stoull(*v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != v->size() || (*v)[0] == '-')
        return p.error = "--run-seed needs an unsigned integer, got \"" + *v + "\"", p;
      p.options.run_seed = seed;
    } else if (a == "--no-output") {
      p.options.outputs = false;
    } else if (a == "--catalog") {
      p.catalog = true;
    } else if (a == "--help" || a == "-h") {
      p.help = true;
    } else if (a == "--suspend" || a == "--realtime" || a == "--nice" || a == "--nohighlight" ||
               value_of(a, "--outputlogfile")) {
      // Accepted for JSBSim compatibility; batch runs here never wait or sleep.
    } else if (a.rfind("--", 0) != 0 && p.options.script.empty()) {
      p.options.script = a;  // JSBSim takes the script as a bare argument too
    } else {
      return p.error = "unknown option \"" + a + "\" (see sortie run --help)", p;
    }
  }
  return p;
}

void print_run_help() {
  std::cout
      << "usage: sortie run [options] [script]\n"
         "  --script=FILE            JSBSim script (relative to --root)\n"
         "  --aircraft=NAME          aircraft (when no script)\n"
         "  --initfile=NAME          initialization file in the aircraft folder\n"
         "  --root=DIR               JSBSim root (aircraft/, engine/, systems/, scripts/)\n"
         "  --logdirectivefile=FILE  output directive (repeatable)\n"
         "  --output-dir=DIR         where output files go (default: the root, as JSBSim)\n"
         "  --property=NAME=VALUE    set a property before the run\n"
         "  --simulation-rate=R      frame rate in Hz, or dt in s when below 1\n"
         "  --end-time=T             end time [s]\n"
         "  --no-output              write no output files (benchmarks)\n"
         "  --run-seed=N             random streams of the campaign run with seed N\n"
         "                           (written by sortie export)\n"
         "  --catalog                list the properties and exit\n"
         "  --suspend --realtime --nice --nohighlight --outputlogfile=F  accepted, no effect\n";
}

void print_catalog(const Model& m) {
  std::cout << "  Property Catalog for " << m.name << "\n\n";
  for (std::size_t i = 0; i < m.props.size(); ++i) {
    const auto& inf = m.props.info(static_cast<PropId>(i));
    const char* flags = inf.flags == kReadWrite ? "RW" : (inf.flags == kRead ? "R" : "W");
    std::cout << "    " << inf.name << " (" << flags << ")\n";
  }
}

int run_parsed(const ParsedRun& p) {
  try {
    Simulation sim = Simulation::load(p.options);
    if (p.catalog) {
      print_catalog(sim.model());
      return 0;
    }
    sim.console = [](const std::string& text) { std::cout << text; };
    install_trim_hooks(sim, p.options.output_dir.empty() ? p.options.root : p.options.output_dir);
    const auto t0 = std::chrono::steady_clock::now();
    const RunStatus st = sim.run();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << "sortie run: " << to_string(st) << " at t = " << sim.state().t << " s after "
              << sim.state().frame << " frames (" << wall << " s wall)";
    if (!sim.status_message().empty()) std::cerr << ": " << sim.status_message();
    std::cerr << "\n";
    return st == RunStatus::kFinished || st == RunStatus::kTerminated ? 0 : 3;
  } catch (const LoadError& e) {
    std::cerr << "sortie: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int run_command(const std::vector<std::string>& args) {
  ParsedRun p = parse_run_args(args);
  if (p.help) {
    print_run_help();
    return 0;
  }
  if (!p.error.empty()) {
    std::cerr << "sortie run: " << p.error << "\n";
    return 2;
  }
  return run_parsed(p);
}

int catalog_command(const std::vector<std::string>& args) {
  ParsedRun p = parse_run_args(args);
  if (!p.error.empty()) {
    std::cerr << "sortie catalog: " << p.error << "\n";
    return 2;
  }
  p.catalog = true;
  return run_parsed(p);
}

}  // namespace sortie::cli
