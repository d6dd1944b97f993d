#include "libfdm/sim/fcs_properties.h"

#include <numbers>
#include <string>

namespace sortie {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

struct Surface {
  const char* name;
  bool has_mag;
};

constexpr Surface kSurfaces[] = {
    {"left-aileron", true}, {"right-aileron", true}, {"elevator", true}, {"rudder", true},
    {"flap", false},        {"speedbrake", true},    {"spoiler", true},
};

std::string pos(const char* surface, const char* form) {
  return std::string("fcs/") + surface + "-pos-" + form;
}

}  // namespace

void define_fcs_properties(Model& m) {
  auto& p = m.props;
  auto& reset = m.systems.reset_props;
  for (const char* cmd : {"aileron", "elevator", "rudder", "flap", "speedbrake", "spoiler",
                          "pitch-trim", "roll-trim", "yaw-trim"})
    reset.push_back(p.define(std::string("fcs/") + cmd + "-cmd-norm", kReadWrite));
  for (const auto& s : kSurfaces) {
    reset.push_back(p.define(pos(s.name, "rad"), kReadWrite));
    reset.push_back(p.define(pos(s.name, "deg"), kReadWrite));
    reset.push_back(p.define(pos(s.name, "norm"), kReadWrite));
    if (s.has_mag) reset.push_back(p.define(std::string("fcs/mag-") + s.name + "-pos-rad", kRead));
  }
  for (const char* n : {"gear/gear-pos-norm", "gear/gear-cmd-norm", "fcs/left-brake-cmd-norm",
                        "fcs/right-brake-cmd-norm", "fcs/center-brake-cmd-norm",
                        "gear/tailhook-pos-norm", "fcs/wing-fold-pos-norm"})
    p.define(n, kReadWrite);
  reset.push_back(p.define("gear/tailhook-pos-norm"));
  reset.push_back(p.define("fcs/wing-fold-pos-norm"));
  // FGFCS starts with the gear down.
  p.set_initial(p.define("gear/gear-pos-norm"), 1.0);
  p.set_initial(p.define("gear/gear-cmd-norm"), 1.0);
  m.systems.channel_dt = p.define("simulation/channel-dt", kRead);
  m.systems.semimajor = m.planet.semimajor_ft;
  m.systems.semiminor = m.planet.semiminor_ft;
}

int add_engine_controls(Model& m) {
  const int n = static_cast<int>(m.systems.engines.size());
  const std::string idx = n == 0 ? "" : "[" + std::to_string(n) + "]";
  auto def = [&](const char* base) { return m.props.define(std::string(base) + idx, kReadWrite); };
  EngineControls e;
  e.throttle_cmd = def("fcs/throttle-cmd-norm");
  e.throttle_pos = def("fcs/throttle-pos-norm");
  e.mixture_cmd = def("fcs/mixture-cmd-norm");
  e.mixture_pos = def("fcs/mixture-pos-norm");
  e.advance_cmd = def("fcs/advance-cmd-norm");
  e.advance_pos = def("fcs/advance-pos-norm");
  e.feather_cmd = def("fcs/feather-cmd-norm");
  e.feather_pos = def("fcs/feather-pos-norm");
  m.systems.engines.push_back(e);
  return n;
}

FcsTarget fcs_target(const PropertyRegistry& props, PropId id) {
  FcsTarget t;
  t.id = id;
  const std::string& name = props.info(id).name;
  for (const auto& s : kSurfaces) {
    const bool rad = name == pos(s.name, "rad");
    const bool deg = name == pos(s.name, "deg");
    if (!rad && !deg) continue;
    if (auto twin = props.find(pos(s.name, rad ? "deg" : "rad"))) t.twin = *twin;
    t.twin_scale = rad ? kRadToDeg : 1.0 / kRadToDeg;
    if (!s.has_mag) continue;
    if (auto mag = props.find(std::string("fcs/mag-") + s.name + "-pos-rad")) t.mag = *mag;
    t.mag_scale = rad ? 1.0 : 1.0 / kRadToDeg;
  }
  return t;
}

}  // namespace sortie
