// `sortie trim`: trim an aircraft (JSBSim mode preset, standalone trim file, or command-line
// variables/targets), optionally over an envelope sweep written as CSV or HDF5.
#include "trim/trim.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "cli/commands.h"
#include "cli/json.h"
#include "cli/trim_run.h"
#include "cli/trim_sweep.h"
#include "libfdm/parse/element.h"
#include "libfdm/sim/simulation.h"
#include "trim/simple_trim.h"
#include "trim/spec_xml.h"

namespace sortie::cli {

namespace {

struct SweepAxis {
  std::string name;  // vt, altitude, or a writable property
  double start = 0.0, stop = 0.0, step = 1.0;
};

struct TrimArgs {
  RunOptions run;
  std::string mode = "full", spec_file, sweep_csv;
  double nlf = 1.0;
  std::optional<trim::Algorithm> algorithm;
  std::vector<trim::Variable> vars;
  std::vector<trim::Target> targets;
  std::vector<trim::ExtraState> states;
  std::optional<double> vt, altitude, turn_rate, pitch_rate;
  std::vector<SweepAxis> sweep;
  bool json = false, verbose = false, help = false;
  bool mode_given = false, nlf_given = false;
  std::optional<int> jsbsim_mode;  // the trim mode a --script asked for
  std::string command_line;        // for the HDF5 sweep's attributes
};

std::optional<std::string> opt(const std::string& a, const char* key) {
  const std::string k = std::string(key) + "=";
  if (a.rfind(k, 0) == 0) return a.substr(k.size());
  return std::nullopt;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string part; std::getline(ss, part, sep);) out.push_back(part);
  return out;
}

double num(const std::string& text, const std::string& what) {
  double x;
  if (!parse_double(text, x))
    throw std::invalid_argument(what + ": \"" + text + "\" is not a number");
  return x;
}

TrimArgs parse(const std::vector<std::string>& args) {
  TrimArgs t;
  t.run.outputs = false;
  for (const auto& a : args) {
    std::optional<std::string> v;
    if ((v = opt(a, "--root")))
      t.run.root = *v;
    else if ((v = opt(a, "--aircraft")))
      t.run.aircraft = *v;
    else if ((v = opt(a, "--initfile")))
      t.run.initfile = *v;
    else if ((v = opt(a, "--script")))
      t.run.script = *v;
    else if ((v = opt(a, "--mode"))) {
      t.mode = *v;
      t.mode_given = true;
    } else if ((v = opt(a, "--spec")))
      t.spec_file = *v;
    else if ((v = opt(a, "--nlf"))) {
      t.nlf = num(*v, "--nlf");
      t.nlf_given = true;
    } else if ((v = opt(a, "--vt")))
      t.vt = num(*v, "--vt");
    else if ((v = opt(a, "--altitude")))
      t.altitude = num(*v, "--altitude");
    else if ((v = opt(a, "--turn-rate")))
      t.turn_rate = num(*v, "--turn-rate");
    else if ((v = opt(a, "--pitch-rate")))
      t.pitch_rate = num(*v, "--pitch-rate");
    else if ((v = opt(a, "--sweep-output")))
      t.sweep_csv = *v;
    else if ((v = opt(a, "--algorithm"))) {
      t.algorithm = trim::parse_algorithm(*v);
      if (!t.algorithm) throw std::invalid_argument("--algorithm: unknown \"" + *v + "\"");
    } else if ((v = opt(a, "--property"))) {
      auto eq = v->rfind('=');
      if (eq == std::string::npos) throw std::invalid_argument("--property needs name=value");
      t.run.properties.emplace_back(v->substr(0, eq), num(v->substr(eq + 1), "--property"));
    } else if ((v = opt(a, "--var"))) {  // name:lower:upper[:initial]
      auto p = split(*v, ':');
      if (p.size() < 3) throw std::invalid_argument("--var needs name:lower:upper[:initial]");
      trim::Variable x{p[0], num(p[1], "--var"), num(p[2], "--var"), {}, {}};
      if (p.size() > 3) x.initial = num(p[3], "--var");
      t.vars.push_back(x);
    } else if ((v = opt(a, "--target"))) {  // name=value[:tolerance]
      auto eq = v->rfind('=');
      if (eq == std::string::npos)
        throw std::invalid_argument("--target needs name=value[:tolerance]");
      auto p = split(v->substr(eq + 1), ':');
      trim::Target x{v->substr(0, eq), num(p[0], "--target"),
                     p.size() > 1 ? num(p[1], "--target") : 1e-6};
      t.targets.push_back(x);
    } else if ((v = opt(a, "--state"))) {  // value:rate:lower:upper
      auto p = split(*v, ':');
      if (p.size() != 4) throw std::invalid_argument("--state needs value:rate:lower:upper");
      t.states.push_back({p[0], p[1], num(p[2], "--state"), num(p[3], "--state")});
    } else if ((v = opt(a, "--sweep"))) {  // name=start:stop:step
      auto eq = v->find('=');
      auto p = eq == std::string::npos ? std::vector<std::string>{} : split(v->substr(eq + 1), ':');
      if (p.size() != 3) throw std::invalid_argument("--sweep needs name=start:stop:step");
      t.sweep.push_back(
          {v->substr(0, eq), num(p[0], "--sweep"), num(p[1], "--sweep"), num(p[2], "--sweep")});
      if (!(t.sweep.back().step > 0.0))
        throw std::invalid_argument("--sweep step must be positive");
    } else if (a == "--json")
      t.json = true;
    else if (a == "--verbose")
      t.verbose = true;
    else if (a == "--help" || a == "-h")
      t.help = true;
    else
      throw std::invalid_argument("unknown option \"" + a + "\" (see sortie trim --help)");
  }
  return t;
}

void usage() {
  std::cout
      << "usage: sortie trim --root=DIR (--aircraft=NAME [--initfile=NAME] | --script=FILE)\n"
         "         [--mode=longitudinal|full|pullup|turn] [--nlf=N] [--spec=TRIMFILE.xml]\n"
         "         [--vt=FPS] [--altitude=FT] [--turn-rate=RAD_S] [--pitch-rate=RAD_S]\n"
         "         [--var=NAME:LO:HI[:INIT]]... [--target=NAME=VALUE[:TOL]]...\n"
         "         [--state=VALUE:RATE:LO:HI]... [--property=NAME=VALUE]...\n"
         "         [--algorithm=slsqp|cobyla|bobyqa|nelder-mead|auglag]\n"
         "         [--sweep=NAME=START:STOP:STEP]... [--sweep-output=FILE.csv|FILE.h5] [--json] "
         "[--verbose]\n"
         "Exit status 0 when the trim converged, 1 when it failed (the reason is printed).\n";
}

trim::TrimSpec build_spec(const TrimArgs& a, const Model& m, const State& base) {
  trim::TrimSpec s;
  if (!a.spec_file.empty()) {
    Element el = parse_xml_file(a.run.root / a.spec_file);
    if (el.name != "trim") el.fail("expected a <trim> element");
    s = trim::parse_trim_element(el, m, base);
  } else if (a.jsbsim_mode) {
    s = trim::jsbsim_preset(m, base, *a.jsbsim_mode, a.nlf);
  } else {
    s = trim::preset(m, base, a.mode, a.nlf);
  }
  if (a.algorithm) s.algorithm = *a.algorithm;
  for (const auto& v : a.vars) {
    std::erase_if(s.variables, [&](const trim::Variable& x) { return x.name == v.name; });
    s.variables.push_back(v);
  }
  for (const auto& t : a.targets) {
    std::erase_if(s.targets, [&](const trim::Target& x) { return x.name == t.name; });
    s.targets.push_back(t);
  }
  for (const auto& x : a.states) s.states.push_back(x);
  if (a.vt) s.vt_fps = *a.vt;
  if (a.altitude) s.h_sl_ft = *a.altitude;
  if (a.turn_rate) s.psidot = *a.turn_rate;
  if (a.pitch_rate) s.thetadot = *a.pitch_rate;
  return s;
}

void print_json(const trim::TrimResult& r) {
  std::ostringstream o;
  o << "{\"converged\": " << (r.converged ? "true" : "false") << ", \"variables\": {";
  for (std::size_t i = 0; i < r.variables.size(); ++i)
    o << (i ? ", " : "") << json_string(r.variables[i].first) << ": "
      << json_number(r.variables[i].second);
  o << "}, \"residuals\": {";
  for (std::size_t i = 0; i < r.residuals.size(); ++i)
    o << (i ? ", " : "") << json_string(r.residuals[i].first) << ": "
      << json_number(r.residuals[i].second);
  o << "}, \"active_bounds\": [";
  for (std::size_t i = 0; i < r.active_bounds.size(); ++i)
    o << (i ? ", " : "") << json_string(r.active_bounds[i]);
  o << "], \"iterations\": " << r.iterations << ", \"starts\": " << r.starts_used
    << ", \"seconds\": " << json_number(r.seconds) << ", \"cost\": " << json_number(r.cost);
  if (!r.converged) o << ", \"reason\": " << json_string(r.reason);
  o << "}\n";
  std::cout << o.str();
}

void print_text(const trim::TrimResult& r) {
  std::cout << (r.converged ? "trim converged" : "trim FAILED") << " (" << r.iterations
            << " evaluations, " << r.starts_used << " start(s), " << r.seconds << " s)\n";
  if (!r.converged) std::cout << "reason: " << r.reason << "\n";
  std::cout.precision(10);
  for (const auto& [n, v] : r.variables) std::cout << "  " << n << " = " << v << "\n";
  std::cout << "residuals:\n";
  for (const auto& [n, v] : r.residuals) std::cout << "  " << n << " = " << v << "\n";
  for (const auto& b : r.active_bounds) std::cout << "  at bound: " << b << "\n";
}

}  // namespace

