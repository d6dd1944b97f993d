#include "libfdm/sim/load_parts.h"

namespace sortie {

void ModelCompiler::ground_reactions(const Element& el) {
  int i = 0;
  for (const Element* c : el.children_named("contact")) {
    const std::string type = c->attr_or("type", "BOGEY");
    if (type != "BOGEY" && type != "STRUCTURE")
      c->fail("unknown contact type \"" + type + "\" (BOGEY or STRUCTURE)");
    if (!c->child("spring_coeff")) c->fail("<contact> needs a <spring_coeff>");
    const Element* loc = c->child("location");
    if (!loc) c->fail("<contact> needs a <location>");
    m.ground.contacts.push_back({read_location(*loc, "IN"), c->loc});
    const std::string base =
        "gear/unit" + (i == 0 ? std::string() : "[" + std::to_string(i) + "]") + "/";
    for (const char* p :
         {"AGL-ft", "WOW", "x-position", "y-position", "z-position", "compression-ft",
          "compression-velocity-fps", "static_friction_coeff", "dynamic_friction_coeff",
          "slip-angle-deg", "side_friction_coeff", "rolling_friction_coeff", "solid", "bumpiness",
          "maximum-force-lbs", "rolling_friction-factor", "static-friction-factor"})
      m.props.define(base + p, kReadWrite, 0.0, c->loc);
    m.props.define(base + "wheel-speed-fps", kRead, 0.0, c->loc);
    ++i;
  }
  m.props.set_initial(m.s.gear_num_units, i);
}

}  // namespace sortie
