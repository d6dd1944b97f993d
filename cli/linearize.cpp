// `sortie linearize`: trim (same options as `sortie trim`), then the linear model and its modes.
#include "linearize/linearize.h"

#include <iostream>

#include "cli/commands.h"
#include "cli/trim_run.h"
#include "sortie_version.h"

namespace sortie::cli {

namespace {

std::optional<std::string> opt(const std::string& a, const char* key) {
  const std::string k = std::string(key) + "=";
  if (a.rfind(k, 0) == 0) return a.substr(k.size());
  return std::nullopt;
}

void usage() {
  std::cout << "usage: sortie linearize <sortie trim options> [--json] [--mat=FILE.mat] "
               "[--sce=FILE.sce] [--h5=FILE.h5]\n"
               "         [--subset=longitudinal|lateral] [--richardson] [--step=REL]\n"
               "         [--states=Vt,Alpha,...] [--inputs=PROP,...] [--outputs=PROP,...]\n"
               "         [--property-state=VALUE:RATE]... [--no-fcs-states | --all-fcs-states]\n"
               "FCS filters, lagged actuators and sensors and integrals are states after the\n"
               "flight states (docs/linearize.md); --no-fcs-states gives JSBSim's state set.\n"
               "Trims first (exit 1 when the trim fails), then prints A, B, C, D and the modes.\n";
}

std::vector<std::string> list(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const auto comma = s.find(',', start);
    out.push_back(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void print_text(const lin::StateSpace& ss, const std::vector<lin::Mode>& ms) {
  std::cout << "states:";
  for (const auto& s : ss.states) std::cout << " " << s;
  std::cout << "\ninputs:";
  for (const auto& s : ss.inputs) std::cout << " " << s;
  std::cout << "\nA =\n" << ss.A << "\nB =\n" << ss.B << "\nmodes:\n";
  for (const auto& m : ms)
    std::cout << "  " << m.name << ": " << m.eigenvalue.real()
              << (m.eigenvalue.imag() >= 0 ? " + " : " - ") << std::abs(m.eigenvalue.imag())
              << "i  wn " << m.natural_frequency << " rad/s, zeta " << m.damping << ", period "
              << m.period << " s, time to " << (m.unstable ? "double " : "half ") << m.time_to_half
              << " s\n";
}

std::vector<std::pair<std::string, std::string>> provenance(const std::vector<std::string>& args) {
  std::string cmd = "sortie linearize";
  for (const auto& a : args)
    cmd += a.find_first_of(" \t\"'") == std::string::npos ? " " + a : " '" + a + "'";
  return {
      {"sortie_version", SORTIE_VERSION}, {"git_commit", SORTIE_GIT_COMMIT}, {"command_line", cmd}};
}

}  // namespace

int linearize_command(const std::vector<std::string>& args) {
  std::vector<std::string> trim_args;
  lin::Selection sel;
  std::string mat, sce, h5, subset;
  bool json = false;
  try {
    for (const auto& a : args) {
      std::optional<std::string> v;
      if (a == "--help" || a == "-h") return usage(), 0;
      if (a == "--json")
        json = true;
      else if (a == "--richardson")
        sel.richardson = true;
      else if (a == "--no-fcs-states")
        sel.fcs_states = false;
      else if (a == "--all-fcs-states")
        sel.fcs_all_states = true;
      else if ((v = opt(a, "--mat")))
        mat = *v;
      else if ((v = opt(a, "--sce")))
        sce = *v;
      else if ((v = opt(a, "--h5")))
        h5 = *v;
      else if ((v = opt(a, "--subset")))
        subset = *v;
      else if ((v = opt(a, "--step")))
        sel.relative_step = std::stod(*v);
      else if ((v = opt(a, "--states")))
        sel.states = list(*v);
      else if ((v = opt(a, "--inputs")))
        sel.inputs = list(*v);
      else if ((v = opt(a, "--outputs")))
        sel.outputs = list(*v);
      else if ((v = opt(a, "--property-state"))) {
        const auto c = v->find(':');
        if (c == std::string::npos)
          throw std::invalid_argument("--property-state needs VALUE:RATE");
        sel.property_states.emplace_back(v->substr(0, c), v->substr(c + 1));
      } else
        trim_args.push_back(a);
    }
    TrimRun run = trim_from_args(trim_args);
    if (!run.result.converged) {
      std::cerr << "sortie linearize: trim failed: " << run.result.reason << "\n";
      return 1;
    }
    lin::StateSpace ss = lin::linearize(run.sim.model(), run.result.state, sel);
    if (subset == "longitudinal")
      ss = lin::longitudinal(ss);
    else if (subset == "lateral")
      ss = lin::lateral(ss);
    else if (!subset.empty())
      throw std::invalid_argument("--subset: longitudinal or lateral");
    const auto ms = lin::modes(ss);
    if (!mat.empty()) lin::write_mat(ss, ms, mat);
    if (!sce.empty()) lin::write_sce(ss, sce, true);
    if (!h5.empty()) lin::write_h5(ss, ms, h5, provenance(args));
    if (json)
      std::cout << lin::to_json(ss, ms) << "\n";
    else
      print_text(ss, ms);
    return 0;
  } catch (const LoadError& e) {
    std::cerr << "sortie linearize: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "sortie linearize: " << e.what() << "\n";
  }
  return 2;
}

}  // namespace sortie::cli