int trim_sweep(const TrimArgs& a, Simulation& sim, trim::TrimSpec spec);

namespace {

// CSV to stdout or FILE.csv; HDF5 when the name ends in .h5.
void write_sweep(const std::string& file, const SweepTable& t) {
  if (file.empty()) return write_sweep_csv(t, std::cout);
  if (std::filesystem::path(file).extension() == ".h5") return write_sweep_h5(t, file);
  std::ofstream out(file);
  if (!out) throw std::invalid_argument("--sweep-output: cannot write " + file);
  write_sweep_csv(t, out);
}

std::string command_line(const std::vector<std::string>& args) {
  std::string s = "sortie trim";
  for (const auto& a : args)
    s += a.find_first_of(" \t\"'") == std::string::npos ? " " + a : " '" + a + "'";
  return s;
}

// The state the trim starts from. With --script: JSBSim's scripts start the engines and set
// controls in events before they ask for a trim (simulation/do_simple_trim), so the script's
// frames run up to its first trim request and the trim starts there, from the initial
// conditions as JSBSim's FGTrim does, in the request's mode (JSBSim's preset of that mode:
// jsbsim_preset) and load factor unless --mode,
// --nlf or --spec say otherwise. A script that never asks is trimmed at its initial conditions.
void prepare(Simulation& sim, TrimArgs& a) {
  sim.run_ic();
  if (a.run.script.empty()) return;
  const Simulation::Snapshot start = sim.snapshot();
  std::optional<std::pair<int, double>> request;
  sim.on_trim = [&request](Simulation&, int mode, double nlf) {
    if (!request) request = std::pair{mode, nlf};
    return std::string();
  };
  while (!request && sim.step()) {
  }
  sim.on_trim = nullptr;
  if (!request) {
    sim.restore(start);
    return;
  }
  sim.state() = sim.initial_condition_state();
  if (!a.mode_given && a.spec_file.empty()) {
    const char* name = trim::jsbsim_mode_name(request->first);
    if (!name)
      throw std::invalid_argument("the script asks for JSBSim trim mode " +
                                  std::to_string(request->first) + ", which has no preset");
    a.mode = name;
    a.jsbsim_mode = request->first;
  }
  if (!a.nlf_given) a.nlf = request->second;
}

}  // namespace

