#include "libfdm/sim/slots.h"

#include "libfdm/sim/winds.h"

namespace sortie {

CoreSlots define_core_properties(PropertyRegistry& props) {
  CoreSlots s;
#define SORTIE_DEFINE_SLOT(member, name, flags) s.member = props.define(name, flags);
  SORTIE_CORE_PROPERTIES(SORTIE_DEFINE_SLOT)
  SORTIE_DERIVED_PROPERTIES(SORTIE_DEFINE_SLOT)
#undef SORTIE_DEFINE_SLOT
  set_winds_defaults(props, s);
  return s;
}

}  // namespace sortie
