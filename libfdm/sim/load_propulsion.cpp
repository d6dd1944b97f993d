#include "libfdm/sim/load_parts.h"

namespace sortie {

void ModelCompiler::propulsion(const Element& el) {
  declare_properties(el);
  for (const auto& c : el.children)
    if (c.name != "property")
      c.fail("<" + c.name +
             "> in <propulsion> is not supported yet (engines, thrusters and tanks "
             "arrive with the aircraft-systems work); refusing to fly this model without it");
}

}  // namespace sortie