TrimRun trim_from_args(const std::vector<std::string>& args) {
  TrimArgs a = parse(args);
  Simulation sim = Simulation::load(a.run);
  prepare(sim, a);
  trim::TrimSpec spec = build_spec(a, sim.model(), sim.state());
  trim::TrimResult r = trim::solve(sim.model(), sim.state(), spec);
  return TrimRun{std::move(sim), std::move(spec), std::move(r)};
}

int trim_command(const std::vector<std::string>& args) {
  try {
    TrimArgs a = parse(args);
    if (a.help) return usage(), 0;
    a.command_line = command_line(args);
    Simulation sim = Simulation::load(a.run);
    prepare(sim, a);
    trim::TrimSpec spec = build_spec(a, sim.model(), sim.state());
    if (!a.sweep.empty()) return trim_sweep(a, sim, spec);
    std::ostream& log = a.json ? std::cerr : std::cout;
    trim::Progress progress;
    if (a.verbose)
      progress = [&log](int n, double c, const std::vector<double>&) {
        log << "  evaluation " << n << ": cost " << c << "\n";
      };
    const trim::TrimResult r = trim::solve(sim.model(), sim.state(), spec, progress);
    a.json ? print_json(r) : print_text(r);
    return r.converged ? 0 : 1;
  } catch (const LoadError& e) {
    std::cerr << "sortie trim: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "sortie trim: " << e.what() << "\n";
    return 2;
  } catch (const std::runtime_error& e) {  // HDF5 output
    std::cerr << "sortie trim: " << e.what() << "\n";
    return 2;
  }
}

