#pragma once
// A tiny model holding one inline <system> for the FCS unit tests: no aircraft, no EOM, only
// the properties the channels declare, run with run_systems().
#include <memory>
#include <string>
#include <vector>

#include "libfdm/sim/fcs_properties.h"
#include "libfdm/sim/fcs_run.h"
#include "libfdm/sim/load_parts.h"
#include "libfdm/sim/stages.h"

namespace sortie {

struct FcsHarness {
  std::unique_ptr<Model> m = std::make_unique<Model>();
  State s;

  // `body`: the inside of a <system> (properties and channels).
  explicit FcsHarness(const std::string& body, double dt = 0.01) {
    m->s = define_core_properties(m->props);
    m->planet = default_planet();
    define_fcs_properties(*m);
    const Element el = parse_xml_string("<system name=\"test\">\n" + body + "\n</system>", "t.xml");
    std::vector<Element> directives;
    const LoadPaths paths = default_paths("/nonexistent");
    ModelCompiler mc{*m, paths, "/nonexistent", {m->props, {}, {}}, directives, {}};
    mc.systems(el);
    m->props.finalize();
    s.v = m->props.initial_values();
    s.dt = dt;
    init_systems(*m, s);
  }
  double& operator[](const std::string& name) { return s.v[*m->props.find(name)]; }
  void step(Discrete mode = Discrete::kAdvance) { run_systems(*m, s, mode); }
};

// The load error message (file:line: reason) of a system body, or "" when it loads.
inline std::string fcs_load_error(const std::string& body) {
  try {
    FcsHarness h(body);
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

}  // namespace sortie
