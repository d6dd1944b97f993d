#pragma once
// JSBSim's dispersion attributes on numbers in model files:
//   <ixx unit="SLUG*FT2" dispersion="0.5" type="gaussian"> 1200 </ixx>
// At load the number becomes a hidden property slot ("dispersion/<n>") holding the nominal, and
// the consumer reads the slot; the registry keeps the record for a campaign. D is converted with
// the element's unit= like the number itself.
#include <string>
#include <string_view>

#include "libfdm/model/properties.h"
#include "libfdm/parse/element.h"

namespace sortie {

// kNoProp when `el` has no dispersion= attribute; otherwise the slot, defined with initial value
// `nominal` (already in `unit`). Throws LoadError at `el` for an unknown type= or a negative D.
PropId dispersed_slot(PropertyRegistry& props, const Element& el, std::string_view context,
                      double nominal, std::string_view unit);

// Same for a number that already has a property slot (a point-mass weight): record only.
void record_dispersion(PropertyRegistry& props, const Element& el, std::string_view context,
                       PropId slot, double nominal, std::string_view unit);

}  // namespace sortie