// Envelope sweep: every combination of the axes (the last varies fastest), each point
// warm-started from the previous one; failed points are kept and marked.
int trim_sweep(const TrimArgs& a, Simulation& sim, trim::TrimSpec spec) {
  const Model& m = sim.model();
  std::vector<std::vector<double>> values;
  std::size_t total = 1;
  for (const auto& ax : a.sweep) {
    values.emplace_back();
    for (double x = ax.start; x <= ax.stop + 1e-9 * std::abs(ax.step); x += ax.step)
      values.back().push_back(x);
    total *= values.back().size();
  }
  SweepTable table;
  table.command_line = a.command_line;
  for (const auto& ax : a.sweep) table.parameters.push_back(ax.name);
  int failures = 0;
  std::vector<std::pair<std::string, double>> warm;
  for (std::size_t k = 0; k < total; ++k) {
    State base = sim.state();
    trim::TrimSpec s = spec;
    std::size_t rem = k;
    SweepTable::Row row;
    row.point.resize(a.sweep.size());
    for (std::size_t i = a.sweep.size(); i-- > 0;) {
      row.point[i] = values[i][rem % values[i].size()];
      rem /= values[i].size();
      const auto& name = a.sweep[i].name;
      if (name == "vt")
        s.vt_fps = row.point[i];
      else if (name == "altitude")
        s.h_sl_ft = row.point[i];
      else if (auto id = m.props.find(name))
        base.v[*id] = row.point[i];
      else
        throw std::invalid_argument("--sweep: unknown property \"" + name + "\"");
    }
    for (auto& v : s.variables)
      for (const auto& [n, x] : warm)
        if (n == v.name) v.initial = x;
    const trim::TrimResult r = trim::solve(m, base, s);
    if (r.converged) warm = r.variables;
    failures += r.converged ? 0 : 1;
    if (table.rows.empty()) {
      for (const auto& [n, x] : r.variables) table.variables.push_back(n);
      for (const auto& [n, x] : r.residuals) table.residuals.push_back(n);
    }
    for (const auto& [n, x] : r.variables) row.variables.push_back(x);
    for (const auto& [n, x] : r.residuals) row.residuals.push_back(x);
    row.converged = r.converged;
    row.iterations = r.iterations;
    row.seconds = r.seconds;
    row.reason = r.reason;
    table.rows.push_back(std::move(row));
  }
  write_sweep(a.sweep_csv, table);
  std::cerr << "sortie trim: " << total - failures << " of " << total << " points converged\n";
  return failures == 0 ? 0 : 1;
}

}  // namespace sortie::cli
