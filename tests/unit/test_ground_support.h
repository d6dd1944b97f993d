#pragma once
// Tiny aircraft for the ground-reaction tests: a rigid body with no aerodynamics standing on
// contacts written inline, on flat terrain at sea level.
#include <filesystem>
#include <fstream>
#include <string>

#include "libfdm/sim/simulation.h"
#include "tests/support/reference.h"

namespace sortie::test {

// Writes <root>/aircraft/gt/gt.xml (mass_balance + the given <ground_reactions> body and
// optional extra top-level XML) and <root>/aircraft/gt/ic.xml, returns the root.
inline std::filesystem::path write_ground_aircraft(const std::string& contacts,
                                                   const std::string& ic_body,
                                                   const std::string& extra = "") {
  const auto root = make_temp_dir("ground");
  std::filesystem::create_directories(root / "aircraft/gt");
  std::ofstream(root / "aircraft/gt/gt.xml") << R"(<?xml version="1.0"?>
<fdm_config name="gt" version="2.0" release="ALPHA">
  <metrics>
    <wingarea unit="FT2"> 100 </wingarea> <wingspan unit="FT"> 30 </wingspan>
    <chord unit="FT"> 4 </chord>
    <location name="AERORP" unit="IN"> <x> 80 </x> <y> 0 </y> <z> 0 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 1000 </ixx> <iyy unit="SLUG*FT2"> 1500 </iyy>
    <izz unit="SLUG*FT2"> 2200 </izz>
    <emptywt unit="LBS"> 2000 </emptywt>
    <location name="CG" unit="IN"> <x> 80 </x> <y> 0 </y> <z> 0 </z> </location>
  </mass_balance>
  <ground_reactions>)" << contacts << R"(</ground_reactions>)"
                                             << extra << R"(
  <aerodynamics/>
</fdm_config>
)";
  std::ofstream(root / "aircraft/gt/ic.xml")
      << "<initialize name=\"ic\">" << ic_body << "</initialize>\n";
  return root;
}

inline Simulation load_ground_aircraft(const std::filesystem::path& root,
                                       std::vector<std::pair<std::string, double>> props = {}) {
  RunOptions o;
  o.root = root;
  o.aircraft = "gt";
  o.initfile = "ic";
  o.outputs = false;
  o.end_time = 1e9;
  o.properties = std::move(props);
  return Simulation::load(o);
}

inline double prop(const Simulation& sim, const std::string& name) {
  return sim.state().v[static_cast<std::size_t>(*sim.model().props.find(name))];
}

// A wheel: location [in], spring [lbf/ft], damping [lbf/ft/s], extra elements.
inline std::string bogey(const std::string& name, double x, double y, double z, double k, double b,
                         const std::string& extra = "") {
  return "<contact type=\"BOGEY\" name=\"" + name + "\"><location unit=\"IN\"><x>" +
         std::to_string(x) + "</x><y>" + std::to_string(y) + "</y><z>" + std::to_string(z) +
         "</z></location><static_friction>0.8</static_friction>"
         "<dynamic_friction>0.5</dynamic_friction><rolling_friction>0.02</rolling_friction>"
         "<spring_coeff unit=\"LBS/FT\">" +
         std::to_string(k) + "</spring_coeff><damping_coeff unit=\"LBS/FT/SEC\">" +
         std::to_string(b) + "</damping_coeff>" + extra + "</contact>\n";
}

// Level, at rest, CG `h_ft` above sea level (terrain at 0).
inline std::string ic_at(double h_ft, double wbody_fps = 0.0) {
  return "<ubody unit=\"FT/SEC\">0</ubody><vbody unit=\"FT/SEC\">0</vbody>"
         "<wbody unit=\"FT/SEC\">" +
         std::to_string(wbody_fps) +
         "</wbody><latitude unit=\"DEG\">0</latitude><longitude unit=\"DEG\">0</longitude>"
         "<phi unit=\"DEG\">0</phi><theta unit=\"DEG\">0</theta><psi unit=\"DEG\">0</psi>"
         "<altitude unit=\"FT\">" +
         std::to_string(h_ft) + "</altitude><elevation unit=\"FT\">0</elevation>";
}

}  // namespace sortie::test
