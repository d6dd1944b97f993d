#pragma once
// Shared set-up for the propulsion tests: a model compiled from inline XML (engine files from
// ../shared/reference/jsbsim/engine) and a State at chosen air data, run through the
// propulsion stage alone so each test controls every input.
#include <gtest/gtest.h>

#include <string>

#include "libfdm/parse/element.h"
#include "libfdm/sim/load.h"
#include "libfdm/sim/propulsion_parts.h"
#include "libfdm/sim/propulsion_run.h"
#include "libfdm/sim/stages.h"
#include "tests/support/reference.h"

namespace sortie::test {

inline Model compile_inline(const std::string& body, const std::string& name = "t") {
  const std::string xml = "<fdm_config name=\"" + name + "\">" + body + "</fdm_config>";
  AircraftSource src{make_temp_dir("prop") / (name + ".xml"), make_temp_dir("prop"),
                     parse_xml_string(xml, name + ".xml")};
  LoadPaths paths = default_paths(reference_dir() / "jsbsim");
  std::vector<Element> directives;
  Model m = compile_model(src, paths, directives);
  m.props.finalize();
  return m;
}

struct Air {
  double p_psf = 2116.22, t_r = 518.67, rho = 0.0023769, a_fps = 1116.45;
  double sigma = 1.0, delta = 1.0, u_fps = 0.0, vc_kts = 0.0, qbar = 0.0, mach = 0.0;
};

inline State make_state(const Model& m, const Air& air, double dt) {
  State s;
  s.v = m.props.initial_values();
  s.dt = dt;
  const CoreSlots& k = m.s;
  auto& v = s.v;
  v[k.P_psf] = air.p_psf;
  v[k.T_R] = air.t_r;
  v[k.rho] = air.rho;
  v[k.a_fps] = air.a_fps;
  v[k.atm_sigma] = air.sigma;
  v[k.atm_delta] = air.delta;
  v[k.u_aero] = air.u_fps;
  v[k.vt] = air.u_fps;
  v[k.vc_kts] = air.vc_kts;
  v[k.qbar] = air.qbar;
  v[k.mach] = air.mach;
  v[k.pt_psf] = air.p_psf + air.qbar;
  v[k.tat_r] = air.t_r;
  v[k.tat_c] = (air.t_r - 491.67) / 1.8;
  ensure_propulsion_state(m, s);
  return s;
}

inline Eigen::Vector3d step(const Model& m, State& s, Discrete mode, Eigen::Vector3d* M = nullptr) {
  Eigen::Vector3d F, Mo;
  run_propulsion(m, Frames{}, s, mode, F, Mo);
  if (M) *M = Mo;
  return F;
}

inline PropId prop(const Model& m, const std::string& name) {
  auto id = m.props.find(name);
  EXPECT_TRUE(id.has_value()) << name;
  return id.value_or(0);
}

}  // namespace sortie::test
